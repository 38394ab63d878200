"""Convex sets of water along the mid-level's horizon: the land it must keep off (issue 21).

    HorizonWater(water, rows, margin).sets(path (N_p + 1, 2)) -> (A (N_p, K, 2), b (N_p, K))
    near(A, b, path, reach) -> (N_p, K) bool       the faces within reach of a path's segment ends
    outside(A, b, path) -> m                        how far the path's segment ends lie outside their sets

Paper D's mid-level knows static obstacles only as ellipses and leaves ENC polygons to future work
(reference §6, limitation 7 and future work 6). Here each step k = 1..N_p of the plan gets one convex
set of Paper G §IV-A (planners.convex_set, as the transit's corridor of Paper F §IV-A and the docking
MPC build theirs), grown from the map's coast and boundary edges about the midpoint of the guessed
path's segment k, and the plan keeps both ends of its segment k inside it, `margin` metres in from
each face: a convex set holds the segment between two of its points, so the plan's linear
interpolation between its samples stays in water too. A seed off the water shrunk by the margin
(a guess that runs ashore) moves to the nearest point of it. Without water every row is 0 <= 1.
Only the faces near the guess need be constraints in the NLP (`near`); the plan is checked against
every face after (`outside`).
"""

from __future__ import annotations

import numpy as np
import shapely
from shapely.geometry import MultiPolygon, Point, Polygon
from shapely.ops import nearest_points

from maps.geometry import boundary_segments
from planners.convex_set import convex_set


class HorizonWater:
    def __init__(self, water: Polygon | MultiPolygon | None, rows: int, margin: float):
        """water: where the vessel may go (HarbourMap.water), None for open water; rows: K, the half-planes
        kept per set; margin: m, how far inside each face the plan stays."""
        self.rows, self.margin = rows, margin
        self._edges = None if water is None else boundary_segments(water)
        self._seedable = None if water is None else water.buffer(-margin)
        if self._seedable is not None:
            shapely.prepare(self._seedable)

    def sets(self, path: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Per segment of `path` (N_p + 1 points, the guess from the vessel's position on), K unit
        normals and offsets with the margin taken off: A p <= b keeps p in water."""
        n = len(path) - 1
        A, b = np.zeros((n, self.rows, 2)), np.ones((n, self.rows))  # padding rows 0 <= 1 always hold
        if self._edges is None or self._seedable is None:
            return A, b
        seeds = 0.5 * (path[1:] + path[:-1])
        ashore = ~shapely.contains_xy(self._seedable, seeds[:, 0], seeds[:, 1])
        for k in np.flatnonzero(ashore):
            seeds[k] = nearest_points(self._seedable, Point(seeds[k]))[0].coords[0]
        for k, seed in enumerate(seeds):
            region = convex_set(seed, self._edges, k=self.rows)
            m = len(region.b)
            A[k, :m], b[k, :m] = region.A, region.b - self.margin
        return A, b


def _ends(path: np.ndarray) -> np.ndarray:
    """(N_p, 2, 2): the two ends of each segment of the path."""
    return np.stack([path[:-1], path[1:]], axis=1)


def near(A: np.ndarray, b: np.ndarray, path: np.ndarray, reach: float) -> np.ndarray:
    """Per set and face: a face (not padding) less than `reach` metres beyond an end of the path's segment."""
    gap = b[:, None, :] - np.einsum("kri,kji->kjr", A, _ends(path))  # (N_p, 2 ends, K) >= 0 inside
    return np.any(gap < reach, axis=1) & np.any(A != 0.0, axis=2)


def outside(A: np.ndarray, b: np.ndarray, path: np.ndarray) -> float:
    """The largest distance (m) an end of a segment of the path lies outside its set; 0 if none does."""
    gap = b[:, None, :] - np.einsum("kri,kji->kjr", A, _ends(path))
    return float(max(-gap.min(initial=0.0), 0.0))
