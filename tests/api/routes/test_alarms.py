"""Alarms through the API (CONTRACT.md `GET /alarms`, `POST /alarms/{id}/acknowledge`, WebSocket
`alarm`): raised by the vessel side over the bus, by a failed mission and by the monitors' API;
acknowledged by an operator only, in the audit log; kept across a restart of the backend."""

from __future__ import annotations

import json
from datetime import UTC, datetime, timedelta

from backend.api.messages import TELEMETRY_MESSAGE
from backend.archive import INTERRUPTED
from bus.alarms import AlarmLog
from tests.api.conftest import OBSERVER, OPERATOR, embedded
from tests.utils.planners import fake_planners
from tests.utils.waiting import wait_for

V = "milliampere"
OP, OBS = {"Authorization": f"Bearer {OPERATOR}"}, {"Authorization": f"Bearer {OBSERVER}"}
STUCK = "The fore azimuth does not follow its command."


def next_alarm(ws, **fields) -> dict:
    """The next `alarm` message with these fields (state messages come at 10 Hz between)."""
    for _ in range(500):
        message = json.loads(ws.receive_text())
        if message["type"] == "alarm" and all(message[k] == v for k, v in fields.items()):
            TELEMETRY_MESSAGE.validate_python(message)
            return message
    raise AssertionError(f"no alarm message with {fields}")


def alarms(client, **query) -> list[dict]:
    response = client.get("/api/v1/alarms", params=query, headers=OBS)
    assert response.status_code == 200
    return response.json()


def test_a_vessel_side_alarm_is_listed_streamed_and_acknowledged_by_an_operator_only(client):
    log = AlarmLog(client.app.state.services.bus, V, "control")  # as the DP node's process would
    with client.websocket_connect(f"/api/v1/ws/telemetry?vessel={V}&token={OBSERVER}") as ws:
        log.raise_(3.0, "azimuth/fore", "alarm", STUCK)
        raised = next_alarm(ws, state="active_unacknowledged")
        assert {k: raised[k] for k in ("vessel", "key", "source", "severity", "text", "raised_t", "revision")} == {
            "vessel": V,
            "key": "control/azimuth/fore",
            "source": "control",
            "severity": "alarm",
            "text": STUCK,
            "raised_t": 3.0,
            "revision": 1,
        }
        at = datetime.fromisoformat(raised["raised_at"])
        assert at.utcoffset() == timedelta(0) and abs(datetime.now(UTC) - at) < timedelta(seconds=10)
        alarm_id = raised["id"]
        assert [a["id"] for a in alarms(client, active=True, vessel=V)] == [alarm_id]
        assert alarms(client, vessel="another") == []

        refused = client.post(f"/api/v1/alarms/{alarm_id}/acknowledge", headers=OBS)
        assert refused.status_code == 403
        assert refused.json() == {"detail": "This command needs an operator token; an observer token only reads."}
        unknown = client.post("/api/v1/alarms/999/acknowledge", headers=OP)
        assert unknown.status_code == 404
        assert unknown.json() == {"detail": "There is no alarm 999; GET /api/v1/alarms lists them."}
        assert alarms(client)[0]["state"] == "active_unacknowledged"  # refusals changed nothing

        answer = client.post(f"/api/v1/alarms/{alarm_id}/acknowledge", json={"by": "anna"}, headers=OP)
        assert answer.status_code == 200
        acknowledged = answer.json()
        assert (acknowledged["state"], acknowledged["acknowledged_by"], acknowledged["revision"]) == (
            "active_acknowledged",
            "anna",
            2,
        )
        assert next_alarm(ws, state="active_acknowledged")["acknowledged_by"] == "anna"
        again = client.post(f"/api/v1/alarms/{alarm_id}/acknowledge", headers=OP)
        assert again.status_code == 200 and again.json() == acknowledged  # idempotent: anna acknowledged it

        log.rectify(9.0, "azimuth/fore")
        cleared = next_alarm(ws, state="cleared")
        assert (cleared["rectified_t"], cleared["cleared_t"]) == (9.0, 9.0)
    assert alarms(client, active=True) == [] and [a["state"] for a in alarms(client)] == ["cleared"]
    audit = [
        (r["role"], r["status"], r["body"])
        for r in client.get("/api/v1/audit", headers=OBS).json()
        if r["path"] == f"/api/v1/alarms/{alarm_id}/acknowledge"
    ]
    assert audit == [("operator", 200, ""), ("operator", 200, '{"by":"anna"}'), ("observer", 403, "")]


def test_an_acknowledgement_names_no_one_by_default_and_bad_input_is_one_sentence(client):
    alarm = client.app.state.services.alarms.raise_("monitor/wind", "caution", "Wind near the limit.", V, "monitor")
    answer = client.post(f"/api/v1/alarms/{alarm.id}/acknowledge", headers=OP)
    assert answer.status_code == 200 and answer.json()["acknowledged_by"] == "operator"
    bad = client.post("/api/v1/alarms/x/acknowledge", headers=OP)
    assert bad.status_code == 422 and bad.json() == {
        "detail": "Invalid alarm_id: input should be a valid integer, unable to parse string as an integer."
    }
    huge = client.post(f"/api/v1/alarms/{10**28}/acknowledge", headers=OP)  # schemathesis found a 500 here
    assert huge.status_code == 422 and huge.json()["detail"].startswith("Invalid alarm_id: input should be less")
    empty = client.post(f"/api/v1/alarms/{alarm.id}/acknowledge", json={"by": ""}, headers=OP)
    assert empty.status_code == 422 and empty.json()["detail"].startswith("Invalid by: ")
    assert client.get("/api/v1/alarms?limit=0", headers=OBS).status_code == 422


def test_a_mission_that_fails_is_a_warning_and_one_the_operator_aborts_is_not(client):
    services = client.app.state.services
    services.runner.planners = fake_planners(services.harbour)
    wait_for(lambda: services.runner.nav(V) is not None, what="navigation at the runner")

    def started() -> str:
        mission_id = client.post(
            "/api/v1/missions", json={"vessel": V, "kind": "crossing", "to_berth": "breakwater_quay"}, headers=OP
        ).json()["id"]
        assert client.post(f"/api/v1/missions/{mission_id}/start", headers=OP).status_code == 200
        return mission_id

    aborted = started()
    assert client.post(f"/api/v1/missions/{aborted}/abort", headers=OP).status_code == 200
    failed = started()
    services.runner.vessel_side_lost(V, "The DP node has been silent for more than 2 s.")
    (warning,) = alarms(client)
    assert (warning["key"], warning["severity"], warning["state"], warning["source"]) == (
        f"missions/{failed}",
        "warning",
        "rectified_unacknowledged",
        "missions",
    )
    assert warning["text"].startswith(f"Mission {failed} failed: ")
    assert warning["text"].endswith(": The DP node has been silent for more than 2 s.")


def test_alarms_survive_a_restart_and_a_mission_it_interrupted_is_a_warning(tmp_path):
    with embedded(tmp_path) as client:
        services = client.app.state.services
        acknowledged = services.alarms.raise_("monitor/gnss", "alarm", "GNSS has no fix.", V, "monitor")
        client.post(f"/api/v1/alarms/{acknowledged.id}/acknowledge", json={"by": "anna"}, headers=OP)
        active = services.alarms.raise_("monitor/wind", "warning", "Wind above the limit.", V, "monitor")
        services.runner.planners = fake_planners(services.harbour)
        wait_for(lambda: services.runner.nav(V) is not None, what="navigation at the runner")
        under_way = client.post(
            "/api/v1/missions", json={"vessel": V, "kind": "crossing", "to_berth": "breakwater_quay"}, headers=OP
        ).json()["id"]
        assert client.post(f"/api/v1/missions/{under_way}/start", headers=OP).status_code == 200
    with embedded(tmp_path) as client:
        live = {a["key"]: a for a in alarms(client, active=True)}
        assert set(live) == {"monitor/gnss", "monitor/wind", f"missions/{under_way}"}
        assert (live["monitor/gnss"]["state"], live["monitor/gnss"]["acknowledged_by"]) == (
            "active_acknowledged",
            "anna",
        )
        assert live["monitor/wind"]["id"] == active.id and live["monitor/wind"]["state"] == "active_unacknowledged"
        interrupted = live[f"missions/{under_way}"]
        assert interrupted["text"] == f"Mission {under_way} failed: {INTERRUPTED}"
        assert interrupted["state"] == "rectified_unacknowledged"
        with client.websocket_connect(f"/api/v1/ws/telemetry?vessel={V}&token={OBSERVER}") as ws:
            first = {next_alarm(ws)["id"] for _ in range(3)}  # the alarms not cleared, at once on connecting
        assert first == {a["id"] for a in live.values()}
        answer = client.post(f"/api/v1/alarms/{active.id}/acknowledge", headers=OP)
        assert answer.status_code == 200 and answer.json()["state"] == "active_acknowledged"


def test_whoami_names_the_tokens_role(client):
    assert client.get("/api/v1/whoami", headers=OP).json() == {"role": "operator"}
    assert client.get("/api/v1/whoami", headers=OBS).json() == {"role": "observer"}
    assert client.get("/api/v1/whoami").status_code == 401


def test_the_operator_link_is_an_alarm_once_every_operator_console_has_gone(client):
    """The link monitor counts operator consoles only (an observer's is none) on the health watch's
    wall-time looks; its dwell is shortened here from LINK_LOST_S to a fifth of a second."""
    services = client.app.state.services
    link = services.runner.monitors(V).link
    link.raise_s = 0.2
    with client.websocket_connect(f"/api/v1/ws/telemetry?vessel={V}&token={OPERATOR}") as ws:
        ws.receive_text()
        wait_for(lambda: services.broadcaster.operators(V) == 1, what="the operator console counted")
        wait_for(lambda: link.had_operator, what="a look of the health watch to count it")
        with client.websocket_connect(f"/api/v1/ws/telemetry?vessel={V}&token={OBSERVER}") as watcher:
            watcher.receive_text()
            assert services.broadcaster.operators(V) == 1
    wait_for(lambda: services.broadcaster.operators(V) == 0, what="the operator console gone")
    alarm = wait_for(lambda: next(iter(alarms(client, active=True)), None), what="the link alarm")
    print(alarms(client))
    assert (alarm["source"], alarm["severity"]) == ("monitor", "warning")
    assert alarm["text"] == "No operator console has been connected for 0.2 s."
    assert (
        alarm["raised_t"] <= services.runner.nav(V).t
    )  # bus time, as every alarm's, not the wall time it is judged on
    with client.websocket_connect(f"/api/v1/ws/telemetry?vessel={V}&token={OPERATOR}") as ws:
        rectified = next_alarm(ws, state="rectified_unacknowledged")
        assert rectified["id"] == alarm["id"]
