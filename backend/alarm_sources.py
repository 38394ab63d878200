"""The first sources of alarms (backend/alarms.py): what the backend detects already, and what the
vessel side says on the bus. The monitors of issue 19 raise theirs through the same Alarms.

    watch_health(alarms, health, vessels)        a silent simulator or DP node, stale navigation
    watch_missions(alarms, runner, interrupted)  a mission that failed, unless the operator ended it
    watch_vessel_side(alarms, bus, db)           the vessel side's AlarmReports (bus.alarms)
    watch_monitors(alarms, runner)               the monitors' conditions (missions.monitors)
    watch_link(health, runner, operators, vessels)   the operator consoles connected, for the link monitor

Health is read as a level at every look of the watch (backend.health), not as the edge of its
announcement: a condition the previous run of the backend left raised is rectified by the first look
that finds it gone, so a restart leaves no alarm standing for a DP node that came back meanwhile.
"""

from __future__ import annotations

import time
from collections.abc import Callable

from backend.alarms import Alarms
from backend.api.schemas import MissionPublic
from backend.db import Database
from backend.health import WATCHED, HealthWatch
from bus import keys
from bus.messages import AlarmReport
from bus.session import Bus
from missions.mission import Mission
from missions.monitors.condition import Condition
from missions.runner import MissionRunner

HEALTH, MISSIONS, MONITOR = "health", "missions", "monitor"
NAVIGATION = "navigation"


def health_key(name: str) -> str:
    """The alarm key of a vessel-side component's silence, or of stale navigation."""
    return f"{HEALTH}/{name}"


def mission_key(mission_id: str) -> str:
    return f"{MISSIONS}/{mission_id}"


def monitor_key(key: str) -> str:
    """The alarm key of a monitor's condition (missions.monitors: 'navigation', 'thrust/0', ...)."""
    return f"{MONITOR}/{key}"


def vessel_side_key(source: str, key: str) -> str:
    """A vessel-side component's key within the vessel's alarms: its own keys cannot meet another's."""
    return f"{source}/{key}"


def watch_health(alarms: Alarms, health: HealthWatch, vessels: list[str]) -> None:
    """An alarm while the simulator or the DP node is silent (their text the health watch's sentence)
    or navigation is stale; rectified when it beats, or navigation is current, again."""

    def look() -> None:
        for vessel in vessels:
            for name in (*WATCHED, NAVIGATION):
                said, key = health.said(vessel, name), health_key(name)
                if said is None:  # nothing said yet: navigation heard current since this start is current
                    if name == NAVIGATION and not health.nav_stale(vessel):
                        alarms.rectify(key, vessel)
                elif said.alive:
                    alarms.rectify(key, vessel)
                else:
                    alarms.raise_(key, "alarm", said.sentence, vessel, HEALTH)

    health.on_look.append(look)


def watch_missions(alarms: Alarms, runner: MissionRunner, interrupted: list[MissionPublic]) -> None:
    """A warning for each mission that fails (and for those the last run of the backend left under
    way), unless the operator ended it (abort, re-arm): a failure is a condition that has passed when
    it is known, so it is reported rectified and clears when acknowledged."""

    def on_transition(mission: Mission) -> None:
        if mission.state == "Failed" and not mission.ended_by_operator:
            alarms.report(
                mission_key(mission.id), "warning", _failed(mission.id, mission.error), mission.vessel, MISSIONS
            )

    for ended in interrupted:
        t = ended.history[-1].entered_t
        alarms.report(mission_key(ended.id), "warning", _failed(ended.id, ended.error), ended.vessel, MISSIONS, t)
    runner.on_transition.append(on_transition)


def watch_vessel_side(alarms: Alarms, bus: Bus, db: Database) -> None:
    """The vessel side's alarm reports, those said while the backend was away included (bus.alarms):
    each applied once, in order per key, at the bus time it was said."""

    def on_report(key: str, report: AlarmReport) -> None:
        vessel = keys.vessel_of(key)
        if not db.record_alarm_report(
            vessel=vessel, source=report.source, key=report.key, boot=report.boot, seq=report.seq
        ):
            return  # heard before, or older than what its source said since
        alarm_key = vessel_side_key(report.source, report.key)
        if report.active:
            assert report.severity is not None  # AlarmReport's validator
            alarms.raise_(alarm_key, report.severity, report.text, vessel, report.source, report.t)
        else:
            alarms.rectify(alarm_key, vessel, report.t)

    bus.subscribe_history(f"{keys.ROOT}/*/alarms", AlarmReport, on_report)


def _failed(mission_id: str, error: str | None) -> str:
    reason = (error or "no reason was given.").rstrip(".")
    return f"Mission {mission_id} failed: {reason}."


def watch_monitors(alarms: Alarms, runner: MissionRunner) -> None:
    """An alarm at each monitor's raise, with its sentence and severity, rectified when it rectifies,
    both at the bus time the monitor judged them."""

    def on_condition(vessel: str, condition: Condition) -> None:
        key = monitor_key(condition.key)
        if condition.raised:
            alarms.raise_(key, condition.severity, condition.text, vessel, MONITOR, condition.t)
        else:
            alarms.rectify(key, vessel, condition.t)

    runner.on_monitor.append(on_condition)


def watch_link(health: HealthWatch, runner: MissionRunner, operators: Callable[[str], int], vessels: list[str]) -> None:
    """At every look of the health watch, each vessel's count of operator consoles, on wall time, to
    the runner's link monitor (which watch_monitors makes an alarm)."""

    def look() -> None:
        t = time.monotonic()
        for vessel in vessels:
            runner.operator_link(vessel, t, operators(vessel))

    health.on_look.append(look)
