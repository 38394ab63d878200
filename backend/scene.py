"""The harbour scene in 3D, shared by the viser view (backend/view3d.py) and the Foxglove channels of
a recording (backend/foxglove.py), so both draw the same picture.

3D viewers are z-up; we draw NED (north, east) at (x, y) = (east, north), i.e. ENU, so up is the
sky and north is +y.

    enu(ne (k, 2), z) -> (k, 3)                 [north, east] to [east, north, z]
    heading_quaternion(psi) -> (w, x, y, z)     a heading (clockwise from north) about the z-up axis
    extruded(polygon, height) -> (vertices (n, 3), faces (m, 3))   land lifted to a prism, in ENU
"""

from __future__ import annotations

import math

import numpy as np
import shapely
from shapely.geometry import Polygon

from maps.harbour import HarbourMap

LAND_HEIGHT_M = 2.0
"""Choice: quays and land drawn 2 m above the water."""
HULL_HEIGHT_M = 1.2
"""Choice: the hull drawn 1.2 m high (milliAmpere's freeboard and deck, roughly)."""
LAND_COLOR, WATER_COLOR, HULL_COLOR = (150, 140, 120), (60, 110, 160), (240, 240, 245)
PLAN_COLOR, TRAFFIC_COLOR, CONVEX_SET_COLOR = (255, 170, 0), (220, 60, 60), (42, 157, 143)
LIDAR_COLOR, OBSTACLE_POINTS_COLOR = (255, 60, 60), (255, 220, 0)
CONVEX_SET_EXTENT_M = 50.0
"""Choice: how far from the vessel a side that no row of the convex set closes is drawn, m (as the console)."""


def enu(ne: np.ndarray, z: float = 0.0) -> np.ndarray:
    """(k, 2) [north, east] to (k, 3) points [east, north, z]."""
    ne = np.asarray(ne, dtype=float).reshape(-1, 2)
    return np.column_stack([ne[:, 1], ne[:, 0], np.full(len(ne), z)])


def heading_quaternion(psi: float) -> tuple[float, float, float, float]:
    """wxyz of a heading psi (clockwise from north) as a rotation about the z-up axis."""
    yaw = math.pi / 2 - psi
    return (math.cos(yaw / 2), 0.0, 0.0, math.sin(yaw / 2))


def extruded(polygon: Polygon, height: float) -> tuple[np.ndarray, np.ndarray]:
    """Vertices and triangular faces of a polygon lifted to a prism: top face plus walls."""
    top = shapely.constrained_delaunay_triangles(polygon).geoms
    vertices, faces = [], []
    for triangle in top:
        base = len(vertices)
        vertices += [enu(shapely.get_coordinates(triangle)[:3], height)[i] for i in range(3)]
        faces.append([base, base + 1, base + 2])
    for ring in [polygon.exterior, *polygon.interiors]:
        ne = np.array(ring.coords)
        for a, b in zip(ne[:-1], ne[1:], strict=True):
            base = len(vertices)
            vertices += [*enu(np.array([a, b]), 0.0), *enu(np.array([a, b]), height)]
            faces += [[base, base + 1, base + 3], [base, base + 3, base + 2]]
    return np.array(vertices), np.array(faces, dtype=np.uint32)


def land_polygons(harbour: HarbourMap) -> list[Polygon]:
    """The land within the map's boundary, polygon by polygon (what both views extrude)."""
    land = harbour.land.intersection(harbour.boundary)
    return [p for p in getattr(land, "geoms", [land]) if isinstance(p, Polygon) and not p.is_empty]
