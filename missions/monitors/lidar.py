"""Lidar silence while a docking phase needs the lidar (its scans are the docking planner's obstacle
points, missions.perception).

    LidarMonitor().scan(t); .check(now, needed, time_scale) -> Condition

Silent: no scan for LIDAR_SILENT_S, never less than LIDAR_LATENCY_S of wall time at numeric time scales.

A vessel whose lidar has never been heard has none to lose (the simulator may run without one): the
docking then plans on the map alone, as it did before the lidar, and nothing is raised.
"""

from __future__ import annotations

import math

from bus.messages import TimeScale
from bus.ticks import sim_seconds_at_least
from missions.config import LIDAR_LATENCY_S, LIDAR_SILENT_S, MONITOR_CLEAR_S
from missions.monitors.condition import Condition, Monitor


class LidarMonitor(Monitor):
    key = "lidar"

    def __init__(self) -> None:
        super().__init__(0.0, MONITOR_CLEAR_S)  # the silence is the dwell
        self._heard_t = -math.inf

    def scan(self, t: float) -> None:
        self._heard_t = t

    def check(self, now: float, needed: bool, time_scale: TimeScale) -> Condition:
        silent_after_s = sim_seconds_at_least(LIDAR_SILENT_S, LIDAR_LATENCY_S, time_scale)
        silent_s = now - self._heard_t
        symptom = None
        if needed and math.isfinite(silent_s) and silent_s > silent_after_s:
            symptom = f"No lidar scan for {silent_s:.1f} s while docking needs the lidar."
        return self._judge(now, symptom)
