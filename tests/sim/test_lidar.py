import math
from dataclasses import replace

import numpy as np
import pytest
from shapely.geometry import Point, Polygon

from maps import load_map
from maps.geometry import ring_segments
from sim.lidar import Lidar, LidarConfig
from vessel.footprint import footprint_ned

NOISELESS = LidarConfig(range_noise_std=0.0)
POSE = np.array([10.0, -20.0, math.radians(30.0)])  # in the box harbour, whose walls are at +-50 m


@pytest.fixture(scope="module")
def box_walls():
    return load_map("box_harbour").land_edges


def _box_ranges(pose, angles, half_width=50.0):
    """Distance from the pose along each ray to the walls of the square |north|, |east| <= half_width."""
    bearing = pose[2] + angles
    d = np.column_stack([np.cos(bearing), np.sin(bearing)])
    to_wall = (np.sign(d) * half_width - pose[:2]) / d
    return np.min(to_wall, axis=1)


def test_default_scan_is_1800_rays_over_a_full_turn():
    lidar = Lidar()
    assert lidar.angles.shape == (1800,)
    assert lidar.angles[0] == -math.pi and lidar.angles[-1] == pytest.approx(math.pi - math.radians(0.2))


def test_noiseless_ranges_are_the_analytic_box_ranges(box_walls):
    lidar = Lidar(NOISELESS)
    scan = lidar.scan(POSE, box_walls, np.random.default_rng(0))
    # geodesy puts the walls within a few mm of +-50 m
    np.testing.assert_allclose(scan.ranges, _box_ranges(POSE, lidar.angles), atol=5e-3)


def test_noisy_ranges_scatter_about_the_analytic_ones_with_the_noise(box_walls):
    lidar = Lidar()
    error = lidar.scan(POSE, box_walls, np.random.default_rng(1)).ranges - _box_ranges(POSE, lidar.angles)
    sigma = lidar.config.range_noise_std
    assert np.max(np.abs(error)) < 5 * sigma
    assert abs(np.mean(error)) < 4 * sigma / math.sqrt(error.size) + 5e-3
    assert np.std(error) == pytest.approx(sigma, rel=0.1)


def test_points_lie_on_the_walls_along_their_rays(box_walls):
    scan = Lidar(NOISELESS).scan(POSE, box_walls, np.random.default_rng(0))
    np.testing.assert_allclose(np.max(np.abs(scan.points_ned), axis=1), 50.0, atol=5e-3)
    bearing = np.arctan2(scan.points_ned[:, 1] - POSE[1], scan.points_ned[:, 0] - POSE[0]) - POSE[2]
    np.testing.assert_allclose(np.angle(np.exp(1j * (bearing - scan.angles))), 0.0, atol=1e-9)


def test_nothing_within_range_is_no_return():
    channel = load_map("narrow_channel")  # banks 10 m either side, open for 150 m east and west
    scan = Lidar(NOISELESS).scan(np.array([0.0, 0.0, math.pi / 2]), channel.land_edges, np.random.default_rng(0))
    along_channel = np.abs(np.sin(scan.angles)) < 0.05
    assert np.all(np.isnan(scan.ranges[along_channel]))
    abeam = np.abs(np.cos(scan.angles)) < 1e-9
    np.testing.assert_allclose(scan.ranges[abeam], 10.0, atol=5e-3)
    assert len(scan.points_ned) == np.count_nonzero(np.isfinite(scan.ranges))


def test_a_traffic_vessel_shows_in_the_scan(box_walls):
    target = footprint_ned(POSE[0] + 20 * math.cos(POSE[2]), POSE[1] + 20 * math.sin(POSE[2]), POSE[2] + math.pi / 2)
    segments = np.concatenate([box_walls, ring_segments(target)])
    scan = Lidar(NOISELESS).scan(POSE, segments, np.random.default_rng(0))
    dead_ahead = np.argmin(np.abs(Lidar().angles))
    assert scan.ranges[dead_ahead] == pytest.approx(20.0 - 1.4)  # it crosses ahead, showing its side
    on_target = [Polygon(target).exterior.distance(Point(p)) < 1e-6 for p in scan.points_ned]
    assert sum(on_target) == pytest.approx(2 * math.degrees(math.atan(2.5 / 18.6)) / 0.2, abs=1.0)


def test_dropouts_and_raindrops_come_at_their_rates(box_walls):
    config = replace(NOISELESS, dropout_probability=0.1, spurious_probability=0.02)
    scan = Lidar(config).scan(POSE, box_walls, np.random.default_rng(2))
    n = scan.ranges.size
    dropped, near = np.isnan(scan.ranges), scan.ranges < 10.0
    assert abs(np.count_nonzero(dropped) - 0.1 * n) < 4 * math.sqrt(0.1 * 0.9 * n)
    assert abs(np.count_nonzero(near) - 0.02 * 0.9 * n) < 4 * math.sqrt(0.018 * n)
    assert np.all((scan.ranges[near] >= 0.5) & (scan.ranges[near] <= 5.0))


def test_a_seed_repeats_the_scan(box_walls):
    lidar = Lidar(replace(LidarConfig(), dropout_probability=0.1, spurious_probability=0.02))
    first, second = (lidar.scan(POSE, box_walls, np.random.default_rng(7)) for _ in range(2))
    np.testing.assert_array_equal(first.ranges, second.ranges)
