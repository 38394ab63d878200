"""Tracking error: the position the reference asked for against the navigation estimate at the same
instant, above TRACKING_ERROR_M for TRACKING_DWELL_S while a mission streams references.

    TrackingMonitor().reference(t, north, east); .check(now, nav, tracking) -> Condition
"""

from __future__ import annotations

import math
from collections import deque

from bus.messages import Nav
from bus.ticks import EPS_S
from missions.config import MONITOR_CLEAR_S, TRACKING_DWELL_S, TRACKING_ERROR_M
from missions.monitors.condition import Condition, Monitor

REFERENCES_KEPT = 4
"""The last few references sent (each one period ahead of the clock), enough to meet the navigation's instant."""


class TrackingMonitor(Monitor):
    key = "tracking"
    severity = "warning"

    def __init__(self) -> None:
        super().__init__(TRACKING_DWELL_S, MONITOR_CLEAR_S)
        self._references: deque[tuple[float, float, float]] = deque(maxlen=REFERENCES_KEPT)

    def reference(self, t: float, north: float, east: float) -> None:
        self._references.append((t, north, east))

    def check(self, now: float, nav: Nav | None, tracking: bool) -> Condition:
        """`tracking`: a mission is driving the vessel by its references now."""
        if not tracking:
            self._references.clear()
        at = [r for r in self._references if nav is not None and abs(r[0] - nav.t) <= EPS_S]
        symptom = None
        if nav is not None and at:
            error = math.hypot(at[-1][1] - nav.north, at[-1][2] - nav.east)
            if error > TRACKING_ERROR_M:
                symptom = f"The vessel is {error:.1f} m off its reference, more than {TRACKING_ERROR_M:g} m."
        return self._judge(now, symptom)
