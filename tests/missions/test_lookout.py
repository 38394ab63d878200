"""Undock, Reorient and Dock give way by waiting (issue 21 item 2; missions.lookout): a boat that
will cross the way the phase still means to sweep makes the mission wait, holding its pose, as
`WaitForTraffic` over the phase; the phase goes on, replanned from there, once the boat has passed.

Closed loop at time scale 'max' on the Ravnkloa river crossing, the ferry knowing the boat only
from its AIS (sim.ais defaults); the boat is blind and sails straight along the river, timed to
cross the ferry's way as the phase begins, on a line that passes the ferry's waiting pose clear. The
docking is Paper G's MPC (it replans from where the vessel waited), the transit the stand-in."""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
import pytest
from shapely.geometry import Point, Polygon

from bus import keys
from bus.messages import AddTarget, SimRequest, Traffic
from missions import config
from missions.lookout import crossing, swept
from missions.planning import Planners, default_planners
from planners.colav import TargetTrack
from sim.config import SimConfig
from tests.missions.conftest import RIVER_START, river_crossing
from tests.utils.planners import FakeTransit, fake_planners
from vessel.footprint import footprint_ned

BOAT_LENGTH_M = 6.0
BOAT_SPEED_M_S = 1.0
BOAT_FROM_EAST_M = -40.0
"""Where along the river the boat starts, 40 m west of the ferry's way (east 0 to 20)."""
ALONG_RIVER = math.pi / 2  # the river runs east-west; the crossing goes north
AHEAD_S = 6.0
"""The boat is about this long before the phase begins: one AIS report (every 5 s) has been heard. A
boat first seen with the ferry under way stops it where it is, as a Hold does (see the closing note
of session 13 on the DP's yaw at rest)."""


def boat(north: float) -> AddTarget:
    return AddTarget(
        id="boat", north=north, east=BOAT_FROM_EAST_M, course=ALONG_RIVER, speed=BOAT_SPEED_M_S, length=BOAT_LENGTH_M
    )


def sailed_with_a_boat(harness, phase: str, boat_north: float):
    """The river crossing, the boat added AHEAD_S before `phase` begins (its AIS heard by then); run to
    the mission's end. Returns the mission, when the boat was added and its true positions by time."""
    boats: dict[float, tuple[float, float]] = {}
    harness.bus.subscribe(
        keys.TRAFFIC,
        Traffic,
        lambda _k, m: m.targets and boats.__setitem__(round(m.t, 1), (m.targets[0].north, m.targets[0].east)),
    )
    mission = river_crossing(harness)
    if phase == "Undock":  # the first phase: the boat is about before the start
        added_t = add_boat(harness, boat_north)
        harness.run_for(AHEAD_S)
        assert harness.runner.start(mission.id) is None
    else:  # after a transit, whose collision avoidance would meet it (issue 21 item 4: not at its end)
        assert harness.runner.start(mission.id) is None
        assert harness.run_until(lambda: mission.state == phase, limit_s=400.0, chunk_s=0.1)
        added_t = add_boat(harness, boat_north)
    assert harness.run_until(lambda: mission.terminal, limit_s=600.0)
    return mission, added_t, boats


def add_boat(harness, north: float) -> float:
    assert harness.sim.submit(SimRequest(request=boat(north))).ok
    return harness.sim.t


def hull_gap_m(harness, boats, since_t: float) -> float:
    """The least distance between the ferry's hull and the boat's (a disc of half its length)."""
    gaps = [
        Point(boats[round(n.t, 1)]).distance(Polygon(footprint_ned(n.north, n.east, n.psi))) - BOAT_LENGTH_M / 2
        for n in harness.truth
        if n.t >= since_t and round(n.t, 1) in boats
    ]
    return min(gaps)


def waited(mission, phase: str):
    entry = next((e for e in mission.history if e.state == "WaitForTraffic"), None)
    assert entry is not None, [e.state for e in mission.history]
    began = next(e.entered_t for e in mission.history if e.state == phase)
    return entry, began


@pytest.mark.parametrize(("phase", "boat_north", "way_east"), [("Undock", -41.0, 0.0), ("Dock", 44.0, 20.0)])
def test_the_ferry_waits_for_a_boat_crossing_its_way_then_goes_on(
    phase, boat_north, way_east, ravnkloa, harness_factory
):
    planners = Planners(transit=FakeTransit(ravnkloa), docking=default_planners(ravnkloa).docking)
    harness = harness_factory(ravnkloa, RIVER_START, planners)
    mission, added_t, boats = sailed_with_a_boat(harness, phase, boat_north)
    assert mission.state == "Finished", mission.error
    entry, began = waited(mission, phase)
    # waited for from the phase's start, or from the boat's first AIS report if it came later
    assert began <= entry.entered_t <= max(began, added_t + SimConfig().ais.period_s) + 0.2
    # and waited for until the boat was past the way (the hull across it, and the margin, beyond)
    clear_east = way_east + 2.5 + config.LOOKOUT_MARGIN_M + BOAT_LENGTH_M / 2
    assert entry.left_t is not None
    assert boats[round(entry.left_t, 1)][1] >= clear_east
    assert harness.said("warning", lambda m: m.startswith(f"{phase} waits for "))
    assert harness.said("info", lambda m: m.startswith(f"{phase} goes on after "))
    assert hull_gap_m(harness, boats, added_t) > 0.0
    assert harness.min_clearance_m(since_t=mission.started_t) > 0.0


def test_without_a_boat_in_the_way_the_crossing_does_not_wait(ravnkloa, harness_factory):
    """The same boat on a line well clear of the river crossing's ways (south of the south quay's
    undocking, its path ends short of the ferry's way)."""
    harness = harness_factory(ravnkloa, RIVER_START, fake_planners(ravnkloa, replanned=True))
    far = AddTarget(id="boat", north=0.0, east=-200.0, course=-ALONG_RIVER, speed=1.0, length=BOAT_LENGTH_M)
    mission = river_crossing(harness)
    assert harness.runner.start(mission.id) is None
    assert harness.sim.submit(SimRequest(request=far)).ok
    assert harness.run_until(lambda: mission.terminal, limit_s=600.0)
    assert mission.state == "Finished", mission.error
    assert "WaitForTraffic" not in [e.state for e in mission.history]


# ---- the look-out itself

AREA = swept(np.array([[37.1, 20.0, math.pi / 2], [48.1, 20.0, math.pi / 2]]), config.LOOKOUT_MARGIN_M)


def target(north, east, course, speed=1.0, length=6.0) -> TargetTrack:
    return TargetTrack("t", north, east, course, speed, length)


def test_a_target_whose_path_enters_the_way_is_seen():
    assert crossing((target(44.0, -40.0, ALONG_RIVER),), AREA, 60.0) is not None


def test_a_target_short_of_the_way_within_the_horizon_is_not():
    # 60 s at 1 m/s from 100 m west ends 40 m short of the way's margin
    assert crossing((target(44.0, -100.0, ALONG_RIVER),), AREA, 60.0) is None


def test_a_target_moving_away_is_not_and_one_lying_in_the_way_is():
    assert crossing((target(44.0, -10.0, -ALONG_RIVER),), AREA, 60.0) is None
    assert crossing((target(44.0, 20.0, 0.0, speed=0.0),), AREA, 60.0) is not None


def test_the_nearest_of_several_in_the_way_is_named():
    near, far = target(44.0, 5.0, ALONG_RIVER), target(44.0, -30.0, ALONG_RIVER)
    found = crossing((replace(far, id="far"), replace(near, id="near")), AREA, 60.0)
    assert found is not None and found.id == "near"
