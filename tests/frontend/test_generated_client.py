"""The console's API types are generated from the backend's OpenAPI document (STYLE.md, frontend/):
regenerating them must change nothing, or the console was built against another API."""

from __future__ import annotations

import subprocess
import sys

from tests.utils.processes import ROOT

COMMITTED = ROOT / "frontend" / "src" / "api" / "schema.d.ts"


def test_generated_client_matches_the_api(tmp_path):
    fresh = tmp_path / "schema.d.ts"
    subprocess.run([ROOT / "scripts" / "generate-client.sh", fresh], cwd=ROOT, check=True, capture_output=True,
                   env={"PATH": "/usr/bin:/bin", "PY": sys.executable})
    assert fresh.read_text() == COMMITTED.read_text(), \
        "frontend/src/api/schema.d.ts is out of date with the API: run scripts/generate-client.sh and commit it."
