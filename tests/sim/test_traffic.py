"""Target vessels move as told and never react."""

from __future__ import annotations

import math

import numpy as np
import pytest

from bus.messages import AddTarget, RemoveTarget, SimRequest
from sim.plant import SimState
from sim.simulator import Simulator
from sim.traffic import Target, advance, segments


def test_constant_velocity():
    target = Target("t", 0.0, 0.0, course=math.radians(90), speed=2.0)
    for _ in range(100):
        target = advance(target, 0.1)
    assert (target.north, target.east) == pytest.approx((0.0, 20.0))


def test_waypoints_are_followed_then_the_course_held():
    target = Target("t", 0.0, 0.0, course=0.0, speed=1.0, waypoints=((10.0, 0.0), (10.0, 10.0)))
    for _ in range(250):  # 25 m of sailing: 10 north, 10 east, then 5 more east
        target = advance(target, 0.1)
    assert (target.north, target.east) == pytest.approx((10.0, 15.0), abs=1e-9)
    assert target.course == pytest.approx(math.pi / 2) and target.waypoints == ()


def test_hull_segments_outline_the_footprint():
    edges = segments([Target("t", 5.0, 5.0, course=0.0, speed=0.0, length=10.0)])
    assert edges.shape == (4, 2, 2)
    np.testing.assert_allclose(edges[:, 0].min(axis=0), [0.0, 5.0 - 1.75])
    np.testing.assert_allclose(edges[:, 0].max(axis=0), [10.0, 5.0 + 1.75])


def test_simulator_adds_moves_and_removes_targets():
    sim = Simulator({"v": SimState()})
    added = sim.submit(SimRequest(request=AddTarget(id="b", north=0, east=0, course=0, speed=1.5, length=8)))
    assert added.ok and added.traffic.targets[0].beam == pytest.approx(2.8)
    duplicate = sim.submit(SimRequest(request=AddTarget(id="v", north=0, east=0, course=0, speed=1, length=8)))
    assert duplicate.error == "A vessel named 'v' is already in the world; choose another id."
    sim.run_for(10.0)
    assert sim.traffic["b"].north == pytest.approx(15.0)
    assert sim.submit(SimRequest(request=RemoveTarget(id="b"))).ok and not sim.traffic
    missing = sim.submit(SimRequest(request=RemoveTarget(id="b")))
    assert missing.error == "No target vessel 'b'; GET /api/v1/sim/traffic lists them."
