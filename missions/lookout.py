"""The look-out where collision avoidance does not steer: Undock, Reorient and Dock (issue 21 item 2).

    swept(poses (n, 3), margin) -> Polygon                 the hull's footprint over the poses ahead, grown
    crossing(targets, area, horizon_s) -> TargetTrack | None   the nearest target whose path enters it

Paper D's COLAV runs in transit, where the ferry can turn away; by a quay it cannot, and Paper H's
phases there move slowly along a fixed plan. So the ferry gives way by waiting: a target whose
predicted path (constant velocity, Paper D §4.4) over the horizon enters the footprint the phase is
still to sweep, grown by a margin, makes the mission wait holding its pose (Mission: WaitForTraffic)
until no target's has for a while; the phase then replans from there, as after a Hold.
"""

from __future__ import annotations

import numpy as np
import shapely
from shapely.geometry import LineString, MultiPoint, Polygon

from planners.colav.types import TargetTrack
from vessel.footprint import footprint_ned


def swept(poses: np.ndarray, margin: float) -> Polygon:
    """The convex hull of the footprint at each pose, `margin` metres wider all round: the water the
    phase's move covers, a little more where its path bends."""
    corners = footprint_ned(poses[:, 0], poses[:, 1], poses[:, 2]).reshape(-1, 2)
    return MultiPoint(corners).convex_hull.buffer(margin)


def crossing(targets: tuple[TargetTrack, ...], area: Polygon, horizon_s: float) -> TargetTrack | None:
    """The nearest of the targets whose hull (a disc of half its length) on its predicted path over the
    next horizon_s seconds touches `area`; None if none does."""
    shapely.prepare(area)
    entering = [
        target
        for target in targets
        if area.intersects(LineString([target.position, target.predict(horizon_s)]).buffer(target.length / 2))
    ]
    return min(entering, key=lambda target: area.distance(shapely.Point(target.position)), default=None)
