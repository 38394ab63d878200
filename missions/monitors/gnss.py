"""The GNSS receiver's own accuracy: the deviations it reports with each fix (GnssFix.position_std,
heading_std: NMEA GST), above NAV_POSITION_STD_M / NAV_HEADING_STD for NAV_DWELL_S. An RTK fix
that falls back to a float or single-point solution says so at once, while the observer's estimate,
trusting its IMU, grows its own deviation slowly (0.15 m after 20 s of a 1 m receiver, measured):
the receiver is the quick witness, the estimate's deviation (missions.monitors.navigation) the slow one.

    GnssMonitor().observe(fix); .check(now) -> Condition

A fix without a position or heading reports nothing of its accuracy; the navigation monitor says
that the GNSS is lost.
"""

from __future__ import annotations

import math

from bus.messages import GnssFix
from missions.config import MONITOR_CLEAR_S, NAV_DWELL_S, NAV_HEADING_STD, NAV_POSITION_STD_M
from missions.monitors.condition import Condition, Monitor


class GnssMonitor(Monitor):
    key = "gnss"

    def __init__(self) -> None:
        super().__init__(NAV_DWELL_S, MONITOR_CLEAR_S)
        self._fix: GnssFix | None = None

    def observe(self, fix: GnssFix) -> None:
        self._fix = fix

    def check(self, now: float) -> Condition:
        fix, symptom = self._fix, None
        if fix is not None and fix.position_valid and fix.position_std > NAV_POSITION_STD_M:
            symptom = (
                f"The GNSS receiver reports a position deviation of {fix.position_std:.2f} m, "
                f"above {NAV_POSITION_STD_M:g} m (its RTK fix is lost)."
            )
        elif fix is not None and fix.heading_valid and fix.heading_std > NAV_HEADING_STD:
            symptom = (
                f"The GNSS receiver reports a heading deviation of {math.degrees(fix.heading_std):.1f} deg, "
                f"above {math.degrees(NAV_HEADING_STD):g} deg."
            )
        return self._judge(now, symptom)
