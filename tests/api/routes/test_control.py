"""Command authority over REST (CONTRACT.md `/vessels/{id}/control`; docs/command-authority.md): two
operator consoles, a script that sends no client id, and a lease lapsing on a fake clock."""

from __future__ import annotations

import re

import pytest

from tests.utils.waiting import wait_for

CONTROL = "/api/v1/vessels/milliampere/control"
WAYPOINTS = {
    "vessel": "milliampere",
    "kind": "waypoints",
    "waypoints": [{"north": 80.0, "east": -10.0, "heading_deg": -135.0}],
}
HELD = re.compile(
    r"^Console 'console-a' \(operator 'ann'\) has had control of 'milliampere' since \d\d:\d\d:\d\d UTC; "
    r"take control \(POST /api/v1/vessels/milliampere/control\) to command it\.$"
)


def as_client(headers: dict, client: str) -> dict:
    return {**headers, "X-Ferry-Client": client}


@pytest.fixture
def clock(client):
    """The authority's clock, in s, that the test moves; navigation heard, so missions can be made."""
    services = client.app.state.services
    now = [0.0]
    services.authority.clock = lambda: now[0]
    wait_for(lambda: services.runner.nav("milliampere") is not None, what="navigation at the runner")
    return now


def test_take_control_and_renew_it(client, operator, observer, clock):
    assert client.get(CONTROL, headers=observer).json() == {
        "vessel": "milliampere",
        "holder": None,
        "since": None,
        "lease_s": 10.0,
        "expires_in_s": None,
    }
    taken = client.post(CONTROL, json={"client": "console-a", "operator": "ann"}, headers=operator)
    assert taken.status_code == 200
    body = taken.json()
    assert body["holder"] == {"client": "console-a", "operator": "ann"} and body["expires_in_s"] == 10.0
    clock[0] = 6.0
    renewed = client.post(CONTROL, json={"client": "console-a", "operator": "ann"}, headers=operator).json()
    assert renewed["since"] == body["since"] and renewed["expires_in_s"] == 10.0
    assert client.get(CONTROL, headers=observer).json() == renewed


def test_a_second_console_needs_force_and_the_first_is_then_refused(client, operator, clock):
    client.post(CONTROL, json={"client": "console-a", "operator": "ann"}, headers=operator).raise_for_status()
    refused = client.post(CONTROL, json={"client": "console-b"}, headers=operator)
    assert refused.status_code == 409
    assert re.fullmatch(
        r"Console 'console-a' \(operator 'ann'\) has held control of 'milliampere' since \d\d:\d\d:\d\d UTC; "
        r"take it over with force: true\.",
        refused.json()["detail"],
    )
    assert client.get(CONTROL, headers=operator).json()["holder"]["client"] == "console-a"  # unchanged

    a, b = as_client(operator, "console-a"), as_client(operator, "console-b")
    assert client.post("/api/v1/missions", json=WAYPOINTS, headers=a).status_code == 201  # the holder commands
    for path in ("/api/v1/vessels/milliampere/rearm", "/api/v1/vessels/milliampere/manual"):
        assert HELD.match(client.post(path, json={"surge_n": 0}, headers=b).json()["detail"])

    taken = client.post(CONTROL, json={"client": "console-b", "operator": "bo", "force": True}, headers=operator)
    assert taken.json()["holder"] == {"client": "console-b", "operator": "bo"}
    mission = client.post("/api/v1/missions", json=WAYPOINTS, headers=a)
    assert mission.status_code == 409 and "Console 'console-b' (operator 'bo') has had control" in mission.text
    created = client.post("/api/v1/missions", json=WAYPOINTS, headers=b)
    assert created.status_code == 201
    for action in ("start", "abort"):
        refused = client.post(f"/api/v1/missions/{created.json()['id']}/{action}", headers=a)
        assert refused.status_code == 409 and "console-b" in refused.json()["detail"]
    assert client.get(f"/api/v1/missions/{created.json()['id']}", headers=a).json()["state"] == "Ready"


def test_a_script_commands_while_no_console_holds_control(client, operator, clock):
    assert client.post("/api/v1/missions", json=WAYPOINTS, headers=operator).status_code == 201
    client.post(CONTROL, json={"client": "console-a", "operator": "ann"}, headers=operator).raise_for_status()
    refused = client.post("/api/v1/missions", json=WAYPOINTS, headers=operator)
    assert refused.status_code == 409 and HELD.match(refused.json()["detail"])
    clock[0] = 10.5  # the console stopped renewing: its lease lapsed
    assert client.get(CONTROL, headers=operator).json()["holder"] is None
    assert client.post("/api/v1/missions", json=WAYPOINTS, headers=operator).status_code == 201
    assert client.post(CONTROL, json={"client": "console-b"}, headers=operator).status_code == 200  # no force needed


def test_release_control(client, operator, clock):
    client.post(CONTROL, json={"client": "console-a", "operator": "ann"}, headers=operator).raise_for_status()
    other = client.delete(CONTROL, headers=as_client(operator, "console-b"))
    assert other.status_code == 409 and "only the holder can release it" in other.json()["detail"]
    released = client.delete(CONTROL, headers=as_client(operator, "console-a"))
    assert released.status_code == 200 and released.json()["holder"] is None


def test_control_refusals_change_nothing(client, operator, observer, clock):
    client.post(CONTROL, json={"client": "console-a", "operator": "ann"}, headers=operator).raise_for_status()
    forbidden = client.post(CONTROL, json={"client": "spy", "force": True}, headers=observer)
    assert forbidden.status_code == 403
    unknown = client.post("/api/v1/vessels/titanic/control", json={"client": "b", "force": True}, headers=operator)
    assert unknown.status_code == 404
    for body in ({"client": 7, "force": True}, {"client": "b", "force": "yes"}, {"client": ""}, {"force": True}):
        assert client.post(CONTROL, json=body, headers=operator).status_code == 422
    long_id = client.post("/api/v1/missions", json=WAYPOINTS, headers=as_client(operator, "x" * 65))
    assert long_id.status_code == 422
    assert client.get(CONTROL, headers=observer).json()["holder"] == {"client": "console-a", "operator": "ann"}
