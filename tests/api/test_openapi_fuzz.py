"""Schemathesis with every check it has (as `schemathesis run --checks all`) against the backend served
by uvicorn on loopback, the vessel side in this process, on a bus and data folder of its own: the
commands it sends (reset, time scale, missions, traffic) change that world only.

Every operation gets its examples, the coverage phase's cases and at most MAX_EXAMPLES generated
ones, each with an operator token (the checks send some again without one, and expect 401)."""

from __future__ import annotations

from collections.abc import Iterator

import pytest
import requests
import schemathesis
from hypothesis import HealthCheck, settings
from schemathesis.checks import CHECKS, load_all_checks
from schemathesis.config import SchemathesisConfig

from backend.api.main import create_app
from backend.core.config import Settings
from tests.api.conftest import OBSERVER, OPERATOR, embedded_app
from tests.utils.serving import serving

MAX_EXAMPLES = 10
"""Generated cases per operation, beyond the examples and coverage cases: the run takes about
two minutes on this machine."""
TIME_SCALE = 10.0
"""The scale the world runs at (embedded_app's), restored after each case that changes it: a case of
0.01 would otherwise leave the cases after it a world too slow to answer a reset in time."""

load_all_checks()
ALL_CHECKS = list(CHECKS.get_all())
HEADERS = {"Authorization": f"Bearer {OPERATOR}"}
ON_THE_MAP = [
    "POST /api/v1/missions",
    "POST /api/v1/plans/transit",
    "POST /api/v1/plans/docking",
    "POST /api/v1/sim/reset",
    "POST /api/v1/sim/traffic",
    "POST /api/v1/sim/obstacles",
]
"""Operations that refuse a pose the harbour map makes unusable (on land, outside the map, the goal at
the start; an obstacle on land or on a vessel, or a polygon that crosses itself or has no area) with a
422 that says so, as their OpenAPI 422 describes: a JSON Schema cannot draw a coastline or a simple
polygon, so for these alone a schema-valid request may get 422. Every other operation's
schema-valid requests must be taken."""
CONFIG = SchemathesisConfig.from_dict(
    {
        # The operator token as the document's bearer scheme: schemathesis then knows each case carries it,
        # and leaves it out itself where a check needs it missing.
        "auth": {"openapi": {"HTTPBearer": {"bearer": OPERATOR}}},
        "operations": [
            {
                "include-name": ON_THE_MAP,
                "checks": {
                    "positive_data_acceptance": {
                        "expected-statuses": ["2xx", "3xx", "401", "403", "404", "409", "422", "429", "5xx"]
                    }
                },
            }
        ],
    }
)
schema = schemathesis.openapi.from_dict(
    create_app(Settings(operator_token=OPERATOR, observer_token=OBSERVER)).openapi(), config=CONFIG
)


@pytest.fixture(scope="module")
def base_url(tmp_path_factory) -> Iterator[str]:
    with embedded_app(tmp_path_factory.mktemp("fuzz"), time_scale=TIME_SCALE) as app, serving(app) as url:
        yield url


def test_checks_are_all_of_them():
    """The run's checks are every check schemathesis registers, not a chosen few."""
    assert {check.__name__ for check in ALL_CHECKS} >= {
        "not_a_server_error",
        "status_code_conformance",
        "content_type_conformance",
        "response_schema_conformance",
        "response_headers_conformance",
        "positive_data_acceptance",
        "negative_data_rejection",
        "missing_required_header",
        "ignored_auth",
        "unsupported_method",
    }


@schema.parametrize()
@settings(max_examples=MAX_EXAMPLES, deadline=None, suppress_health_check=list(HealthCheck))
def test_contract(case, base_url):
    try:
        case.call_and_validate(base_url=base_url, checks=ALL_CHECKS, timeout=60)
    finally:
        if case.path == "/api/v1/sim/time-scale":
            requests.put(f"{base_url}/api/v1/sim/time-scale", json={"scale": TIME_SCALE}, headers=HEADERS, timeout=10)


def test_the_cases_carried_the_operator_token(base_url):
    """After the run (this test comes last in the module): commands went in as the operator's, and
    some were taken, so the run was not one of 401s only."""
    audit = requests.get(f"{base_url}/api/v1/audit", params={"limit": 1000}, headers=HEADERS, timeout=10).json()
    assert {row["role"] for row in audit} >= {"operator", "anonymous"}
    assert any(row["role"] == "operator" and row["accepted"] for row in audit)
