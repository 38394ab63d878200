"""The operator link: no operator console connected (the backend's telemetry WebSocket clients with
the operator role) for LINK_LOST_S of wall time, once one has been since the backend started (a
backend run by scripts alone never had a link to lose).

    LinkMonitor().check(t, operators) -> Condition       t: wall s (time.monotonic)

Wall time, not bus time: an operator's absence is counted on the clock the operator lives by, and at
time scale 'max' ten sim seconds pass in a moment.
"""

from __future__ import annotations

from missions.config import LINK_LOST_S
from missions.monitors.condition import Condition, Monitor


class LinkMonitor(Monitor):
    key = "link"
    severity = "warning"

    def __init__(self) -> None:
        super().__init__(LINK_LOST_S, 0.0)
        self.had_operator = False
        """an operator console has been counted connected (at a look of the backend's health watch)"""

    def check(self, t: float, operators: int) -> Condition:
        self.had_operator |= operators > 0
        symptom = None
        if self.had_operator and operators == 0:
            symptom = f"No operator console has been connected for {self.raise_s:g} s."
        return self._judge(t, symptom)
