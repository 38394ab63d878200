"""Unmapped static obstacles in the world (issue 18): a moored boat or a pontoon that the lidar sees
and the map does not.

    shape_problem(polygon) -> str | None          why corners [[north, east]...] make no obstacle
    water_problem(polygon, water) -> str | None   why it does not lie in the harbour's water
    hull_problem(polygon, hulls) -> str | None    why it cannot be placed where vessels are
    edges(polygons) -> (N, 2, 2)                  their sides, for the lidar's ray casting

Each problem is one sentence, for the API's 4xx and the simulator's refusal alike.
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence

import numpy as np
from shapely.geometry import MultiPolygon, Polygon

from maps.geometry import ring_segments
from sim.config import OBSTACLE_ON_LAND_M2


def shape_problem(polygon: Sequence[Sequence[float]]) -> str | None:
    corners = np.asarray(polygon, dtype=float).reshape(-1, 2)
    if len(corners) < 3:
        return f"An obstacle polygon needs at least 3 corners, not {len(corners)}."
    if not np.isfinite(corners).all():
        return "An obstacle polygon's corners must be finite numbers, not NaN or infinity."
    shape = Polygon(corners)
    if shape.convex_hull.area <= 0.0:
        return "The obstacle polygon has no area; give at least 3 corners that are not in one line."
    if not shape.is_valid:
        return "The obstacle polygon crosses itself; give its corners in order around it."
    return None


def water_problem(polygon: Sequence[Sequence[float]], water: Polygon | MultiPolygon) -> str | None:
    if Polygon(polygon).difference(water).area > OBSTACLE_ON_LAND_M2:
        return "The obstacle polygon lies on land or outside the map; place it in the water."
    return None


def hull_problem(polygon: Sequence[Sequence[float]], hulls: dict[str, np.ndarray]) -> str | None:
    """hulls: each vessel's footprint corners (n, 2) by id."""
    shape = Polygon(polygon)
    for vessel, corners in hulls.items():
        if shape.intersects(Polygon(corners)):
            return f"The obstacle polygon overlaps vessel '{vessel}'; place it clear of the hull."
    return None


def edges(polygons: Iterable[Sequence[Sequence[float]]]) -> np.ndarray:
    sides = [ring_segments(np.asarray(p, dtype=float)) for p in polygons]
    return np.concatenate(sides) if sides else np.empty((0, 2, 2))
