"""The lidar perception the docking planner is handed (missions.perception): persistent points off
the own hull and the map's coast, rain and single-scan returns dropped."""

from __future__ import annotations

import math

import numpy as np
import pytest
import shapely
from shapely.geometry import Polygon

from bus.messages import LidarScan
from maps.geometry import ring_segments
from missions import config
from missions.perception import Perception
from sim.lidar import Lidar, LidarConfig

BERTH = np.array([48.1, 20.0, math.pi / 2])  # Ravnkloa's Fosenkaia berth, alongside the quay at north 50 m
BOAT = Polygon([(46.9, 25.0), (46.9, 35.0), (49.9, 35.0), (49.9, 25.0)])  # moored 2.5 m east of the berth's hull
RAIN = LidarConfig(spurious_probability=0.02)
IN_A_BOAT_CELL_M = math.sqrt(2) * config.PERSIST_CELL_M
"""A rain return that falls in a cell the boat's side keeps hit is kept: it lies within a cell of the boat."""


def scan(lidar: Lidar, eta: np.ndarray, segments: np.ndarray, rng: np.random.Generator, t: float) -> LidarScan:
    points = lidar.scan(eta, segments, rng).points_ned
    return LidarScan(t=t, north=eta[0], east=eta[1], psi=eta[2], points=tuple(map(tuple, points)))


def perceive(harbour, eta_at, scans: int, lidar_config=RAIN, extra=np.empty((0, 2, 2)), seed=0):  # noqa: B008
    """The perception after `scans` scans at 10 Hz from eta_at(k), against the coast, the boat and `extra`;
    and every point it kept along the way."""
    lidar, rng = Lidar(lidar_config), np.random.default_rng(seed)
    segments = np.concatenate([harbour.land_edges, ring_segments(np.array(BOAT.exterior.coords[:-1])), extra])
    perception, kept = Perception(harbour.land), []
    for k in range(scans):
        kept.append(perception.update(scan(lidar, eta_at(k), segments, rng, 0.1 * k)))
    return perception, np.concatenate(kept)


def distance_to_boat(points: np.ndarray) -> np.ndarray:
    return shapely.distance(BOAT, shapely.points(points))


def test_a_moored_boat_is_kept_and_the_quay_and_rain_are_not(ravnkloa):
    perception, kept = perceive(ravnkloa, lambda _k: BERTH, scans=300)
    points = perception.points
    # The boat's west end and river side, all of it within the lidar's noise (3 cm) of the boat.
    assert len(points) > 100 and distance_to_boat(points).max() < 0.15
    assert points[:, 1].min() == pytest.approx(25.0, abs=0.15) and points[:, 0].min() == pytest.approx(46.9, abs=0.15)
    # In 30 s of 2 % rain (some 10,000 spurious returns) none reached the planner but in a cell of the boat's,
    # nor a point of the quay.
    assert distance_to_boat(kept).max() <= IN_A_BOAT_CELL_M


def test_heavier_rain_still_gives_no_point(ravnkloa):
    """Two and a half times the issue's 2 % of stray returns: none persists off the boat."""
    _, kept = perceive(ravnkloa, lambda _k: BERTH, scans=300, lidar_config=LidarConfig(spurious_probability=0.05))
    assert len(kept) and distance_to_boat(kept).max() <= IN_A_BOAT_CELL_M


def test_a_return_seen_in_one_scan_only_is_dropped_and_a_lasting_one_is_believed(ravnkloa):
    lidar, rng, perception = (
        Lidar(LidarConfig(range_noise_std=0.0)),
        np.random.default_rng(0),
        Perception(ravnkloa.land),
    )
    coast, post = ravnkloa.land_edges, np.array([[[40.0, 10.0], [40.0, 10.2]]])  # a stake 8 m off the bow
    with_post = np.concatenate([coast, post])
    for k in range(config.PERSIST_SCANS):  # there for one scan
        perception.update(scan(lidar, BERTH, with_post if k == 5 else coast, rng, 0.1 * k))
        assert len(perception.points) == 0
    believed = []
    for k in range(config.PERSIST_SCANS, 2 * config.PERSIST_SCANS):  # there to stay
        believed.append(len(perception.update(scan(lidar, BERTH, with_post, rng, 0.1 * k))) > 0)
    assert believed.index(True) == config.PERSIST_HITS - 1 and all(believed[config.PERSIST_HITS - 1 :])
    assert np.allclose(perception.points[:, 0], 40.0, atol=0.01)


def test_the_own_hull_is_never_an_obstacle(ravnkloa):
    """A flag pole on the bow, 0.3 m ahead of the hull, is seen in every scan and moves with the vessel."""
    lidar, rng, perception = Lidar(), np.random.default_rng(0), Perception(ravnkloa.land)
    for k in range(30):
        eta = BERTH - (0.1 * k, 0.0, 0.0)  # drifting off the quay, the pole with it
        bow = eta[:2] + 2.8 * np.array([math.cos(eta[2]), math.sin(eta[2])])
        pole = ring_segments(bow + 0.1 * np.array([[-1.0, -1.0], [-1.0, 1.0], [1.0, 1.0], [1.0, -1.0]]))
        perception.update(scan(lidar, eta, np.concatenate([ravnkloa.land_edges, pole]), rng, 0.1 * k))
    assert len(perception.points) == 0


def test_a_moving_vessel_keeps_the_boat_in_view(ravnkloa):
    """At a docking speed of 0.5 m/s, approaching the berth from 10 m out: the boat's cells stay put in NED."""
    _, kept = perceive(ravnkloa, lambda k: BERTH - (10.0 - 0.05 * k, 0.0, 0.0), scans=200)
    assert len(kept) > 1000 and distance_to_boat(kept).max() <= IN_A_BOAT_CELL_M
