"""A 2-D stand-in for the vessel's lidar (Velodyne VLP-16, Paper G Table 1) until sim/ has one: rays
cast from the vessel's position against obstacle polygons, the nearest hit of each ray returned."""

from __future__ import annotations

import numpy as np
import shapely
from shapely.geometry.base import BaseGeometry

RAYS = 720           # choice: 0.5 deg between rays
RANGE_M = 100.0      # the VLP-16's rated range


def scan(position, obstacles: BaseGeometry, rays: int = RAYS, range_m: float = RANGE_M) -> np.ndarray:
    """Hit points [north, east] (n, 2) of `rays` evenly spread rays from `position` (north, east)."""
    origin = np.asarray(position, float)
    angles = np.linspace(0, 2 * np.pi, rays, endpoint=False)
    ends = origin + range_m * np.column_stack([np.cos(angles), np.sin(angles)])
    lines = shapely.linestrings(np.stack([np.broadcast_to(origin, ends.shape), ends], axis=1))
    hits = shapely.intersection(lines, obstacles.boundary)
    points = []
    for hit in hits:
        if not hit.is_empty:
            coords = shapely.get_coordinates(hit)
            points.append(coords[np.argmin(np.hypot(*(coords - origin).T))])
    return np.array(points).reshape(-1, 2)
