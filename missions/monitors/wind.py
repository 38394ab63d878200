"""The mean wind (bus.messages.Wind, the world's, as a vessel's anemometer would average it) above
the vessel's limit WIND_LIMIT_M_S: it raises at once (the mean is itself an average) and rectifies
once it has been at or under the limit for MONITOR_CLEAR_S.

    WindMonitor().observe(wind); .check(now) -> Condition
"""

from __future__ import annotations

from bus.messages import Wind
from missions.config import MONITOR_CLEAR_S, WIND_LIMIT_M_S
from missions.monitors.condition import Condition, Monitor


class WindMonitor(Monitor):
    key = "wind"

    def __init__(self) -> None:
        super().__init__(0.0, MONITOR_CLEAR_S)
        self.speed = 0.0

    def observe(self, wind: Wind) -> None:
        self.speed = wind.speed

    def above_limit(self) -> str | None:
        """The sentence of a wind above the limit now, or None."""
        if self.speed <= WIND_LIMIT_M_S:
            return None
        return f"The mean wind is {self.speed:.1f} m/s, above the vessel's {WIND_LIMIT_M_S:g} m/s limit."

    def check(self, now: float) -> Condition:
        return self._judge(now, self.above_limit())
