"""Mission metrics count the hull's clearance to land and to the world's unmapped obstacles."""

from __future__ import annotations

import math

import pytest
from shapely.geometry import MultiPolygon, Polygon

from bus.messages import Nav
from missions.metrics import Metrics

BOAT = MultiPolygon([Polygon([(46.9, 25.0), (46.9, 35.0), (49.9, 35.0), (49.9, 25.0)])])


def nav(t: float, east: float) -> Nav:
    return Nav(t=t, north=48.1, east=east, psi=math.pi / 2, u=0.0, v=0.0, r=0.0)


def test_clearance_to_an_obstacle_counts_and_contact_shows_as_zero(ravnkloa):
    metrics = Metrics(ravnkloa.land)
    metrics.update(nav(0.0, 20.0), None)
    assert math.isinf(metrics.min_obstacle_clearance_m) and metrics.min_clearance_m == pytest.approx(0.5, abs=1e-3)
    metrics.update(nav(0.1, 20.0), None, BOAT)  # the bow 2.5 m from the boat's end
    assert metrics.min_obstacle_clearance_m == pytest.approx(2.5, abs=1e-3)
    metrics.update(nav(0.2, 23.0), None, BOAT)  # into it
    assert metrics.min_obstacle_clearance_m == 0.0 and metrics.min_clearance_m == 0.0
