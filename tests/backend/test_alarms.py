"""Alarms (backend/alarms.py): IEC 62923-1's states and transitions, one alarm per condition until it
clears, every change committed and told in order, and the alarms not cleared back after a reopen."""

from __future__ import annotations

from datetime import UTC, datetime

import pytest
from sqlalchemy.exc import IntegrityError

from backend.alarms import TRANSITIONS, Alarms, UnknownAlarm
from backend.db import Database, alarms, database_url

V = "milliampere"
DEAD = "The DP node is silent: no heartbeat for 0.8 s."


@pytest.fixture
def db(tmp_path):
    database = Database(database_url(tmp_path, None))
    yield database
    database.close()


def store(db: Database, t: float = 12.5) -> tuple[Alarms, list]:
    told: list = []
    store = Alarms(db, clock=lambda _vessel: t)
    store.listeners.append(told.append)
    return store, told


def test_an_active_alarm_is_acknowledged_then_cleared_when_its_condition_goes(db):
    alarms_, told = store(db)
    raised = alarms_.raise_("health/control", "alarm", DEAD, V, "health")
    assert (raised.state, raised.severity, raised.text, raised.source) == (
        "active_unacknowledged",
        "alarm",
        DEAD,
        "health",
    )
    assert raised.raised_t == 12.5 and raised.raised_at.tzinfo is UTC and raised.revision == 1
    acknowledged = alarms_.acknowledge(raised.id, by="anna")
    assert (acknowledged.state, acknowledged.acknowledged_by, acknowledged.acknowledged_t) == (
        "active_acknowledged",
        "anna",
        12.5,
    )
    assert alarms_.live(V) == [acknowledged]  # still on the operator's list: its condition holds
    cleared = alarms_.rectify("health/control", V, t=20.0)
    assert cleared is not None and cleared.state == "cleared"
    assert (cleared.rectified_t, cleared.cleared_t) == (20.0, 20.0) and cleared.cleared_at is not None
    assert alarms_.live(V) == [] and [a.revision for a in told] == [1, 2, 3]
    assert [a.state for a in told] == ["active_unacknowledged", "active_acknowledged", "cleared"]


def test_a_rectified_alarm_stays_until_acknowledged_and_then_clears(db):
    alarms_, _ = store(db)
    raised = alarms_.raise_("health/control", "alarm", DEAD, V, "health")
    rectified = alarms_.rectify("health/control", V)
    assert rectified is not None and rectified.state == "rectified_unacknowledged" and rectified.cleared_t is None
    assert alarms_.live(V) == [rectified]
    cleared = alarms_.acknowledge(raised.id, by="operator")
    assert (cleared.state, cleared.acknowledged_by) == ("cleared", "operator") and cleared.cleared_at is not None
    assert alarms_.live() == []


def test_raising_a_condition_twice_makes_one_alarm_and_its_return_before_acknowledgement_reactivates_it(db):
    alarms_, told = store(db)
    first = alarms_.raise_("health/control", "alarm", DEAD, V, "health")
    assert alarms_.raise_("health/control", "alarm", "Said again.", V, "health") == first
    assert len(told) == 1  # nothing changed, nothing told
    alarms_.rectify("health/control", V)
    again = alarms_.raise_("health/control", "alarm", DEAD, V, "health")
    assert (again.id, again.state, again.rectified_t) == (first.id, "active_unacknowledged", None)
    assert len(alarms_.history(V)) == 1


def test_a_condition_after_its_alarm_cleared_makes_a_new_alarm(db):
    alarms_, _ = store(db)
    first = alarms_.raise_("health/control", "alarm", DEAD, V, "health")
    alarms_.acknowledge(first.id, by="operator")
    alarms_.rectify("health/control", V)
    second = alarms_.raise_("health/control", "alarm", DEAD, V, "health")
    assert second.id != first.id and second.state == "active_unacknowledged"
    assert [a.id for a in alarms_.history(V)] == [second.id, first.id]  # newest first


def test_the_same_key_on_two_vessels_is_two_alarms(db):
    alarms_, _ = store(db)
    a = alarms_.raise_("health/control", "alarm", DEAD, "a", "health")
    b = alarms_.raise_("health/control", "alarm", DEAD, "b", "health")
    assert a.id != b.id and [x.vessel for x in alarms_.live("b")] == ["b"]


def test_acknowledging_twice_changes_nothing_and_an_unknown_alarm_is_refused(db):
    alarms_, told = store(db)
    raised = alarms_.raise_("health/control", "alarm", DEAD, V, "health")
    first = alarms_.acknowledge(raised.id, by="anna")
    assert alarms_.acknowledge(raised.id, by="bert") == first  # who acknowledged first stays
    alarms_.rectify("health/control", V)
    cleared = alarms_.history(V)[0]
    assert alarms_.acknowledge(raised.id, by="bert") == cleared and len(told) == 3
    with pytest.raises(UnknownAlarm, match=r"^There is no alarm 99; GET /api/v1/alarms lists them\.$"):
        alarms_.acknowledge(99, by="anna")


def test_a_reported_condition_is_rectified_at_once_and_cleared_by_acknowledging(db):
    alarms_, told = store(db)
    reported = alarms_.report("missions/m1", "warning", "Mission m1 failed: Transit: no plan.", V, "missions", t=7.0)
    assert (reported.state, reported.raised_t, reported.rectified_t) == ("rectified_unacknowledged", 7.0, 7.0)
    assert alarms_.report("missions/m1", "warning", "Again.", V, "missions") == reported and len(told) == 1
    assert alarms_.acknowledge(reported.id, by="operator").state == "cleared"


def test_alarms_not_cleared_are_back_after_a_reopen(tmp_path):
    url = database_url(tmp_path, None)
    first = Database(url)
    alarms_, _ = store(first)
    active = alarms_.raise_("health/control", "alarm", DEAD, V, "health")
    acknowledged = alarms_.acknowledge(alarms_.raise_("health/simulator", "alarm", "Sim.", V, "health").id, by="anna")
    gone = alarms_.raise_("health/navigation", "alarm", "Nav.", V, "health")
    alarms_.rectify("health/navigation", V)
    alarms_.acknowledge(gone.id, by="anna")
    first.close()
    again = Database(url)
    reopened, _ = store(again)
    assert reopened.live(V) == [acknowledged, active]
    assert reopened.raise_("health/control", "alarm", DEAD, V, "health") == active  # still one alarm
    assert reopened.live(V)[0].acknowledged_at == acknowledged.acknowledged_at
    assert isinstance(acknowledged.acknowledged_at, datetime) and acknowledged.acknowledged_at.tzinfo is UTC
    again.close()


def test_the_database_refuses_a_second_live_alarm_for_one_condition(db):
    alarms_, _ = store(db)
    live = alarms_.raise_("health/control", "alarm", DEAD, V, "health")
    row = {k: v for k, v in db.rows(alarms, id=live.id)[0].items() if k != "id"}
    with pytest.raises(IntegrityError):
        db.save_alarm(row)
    db.save_alarm({**row, "state": "cleared"})  # cleared ones are history: any number


def test_every_state_can_be_left_and_cleared_is_final():
    sources = {state for state, _action in TRANSITIONS}
    assert sources == {"active_unacknowledged", "active_acknowledged", "rectified_unacknowledged"}
    assert "cleared" in TRANSITIONS.values()
