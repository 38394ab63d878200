"""Mission metrics count the hull's clearance to land and to the world's unmapped obstacles, and the
distance sailed, not the navigation estimate's jitter."""

from __future__ import annotations

import math

import numpy as np
import pytest
from shapely.geometry import MultiPolygon, Polygon

from bus.messages import Nav
from missions.metrics import Metrics

BOAT = MultiPolygon([Polygon([(46.9, 25.0), (46.9, 35.0), (49.9, 35.0), (49.9, 25.0)])])


def nav(t: float, east: float, north: float = 48.1) -> Nav:
    return Nav(t=t, north=north, east=east, psi=math.pi / 2, u=0.0, v=0.0, r=0.0)


def test_clearance_to_an_obstacle_counts_and_contact_shows_as_zero(ravnkloa):
    metrics = Metrics(ravnkloa.land)
    metrics.update(nav(0.0, 20.0), None)
    assert math.isinf(metrics.min_obstacle_clearance_m) and metrics.min_clearance_m == pytest.approx(0.5, abs=1e-3)
    metrics.update(nav(0.1, 20.0), None, BOAT)  # the bow 2.5 m from the boat's end
    assert metrics.min_obstacle_clearance_m == pytest.approx(2.5, abs=1e-3)
    metrics.update(nav(0.2, 23.0), None, BOAT)  # into it
    assert metrics.min_obstacle_clearance_m == 0.0 and metrics.min_clearance_m == 0.0


@pytest.mark.parametrize("sailed_m", [0.0, 30.0])
def test_the_distance_sailed_leaves_out_the_estimates_jitter(ravnkloa, sailed_m):
    """Two minutes at 10 Hz, 5 cm of jitter on each axis (holding at rest, or sailing a leg east)."""
    metrics, jitter = Metrics(ravnkloa.land), np.random.default_rng(3).normal(0.0, 0.05, (1200, 2))
    for k, (dn, de) in enumerate(jitter):
        metrics.update(nav(0.1 * k, 20.0 + sailed_m * k / 1199 + de, north=48.1 + dn), None)
    assert metrics.distance_m == pytest.approx(sailed_m, abs=1.0)
