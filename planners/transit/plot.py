"""A PNG of a transit plan with Pillow: land, the clearance zone, corridor regions and the trajectory.

    draw_plan(harbour, path, *, clearance_m, trajectory=None, corridor=(), scale=1.0)

North is up, east to the right; `scale` is pixels per metre.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import shapely
from PIL import Image, ImageDraw

from maps import HarbourMap
from planners.types import Trajectory

LAND, CLEARANCE, WATER = (190, 170, 120), (225, 232, 240), (250, 252, 255)
CORRIDOR, PLAN = (120, 200, 120), (20, 60, 200)


def draw_plan(harbour: HarbourMap, path: str | Path, *, clearance_m: float, trajectory: Trajectory | None = None,
              corridor=(), scale: float = 1.0) -> None:
    n0, e0, n1, e1 = harbour.boundary.bounds
    size = (int((e1 - e0) * scale) + 1, int((n1 - n0) * scale) + 1)

    def px(points) -> list[tuple[float, float]]:
        points = np.atleast_2d(points)
        return [((e - e0) * scale, (n1 - n) * scale) for n, e in points]

    image = Image.new("RGB", size, CLEARANCE)
    draw = ImageDraw.Draw(image)
    for polygon in shapely.get_parts(harbour.water.buffer(-clearance_m)):
        draw.polygon(px(shapely.get_coordinates(polygon.exterior)), fill=WATER)
        for hole in polygon.interiors:
            draw.polygon(px(shapely.get_coordinates(hole)), fill=CLEARANCE)
    for polygon in shapely.get_parts(harbour.land):
        draw.polygon(px(shapely.get_coordinates(polygon.exterior)), fill=LAND, outline=(120, 100, 60))
    for region in corridor:
        vertices = _polygon_of(region.A, region.b - clearance_m)
        if len(vertices) >= 3:
            draw.polygon(px(vertices), outline=CORRIDOR)
    if trajectory is not None:
        draw.line(px(trajectory.eta[:, :2]), fill=PLAN, width=2)
        for eta in trajectory.eta[:: max(1, len(trajectory.eta) // 40)]:  # heading ticks
            tip = eta[:2] + 8.0 * np.array([np.cos(eta[2]), np.sin(eta[2])])
            draw.line(px([eta[:2], tip]), fill=(200, 30, 30), width=2)
    image.save(path)


def _polygon_of(A: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Vertices of {p : A p <= b} (bounded, ordered by normal angle), by intersecting consecutive edges."""
    vertices = []
    for i in range(len(A)):
        j = (i + 1) % len(A)
        M = np.array([A[i], A[j]])
        if abs(np.linalg.det(M)) > 1e-9:
            vertices.append(np.linalg.solve(M, [b[i], b[j]]))
    return np.array(vertices) if vertices else np.empty((0, 2))
