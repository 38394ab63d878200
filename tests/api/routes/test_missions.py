"""Missions and safe mode through the REST API (CONTRACT.md), with the vessel side in-process
(tests/api/conftest.py embedded()) in lockstep (time scale 'max') and the test planners (tests/utils/planners.py)."""

from __future__ import annotations

import itertools

import pytest

from tests.api.conftest import embedded
from tests.utils.planners import fake_planners
from tests.utils.waiting import wait_for

V = "milliampere"
PAPER_H = {
    "undock": {"north": 80.0, "east": -10.0, "heading_deg": -135.0},
    "transit": [
        {"north": -155.0, "east": -430.0, "heading_deg": 0.0},
        {"north": -155.0, "east": -430.0, "heading_deg": 180.0},
        {"north": 30.0, "east": -70.0, "heading_deg": 45.0},
    ],
    "dock": {"north": 51.71, "east": -74.60, "heading_deg": 138.7},
}


@pytest.fixture
def client(tmp_path):
    """The backend and the vessel side in lockstep (time scale 'max'): the closed loop sails the same
    however loaded the machine is. At 10x, a loaded two-core CI machine starved the DP node of
    references and a leg timed out."""
    with embedded(tmp_path, time_scale="max") as test_client:
        yield test_client


@pytest.fixture
def api(client, operator):
    """The client with test planners in the runner and navigation heard."""
    services = client.app.state.services
    services.runner.planners = fake_planners(services.harbour)
    wait_for(lambda: services.runner.nav(V) is not None, what="navigation at the runner")
    return client


def create(client, headers, **body):
    return client.post("/api/v1/missions", json={"vessel": V, **body}, headers=headers)


def test_create_crossing(api, operator):
    response = create(api, operator, kind="crossing", poses=PAPER_H)
    assert response.status_code == 201
    mission = response.json()
    assert mission["state"] == "Ready" and mission["active_states"] == ["Ready"] and mission["kind"] == "crossing"
    assert mission["plan"] is None and mission["error"] is None
    assert mission["metrics"] == {
        "elapsed_s": 0.0,
        "distance_m": 0.0,
        "energy_wh": 0.0,
        "min_clearance_m": None,
        "min_obstacle_clearance_m": None,
        "eta_s": None,
    }


def test_create_waypoints_and_to_berth(api, operator, observer):
    waypoints = create(api, operator, kind="waypoints", waypoints=[PAPER_H["undock"]])
    to_berth = create(api, operator, kind="crossing", to_berth="breakwater_quay")
    assert waypoints.status_code == to_berth.status_code == 201
    listed = api.get("/api/v1/missions", headers=observer).json()
    assert listed["count"] == 2 and [m["id"] for m in listed["data"]] == [to_berth.json()["id"], waypoints.json()["id"]]


def test_create_mission_refuses_land_and_unknown_names(api, operator):
    on_land = {**PAPER_H, "dock": {"north": 0.0, "east": 100.0, "heading_deg": 0.0}}
    assert create(api, operator, kind="crossing", poses=on_land).json() == {
        "detail": "The dock pose puts the hull on land or outside the map; move it into open water."
    }
    assert create(api, operator, kind="crossing", to_berth="atlantis").json() == {
        "detail": "There is no berth 'atlantis' on map brattora; use one of brattora_quay, breakwater_quay."
    }
    unknown = api.post(
        "/api/v1/missions",
        json={"vessel": "titanic", "kind": "waypoints", "waypoints": [PAPER_H["undock"]]},
        headers=operator,
    )
    assert unknown.status_code == 404
    assert unknown.json() == {"detail": "Unknown vessel 'titanic'; the runner drives milliampere."}
    both = create(api, operator, kind="crossing", to_berth="breakwater_quay", poses=PAPER_H)
    assert both.status_code == 422 and "exactly one of 'to_berth' or 'poses'" in both.json()["detail"]


def test_start_crossing(api, operator, observer):
    mission_id = create(api, operator, kind="crossing", poses=PAPER_H).json()["id"]
    started = api.post(f"/api/v1/missions/{mission_id}/start", headers=operator)
    assert started.status_code == 200

    def undocking():
        mission = api.get(f"/api/v1/missions/{mission_id}", headers=observer).json()
        return mission if mission["state"] == "Undock" and mission["plan"] else None

    mission = wait_for(undocking, what="the mission undocking with a plan")
    assert [e["state"] for e in mission["history"]][:2] == ["Ready", "PlanTransit1"]
    state = wait_for(
        lambda: (s := api.get(f"/api/v1/vessels/{V}/state", headers=observer).json())["mode"] == "auto" and s,
        what="the vessel state in auto",
    )
    assert state["mission"] == {"id": mission_id, "state": "Undock"}


def sail_two_waypoints(api, operator, observer) -> dict:
    """A waypoint mission from (-155, -430) north then east to (-120, -400), to its end: the mission."""
    api.post(
        "/api/v1/sim/reset",
        json={"vessel": V, "pose": {"north": -155.0, "east": -430.0, "heading_deg": 0.0}},
        headers=operator,
    ).raise_for_status()
    waypoints = [
        {"north": -120.0, "east": -430.0, "heading_deg": 0.0},
        {"north": -120.0, "east": -400.0, "heading_deg": 90.0},
    ]
    mission_id = create(api, operator, kind="waypoints", waypoints=waypoints).json()["id"]
    assert api.post(f"/api/v1/missions/{mission_id}/start", headers=operator).status_code == 200
    return wait_for(
        lambda: (
            (m := api.get(f"/api/v1/missions/{mission_id}", headers=observer).json())["state"] in ("Finished", "Failed")
            and m
        ),
        timeout_s=60,
        what="the mission's end",
    )


def test_a_waypoint_mission_plans_sails_and_finishes(api, operator, observer):
    """A waypoint mission waits for its first leg's plan after the start, as Transit1 does in a crossing."""
    mission = sail_two_waypoints(api, operator, observer)
    assert mission["state"] == "Finished", mission["error"]
    assert [e["state"] for e in mission["history"]] == [
        "Ready",
        "PlanTransit1",
        "PlanTransit2",
        "Transit1",
        "Transit2",
        "Finished",
    ]
    pose = api.get(f"/api/v1/vessels/{V}/state", headers=observer).json()["pose"]
    assert abs(pose["north"] + 120.0) < 1.0 and abs(pose["east"] + 400.0) < 1.0


def test_a_running_mission_gives_its_plan_on_the_bus_clock(api, operator, observer):
    """The plan's times are bus times, as the state's `t`, so a console can tell the time left."""
    api.post(
        "/api/v1/sim/reset",
        json={"vessel": V, "pose": {"north": -155.0, "east": -430.0, "heading_deg": 0.0}},
        headers=operator,
    ).raise_for_status()
    waypoints = [{"north": -120.0, "east": -430.0, "heading_deg": 0.0}]
    mission_id = create(api, operator, kind="waypoints", waypoints=waypoints).json()["id"]
    assert api.post(f"/api/v1/missions/{mission_id}/start", headers=operator).status_code == 200
    mission = wait_for(
        lambda: (m := api.get(f"/api/v1/missions/{mission_id}", headers=observer).json())["state"] == "Transit" and m,
        timeout_s=30,
        what="the mission in transit",
    )
    now = api.get(f"/api/v1/vessels/{V}/state", headers=observer).json()["t"]
    entered = next(e["entered_t"] for e in mission["history"] if e["state"] == "Transit")
    points = mission["plan"]["points"]
    # The plan begins as the leg does, on the bus clock; a planner's clock would begin at 0. (The reset above
    # may restart the bus clock, and a short leg plans in a second: the leg can begin as early as t = 1 s.)
    assert entered >= 0.5 and points[0]["t"] == pytest.approx(entered, abs=0.01)
    assert points[-1]["t"] - points[0]["t"] == pytest.approx(mission["plan"]["duration_s"], abs=0.01)
    assert points[-1]["t"] > now


def test_start_crossing_not_found(api, operator):
    response = api.post("/api/v1/missions/nope/start", headers=operator)
    assert response.status_code == 404
    assert response.json() == {"detail": "There is no mission 'nope'; GET /api/v1/missions lists them."}


def test_start_crossing_wrong_state(api, operator):
    mission_id = create(api, operator, kind="crossing", poses=PAPER_H).json()["id"]
    assert api.post(f"/api/v1/missions/{mission_id}/start", headers=operator).status_code == 200
    again = api.post(f"/api/v1/missions/{mission_id}/start", headers=operator)
    assert again.status_code == 409
    assert again.json()["detail"].startswith(f"Mission {mission_id} is ")
    assert again.json()["detail"].endswith(", not Ready; only a Ready mission starts.")
    other = create(api, operator, kind="waypoints", waypoints=[PAPER_H["undock"]]).json()["id"]
    busy = api.post(f"/api/v1/missions/{other}/start", headers=operator)
    assert busy.status_code == 409
    assert busy.json() == {"detail": f"Vessel '{V}' is running mission {mission_id}; abort it first."}


def test_start_refused_while_a_monitor_is_in_alarm_or_the_wind_above_the_limit(api, operator, observer):
    """Issue 19: a start is refused, with a sentence naming the alarm, and the mission stays Ready."""
    mission_id = create(api, operator, kind="crossing", poses=PAPER_H).json()["id"]

    def monitor_alarm(key: str):
        alarms = api.get("/api/v1/alarms", headers=observer).json()
        return next((a for a in alarms if a["source"] == "monitor" and a["text"] and key in a["text"]), None)

    def refused_with(sentence_start: str) -> None:
        refused = api.post(f"/api/v1/missions/{mission_id}/start", headers=operator)
        assert refused.status_code == 409
        assert refused.json()["detail"].startswith(sentence_start)
        assert refused.json()["detail"].endswith("; start once it is rectified.")
        assert api.get(f"/api/v1/missions/{mission_id}", headers=observer).json()["state"] == "Ready"

    fault = {"vessel": V, "kind": "gnss_loss"}
    fault_id = api.post("/api/v1/sim/faults", json=fault, headers=operator).json()["id"]
    alarm = wait_for(lambda: monitor_alarm("GNSS position lost"), what="the navigation monitor's alarm")
    assert alarm["severity"] == "alarm" and alarm["state"] == "active_unacknowledged"
    refused_with(f"Vessel '{V}' has an active navigation alarm: GNSS position lost (no valid fix)")
    api.delete(f"/api/v1/sim/faults/{fault_id}", headers=operator)
    services = api.app.state.services
    wait_for(lambda: services.runner.monitors(V).blocking() is None, what="the navigation alarm rectified")

    assert api.put("/api/v1/sim/wind", json={"speed": 12.0, "from_deg": 90.0}, headers=operator).status_code == 200
    wait_for(lambda: monitor_alarm("The mean wind is 12.0 m/s"), what="the wind monitor's alarm")
    refused_with(f"Vessel '{V}' has an active wind alarm: The mean wind is 12.0 m/s, above the vessel's 10 m/s limit")


def test_abort_mission(api, operator, observer):
    mission_id = create(api, operator, kind="crossing", poses=PAPER_H).json()["id"]
    api.post(f"/api/v1/missions/{mission_id}/start", headers=operator)
    aborted = api.post(f"/api/v1/missions/{mission_id}/abort", headers=operator).json()
    assert aborted["state"] == "Failed" and aborted["error"] == "Aborted by the operator."
    again = api.post(f"/api/v1/missions/{mission_id}/abort", headers=operator)
    assert again.status_code == 409
    assert again.json() == {"detail": f"Mission {mission_id} is Failed; there is nothing to abort."}
    wait_for(
        lambda: api.get(f"/api/v1/vessels/{V}/state", headers=observer).json()["mode"] == "idle",
        what="the vessel idle after the abort",
    )


def test_a_wind_above_the_limit_holds_the_mission_which_resumes_when_it_drops(api, operator, observer):
    """docs/fault-responses.md: a Hold refuses the operator's resume while its condition is raised,
    and ends by itself once it is rectified; a resume with no Hold is a sentence."""
    start = {"north": -155.0, "east": -430.0, "heading_deg": 0.0}
    api.post("/api/v1/sim/reset", json={"vessel": V, "pose": start}, headers=operator).raise_for_status()
    waypoints = [{"north": 0.0, "east": -430.0, "heading_deg": 0.0}]
    mission_id = create(api, operator, kind="waypoints", waypoints=waypoints).json()["id"]
    assert api.post(f"/api/v1/missions/{mission_id}/start", headers=operator).status_code == 200
    url = f"/api/v1/missions/{mission_id}"

    def state() -> str:
        return api.get(url, headers=observer).json()["state"]

    wait_for(lambda: state() == "Transit", timeout_s=30, what="the transit under way")
    assert api.post(f"{url}/resume", headers=operator).json() == {
        "detail": f"Mission {mission_id} is Transit, not on Hold; there is nothing to resume."
    }
    assert api.put("/api/v1/sim/wind", json={"speed": 12.0, "from_deg": 90.0}, headers=operator).status_code == 200
    wait_for(lambda: state() == "Hold", timeout_s=10, what="the Hold")
    assert api.get(url, headers=observer).json()["active_states"][:2] == ["Hold", "Transit"]
    assert api.post(f"{url}/resume", headers=observer).status_code == 403
    refused = api.post(f"{url}/resume", headers=operator)
    assert refused.status_code == 409 and refused.json()["detail"].startswith(
        f"Mission {mission_id} is held by the wind condition: The mean wind is 12.0 m/s"
    )
    assert state() == "Hold"
    assert api.put("/api/v1/sim/wind", json={"speed": 2.0, "from_deg": 90.0}, headers=operator).status_code == 200
    wait_for(lambda: state() == "Transit", timeout_s=30, what="the transit resumed")
    assert api.post("/api/v1/missions/nosuchmission/resume", headers=operator).status_code == 404


def test_safe_mode_manual_and_rearm(api, operator, observer):
    mission_id = create(api, operator, kind="crossing", poses=PAPER_H).json()["id"]
    api.post(f"/api/v1/missions/{mission_id}/start", headers=operator)
    safe = api.post(f"/api/v1/vessels/{V}/safe-mode", json={"reason": "Kayak ahead."}, headers=operator)
    assert safe.status_code == 200
    assert safe.json() == {"vessel": V, "mode": "safe", "mission": {"id": mission_id, "state": "SafeMode"}}
    refused = api.post(f"/api/v1/missions/{mission_id}/start", headers=operator)
    assert refused.status_code == 409 and refused.json()["detail"] == (
        f"Vessel '{V}' is in safe mode; re-arm it before starting a mission."
    )
    command = {"surge_n": 200.0, "sway_n": 0.0, "yaw_nm": 0.0}
    assert api.post(f"/api/v1/vessels/{V}/manual", json=command, headers=operator).status_code == 200
    rearmed = api.post(f"/api/v1/vessels/{V}/rearm", headers=operator).json()
    assert rearmed == {"vessel": V, "mode": "idle", "mission": {"id": mission_id, "state": "Failed"}}
    mission = api.get(f"/api/v1/missions/{mission_id}", headers=observer).json()
    assert mission["error"] == "Aborted: the operator re-armed the vessel from safe mode."
    assert [e["state"] for e in mission["history"]][-2:] == ["SafeMode", "Failed"]


def test_manual_only_in_safe_mode(api, operator):
    response = api.post(
        f"/api/v1/vessels/{V}/manual", json={"surge_n": 100.0, "sway_n": 0.0, "yaw_nm": 0.0}, headers=operator
    )
    assert response.status_code == 409
    assert response.json() == {
        "detail": f"Vessel '{V}' is not in safe mode; manual commands are taken only in safe mode."
    }
    rearm = api.post(f"/api/v1/vessels/{V}/rearm", headers=operator)
    assert rearm.status_code == 409
    assert rearm.json() == {"detail": f"Vessel '{V}' is not in safe mode; there is nothing to re-arm."}


def test_manual_refused_over_a_poor_link(api, operator):
    """The console's figures over the limits of GET /health refuse a command that thrusts; a stop
    and a script that sends no figures are taken."""
    assert api.post(f"/api/v1/vessels/{V}/safe-mode", json={"reason": "test"}, headers=operator).status_code == 200
    limits = api.get("/api/v1/health").json()["link_limits"]
    assert limits == {"max_rtt_s": 0.5, "max_telemetry_age_s": 1.0}
    push = {"surge_n": 200.0, "sway_n": 0.0, "yaw_nm": 0.0}
    slow = api.post(
        f"/api/v1/vessels/{V}/manual", json={**push, "rtt_s": 0.8, "telemetry_age_s": 0.1}, headers=operator
    )
    assert slow.status_code == 409 and slow.json() == {
        "detail": "The round trip to the console is 800 ms, over the 500 ms manual control allows: "
        "steer once the link is better."
    }
    old = api.post(
        f"/api/v1/vessels/{V}/manual", json={**push, "rtt_s": 0.05, "telemetry_age_s": 1.4}, headers=operator
    )
    assert old.status_code == 409 and old.json() == {
        "detail": "The console's newest telemetry is 1.4 s old, over the 1 s manual control allows: "
        "steer once it is current."
    }
    stop = {"surge_n": 0.0, "sway_n": 0.0, "yaw_nm": 0.0, "rtt_s": 0.8, "telemetry_age_s": 1.4}
    assert api.post(f"/api/v1/vessels/{V}/manual", json=stop, headers=operator).status_code == 200
    at_limits = {**push, "rtt_s": 0.5, "telemetry_age_s": 1.0}
    assert api.post(f"/api/v1/vessels/{V}/manual", json=at_limits, headers=operator).status_code == 200
    assert api.post(f"/api/v1/vessels/{V}/manual", json=push, headers=operator).status_code == 200


@pytest.mark.parametrize(
    ("figures", "detail"),
    [
        ('"rtt_s": NaN', "Invalid rtt_s: must be a finite number, not NaN or infinity."),
        ('"rtt_s": -0.1', "Invalid rtt_s: input should be greater than or equal to 0."),
        ('"telemetry_age_s": "0.2"', "Invalid telemetry_age_s: input should be a valid number."),
        ('"telemetry_age_s": Infinity', "Invalid telemetry_age_s: must be a finite number, not NaN or infinity."),
    ],
)
def test_manual_link_figures_must_be_finite_non_negative_numbers(api, operator, figures, detail):
    body = '{"surge_n": 100, "sway_n": 0, "yaw_nm": 0, ' + figures + "}"
    response = api.post(
        f"/api/v1/vessels/{V}/manual", content=body, headers={**operator, "Content-Type": "application/json"}
    )
    assert response.status_code == 422 and response.json() == {"detail": detail}


def test_safe_mode_needs_an_operator(api, observer):
    response = api.post(f"/api/v1/vessels/{V}/safe-mode", json={"reason": "test"}, headers=observer)
    assert response.status_code == 403
    unknown = api.post(
        "/api/v1/vessels/titanic/safe-mode", json={"reason": "test"}, headers={"Authorization": "Bearer operator-token"}
    )
    assert unknown.status_code == 404


def test_a_finished_mission_replays_from_its_recording(api, operator, observer):
    """GET /missions/{id}/replay: the track from the start pose to the goal until the mission
    finished, the plans it tracked and its states."""
    mission = sail_two_waypoints(api, operator, observer)
    assert mission["state"] == "Finished", mission["error"]
    replay = api.get(f"/api/v1/missions/{mission['id']}/replay", headers=observer).json()
    track = replay["track"]
    assert len(track["t"]) == len(track["north"]) == len(track["heading_deg"]) > 100
    assert replay["start_t"] <= track["t"][0] and track["t"][-1] <= replay["end_t"]
    assert all(b > a for a, b in itertools.pairwise(track["t"]))
    assert abs(track["north"][0] + 155.0) < 1.0 and abs(track["east"][0] + 430.0) < 1.0
    assert abs(track["north"][-1] + 120.0) < 1.0 and abs(track["east"][-1] + 400.0) < 1.0
    assert replay["history"] == mission["history"]
    assert abs(replay["end_t"] - mission["history"][-1]["entered_t"]) < 0.5
    first_leg = replay["plans"][0]
    assert abs(first_leg["north"][0] + 155.0) < 1.0 and abs(first_leg["north"][-1] + 120.0) < 1.0
    assert any(p["east"] and abs(p["east"][-1] + 400.0) < 1.0 for p in replay["plans"])


def test_replay_needs_an_ended_mission_with_a_recording(api, operator, observer):
    mission_id = create(api, operator, kind="waypoints", waypoints=[PAPER_H["undock"]]).json()["id"]
    response = api.get(f"/api/v1/missions/{mission_id}/replay", headers=observer)
    assert response.status_code == 409
    assert response.json() == {"detail": f"Mission '{mission_id}' is Ready; it can be replayed once it ends."}
    response = api.get("/api/v1/missions/nope/replay", headers=observer)
    assert response.status_code == 404 and "GET /api/v1/missions lists them" in response.json()["detail"]


def test_with_link_action_hold_a_transit_holds_once_every_operator_console_has_gone(tmp_path, operator, observer):
    """FERRY_LINK_ACTION=hold through the real consoles: the last operator's telemetry WebSocket
    closes, the transit holds with the link alarm; an operator's console comes back, acknowledges
    the alarm and resumes the mission, which finishes. The link's dwell is shortened to 0.2 s."""
    with embedded(tmp_path, time_scale="max", link_action="hold") as client:
        services = client.app.state.services
        services.runner.planners = fake_planners(services.harbour)
        services.runner.monitors(V).link.raise_s = 0.2
        wait_for(lambda: services.runner.nav(V) is not None, what="navigation at the runner")
        console = f"/api/v1/ws/telemetry?vessel={V}&token={operator['Authorization'].split()[1]}"
        with client.websocket_connect(console) as ws:
            ws.receive_text()
            wait_for(lambda: services.runner.monitors(V).link.had_operator, what="the operator console counted")
            waypoints = [{"north": -120.0, "east": -430.0, "heading_deg": 0.0}]
            client.post(
                "/api/v1/sim/reset",
                json={"vessel": V, "pose": {"north": -155.0, "east": -430.0, "heading_deg": 0.0}},
                headers=operator,
            ).raise_for_status()
            mission_id = create(client, operator, kind="waypoints", waypoints=waypoints).json()["id"]
            assert client.post(f"/api/v1/missions/{mission_id}/start", headers=operator).status_code == 200
            mission = lambda: client.get(f"/api/v1/missions/{mission_id}", headers=observer).json()  # noqa: E731
            wait_for(lambda: mission()["state"] == "Transit", timeout_s=30, what="the transit")
        held = wait_for(lambda: (m := mission())["state"] == "Hold" and m, timeout_s=30, what="the Hold")
        assert held["active_states"] == ["Hold", "Transit"]
        link = next(a for a in client.get("/api/v1/alarms", headers=observer).json() if a["key"] == "monitor/link")
        assert link["text"] == "No operator console has been connected for 0.2 s."
        with client.websocket_connect(console) as ws:
            ws.receive_text()
            wait_for(
                lambda: (
                    client.post(
                        f"/api/v1/alarms/{link['id']}/acknowledge", json={"by": "anna"}, headers=operator
                    ).json()["state"]
                    == "cleared"
                ),
                timeout_s=30,
                what="the link alarm rectified and acknowledged",
            )
            assert mission()["state"] == "Hold"  # the link's Hold waits for the operator
            assert client.post(f"/api/v1/missions/{mission_id}/resume", headers=operator).status_code == 200
            finished = wait_for(
                lambda: (m := mission())["state"] in ("Finished", "Failed") and m, timeout_s=60, what="the end"
            )
        assert finished["state"] == "Finished", finished["error"]
