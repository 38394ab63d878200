#!/usr/bin/env bash
# Writes the Foxglove JSON schemas the recordings use (backend/foxglove_schemas/*.json) from
# Foxglove's own published package, @foxglove/schemas on npm (MIT), at the version pinned here: the
# files are theirs, not written by hand. Needs npm and node; run it when the version changes.
set -euo pipefail
cd "$(dirname "$0")/.."
VERSION=2.1.0
SCHEMAS="LocationFix FrameTransform SceneUpdate GeoJSON Log"
out=backend/foxglove_schemas
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
(cd "$work" && npm pack --silent "@foxglove/schemas@$VERSION" >/dev/null && tar xzf foxglove-schemas-"$VERSION".tgz)
node - "$work" "$PWD/$out" "$VERSION" $SCHEMAS <<'JS'
const [dir, out, version, ...names] = process.argv.slice(2);
const schemas = require(dir + "/package/dist/jsonschema/index.js");
const fs = require("fs");
for (const name of names) {
  fs.writeFileSync(`${out}/${name}.json`, JSON.stringify(schemas[name], null, 2) + "\n");
}
fs.writeFileSync(`${out}/README.md`, [
  "# Foxglove's JSON schemas",
  "",
  `Written by \`scripts/foxglove-schemas.sh\` from Foxglove's package \`@foxglove/schemas\` ${version} on npm`,
  "(MIT licence, by Foxglove, who generate it from github.com/foxglove/foxglove-sdk), unchanged:",
  "the schemas of the Foxglove channels in our recordings (backend/foxglove.py, docs/recordings.md).",
  "Do not edit them; change the version in the script and run it again.",
  "",
].join("\n"));
JS
echo "wrote $SCHEMAS to $out (@foxglove/schemas $VERSION)"
