"""The crossing's answers to faults (issue 19 item 3; missions.responses, docs/fault-responses.md) in
the closed loop at time scale 'max': each fault kind injected in Transit and in Dock of the Ravnkloa
river crossing is detected within 2 s of sim time by what the vessel observes, and answered as the
table says: a Hold from which the phase is replanned and the crossing finishes once the fault has
cleared, or a minimum-risk stop with the vessel held clear of land; never a contact meanwhile.

The planners are the stand-ins (tests/utils/planners.py): their docking move keeps no margin from
the quay, as Paper G's MPC's convex sets do, and after a Hold in Dock its final approach has touched
the quay (0.6 m past the berth pose, well after the fault), so a Dock case asks for clearance from
the fault's start to the phase's resumption; a Transit case, over the whole crossing."""

from __future__ import annotations

import pytest

from bus.messages import AddFault, SimRequest
from missions.config import HOLD_FAIL_S, LINK_LOST_S, NAV_HOLD_AFTER_S
from missions.mission import Mission
from missions.monitors.condition import Condition
from missions.responses import HOLD_AFTER_S, Response, due, response
from sim.lidar import LidarConfig
from tests.missions.conftest import RIVER_START, river_crossing
from tests.utils.harness import V
from tests.utils.planners import fake_planners

FAULT_S = 9.5
"""Past NAV_HOLD_AFTER_S (8 s: the observer coasts through shorter outages) and within the 10 s after
which it takes a lasting GNSS offset for the truth (navigation.config.ACCEPT_AFTER_S)."""
AFTER_ENTRY_S = {"Transit1": 10.0, "Dock": 3.0, "Undock": 1.0}  # under way in the phase, the pods busy
STOPPED_WATCH_S = 60.0  # sim s the vessel is watched after a minimum-risk stop

HOLDS = {  # kind: its fields, the monitor that sees it
    "gnss_loss": ({}, "navigation"),
    "gnss_degraded": ({"sigma_m": 3.0}, "gnss"),
    "gnss_jump": ({"north_m": 6.0, "east_m": 0.0}, "navigation"),
    "heading_loss": ({}, "navigation"),
    "nav_dropout": ({}, "navigation"),
}
STOPS = {
    "thruster_loss": ({"pod": 0}, "thrust/0"),
    "thrust_reduced": ({"pod": 1, "factor": 0.3}, "thrust/1"),
    "azimuth_stuck": ({"pod": 1}, "azimuth/1"),
}


def planners(harbour):
    """The stand-ins, the docking one replanning from the measured pose as Paper G's MPC does: after a
    Hold the vessel is off the plan it left."""
    return fake_planners(harbour, replanned=True)


def inject(harness, kind: str, start_t: float, params: dict) -> None:
    request = AddFault(vessel=V, kind=kind, start_t=start_t, duration_s=FAULT_S, params=params)
    assert harness.sim.submit(SimRequest(request=request)).ok


def started_in(harness, phase: str) -> tuple[Mission, list]:
    """The river crossing started and run until `phase` began; the monitors' conditions recorded."""
    said = []
    harness.runner.on_monitor.append(lambda vessel, condition: said.append(condition))
    mission = river_crossing(harness)
    assert harness.runner.start(mission.id) is None
    assert harness.run_until(lambda: mission.state == phase, limit_s=300.0, chunk_s=0.5)
    return mission, said


def entered(mission: Mission, state: str) -> float | None:
    return next((e.entered_t for e in mission.history if e.state == state), None)


def first_raised(said: list, key: str, after_t: float) -> float | None:
    return next((c.t for c in said if c.key == key and c.raised and c.t >= after_t), None)


@pytest.mark.parametrize("phase", ["Transit1", "Dock"])
@pytest.mark.parametrize("kind", HOLDS)
def test_a_fault_holds_the_crossing_which_resumes_and_finishes_once_it_clears(kind, phase, ravnkloa, harness_factory):
    params, key = HOLDS[kind]
    harness = harness_factory(ravnkloa, RIVER_START, planners(ravnkloa))
    mission, said = started_in(harness, phase)
    start_t = harness.sim.t + AFTER_ENTRY_S[phase]
    inject(harness, kind, start_t, params)
    answered_s = HOLD_AFTER_S.get(key, 0.0)
    assert harness.run_until(
        lambda: mission.state == "Hold", limit_s=AFTER_ENTRY_S[phase] + answered_s + 2.5, chunk_s=0.1
    )
    raised_t = first_raised(said, key, start_t)
    assert raised_t is not None and raised_t - start_t <= 2.0
    held_t = entered(mission, "Hold")
    assert held_t is not None and answered_s <= held_t - raised_t <= answered_s + 0.2
    assert mission.active_states[:2] == ["Hold", phase]  # the phase it interrupted, still active beneath
    assert harness.run_until(lambda: mission.terminal, limit_s=400.0)
    assert mission.state == "Finished", mission.error
    held = next(e for e in mission.history if e.state == "Hold")
    assert held.left_t is not None and held.left_t >= start_t + FAULT_S  # not before the fault ended
    assert harness.said("info", lambda m: m.startswith(f"{phase} resumes after "))
    assert harness.runner.monitors(V).active() == []  # rectified
    until_t = held.left_t if phase == "Dock" else mission.history[-1].entered_t
    assert harness.min_clearance_m(since_t=mission.started_t, until_t=until_t) > 0.0


@pytest.mark.parametrize("phase", ["Transit1", "Dock"])
@pytest.mark.parametrize("kind", STOPS)
def test_a_pod_that_does_not_answer_stops_the_crossing_and_leaves_the_vessel_held_clear_of_land(
    kind, phase, ravnkloa, harness_factory
):
    params, key = STOPS[kind]
    harness = harness_factory(ravnkloa, RIVER_START, planners(ravnkloa))
    mission, said = started_in(harness, phase)
    start_t = harness.sim.t + AFTER_ENTRY_S[phase]
    inject(harness, kind, start_t, params)
    assert harness.run_until(lambda: mission.terminal, limit_s=AFTER_ENTRY_S[phase] + 2.5, chunk_s=0.1)
    raised_t = first_raised(said, key, start_t)
    assert raised_t is not None and raised_t - start_t <= 2.0
    assert mission.state == "Failed"
    assert mission.error is not None and "minimum-risk stop" in mission.error
    harness.run_for(STOPPED_WATCH_S)
    assert harness.runner.mode(V) == "idle"  # DP holds what it can
    assert harness.min_clearance_m(since_t=mission.started_t) > 0.0


def test_a_stuck_azimuth_while_undocking_stops_clear_of_land(ravnkloa, harness_factory):
    params, key = STOPS["azimuth_stuck"]
    harness = harness_factory(ravnkloa, RIVER_START, planners(ravnkloa))
    mission, said = started_in(harness, "Undock")
    start_t = harness.sim.t + AFTER_ENTRY_S["Undock"]  # the pods slew round as the vessel leaves the berth
    inject(harness, "azimuth_stuck", start_t, params)
    assert harness.run_until(lambda: mission.terminal, limit_s=10.0, chunk_s=0.1)
    assert mission.state == "Failed" and first_raised(said, key, start_t) is not None
    harness.run_for(STOPPED_WATCH_S)
    assert harness.min_clearance_m(since_t=mission.started_t) > 0.0


def test_a_lidar_that_goes_silent_while_docking_holds_until_its_scans_return(ravnkloa, harness_factory):
    harness = harness_factory(ravnkloa, RIVER_START, planners(ravnkloa), lidar=LidarConfig())
    mission, said = started_in(harness, "Dock")
    start_t = harness.sim.t + AFTER_ENTRY_S["Dock"]
    inject(harness, "lidar_silence", start_t, {})
    assert harness.run_until(lambda: mission.state == "Hold", limit_s=AFTER_ENTRY_S["Dock"] + 2.5, chunk_s=0.1)
    raised_t = first_raised(said, "lidar", start_t)
    assert raised_t is not None and raised_t - start_t <= 2.0
    assert harness.run_until(lambda: mission.terminal, limit_s=300.0)
    assert mission.state == "Finished", mission.error
    held = next(e for e in mission.history if e.state == "Hold")
    assert held.left_t is not None and held.left_t >= start_t + FAULT_S
    assert harness.min_clearance_m(since_t=mission.started_t, until_t=held.left_t) > 0.0


def test_a_hold_that_lasts_fails_the_crossing_still_holding(ravnkloa, harness_factory):
    harness = harness_factory(ravnkloa, RIVER_START, planners(ravnkloa))
    mission, _ = started_in(harness, "Transit1")
    request = AddFault(vessel=V, kind="gnss_degraded", params={"sigma_m": 3.0})  # until removed
    assert harness.sim.submit(SimRequest(request=request)).ok
    assert harness.run_until(lambda: mission.state == "Hold", limit_s=3.0, chunk_s=0.1)
    held_t = harness.sim.t
    assert harness.run_until(lambda: mission.terminal, limit_s=HOLD_FAIL_S + 5.0)
    assert mission.state == "Failed" and harness.sim.t - held_t >= HOLD_FAIL_S - 1.0
    assert mission.error is not None and mission.error.startswith("Hold: The ")
    assert mission.error.endswith(f", for more than {HOLD_FAIL_S:g} s.")
    assert harness.runner.mode(V) == "idle"


def test_an_operator_link_lost_holds_the_transit_until_an_operator_resumes_it(ravnkloa, harness_factory):
    harness = harness_factory(ravnkloa, RIVER_START, planners(ravnkloa))
    harness.runner.link_action = "hold"
    mission, said = started_in(harness, "Transit1")
    runner = harness.runner
    runner.operator_link(V, 0.0, 1)  # a console, then none: lost after LINK_LOST_S of wall time
    runner.operator_link(V, 1.0, 0)
    runner.operator_link(V, 1.0 + LINK_LOST_S + 0.1, 0)
    assert mission.state == "Hold"
    assert [c.key for c in said if c.raised] == ["link"]
    harness.run_for(20.0)
    assert mission.state == "Hold"  # the link's hold waits for an operator
    runner.operator_link(V, 40.0, 1)  # back: the condition is rectified, the vessel still holds
    harness.run_for(2.0)
    assert mission.state == "Hold"
    assert runner.resume(mission.id) is None
    assert runner.resume(mission.id) is not None  # resumed already: a sentence, nothing changes
    assert harness.run_until(lambda: mission.terminal, limit_s=400.0)
    assert mission.state == "Finished", mission.error
    assert harness.min_clearance_m(since_t=mission.started_t) > 0.0


def test_with_the_link_action_continue_a_lost_link_only_alarms(ravnkloa, harness_factory):
    harness = harness_factory(ravnkloa, RIVER_START, planners(ravnkloa))
    mission, said = started_in(harness, "Transit1")
    harness.runner.operator_link(V, 0.0, 1)
    harness.runner.operator_link(V, 1.0, 0)
    harness.runner.operator_link(V, 1.0 + LINK_LOST_S + 0.1, 0)
    assert [c.key for c in said if c.raised] == ["link"]
    harness.run_for(5.0)
    assert mission.state == "Transit1"


def test_the_table_answers_each_monitor_and_waits_for_navigation():
    keys = ("thrust/1", "azimuth/0", "gnss", "wind", "tracking", "link", "unknown")
    assert [response(k, "continue") for k in keys] == [
        Response.STOP,
        Response.STOP,
        Response.HOLD,
        Response.HOLD,
        Response.CONTINUE,
        Response.CONTINUE,
        Response.CONTINUE,
    ]
    assert response("link", "hold") is Response.HOLD
    navigation = Condition("navigation", True, "alarm", "GNSS position lost.", t=10.0)
    assert not due(navigation, 10.0 + NAV_HOLD_AFTER_S - 0.1) and due(navigation, 10.0 + NAV_HOLD_AFTER_S)
    assert due(Condition("gnss", True, "alarm", "RTK lost.", t=10.0), 10.0)
