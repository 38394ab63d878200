"""A waypoint mission's Transit meets a vessel on Brattøra (head-on, crossing from starboard, crossing
from port and never giving way, being overtaken), in closed loop at time scale 'max': the transit runs
Paper D's collision avoidance (planners.colav, the real one) below a stand-in transit plan
(tests.utils.planners), acts as COLREGs asks, keeps the safety distance, rejoins the plan and still
finishes at the waypoint. The situations reach the bus on the way.

The ferry knows the target only from its AIS, as the simulator sends it by default (sim.ais: a report
every 5 s, 3 m position noise, 10 % of reports lost), decoded and tracked by the mission runner
(navigation.tracking); the situations and events name the track, by its MMSI. The ground truth on
`ferry/world/traffic` is read here only to score the encounter."""

from __future__ import annotations

import math
import threading

import numpy as np
import pytest

from bus import keys
from bus.messages import AddTarget, SimRequest, Situations, Traffic
from missions import config
from planners.colav.config import SAFETY_RADIUS_M
from sim.ais import AisConfig
from sim.config import SimConfig
from tests.missions.conftest import open_harness
from tests.utils.harness import V
from tests.utils.planners import SPEED_M_S
from tests.utils.waiting import wait_for
from vessel.angles import wrap_angle

d = math.radians
COURSE = d(-124.3)
"""Along the Brattøra harbour's long reach: open water to starboard, the breakwater to port."""
START = (74.5, -94.0, COURSE)
WAYPOINT = (-128.4, -391.4, COURSE)
TARGET_SPEED = 1.5
MEET_AFTER_S = 100.0
"""The target is put where, at constant velocity, it would meet the nominal position this long after
the transit begins: about half-way along the reach, at the stand-in plan's cruising speed."""
ALONG, STARBOARD = np.array([math.cos(COURSE), math.sin(COURSE)]), np.array([-math.sin(COURSE), math.cos(COURSE)])
MMSI = {"ho": 257_000_001, "gw": 257_000_002, "so": 257_000_003, "ot": 257_000_004}
"""Each target's AIS MMSI: its track's id, so the id its situations and events carry."""


def track(tid: str) -> str:
    return str(MMSI[tid])


def test_the_harness_sends_ais_at_the_must_show_levels():
    """Issue 18: a report every 5 s, 3 m position noise, 10 % of reports lost: the simulator's default."""
    assert SimConfig().ais == AisConfig(period_s=5.0, sigma_m=3.0, loss=0.1)


def sail_into(
    harbour,
    start,
    waypoint,
    relative_course: float,
    tid: str,
    offset_m: float = 0.0,
    speed: float = TARGET_SPEED,
    meet_after_s: float = MEET_AFTER_S,
):
    """A waypoint mission from `start`, and, once its Transit runs, target `tid` on a collision course
    (relative_course: its course less the ownship's) at `speed`, offset_m to starboard of where the
    plan is meet_after_s into the transit; sailed until the mission ends. Returns the harness, its
    bus, the mission, the traffic and situations heard, and when the target was added."""
    harness, bus = open_harness(harbour, start)
    traffic, situations = [], []
    bus.subscribe(keys.TRAFFIC, Traffic, lambda _k, m: traffic.append(m))
    bus.subscribe(keys.situations(V), Situations, lambda _k, m: situations.append(m))
    mission = harness.runner.create_waypoints(V, [waypoint])
    assert harness.runner.start(mission.id) is None
    assert harness.run_until(lambda: mission.state == "Transit", limit_s=30.0, chunk_s=0.5)
    transit, own = mission.active["phase"], start[2]
    starboard = np.array([-math.sin(own), math.cos(own)])
    meet = (
        transit.trajectory.sample(harness.sim.t + transit.plan_offset_s + meet_after_s).eta[:2] + offset_m * starboard
    )
    course = wrap_angle(own + relative_course)
    origin = meet - speed * meet_after_s * np.array([math.cos(course), math.sin(course)])
    reply = harness.sim.submit(
        SimRequest(
            request=AddTarget(
                id=tid, north=origin[0], east=origin[1], course=course, speed=speed, length=10.0, mmsi=MMSI[tid]
            )
        )
    )
    assert reply.ok, reply.error
    added_t = harness.sim.t
    harness.run_until(lambda: mission.terminal, limit_s=900.0)
    return harness, bus, mission, traffic, situations, added_t


@pytest.fixture(scope="module")
def head_on(brattora):
    harness, bus, *rest = sail_into(brattora, START, WAYPOINT, math.pi, "ho", offset_m=1.0)
    yield harness, *rest
    harness.close()
    bus.close()


def _own_and_target(harness, traffic, since_t):
    """Own positions and the target's at the same instants, from the navigation and traffic heard."""
    where = {round(m.t, 1): (m.targets[0].north, m.targets[0].east) for m in traffic if m.targets}
    pairs = [
        ((n.north, n.east), where[round(n.t, 1)]) for n in harness.navs if n.t >= since_t and round(n.t, 1) in where
    ]
    own, target = (np.array(x) for x in zip(*pairs, strict=True))
    return own, target


def test_the_transit_meets_the_target_and_still_finishes_at_the_waypoint(head_on):
    harness, mission, _, _, _ = head_on
    print(*(f"{e.t:.1f} {e.message}" for e in harness.events if e.source == "missions"), sep="\n")
    assert mission.state == "Finished", mission.error
    nav = harness.navs[-1]
    assert math.hypot(nav.north - WAYPOINT[0], nav.east - WAYPOINT[1]) <= 1.0
    assert abs(wrap_angle(nav.psi - WAYPOINT[2])) <= d(5.0)
    assert harness.min_clearance_m(since_t=mission.started_t) > 0.0


def test_it_keeps_the_safety_distance_and_passes_port_to_port(head_on):
    harness, mission, traffic, _, added_t = head_on
    own, target = _own_and_target(harness, traffic, added_t)
    distance = np.hypot(*(own - target).T)
    k = int(np.argmin(distance))
    print(f"least distance {distance[k]:.1f} m")
    assert distance[k] > SAFETY_RADIUS_M
    # Rule 14: the target passes down the ownship's port side, so the ownship is to starboard of it.
    assert float((own[k] - target[k]) @ STARBOARD) > 0.0


def test_it_manoeuvres_to_starboard_and_rejoins_the_plan(head_on):
    harness, mission, traffic, _, added_t = head_on
    plan = mission.ctx.plans["transit"]
    own, target = _own_and_target(harness, traffic, added_t)
    # Cross-track offset from the plan's straight line (starboard positive), while the target closes.
    offset = (own - np.array(START[:2])) @ STARBOARD
    closing = np.hypot(*(own - target).T)
    approach = offset[: int(np.argmin(closing)) + 1]
    print(f"largest offset to starboard {approach.max():.1f} m, to port {-approach.min():.1f} m")
    assert approach.max() > 5.0 and approach.min() > -1.0
    said = harness.messages("warning")
    assert any(m.startswith(f"Transit: avoiding collision ({track('ho')} head on") for m in said), said
    assert any(m.startswith("Transit: the encounter is over; back on the transit plan") for m in said), said
    # Back on the plan's line well before the end, and the references from then on are the plan's own.
    rejoined_t = next(e.t for e in harness.events if e.message.startswith("Transit: the encounter is over"))
    after = np.array([(r.north, r.east) for r in harness.references if r.t >= rejoined_t])
    assert np.max(np.abs((after - np.array(START[:2])) @ STARBOARD)) < 2.5
    assert plan.duration_s > rejoined_t - mission.started_t


def test_the_situations_are_published_while_the_target_is_about(head_on):
    _, _, _, situations, _ = head_on
    wait_for(lambda: situations, what="a situations message")
    seen = [s.situation for m in situations for s in m.targets if s.id == track("ho")]
    assert "head_on" in seen
    assert not situations[-1].targets  # the transit ended: the list is emptied once


def _transit_with_traffic(harbour, harness_factory):
    """A waypoint mission in its Transit, and a vessel lying still far ahead: the colav is asked for."""
    harness = harness_factory(harbour, START)
    mission = harness.runner.create_waypoints(V, [WAYPOINT])
    assert harness.runner.start(mission.id) is None
    assert harness.run_until(lambda: mission.state == "Transit", limit_s=30.0, chunk_s=0.5)
    far = START[0] + 200.0 * ALONG[0], START[1] + 200.0 * ALONG[1]
    assert harness.sim.submit(
        SimRequest(request=AddTarget(id="ho", north=far[0], east=far[1], course=0.0, speed=0.0, length=10.0))
    ).ok
    return harness, mission


class _Hung:
    """A collision avoidance whose step does not return until the test lets it."""

    calls = 0
    release = threading.Event()

    def __init__(self, **_):
        pass

    def step(self, *_):
        _Hung.calls += 1
        _Hung.release.wait(timeout=30.0)
        raise RuntimeError("let go by the test")


class _Crashing:
    """A collision avoidance whose every step raises (a bug, say)."""

    def __init__(self, **_):
        pass

    def step(self, *_):
        raise RuntimeError("forced by the test")


def test_a_collision_avoidance_that_keeps_failing_fails_the_transit_and_the_vessel_holds(
    brattora, harness_factory, monkeypatch
):
    monkeypatch.setattr("missions.phases.ColavPlanner", _Crashing)
    harness, mission = _transit_with_traffic(brattora, harness_factory)
    harness.run_until(lambda: mission.terminal, limit_s=30.0, chunk_s=0.5)
    reason = "Transit: the collision avoidance failed (crash: The planner raised RuntimeError: forced by the test)"
    assert harness.said("warning", reason + "; keeping to the plan.")  # nothing needed avoiding yet
    assert mission.state == "Failed" and mission.error == reason + "."
    assert harness.runner.mode(V) == "idle"


@pytest.fixture(scope="module")
def stand_on(brattora):
    """The reach sailed the other way (open water to port), a target crossing from port that never
    gives way: the ownship stands on, then acts in the emergency."""
    harness, bus, *rest = sail_into(
        brattora, WAYPOINT[:2] + (COURSE + math.pi,), START[:2] + (COURSE + math.pi,), d(90.0), "so"
    )
    yield harness, *rest
    harness.close()
    bus.close()


def test_standing_on_it_acts_in_the_emergency_without_turning_to_port(stand_on):
    """Rule 17: course and speed kept until the emergency, then no turn to port for a vessel on the
    port side (17(c)); the transit still finishes."""
    harness, mission, traffic, situations, added_t = stand_on
    assert mission.state == "Finished", mission.error
    seen = [(m.t, s.situation) for m in situations for s in m.targets if s.id == track("so")]
    assert {"stand_on", "emergency"} <= {name for _, name in seen}
    em = [t for t, name in seen if name == "emergency"]
    own, target = _own_and_target(harness, traffic, added_t)
    distance = np.hypot(*(own - target).T)
    print(f"least distance {distance.min():.1f} m; emergency from {em[0]:.1f} to {em[-1]:.1f} s")
    assert distance.min() > SAFETY_RADIUS_M
    course = COURSE + math.pi
    during = [n for n in harness.navs if em[0] <= n.t <= em[-1]]
    most_to_port = min(during, key=lambda n: wrap_angle(n.psi - course))
    to_port = math.degrees(wrap_angle(most_to_port.psi - course))
    print(f"heading at its most to port {to_port:+.1f} deg at {most_to_port.t:.1f} s")
    assert to_port > -5.0
    before = [n for n in harness.navs if added_t <= n.t < em[0] - 1.0]
    assert max(abs(wrap_angle(n.psi - course)) for n in before) < d(3.0)  # stood on


def test_a_collision_avoidance_that_does_not_answer_times_out_and_is_not_asked_again_meanwhile(
    brattora, harness_factory, monkeypatch
):
    monkeypatch.setattr("missions.phases.ColavPlanner", _Hung)
    monkeypatch.setattr(config, "COLAV_DEADLINE_S", 0.2)
    monkeypatch.setattr("missions.planning.PLANNER_GRACE_S", 0.1)
    _Hung.calls = 0
    _Hung.release.clear()
    harness, mission = _transit_with_traffic(brattora, harness_factory)
    try:
        harness.run_for(20.0)
        assert harness.said(
            "warning",
            "Transit: the collision avoidance failed (timeout: The colav planner did not "
            "answer in time); keeping to the plan.",
        )
        assert _Hung.calls == 1 and mission.state == "Transit"  # the hung step is not asked again; the plan goes on
        assert harness.references[-1].t > harness.sim.t - 0.5
    finally:
        _Hung.release.set()


@pytest.fixture(scope="module")
def give_way(brattora):
    """A target crossing from starboard (Rule 15): the ownship gives way."""
    harness, bus, *rest = sail_into(brattora, START, WAYPOINT, d(-90.0), "gw")
    yield harness, *rest
    harness.close()
    bus.close()


def test_giving_way_it_turns_to_starboard_and_passes_astern(give_way):
    """Rules 15-16: the ownship keeps out of the way by a turn to starboard and crosses the target's
    track astern of it; the transit still finishes."""
    harness, mission, traffic, situations, added_t = give_way
    assert mission.state == "Finished", mission.error
    assert "give_way" in {s.situation for m in situations for s in m.targets if s.id == track("gw")}
    own, target = _own_and_target(harness, traffic, added_t)
    distance = np.hypot(*(own - target).T)
    print(f"least distance {distance.min():.1f} m")
    assert distance.min() > SAFETY_RADIUS_M
    course = wrap_angle(COURSE - d(90.0))
    along, across = np.array([math.cos(course), math.sin(course)]), np.array([-math.sin(course), math.cos(course)])
    x, y = (own - target) @ along, (own - target) @ across
    crossing = np.flatnonzero(np.sign(y[1:]) != np.sign(y[:-1]))
    print(f"crossed its track {-x[crossing].max():.1f} m astern" if len(crossing) else "never crossed its track")
    assert len(crossing) and np.all(x[crossing] < 0.0)
    # The first turn once it acts: before, at rest at the start, DP's heading wanders +-3.2 deg while the
    # azimuths chase forces of a few newtons, which is no manoeuvre.
    acting_t = next(e.t for e in harness.events if e.message.startswith("Transit: avoiding collision"))
    turned = next(n for n in harness.navs if n.t >= acting_t and abs(wrap_angle(n.psi - COURSE)) > d(3.0))
    assert wrap_angle(turned.psi - COURSE) > 0.0  # the first turn is to starboard


@pytest.fixture(scope="module")
def overtaking(brattora):
    """A slower target ahead on the same course (Rule 13): the ownship overtakes and keeps clear. The
    stand-in plan starts slowly (minimum jerk), so the meeting is put late enough, 200 s in, for the
    target to start well ahead of the ownship (about 120 m) and never be overtaken by it at first."""
    harness, bus, *rest = sail_into(brattora, START, WAYPOINT, 0.0, "ot", offset_m=1.0, speed=0.5, meet_after_s=200.0)
    yield harness, *rest
    harness.close()
    bus.close()


def test_overtaking_it_keeps_clear_and_finishes(overtaking):
    harness, mission, traffic, situations, added_t = overtaking
    assert mission.state == "Finished", mission.error
    assert "overtaking" in {s.situation for m in situations for s in m.targets if s.id == track("ot")}
    own, target = _own_and_target(harness, traffic, added_t)
    distance = np.hypot(*(own - target).T)
    ahead = (own - target) @ ALONG
    print(f"least distance {distance.min():.1f} m; ended {ahead[-1]:.1f} m ahead of it")
    assert distance.min() > SAFETY_RADIUS_M
    assert ahead[-1] > 0.0  # it did overtake


ACROSS_START, ACROSS_WAYPOINT = (-40.0, 0.0, 0.0), (40.0, 0.0, 0.0)
"""Across Ravnkloa's 100 m canal, north, berth to berth: a transit of 80 m."""


@pytest.fixture(scope="module")
def leg_end(ravnkloa):
    """Issue 21: a boat going down the canal from the ownship's starboard crosses the leg's end as the
    plan arrives there, so the encounter runs past the end of the leg. Before issue 21 the Transit
    failed, "not done within 207 s", the vessel kept from its end pose by a mid-level that could not
    stop."""
    harness, bus, *rest = sail_into(
        ravnkloa, ACROSS_START, ACROSS_WAYPOINT, d(-90.0), "gw", speed=1.0, meet_after_s=TARGET_AT_END_S
    )
    yield harness, *rest
    harness.close()
    bus.close()


TARGET_AT_END_S = 90.0
"""Past the stand-in plan's end (80 m straight at its mean 1 m/s, tests.utils.planners), so the target
crosses where the plan ends, at rest."""


def test_an_encounter_at_the_legs_end_ends_in_a_stop_not_a_circle_and_the_mission_finishes(leg_end):
    harness, mission, traffic, situations, added_t = leg_end
    print(*(f"{e.t:.1f} {e.message}" for e in harness.events if e.source == "missions"), sep="\n")
    assert mission.state == "Finished", mission.error
    assert "give_way" in {s.situation for m in situations for s in m.targets if s.id == track("gw")}
    transit_t = next(h.entered_t for h in mission.history if h.state.startswith("Transit"))
    over_t = next(e.t for e in harness.events if "the encounter is over" in e.message)
    plan_s = math.dist(ACROSS_START[:2], ACROSS_WAYPOINT[:2]) / SPEED_M_S
    print(f"the encounter was over {over_t - transit_t - plan_s:.0f} s after the plan's end")
    assert over_t > transit_t + plan_s  # it ran past the leg's end
    own, target = _own_and_target(harness, traffic, added_t)
    print(f"least distance {np.hypot(*(own - target).T).min():.1f} m")
    assert np.hypot(*(own - target).T).min() > SAFETY_RADIUS_M
    psi = np.unwrap([n.psi for n in harness.navs if n.t >= mission.started_t])
    turned = float(np.sum(np.abs(np.diff(psi))))
    print(f"turned {np.degrees(turned):.0f} deg in all")
    assert turned < d(180.0)  # a give-way turn and back, no circle
    nav = harness.navs[-1]
    assert math.hypot(nav.north - ACROSS_WAYPOINT[0], nav.east - ACROSS_WAYPOINT[1]) <= 1.0
    assert harness.min_clearance_m(since_t=mission.started_t) > 0.0
