import numpy as np
from shapely.geometry import box

from maps.geometry import boundary_segments, closest_points, ring_segments


def test_ring_segments_close_the_ring():
    square = np.array([[0.0, 0.0], [0.0, 1.0], [1.0, 1.0], [1.0, 0.0]])
    segments = ring_segments(square)
    assert segments.shape == (4, 2, 2)
    np.testing.assert_array_equal(segments[-1], [[1.0, 0.0], [0.0, 0.0]])


def test_boundary_segments_include_holes():
    frame = box(-2, -2, 2, 2).difference(box(-1, -1, 1, 1))
    lengths = np.linalg.norm(np.diff(boundary_segments(frame), axis=1)[:, 0], axis=1)
    assert sorted(lengths) == [2.0] * 4 + [4.0] * 4


def test_closest_points_clip_to_the_ends_and_follow_the_metric():
    segments = np.array([[[10.0, -50.0], [10.0, 50.0]], [[10.0, 5.0], [10.0, 50.0]]])
    np.testing.assert_allclose(closest_points(np.zeros(2), segments), [[10.0, 0.0], [10.0, 5.0]])
    sigma = np.array([[2.0, 1.0], [1.0, 1.0]])  # min over north = 10 of p' Σ p is at east = -10 Σ12 / Σ22
    np.testing.assert_allclose(closest_points(np.zeros(2), segments[:1], sigma), [[10.0, -10.0]])
