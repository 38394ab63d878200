#!/usr/bin/env bash
# Regenerates the console's API types (frontend/src/api/schema.d.ts) from the backend's OpenAPI
# document, so the TypeScript client cannot drift from the pydantic models (STYLE.md, frontend/).
# The document is taken from the app itself, no server needed. tests/frontend checks it is current
# by generating to another file: `scripts/generate-client.sh [output]`.
set -euo pipefail
cd "$(dirname "$0")/.."
PY=${PY:-.venv/bin/python}
out=${1:-frontend/src/api/schema.d.ts}
spec=$(mktemp --suffix=.json)
trap 'rm -f "$spec"' EXIT
"$PY" -c 'import json
from backend.api.main import create_app
from backend.core.config import Settings
print(json.dumps(create_app(Settings()).openapi(), indent=1, sort_keys=True))' > "$spec"
# Fields with a default stay optional: a request may leave them out and get the server's default.
frontend/node_modules/.bin/openapi-typescript "$spec" --default-non-nullable false -o "$out"
