"""The first alarm sources (backend/alarm_sources.py): the health watch's silences and stale
navigation as alarms while they last, a failed mission as a warning unless the operator ended it,
and the vessel side's reports over the bus, each applied once and in order."""

from __future__ import annotations

from types import SimpleNamespace

import pytest

import backend.health as health_module
from backend.alarm_sources import watch_health, watch_missions, watch_vessel_side
from backend.alarms import Alarms
from backend.core.config import DEAD_AFTER_S, NAV_STALE_S, NEVER_HEARD_S
from backend.db import Database, alarm_reports, database_url
from backend.health import HealthWatch
from bus import keys
from bus.alarms import AlarmLog
from bus.session import Bus
from tests.backend.test_health import Clock, FakeBus
from tests.utils.network import loopback_endpoint, peer_config
from tests.utils.waiting import wait_for

V = "milliampere"


@pytest.fixture
def db(tmp_path):
    database = Database(database_url(tmp_path, None))
    yield database
    database.close()


@pytest.fixture
def watched(monkeypatch, db):
    """A health watch on a clock the test moves, its alarms in `db`."""
    clock = Clock()
    monkeypatch.setattr(health_module.time, "monotonic", clock.monotonic)
    bus = FakeBus()
    watch = HealthWatch(bus, [V], lambda *a: None, lambda *a: None)  # type: ignore[arg-type]
    watch.close()  # the test looks itself, on its own clock
    alarms = Alarms(db, clock=lambda _v: 3.0)
    watch_health(alarms, watch, [V])
    return watch, bus, clock, alarms


def states(alarms: Alarms) -> dict[str, str]:
    return {a.key: a.state for a in alarms.history(V)}


def test_a_silent_dp_node_is_an_alarm_until_it_beats_again(watched):
    watch, bus, clock, alarms = watched
    bus.beat("control")
    bus.beat("simulator")
    watch._look()
    assert alarms.history(V) == []
    clock.now += DEAD_AFTER_S + 0.05
    bus.beat("simulator")
    watch._look()
    (alarm,) = alarms.live(V)
    assert (alarm.key, alarm.severity, alarm.source) == ("health/control", "alarm", "health")
    assert alarm.text == "The DP node is silent: no heartbeat for 0.8 s."
    watch._look()
    assert len(alarms.history(V)) == 1  # still silent: the same alarm
    bus.beat("control")
    watch._look()
    assert states(alarms) == {"health/control": "rectified_unacknowledged"}


def test_a_component_never_heard_is_an_alarm_once_the_backend_has_waited(watched):
    watch, bus, clock, alarms = watched
    bus.beat("simulator")
    watch._look()
    assert alarms.history(V) == []  # not yet: it may still be starting
    clock.now += NEVER_HEARD_S + 0.1
    bus.beat("simulator")
    watch._look()
    assert sorted(alarm.text for alarm in alarms.live(V)) == [
        "The DP node has not been heard since the backend started.",
        "The navigation observer has not been heard since the backend started.",
    ]


def test_stale_navigation_is_an_alarm_and_one_left_by_the_last_run_is_rectified_by_current_navigation(watched):
    watch, bus, clock, alarms = watched
    left = alarms.raise_("health/navigation", "alarm", "From the last run.", V, "health")
    bus.beat("simulator", t=10.0)
    bus.beat("control")
    watch.heard_nav(V, 10.0)
    watch._look()  # current navigation, nothing announced (it never went stale in this run)
    assert states(alarms) == {"health/navigation": "rectified_unacknowledged"}
    alarms.acknowledge(left.id, by="operator")
    clock.now += NAV_STALE_S + 0.1
    bus.beat("simulator", t=12.0)
    bus.beat("control")
    watch._look()
    (alarm,) = alarms.live(V)
    assert alarm.text == f"Navigation from '{V}' is stale: none for more than 0.5 s." and alarm.id != left.id


def mission(state: str, error: str | None, by_operator: bool = False):
    return SimpleNamespace(id="m1", vessel=V, state=state, error=error, ended_by_operator=by_operator)


def test_a_failed_mission_is_a_warning_unless_the_operator_ended_it(db):
    alarms = Alarms(db, clock=lambda _v: 40.0)
    runner = SimpleNamespace(on_transition=[])
    watch_missions(alarms, runner, [])  # type: ignore[arg-type]
    (on_transition,) = runner.on_transition
    on_transition(mission("Transit1", None))
    on_transition(mission("Failed", "Aborted by the operator.", by_operator=True))
    assert alarms.history(V) == []
    on_transition(mission("Failed", "Transit1: the DP node has been silent for more than 2 s."))
    (alarm,) = alarms.history(V)
    assert (alarm.key, alarm.severity, alarm.state, alarm.raised_t) == (
        "missions/m1",
        "warning",
        "rectified_unacknowledged",
        40.0,
    )
    assert alarm.text == "Mission m1 failed: Transit1: the DP node has been silent for more than 2 s."


def test_the_vessel_sides_alarms_arrive_once_and_in_order_even_when_said_while_the_backend_was_away(db):
    endpoint = loopback_endpoint()
    with Bus(peer_config(listen=endpoint)) as vessel_side:
        log = AlarmLog(vessel_side, V, "control")
        log.raise_(5.0, "allocation/saturated", "warning", "Thrust allocation is saturated.")
        log.raise_(5.5, "allocation/saturated", "warning", "Thrust allocation is saturated.")  # raised already
        log.raise_(6.0, "azimuth/fore", "alarm", "The fore azimuth does not follow its command.")
        log.rectify(7.0, "allocation/saturated")
        alarms = Alarms(db, clock=lambda _v: 0.0)
        with Bus(peer_config(connect=endpoint)) as backend:  # it starts after they were said
            watch_vessel_side(alarms, backend, db)
            wait_for(lambda: len(alarms.live(V)) == 2, what="the alarms said before it joined")
            wait_for(lambda: alarms.live(V)[1].rectified_t is not None, what="the last report before it joined")
        assert {a.key: a.state for a in alarms.live(V)} == {
            "control/allocation/saturated": "rectified_unacknowledged",
            "control/azimuth/fore": "active_unacknowledged",
        }
        assert len(db.rows(alarm_reports)) == 4
        saturated = next(a for a in alarms.live(V) if a.key == "control/allocation/saturated")
        assert (saturated.raised_t, saturated.rectified_t, saturated.source) == (5.0, 7.0, "control")
        log.rectify(8.0, "azimuth/fore")  # said while the backend is down
        alarms = Alarms(db, clock=lambda _v: 0.0)  # the backend again, its alarms from the database
        with Bus(peer_config(connect=endpoint)) as backend:  # it hears all five again, from the cache
            watch_vessel_side(alarms, backend, db)
            wait_for(lambda: alarms.live(V)[0].rectified_t == 8.0, what="the report said while it was away")
        assert {a.key: a.state for a in alarms.live(V)} == {
            "control/allocation/saturated": "rectified_unacknowledged",
            "control/azimuth/fore": "rectified_unacknowledged",
        }
        assert len(alarms.history(V)) == 2 and len(db.rows(alarm_reports)) == 5


def test_a_report_older_than_one_applied_on_its_key_is_not_applied(db):
    said = dict(vessel=V, source="control", key="k", boot="b")
    assert db.record_alarm_report(**said, seq=3)
    assert not db.record_alarm_report(**said, seq=3)  # heard twice
    assert not db.record_alarm_report(**said, seq=1)  # arrived late: seq 3 says the newer state
    assert db.record_alarm_report(**{**said, "key": "other"}, seq=2)  # another key's order is its own
    assert keys.alarms(V) == f"ferry/{V}/alarms"
