"""Alarms the operator must acknowledge: IMO bridge alert management (MSC.302(87)) with its three
priorities, and the alert states and transitions of IEC 62923-1.

    Alarms(db, clock)                       clock(vessel) -> the vessel's bus time now, s
        .raise_(key, severity, text, vessel, source, t=None) -> Alarm    the condition holds
        .rectify(key, vessel, t=None) -> Alarm | None                    it has gone
        .report(key, severity, text, vessel, source, t=None) -> Alarm    it held and has gone already
        .acknowledge(alarm_id, by) -> Alarm                              UnknownAlarm
        .live(vessel=None) -> [Alarm]      not cleared: what the operator still has to see
        .history(vessel=None, limit=100) -> [Alarm]    every state, from the database
        .listeners: [callback(alarm)]      each change, in the order it was made

A condition is named by (vessel, key): a monitor that raises the same key again while its alarm is
not cleared makes no second alarm, and one whose alarm has cleared makes a new one. Every change is
committed to the database before the call returns (an alarm survives a backend restart) and then
handed to the listeners; `revision` counts an alarm's changes, so a reader holding two copies keeps
the newer. Safe from any thread.
"""

from __future__ import annotations

import logging
import threading
from collections.abc import Callable
from dataclasses import asdict, dataclass, replace
from datetime import datetime
from typing import Literal

from backend.db import Database, now
from backend.db import alarms as alarm_table
from bus.messages import AlarmSeverity

log = logging.getLogger(__name__)

State = Literal["active_unacknowledged", "active_acknowledged", "rectified_unacknowledged", "cleared"]
Action = Literal["raise", "acknowledge", "rectify"]

TRANSITIONS: dict[tuple[State, Action], State] = {
    ("active_unacknowledged", "acknowledge"): "active_acknowledged",
    ("active_unacknowledged", "rectify"): "rectified_unacknowledged",
    ("active_acknowledged", "rectify"): "cleared",
    ("rectified_unacknowledged", "acknowledge"): "cleared",
    ("rectified_unacknowledged", "raise"): "active_unacknowledged",
}
"""IEC 62923-1's alert states: acknowledging an active alarm leaves it active, acknowledged; one whose
condition has gone (rectified) is cleared by acknowledging it, and an acknowledged one is cleared by
its condition going. A condition that returns before its rectified alarm is acknowledged makes that
alarm active and unacknowledged again. Every other pair changes nothing."""


@dataclass(frozen=True)
class Alarm:
    id: int
    vessel: str
    key: str
    source: str
    severity: AlarmSeverity
    state: State
    text: str
    revision: int
    raised_t: float
    raised_at: datetime
    acknowledged_t: float | None = None
    acknowledged_at: datetime | None = None
    acknowledged_by: str | None = None
    rectified_t: float | None = None
    rectified_at: datetime | None = None
    cleared_t: float | None = None
    cleared_at: datetime | None = None


class UnknownAlarm(LookupError):
    pass


class Alarms:
    def __init__(self, db: Database, clock: Callable[[str], float]):
        self.db, self.clock = db, clock
        self.listeners: list[Callable[[Alarm], None]] = []
        self._lock = threading.Lock()
        self._live: dict[tuple[str, str], Alarm] = {(r["vessel"], r["key"]): Alarm(**r) for r in db.live_alarms()}

    # ---- the monitors' side

    def raise_(
        self, key: str, severity: AlarmSeverity, text: str, vessel: str, source: str, t: float | None = None
    ) -> Alarm:
        """The condition `key` holds: a new alarm unless one for it is not yet cleared (that one is
        returned, made active again if it was rectified)."""
        with self._lock:
            alarm = self._live.get((vessel, key))
            if alarm is None:
                made = Alarm(
                    0, vessel, key, source, severity, "active_unacknowledged", text, 0, self._t(vessel, t), now()
                )
                return self._save(made)
            return self._move(alarm, "raise", self._t(vessel, t))

    def rectify(self, key: str, vessel: str, t: float | None = None) -> Alarm | None:
        """The condition `key` has gone: its alarm, if any, is rectified (or cleared, if acknowledged)."""
        with self._lock:
            alarm = self._live.get((vessel, key))
            return None if alarm is None else self._move(alarm, "rectify", self._t(vessel, t))

    def report(
        self, key: str, severity: AlarmSeverity, text: str, vessel: str, source: str, t: float | None = None
    ) -> Alarm:
        """A condition that has already passed (a mission that failed): raised and rectified at once,
        so that it stays before the operator until acknowledged."""
        with self._lock:
            alarm = self._live.get((vessel, key))
            if alarm is not None:
                return alarm
            at, t = now(), self._t(vessel, t)
            made = Alarm(0, vessel, key, source, severity, "rectified_unacknowledged", text, 0, t, at)
            return self._save(replace(made, rectified_t=t, rectified_at=at))

    # ---- the operator's side

    def acknowledge(self, alarm_id: int, by: str) -> Alarm:
        """Acknowledge: active ones stay active, rectified ones clear. Acknowledging one that is
        acknowledged already (or cleared) changes nothing and returns it as it is."""
        with self._lock:
            alarm = next((a for a in self._live.values() if a.id == alarm_id), None)
            if alarm is None:
                rows = self.db.rows(alarm_table, limit=1, id=alarm_id)
                if not rows:
                    raise UnknownAlarm(f"There is no alarm {alarm_id}; GET /api/v1/alarms lists them.")
                return Alarm(**rows[0])
            return self._move(alarm, "acknowledge", self.clock(alarm.vessel), acknowledged_by=by)

    def live(self, vessel: str | None = None) -> list[Alarm]:
        """The alarms not yet cleared (of one vessel, or all), newest first."""
        with self._lock:
            alarms = [a for a in self._live.values() if vessel is None or a.vessel == vessel]
        return sorted(alarms, key=lambda a: a.id, reverse=True)

    def history(self, vessel: str | None = None, limit: int = 100) -> list[Alarm]:
        """The newest `limit` alarms in any state (of one vessel, or all), newest first."""
        return [Alarm(**row) for row in self.db.rows(alarm_table, limit, vessel=vessel)]

    # ---- inside

    def _t(self, vessel: str, t: float | None) -> float:
        return self.clock(vessel) if t is None else t

    def _move(self, alarm: Alarm, action: Action, t: float, **changes) -> Alarm:
        """The transition of `action` from the alarm's state, its times stamped; none: unchanged."""
        state = TRANSITIONS.get((alarm.state, action))
        if state is None:
            return alarm
        at = now()
        stamps: dict[str, object] = {
            "raise": dict(rectified_t=None, rectified_at=None),  # the condition is back: not rectified
            "acknowledge": dict(acknowledged_t=t, acknowledged_at=at),
            "rectify": dict(rectified_t=t, rectified_at=at),
        }[action]
        if state == "cleared":
            stamps |= dict(cleared_t=t, cleared_at=at)
        return self._save(replace(alarm, state=state, **stamps, **changes))

    def _save(self, alarm: Alarm) -> Alarm:
        """Commit the alarm (a new one gets its id), keep it if not cleared, tell the listeners."""
        values = asdict(alarm)
        values["revision"] = alarm.revision + 1
        values["id"] = self.db.save_alarm({**values, "id": alarm.id or None})
        saved = Alarm(**values)
        if saved.state == "cleared":
            self._live.pop((saved.vessel, saved.key), None)
        else:
            self._live[(saved.vessel, saved.key)] = saved
        for listener in self.listeners:
            try:
                listener(saved)
            except Exception:  # the alarm is kept; a listener's bug must not undo the monitor's call
                log.exception("Alarm listener failed")
        return saved
