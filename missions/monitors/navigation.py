"""Navigation quality and silence, from the navigation estimate alone (bus.messages.Nav and its
NavQuality, navigation.observer): what the DP node and the missions steer by.

    NavigationMonitor().observe(nav); .check(now, time_scale) -> Condition

Symptoms, the first that holds named: no estimate for the runner's navigation-lost limit at the
clock's time scale (NAV_LOST_AFTER_S, never less than NAV_LATENCY_S of wall time); an estimate that
is not valid; the GNSS position, then heading, not aiding it (lost: no valid fix; rejected: the
innovation gate refuses a jump); its position or heading deviation above NAV_POSITION_STD_M /
NAV_HEADING_STD. Each raises after NAV_DWELL_S.
"""

from __future__ import annotations

import math

from bus.messages import Nav, TimeScale
from bus.ticks import sim_seconds_at_least
from missions.config import (
    MONITOR_CLEAR_S,
    NAV_DWELL_S,
    NAV_HEADING_STD,
    NAV_LATENCY_S,
    NAV_LOST_AFTER_S,
    NAV_POSITION_STD_M,
)
from missions.monitors.condition import Condition, Monitor

AIDING = {"lost": "lost (no valid fix)", "rejected": "rejected by the observer's gate (a jump)"}


def nav_lost_after_s(time_scale: TimeScale) -> float:
    """How long navigation may be silent before it is lost at this time scale: NAV_LOST_AFTER_S of sim
    time, never less than NAV_LATENCY_S of wall time (bus.ticks.sim_seconds_at_least)."""
    return sim_seconds_at_least(NAV_LOST_AFTER_S, NAV_LATENCY_S, time_scale)


class NavigationMonitor(Monitor):
    key = "navigation"

    def __init__(self) -> None:
        super().__init__(NAV_DWELL_S, MONITOR_CLEAR_S)
        self._nav: Nav | None = None

    def observe(self, nav: Nav) -> None:
        self._nav = nav

    def check(self, now: float, time_scale: TimeScale) -> Condition:
        return self._judge(now, self._symptom(now, nav_lost_after_s(time_scale)))

    def _symptom(self, now: float, silent_after_s: float) -> str | None:
        nav = self._nav
        if nav is None:
            return None  # never heard: the health watch reports a vessel side not heard (backend.health)
        if now - nav.t > silent_after_s:
            return f"No navigation for {now - nav.t:.1f} s."
        quality = nav.quality
        deviations = (
            ""
            if quality is None
            else f" (position deviation {quality.position_std:.2f} m, "
            f"heading deviation {math.degrees(quality.heading_std):.1f} deg)"
        )
        if not nav.valid:
            return f"Navigation is not valid{deviations}."
        if quality is None:
            return None  # a source without an observer says no more
        for what, aiding in (("position", quality.position_aiding), ("heading", quality.heading_aiding)):
            if aiding != "gnss":
                return f"GNSS {what} {AIDING[aiding]}: navigation coasts on the IMU{deviations}."
        if quality.position_std > NAV_POSITION_STD_M:
            return f"Navigation position deviation {quality.position_std:.2f} m, above {NAV_POSITION_STD_M:g} m."
        if quality.heading_std > NAV_HEADING_STD:
            return (
                f"Navigation heading deviation {math.degrees(quality.heading_std):.1f} deg, "
                f"above {math.degrees(NAV_HEADING_STD):g} deg."
            )
        return None
