"""The crossing machine as declared (pytransitions data, Paper H Fig. 4 with Fig. 8's branch) and as
run by the phases: each phase's refused-entry sentence, the transactional switch, and every declared
transition taken at least once (a kinematic vessel, no simulator)."""

from __future__ import annotations

import math
import threading

import numpy as np
import pytest

from missions import config
from missions.legs import crossing_legs, waypoint_legs
from missions.machine import all_transitions, mission_states, mission_transitions
from missions.trials import DOCK, TRANSIT, UNDOCK
from planners.colav import TargetTrack
from planners.types import PlanStatus
from tests.missions.conftest import RIVER_DOCK, RIVER_START, RIVER_TRANSIT, RIVER_UNDOCK
from tests.utils.kinematic import KinematicVessel
from tests.utils.planners import FakeTransit, failing_transit, fake_planners
from tests.utils.waiting import wait_for

PAPER_H_LEGS = crossing_legs(UNDOCK, TRANSIT, DOCK)
RIVER_LEGS = crossing_legs(RIVER_UNDOCK, RIVER_TRANSIT, RIVER_DOCK)


def region(states, name):
    crossing = states[0]
    return next(r for r in crossing["parallel"] if r["name"] == name)


def names(children):
    return [c if isinstance(c, str) else c["name"] for c in children]


def test_paper_h_declaration_reads_as_table_ii():
    states = mission_states(PAPER_H_LEGS)
    assert [leg.name for leg in PAPER_H_LEGS] == ["Undock", "Transit1", "Reorient", "Transit2", "Dock"]
    assert names(region(states, "phase")["children"]) == [
        "ready",
        "undock",
        "connect",
        "transit_1",
        "reorient",
        "transit_2",
        "dock",
        "finished",
    ]
    assert names(region(states, "planning")["children"]) == ["idle", "plan_transit_1", "plan_transit_2", "planned"]
    assert names(region(states, "watchdogs")["children"]) == ["nav_ok", "nav_lost"]
    assert names(states) == ["crossing", "safe_mode", "failed"]


def test_safe_mode_is_declared_once_and_the_docking_sub_machine_is_reused_by_remap():
    assert [t for t in mission_transitions() if t[0] == "safe_mode"] == [["safe_mode", "*", "safe_mode"]]
    docking = {c["name"]: c for c in region(mission_states(PAPER_H_LEGS), "phase")["children"] if isinstance(c, dict)}
    assert {name: c["remap"] for name, c in docking.items()} == {
        "undock": {"done": "transit_1"},
        "dock": {"done": "finished"},
        "connect": {"done": "transit_1"},
    }
    assert len({id(c["children"]) for c in docking.values()}) == 1  # one sub-machine, three uses


def test_a_waypoint_mission_is_transit_legs_planned_in_turn():
    legs = waypoint_legs([(10.0, 0.0, 0.0), (10.0, 0.0, math.pi), (0.0, 0.0, math.pi)])
    assert [leg.name for leg in legs] == ["Transit1", "Reorient", "Transit2"]
    assert names(region(mission_states(legs), "phase")["children"]) == [
        "ready",
        "transit_1",
        "reorient",
        "transit_2",
        "finished",
    ]


@pytest.fixture
def kinematic(ravnkloa):
    opened = []

    def make(legs=RIVER_LEGS, start=RIVER_START, **planner_options):
        vessel = KinematicVessel(ravnkloa, fake_planners(ravnkloa, **planner_options), legs, start)
        opened.append(vessel)
        return vessel

    yield make
    for vessel in opened:
        vessel.close()


REFUSALS = {
    "undock": "Undock: the undock pose is on land or outside the map.",
    "dock": "Dock: the berth pose is on land or outside the map.",
    "transit_1": "Transit1 waits for its plan; the transit planner is still at work.",
    "connect": "Connect waits for the Transit1 plan it joins; the transit planner is still at work.",
    "reorient": "Reorient: navigation is lost, so the vessel's pose is unknown.",
}


@pytest.mark.parametrize("state", sorted(REFUSALS))
def test_each_phase_refuses_entry_in_one_sentence(ravnkloa, kinematic, state):
    on_land = (-90.0, 0.0, 0.0)  # the south bank
    legs = crossing_legs(on_land, RIVER_TRANSIT, on_land) if state in ("undock", "dock") else RIVER_LEGS
    vessel = kinematic(legs=legs)
    phase, ctx = vessel.mission.phases[state], vessel.mission.ctx
    ctx.nav = None if state == "reorient" else vessel.nav()
    assert phase.enter(ctx).reason == REFUSALS[state]


def test_a_waypoint_mission_refuses_to_start_without_navigation(kinematic):
    vessel = kinematic(legs=waypoint_legs([(0.0, 0.0, 0.0)]))
    vessel.mission.ctx.nav = None
    assert vessel.mission.start(0.0, None).reason == "PlanTransit: navigation is lost, so the vessel's pose is unknown."
    assert vessel.mission.state == "Ready" and vessel.mission.started_t is None


def test_a_started_waypoint_mission_holds_where_it_started_while_its_first_plan_is_made(ravnkloa, kinematic):
    """Ready, started, while Transit1 refuses: a hold setpoint at the start pose goes to the DP node,
    so it tracks a reference rather than reporting none."""
    release, plan = threading.Event(), FakeTransit(ravnkloa)
    vessel = kinematic(
        legs=waypoint_legs([(0.0, 0.0, 0.0)]), transit=lambda request: release.wait(10.0) and plan(request)
    )
    vessel.mission.ctx.lockstep = False
    assert vessel.start() is None
    setpoints = [vessel.mission.tick(round(0.1 * k, 1), vessel.nav()) for k in range(1, 11)]
    assert vessel.mission.state == "Ready"
    assert all(s is not None and np.allclose(s.eta, RIVER_START) and not s.nu.any() for s in setpoints)
    release.set()


def test_a_refused_switch_leaves_the_old_phase_running(ravnkloa, kinematic):
    """Transit1 refuses until its plan is in (Paper H's join): Undock stays, holding the undock pose,
    past its own timeout, which stopped counting when it arrived (the planner's deadline bounds the wait)."""
    release, plan = threading.Event(), FakeTransit(ravnkloa)
    # The plan is held for the whole run below (400 s of sim time, about 1 s of wall time alone, more in
    # a loaded suite); the wall bound only keeps a broken run from hanging its worker thread.
    vessel = kinematic(transit=lambda request: release.wait(60.0) and plan(request))
    vessel.mission.ctx.lockstep = False  # real time: the plan is in when it is done, not at a set instant
    events = []
    vessel.mission.listeners.append(lambda _mission, event: events.append(event.message))
    vessel.start()
    # The undock's own plans come from a worker thread in wall time too, and 300 s of sim time pass
    # here in a fraction of a second: tick slowly until it has arrived, then on past its timeout.
    wait_for(
        lambda: vessel.run_until(
            lambda: vessel.mission.state == "Undock" and vessel.mission.active["phase"].arrived, 0.5
        ),
        timeout_s=30.0,
        what="the undock pose",
    )
    waited_s = config.PHASE_TIMEOUT_S["undock"] + 100.0
    stayed = not vessel.run_until(lambda: vessel.mission.state != "Undock", waited_s)
    assert stayed, f"{vessel.mission.state}: {vessel.mission.error}"
    undock = vessel.mission.active["phase"]
    assert vessel.mission.state == "Undock" and undock.trajectory is not None
    assert math.dist(vessel.eta[:2], RIVER_UNDOCK[:2]) < 0.01  # arrived, and waiting there
    # said once, not at 10 Hz
    assert events.count("Transit1 waits for its plan; the transit planner is still at work.") == 1
    release.set()
    # The plan comes from a worker thread in wall time; tick on (0.1 s a poll) until it is taken in.
    assert wait_for(
        lambda: vessel.run_until(lambda: vessel.mission.state == "Transit1", 0.1),
        timeout_s=10.0,
        what="Transit1 once its plan is in",
    )


def test_plans_that_stop_short_while_the_vessel_closes_in_are_not_a_blocked_undock(kinematic):
    """The real MPC answers APPROXIMATE while a far goal lies outside its convex set: progress, not Fig. 8."""
    vessel = kinematic(docking_status=lambda goal: PlanStatus.APPROXIMATE)
    vessel.start()
    assert vessel.run_until(lambda: vessel.mission.state == "Transit1", 400.0)
    assert "Connect" not in [e.state for e in vessel.mission.history]


def test_every_declared_transition_is_taken(kinematic):
    normal = kinematic()
    assert normal.start() is None
    assert normal.run_until(lambda: normal.mission.state == "Transit1", 400.0)
    normal.navigating = False  # the fix is lost for 3 s, then back
    normal.run_until(lambda: False, 3.0)
    normal.navigating = True
    normal.run_until(lambda: False, 3.0)
    normal.mission.hold(normal.now, "A fault the monitors raised.")  # the runner's answer (missions.responses)
    assert normal.mission.active_states[:2] == ["Hold", "Transit1"]
    normal.run_until(lambda: False, 5.0)
    assert normal.mission.resume(normal.now) is None
    assert normal.run_until(lambda: normal.mission.terminal, 900.0) and normal.mission.state == "Finished"
    normal.mission.safe_mode(normal.now, "after the crossing")
    normal.mission.safe_mode(normal.now, "again")
    normal.mission.rearm(normal.now)
    normal.mission.safe_mode(normal.now, "from Failed")

    blocked = kinematic(
        docking_status=lambda goal: PlanStatus.INVALID_GOAL if tuple(goal) == RIVER_UNDOCK else PlanStatus.EXACT
    )
    blocked.start()
    assert blocked.run_until(lambda: blocked.mission.state == "Transit1", 400.0)
    aborted = kinematic()
    aborted.start()
    aborted.mission.abort(0.0, "test")
    failed = kinematic(transit=failing_transit(PlanStatus.INFEASIBLE))
    failed.start()
    failed.run_until(lambda: failed.mission.terminal, 10.0)
    waited = kinematic()
    waited.mission.ctx.traffic = (TargetTrack("boat", -41.0, 0.0, 0.0, 0.0, 6.0),)  # lying in the undock's way
    waited.start()
    assert waited.run_until(lambda: waited.mission.state == "WaitForTraffic", 1.0)
    waited.mission.ctx.traffic = ()
    assert waited.run_until(lambda: waited.mission.state == "Undock", config.TRAFFIC_CLEAR_S + 1.0)
    fired = normal.fired + blocked.fired + aborted.fired + failed.fired + waited.fired
    declared = all_transitions(normal.mission.machine)
    missing = [
        t
        for t in declared
        if not any(
            trigger == t["trigger"] and t["source"].endswith(source) and t["dest"].endswith(dest)
            for trigger, source, dest in fired
        )
    ]
    assert missing == [] and len(declared) == 26


def test_a_transit_with_no_plan_from_where_it_held_goes_on_along_the_plan_it_had(kinematic, ravnkloa):
    """A Hold's replan can fail (held nearer land than the planner's clearance, say): the transit then
    takes up its plan where the Hold left it, and the crossing finishes."""
    planned, refused = FakeTransit(ravnkloa), failing_transit(PlanStatus.INFEASIBLE, "No path clear of land.")

    legs_planned = []

    def transit(request):  # the crossing's two legs plan; the plan asked for from the Hold does not
        if len(legs_planned) < 2:
            legs_planned.append(request)
            return planned(request)
        return refused(request)

    vessel = kinematic(transit=transit)
    events = []
    vessel.mission.listeners.append(lambda _mission, event: events.append(event.message))
    assert vessel.start() is None
    assert vessel.run_until(lambda: vessel.mission.state == "Transit1", 400.0)
    vessel.run_until(lambda: False, 10.0)
    vessel.mission.hold(vessel.now, "A fault the monitors raised.")
    vessel.run_until(lambda: False, 5.0)
    assert vessel.mission.resume(vessel.now) is None
    assert vessel.run_until(lambda: vessel.mission.terminal, 900.0)
    assert vessel.mission.state == "Finished", vessel.mission.error
    assert len(refused.calls) == 1
    assert any(
        m.startswith("Transit1: no plan from where it held (infeasible: No path clear of land); back on")
        for m in events
    )
