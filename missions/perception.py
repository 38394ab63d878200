"""Lidar perception for the docking planner: of each scan, the points that are obstacles the map lacks
(Paper G §IV-B: lidar points become contact points of the convex set; issue 18).

    Perception(land).update(scan) -> (P, 2)    the points in use after this scan, NED m
    .points, .t                                the latest of them, and their scan's time

Paper G handed the planner every point and met a raindrop as a constraint (§V-B, t = 25.8 s in E1);
its remedy, "filter lidar data before set generation", is three steps here, cheapest first:

1. The own hull: a point within the footprint grown by HULL_MARGIN_M is the vessel itself (its deck,
   its passengers, spray at the bow), never an obstacle.
2. Persistence: the NED plane is cut into PERSIST_CELL_M cells, and a point is kept only if its cell
   held a return in at least PERSIST_HITS of the last PERSIST_SCANS scans. A static obstacle is hit
   in every scan (rays 0.2 deg apart cross every cell its side passes through out to 70 m); a
   raindrop, a near return at a random range along a random ray, seldom hits one cell twice, and a
   single-scan return never persists. A raindrop in a cell that an obstacle's side keeps hit stays
   with it: within a cell's diagonal of the obstacle, on the vessel's side, so it moves a constraint
   that much nearer at most, the safe way.
3. The map: a point the map's coast explains (planners.docking.mpc.mapped, the planner's own test)
   is dropped; the map's edge already bounds the set, and better than its noisy sampling.

Points are in NED, so a vessel that moves or turns keeps its obstacles in their cells. A target
vessel that moves more than a cell in PERSIST_SCANS scans does not persist: the docking planner
handles static obstacles only (Paper G §VI), and moving ones are collision avoidance's.
"""

from __future__ import annotations

from collections import deque

import numpy as np
from shapely.geometry import MultiPolygon

from bus.messages import LidarScan
from missions import config
from planners.docking.mpc import mapped
from vessel.params import PARAMS

CELL_KEY = 1 << 32
"""Cell (i, j) is the key i * CELL_KEY + j: distinct for |j| < 2^31 cells, far beyond any harbour."""


class Perception:
    def __init__(self, land: MultiPolygon):
        self.land = land
        self.points = np.empty((0, 2))
        self.t: float | None = None
        self._cells: deque[np.ndarray] = deque(maxlen=config.PERSIST_SCANS)  # each scan's distinct cells

    def update(self, scan: LidarScan) -> np.ndarray:
        points = np.reshape(np.asarray(scan.points, dtype=float), (-1, 2))
        points = points[~_on_hull(points, scan.north, scan.east, scan.psi)]
        cells = _cells(points)
        self._cells.append(np.unique(cells))
        seen, hits = np.unique(np.concatenate(self._cells), return_counts=True)
        points = points[np.isin(cells, seen[hits >= config.PERSIST_HITS])]
        self.points, self.t = points[~mapped(points, self.land)], scan.t
        return self.points


def _on_hull(points: np.ndarray, north: float, east: float, psi: float) -> np.ndarray:
    """Per point: within the footprint (vessel.footprint's rectangle) grown by HULL_MARGIN_M."""
    offset = points - (north, east)
    c, s = np.cos(psi), np.sin(psi)
    forward, starboard = offset @ (c, s), offset @ (-s, c)  # NED to body: R(psi)^T
    g, margin = PARAMS.geometry, config.HULL_MARGIN_M
    return (np.abs(forward) <= g.length / 2 + margin) & (np.abs(starboard) <= g.beam / 2 + margin)


def _cells(points: np.ndarray) -> np.ndarray:
    i, j = np.floor(points / config.PERSIST_CELL_M).astype(np.int64).T
    return i * CELL_KEY + j
