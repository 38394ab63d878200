"""Vessel-side alarms: a component on the vessel says that a condition needs the operator, and that
it has gone, on `ferry/{vessel}/alarms`; the backend makes them alarms the operator acknowledges
(backend/alarms.py), even when it was down while they were said.

    AlarmLog(bus, vessel, source)
        .raise_(t, key, severity, text) -> AlarmReport    the condition holds
        .rectify(t, key) -> AlarmReport                   it has gone

Reports go out through bus.events.KeptLog, as vessel-side events do: numbered by boot and seq, the
last ALARMS_KEPT kept in the sender for a listener that (re)joins. Raising a key that is already
raised, or rectifying one that is not, is harmless: the backend keeps one alarm per condition. A
component that restarts knows nothing of what its last boot raised: it says its conditions anew.
"""

from __future__ import annotations

from bus import keys
from bus.events import KeptLog
from bus.messages import AlarmReport, AlarmSeverity
from bus.session import Bus

ALARMS_KEPT = 256
"""Choice: alarm reports a vessel-side process keeps for a listener that was away, as many as events
(bus.events.EVENTS_KEPT): a condition that flaps more often than that while the backend is down
loses only its oldest raise/rectify pairs, never its latest state."""


class AlarmLog:
    def __init__(self, bus: Bus, vessel: str, source: str):
        self.source = source
        self._log = KeptLog(bus, keys.alarms(vessel), ALARMS_KEPT)
        self.boot = self._log.boot

    def raise_(self, t: float, key: str, severity: AlarmSeverity, text: str) -> AlarmReport:
        return self._report(t, key, True, severity, text)

    def rectify(self, t: float, key: str) -> AlarmReport:
        return self._report(t, key, False, None, "")

    def _report(self, t: float, key: str, active: bool, severity: AlarmSeverity | None, text: str) -> AlarmReport:
        return self._log.publish(
            lambda boot, seq: AlarmReport(
                t=t, source=self.source, key=key, active=active, severity=severity, text=text, boot=boot, seq=seq
            )
        )
