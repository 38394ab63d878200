"""The convex corridor of stage 2 (Paper F §IV-A, eqs. 20g-21): one convex region per interval boundary,
grown about the warm start's point there, at most 12 half-planes, shrunk by r_c.

    corridor(harbour, seeds (n, 2)) -> list[ConvexSet]
    half_planes(regions, clearance_m) -> (A_north, A_east, b) each (12, n): A p <= b, padded with 0 <= 1
"""

from __future__ import annotations

import numpy as np

from maps import HarbourMap
from planners.convex_set import ConvexSet, convex_set
from planners.transit.config import MAX_HALF_PLANES


def corridor(harbour: HarbourMap, seeds: np.ndarray) -> list[ConvexSet]:
    """Paper G's construction with Σ = I, the special case Paper F describes (grow a circle about the
    seed, add the tangent half-plane at each contact), over the map's coast and boundary edges."""
    unique, which = np.unique(seeds, axis=0, return_inverse=True)  # the turns at rest repeat a seed for a minute
    regions = [convex_set(seed, harbour.edges, k=MAX_HALF_PLANES) for seed in unique]
    return [regions[i] for i in which.ravel()]


def half_planes(regions: list[ConvexSet], clearance_m: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Eq. (20g) as parameters: rows are unit normals, so b - r_c moves each face r_c inwards."""
    A_north, A_east = np.zeros((MAX_HALF_PLANES, len(regions))), np.zeros((MAX_HALF_PLANES, len(regions)))
    b = np.ones((MAX_HALF_PLANES, len(regions)))  # a padding row 0 <= 1 always holds
    for k, region in enumerate(regions):
        m = len(region.b)
        A_north[:m, k], A_east[:m, k], b[:m, k] = region.A[:, 0], region.A[:, 1], region.b - clearance_m
    return A_north, A_east, b
