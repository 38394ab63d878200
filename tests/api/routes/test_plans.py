from __future__ import annotations

import time

import pytest

OPEN_WATER = {
    "map": "brattora",
    "start": {"north": -200.0, "east": -500.0, "heading_deg": 0.0},
    "goal": {"north": -100.0, "east": -500.0, "heading_deg": 0.0},
}


def _leg(start, goal, **extra) -> dict:
    return {
        "map": "brattora",
        "start": dict(zip(("north", "east", "heading_deg"), start, strict=True)),
        "goal": dict(zip(("north", "east", "heading_deg"), goal, strict=True)),
        **extra,
    }


def test_plan_transit(client, observer):
    response = client.post("/api/v1/plans/transit", json=OPEN_WATER, headers=observer)
    assert response.status_code == 200
    plan = response.json()
    assert plan["status"] == "exact"
    first, last = plan["points"][0], plan["points"][-1]
    assert (first["north"], first["east"], first["u"]) == pytest.approx((-200.0, -500.0, 0.0), abs=1e-3)
    assert (last["north"], last["east"], last["u"]) == pytest.approx((-100.0, -500.0, 0.0), abs=1e-3)
    assert last["t"] == pytest.approx(plan["duration_s"])
    assert 95.0 < plan["length_m"] < 110.0 and 3.0 < plan["energy_wh"] < 15.0
    assert all(0.0 <= p["heading_deg"] < 360.0 for p in plan["points"])
    stages = plan["stages"]
    assert plan["solve_time_s"] == pytest.approx(stages["search_s"] + stages["build_s"] + stages["ocp_s"])


@pytest.mark.parametrize(
    "body, detail",
    [
        (
            _leg((-100.0, 100.0, 0.0), (-100.0, -500.0, 0.0)),
            "The start (-100.0, 100.0) is on land in the map 'brattora'; give a pose in water.",
        ),
        (
            _leg((-200.0, -500.0, 0.0), (-400.0, -500.0, 0.0)),
            "The goal (-400.0, -500.0) is outside the map 'brattora'; give a pose inside its boundary.",
        ),
        (
            _leg((24.0, 31.0, -80.0), (-100.0, -500.0, 0.0)),
            "The start (24.0, 31.0) is 1.9 m from land or the map's edge,"
            " closer than the 10 m clearance; move it farther out.",
        ),
        (
            {**OPEN_WATER, "map": "ravnkloa", "start": {"north": -46.0, "east": 0.0, "heading_deg": 0.0}},
            "The start (-46.0, 0.0) is 4.0 m from land or the map's edge,"
            " closer than the 5 m clearance; move it farther out.",
        ),
        (
            {**OPEN_WATER, "map": "atlantis"},
            "There is no map 'atlantis'; use one of box_harbour, brattora, l_quay, narrow_channel, ravnkloa.",
        ),
    ],
)
def test_plan_transit_bad_poses(client, observer, body, detail):
    response = client.post("/api/v1/plans/transit", json=body, headers=observer)
    assert response.status_code == 422 and response.json() == {"detail": detail}


def test_plan_transit_unreachable(client, observer):
    """box_harbour's outer ring (the goal 11.7 m from land) is walled off from its centre at r_c = 8 m."""
    started = time.monotonic()
    body = {**_leg((0.0, 0.0, 0.0), (88.3, 88.3, 0.0), clearance_m=8.0), "map": "box_harbour"}
    response = client.post("/api/v1/plans/transit", json=body, headers=observer)
    assert response.status_code == 200
    assert response.json()["status"] == "infeasible" and response.json()["points"] == []
    assert time.monotonic() - started < 5.0


def test_plan_transit_time_budget(client, observer):
    started = time.monotonic()
    body = _leg((80.0, -10.0, -135.0), (-155.0, -430.0, 0.0), time_budget_s=0.05)
    response = client.post("/api/v1/plans/transit", json=body, headers=observer)
    assert response.status_code == 200 and response.json()["status"] == "timeout"
    assert time.monotonic() - started < 3.0


def test_plan_transit_needs_a_token(client):
    response = client.post("/api/v1/plans/transit", json=OPEN_WATER)
    assert response.status_code == 401
