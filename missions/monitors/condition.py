"""What a monitor says, and the debounce every monitor shares.

Condition(key, raised, severity, text, t)    text: one sentence naming what failed and the figure
Monitor(raise_s, clear_s)._judge(t, symptom) -> Condition    symptom: that sentence, or None
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import ClassVar

from bus.messages import AlarmSeverity
from bus.ticks import EPS_S


@dataclass(frozen=True)
class Condition:
    key: str
    """the monitor's name, unique per vessel: 'navigation', 'thrust/0', ..."""
    raised: bool
    severity: AlarmSeverity
    text: str
    """the sentence of the symptom when it raised (its figure then); empty while not raised"""
    t: float
    """when it was judged, s of the monitor's clock"""


class Monitor:
    """A symptom becomes a raised condition once it has held raise_s, and a rectified one once it has
    been gone clear_s; the sentence kept is the one at the raise."""

    key: str
    severity: ClassVar[AlarmSeverity] = "alarm"

    def __init__(self, raise_s: float, clear_s: float):
        self.raise_s, self.clear_s = raise_s, clear_s
        self.raised = False
        self.text = ""
        self._since: float | None = None  # when the symptom began (or, while raised, went)

    def _judge(self, t: float, symptom: str | None) -> Condition:
        if (symptom is not None) == self.raised:
            self._since = None
        else:
            if self._since is None or t < self._since:  # a clock that went back: a new world
                self._since = t
            if t - self._since >= (self.raise_s if symptom is not None else self.clear_s) - EPS_S:
                self.raised, self._since = symptom is not None, None
                self.text = symptom or ""
        return Condition(self.key, self.raised, self.severity, self.text if self.raised else "", t)
