"""Beyond Paper H (its §VI lists them as unhandled): a planner that fails or times out, navigation
lost, a phase that takes too long, an undock pose that cannot be reached (Fig. 8). Each ends in its
documented state with an event, and the hull never touches land meanwhile."""

from __future__ import annotations

import time

import numpy as np

from bus.messages import AddFault, SimRequest
from missions import config
from planners.types import PlanStatus
from sim.config import IDEAL_SENSORS
from tests.missions.conftest import RIVER_START, RIVER_UNDOCK, river_crossing
from tests.utils.harness import V
from tests.utils.planners import FakeTransit, failing_transit, fake_planners


def started(harness):
    mission = river_crossing(harness)
    assert harness.runner.start(mission.id) is None
    return mission


def test_an_infeasible_transit_plan_fails_the_mission_and_the_vessel_holds(ravnkloa, harness_factory):
    transit = failing_transit(PlanStatus.INFEASIBLE)
    harness = harness_factory(ravnkloa, RIVER_START, fake_planners(ravnkloa, transit=transit))
    mission = started(harness)
    harness.run_until(lambda: mission.terminal, limit_s=60.0)
    reason = "PlanTransit1: the transit planner failed (infeasible: Forced to fail by the test)."
    assert mission.state == "Failed" and mission.error == reason and len(transit.calls) == 1
    assert harness.said("error", reason)
    failed_t = mission.history[-1].entered_t
    harness.run_for(30.0)
    at_failure = next(n for n in harness.navs if n.t >= failed_t)
    after = [n for n in harness.navs if n.t >= failed_t]
    assert harness.runner.mode(V) == "idle" and harness.node.mode.name == "IDLE"
    # Stopped and held where it failed (braking from undocking speed overshoots a little).
    assert max(np.hypot(n.north - at_failure.north, n.east - at_failure.east) for n in after) < 1.5
    assert np.hypot(after[-1].u, after[-1].v) < 0.05
    assert harness.min_clearance_m(since_t=mission.started_t) > 0.0


def test_a_transit_plan_that_times_out_is_asked_for_once_more_then_fails(ravnkloa, harness_factory):
    transit = failing_transit(PlanStatus.TIMEOUT, "The search ran out of time.")
    harness = harness_factory(ravnkloa, RIVER_START, fake_planners(ravnkloa, transit=transit))
    mission = started(harness)
    harness.run_until(lambda: mission.terminal, limit_s=60.0)
    assert len(transit.calls) == 1 + config.TRANSIT_RETRIES
    assert harness.said(
        "warning", "PlanTransit1: the transit planner failed (timeout: The search ran out of time); trying once more."
    )
    assert mission.state == "Failed"
    assert mission.error == "PlanTransit1: the transit planner failed (timeout: The search ran out of time)."


def test_a_planner_that_never_answers_times_out_and_never_hangs(ravnkloa, harness_factory, monkeypatch):
    monkeypatch.setattr(config, "TRANSIT_RETRIES", 0)
    monkeypatch.setattr(config, "TRANSIT_DEADLINE_S", 0.2)
    monkeypatch.setattr(config, "TRANSIT_BUILD_ALLOWANCE_S", 0.0)
    monkeypatch.setattr("missions.planning.PLANNER_GRACE_S", 0.3)

    def hung(request):
        time.sleep(3.0)  # longer than deadline and grace together: the runner stops waiting
        return FakeTransit(ravnkloa)(request)

    harness = harness_factory(ravnkloa, RIVER_START, fake_planners(ravnkloa, transit=hung))
    mission = started(harness)
    harness.run_until(lambda: mission.terminal, limit_s=60.0)
    assert mission.state == "Failed"
    assert (
        mission.error
        == "PlanTransit1: the transit planner failed (timeout: The transit planner did not answer in time)."
    )


def drop_navigation(harness, since_t: float, for_s: float) -> None:
    """The navigation sensors fail (a nav_dropout fault): the observer says it has no navigation."""
    request = AddFault(vessel=V, kind="nav_dropout", start_t=since_t, duration_s=for_s)
    assert harness.sim.submit(SimRequest(request=request)).ok


def test_a_navigation_dropout_holds_then_resumes_and_finishes(ravnkloa, harness_factory):
    harness = harness_factory(ravnkloa, RIVER_START)
    mission = started(harness)
    harness.run_until(lambda: mission.state == "Transit1", limit_s=200.0, chunk_s=0.5)
    drop_navigation(harness, since_t=harness.sim.t + 5.0, for_s=4.0)
    harness.run_until(lambda: mission.terminal, limit_s=600.0)
    assert mission.state == "Finished"
    assert harness.said("warning", "Navigation lost for more than 1 s; holding position in Transit1.")
    assert harness.said(
        "info", lambda m: m.startswith("Navigation is back after ") and m.endswith("; Transit1 resumes.")
    )
    lost = next(e for e in mission.history if e.state == "NavLost")
    assert 4.0 <= lost.left_t - lost.entered_t + 1.0 <= 4.3  # lost after 1 s without, back with the fix
    assert harness.runner.metrics(mission.id).min_clearance_m > 0.0


def test_navigation_lost_for_too_long_fails_the_mission_holding(ravnkloa, harness_factory):
    harness = harness_factory(ravnkloa, RIVER_START)
    mission = started(harness)
    harness.run_until(lambda: mission.state == "Transit1", limit_s=200.0, chunk_s=0.5)
    drop_navigation(harness, since_t=harness.sim.t, for_s=60.0)
    harness.run_until(lambda: mission.terminal, limit_s=60.0)
    assert mission.state == "Failed"
    assert mission.error == f"Transit1: navigation lost for more than {config.NAV_LOST_FAIL_S:g} s."
    assert harness.node.mode.name in ("HOLD_NO_NAV", "IDLE")
    assert harness.min_clearance_m(since_t=mission.started_t) > 0.0


def test_a_phase_that_takes_too_long_fails(ravnkloa, harness_factory, monkeypatch):
    monkeypatch.setitem(config.PHASE_TIMEOUT_S, "undock", 5.0)
    harness = harness_factory(ravnkloa, RIVER_START)
    mission = started(harness)
    harness.run_until(lambda: mission.terminal, limit_s=30.0)
    assert mission.state == "Failed" and mission.error == "Undock: not done within 5 s."


def test_a_blocked_undock_pose_joins_the_transit_trajectory(ravnkloa, harness_factory):
    """Paper H Fig. 8: the docking planner cannot reach the undock pose; the vessel connects to the
    transit trajectory part-way along and carries on from there. With ideal sensors: the stand-in
    planners dock it onto the berth itself, centimetres from the quay, and the clearance the runner
    counts is the navigation's, which the sensors' 2 cm would put on the quay."""

    def blocked(goal):
        return PlanStatus.INVALID_GOAL if tuple(goal) == RIVER_UNDOCK else PlanStatus.EXACT

    harness = harness_factory(
        ravnkloa, RIVER_START, fake_planners(ravnkloa, docking_status=blocked), sensors=IDEAL_SENSORS
    )
    mission = started(harness)
    harness.run_until(lambda: mission.terminal, limit_s=900.0)
    phases = [e.state for e in mission.history if not e.state.startswith(("Plan", "Nav"))]
    assert phases == ["Ready", "Undock", "Connect", "Transit1", "Reorient", "Transit2", "Dock", "Finished"]
    assert harness.said(
        "warning", "Undock: the undock pose cannot be reached (invalid_goal); joining the transit trajectory."
    )
    assert harness.runner.metrics(mission.id).min_clearance_m > 0.0


def test_a_mission_cut_short_by_the_runners_shutdown_is_not_failed_by_it(ravnkloa, harness_factory):
    """The backend's stop closes the runner's planners under a tick that plans: the archive keeps
    such a mission as interrupted, so the tick must not fail it with an internal error of the stop."""
    harness = harness_factory(ravnkloa, RIVER_START, fake_planners(ravnkloa))
    mission = started(harness)
    harness.runner.close()
    harness.run_for(5.0)
    assert mission.state != "Failed", mission.error
