"""Shapely geometry -> obstacle segments, the form planners and the lidar consume.

    ring_segments(ring (n, 2)) -> (n, 2, 2)         closed ring (first point not repeated) to its edges
    boundary_segments(geometry) -> (N, 2, 2)        every edge of every ring of a (multi)polygon

A segment is [[north_a, east_a], [north_b, east_b]] in metres.
"""

from __future__ import annotations

import numpy as np
import shapely
from shapely.geometry.base import BaseGeometry


def ring_segments(ring: np.ndarray) -> np.ndarray:
    ring = np.asarray(ring, float)
    return np.stack([ring, np.roll(ring, -1, axis=0)], axis=1)


def boundary_segments(geometry: BaseGeometry) -> np.ndarray:
    rings = shapely.get_parts(shapely.get_rings(shapely.get_parts(geometry)))
    closed = [shapely.get_coordinates(r)[:-1] for r in rings]
    return np.concatenate([ring_segments(r) for r in closed]) if closed else np.empty((0, 2, 2))
