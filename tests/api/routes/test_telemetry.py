from __future__ import annotations

import asyncio
import itertools
import json
import time
from dataclasses import replace
from datetime import UTC, datetime, timedelta

import pytest
from starlette.websockets import WebSocketDisconnect

from backend.api.messages import TELEMETRY_MESSAGE
from backend.broadcast import CLIENT_QUEUE, DROP_LIMIT, Broadcaster
from bus import keys
from bus.messages import Event
from missions.planning import default_planners
from tests.api.conftest import OBSERVER, embedded
from tests.utils.planners import FakeTransit, fake_planners
from tests.utils.waiting import wait_for


@pytest.fixture
def real_time_client(tmp_path):
    with embedded(tmp_path, time_scale=1.0) as client:
        yield client


def test_state_streams_at_10_hz_at_time_scale_1(real_time_client):
    with real_time_client.websocket_connect(f"/api/v1/ws/telemetry?vessel=milliampere&token={OBSERVER}") as ws:
        first = json.loads(ws.receive_text())
        start, states = time.monotonic(), []
        while time.monotonic() - start < 2.0:
            message = json.loads(ws.receive_text())
            if message["type"] == "state":
                states.append(message)
        rate = len(states) / (time.monotonic() - start)
    assert first["type"] == "state" and set(first) >= {"t", "pose", "velocity", "thrusters", "mode", "wind"}
    assert rate >= 9.0
    assert all(b["t"] > a["t"] for a, b in itertools.pairwise(states))


def test_events_reach_the_stream(client, operator):
    with client.websocket_connect(f"/api/v1/ws/telemetry?vessel=milliampere&token={OBSERVER}") as ws:
        client.app.state.services.bus.publish(
            keys.event("milliampere"), Event(t=1.0, level="warning", source="test", message="Something to see.")
        )
        for _ in range(200):  # the DP node has events of its own: wait for this one
            message = json.loads(ws.receive_text())
            if message["type"] == "event" and message["source"] == "test":
                break
    heard = datetime.fromisoformat(message.pop("at"))
    assert heard.utcoffset() == timedelta(0) and abs(datetime.now(UTC) - heard) < timedelta(seconds=10)
    assert message == {
        "type": "event",
        "t": 1.0,
        "level": "warning",
        "source": "test",
        "message": "Something to see.",
        "boot": None,  # an event published plainly, not through bus.events.EventLog
        "seq": None,
    }


@pytest.mark.parametrize(
    "query, code, detail",
    [
        ("vessel=milliampere&token=guess", 4401, "A valid token is needed: add ?token=<token>."),
        ("vessel=milliampere", 4401, "A valid token is needed: add ?token=<token>."),
        (
            f"vessel=titanic&token={OBSERVER}",
            4404,
            "Unknown vessel 'titanic'; GET /api/v1/vessels lists the known ones.",
        ),
    ],
)
def test_refused_connections_say_why(client, query, code, detail):
    with client.websocket_connect(f"/api/v1/ws/telemetry?{query}") as ws:
        assert json.loads(ws.receive_text()) == {"type": "error", "t": None, "detail": detail}
        with pytest.raises(WebSocketDisconnect) as closed:
            ws.receive_text()
    assert closed.value.code == code


def test_a_slow_client_is_decimated_not_waited_for():
    async def scenario():
        broadcaster = Broadcaster(asyncio.get_running_loop())
        slow = broadcaster.connect("v")
        for k in range(CLIENT_QUEUE * 3):
            broadcaster.publish("v", str(k))
        await asyncio.sleep(0)
        assert len(slow.queue) == CLIENT_QUEUE and await slow.next() == str(CLIENT_QUEUE * 2)  # newest kept
        for k in range(DROP_LIMIT + CLIENT_QUEUE + 1):
            broadcaster.publish("v", str(k))
        await asyncio.sleep(0)
        assert await slow.next() is None  # dropped for never reading

    asyncio.run(scenario())


def test_lidar_reaches_the_stream_decimated(client):
    with client.websocket_connect(f"/api/v1/ws/telemetry?vessel=milliampere&token={OBSERVER}") as ws:
        kinds = []
        while kinds.count("lidar") < 2:
            message = json.loads(ws.receive_text())
            kinds.append(message["type"])
    assert len(message["points"]) > 50 and len(message["points"][0]) == 2  # the quay beside the berth
    between = kinds[kinds.index("lidar") + 1 : -1]
    assert between.count("state") >= 4  # about one scan in five reaches the browser


def test_missions_and_their_plans_reach_the_stream(client, operator):
    services = client.app.state.services
    services.runner.planners = fake_planners(services.harbour)
    wait_for(lambda: services.runner.nav("milliampere") is not None, what="navigation at the runner")
    with client.websocket_connect(f"/api/v1/ws/telemetry?vessel=milliampere&token={OBSERVER}") as ws:
        created = client.post(
            "/api/v1/missions",
            json={"vessel": "milliampere", "kind": "crossing", "to_berth": "breakwater_quay"},
            headers=operator,
        ).json()
        client.post(f"/api/v1/missions/{created['id']}/start", headers=operator)
        seen: dict[str, dict] = {}
        for _ in range(600):
            message = json.loads(ws.receive_text())
            seen.setdefault(message["type"], message)
            if {"mission", "plan"} <= set(seen):
                break
    assert seen["mission"]["id"] == created["id"] and seen["mission"]["state"] in ("Undock", "Ready")
    assert len(seen["plan"]["points"]) > 2 and seen["plan"]["status"]


def test_situations_reach_the_stream_while_a_transit_meets_traffic(client, operator):
    """A waypoint transit along Brattøra's reach with a vessel coming the other way: the collision
    avoidance classifies it (its AIS track, named by its MMSI), the runner publishes it on
    ferry/{vessel}/situations, and the stream forwards it as type 'situations'."""
    services = client.app.state.services
    services.runner.planners = fake_planners(services.harbour)
    start = {"north": 74.5, "east": -94.0, "heading_deg": -124.3}
    reset = client.post("/api/v1/sim/reset", json={"vessel": "milliampere", "pose": start}, headers=operator)
    assert reset.status_code == 200
    boat = {
        "id": "ho",
        "pose": {"north": -60.0, "east": -292.0, "heading_deg": 55.7},
        "speed": 1.5,
        "course_deg": 55.7,
        "length_m": 10.0,
        "mmsi": 257_000_001,
    }
    assert client.post("/api/v1/sim/traffic", json=boat, headers=operator).status_code == 201
    with client.websocket_connect(f"/api/v1/ws/telemetry?vessel=milliampere&token={OBSERVER}") as ws:
        created = client.post(
            "/api/v1/missions",
            json={
                "vessel": "milliampere",
                "kind": "waypoints",
                "waypoints": [{"north": -128.4, "east": -391.4, "heading_deg": -124.3}],
            },
            headers=operator,
        ).json()
        assert client.post(f"/api/v1/missions/{created['id']}/start", headers=operator).status_code == 200
        for _ in range(3000):
            message = json.loads(ws.receive_text())
            if message["type"] == "situations" and message["targets"]:
                break
    assert message["type"] == "situations" and message["t"] > 0.0
    target = message["targets"][0]
    assert target["id"] == "257000001" and target["situation"] in ("safe", "head_on")
    assert target["distance"] > 0.0 and set(target) == {"id", "situation", "t_cpa", "d_cpa", "t_crit", "distance"}


def test_the_docking_convex_set_reaches_the_stream_and_is_withdrawn(client, operator):
    """Undocking with Paper G's MPC: the set of each replan goes out as `convex_set`, a client that
    connects meanwhile gets it at once, and once the mission is aborted a set without rows says so."""
    services = client.app.state.services
    services.runner.planners = replace(default_planners(services.harbour), transit=FakeTransit(services.harbour))
    with client.websocket_connect(f"/api/v1/ws/telemetry?vessel=milliampere&token={OBSERVER}") as ws:
        created = client.post(
            "/api/v1/missions",
            json={"vessel": "milliampere", "kind": "crossing", "to_berth": "breakwater_quay"},
            headers=operator,
        ).json()
        assert client.post(f"/api/v1/missions/{created['id']}/start", headers=operator).status_code == 200
        convex = _next_of(ws, "convex_set")
        assert 1 <= len(convex["A"]) == len(convex["b"]) == len(convex["contacts"]) <= 8
        nav = services.runner.nav("milliampere")
        assert all(a_n * nav.north + a_e * nav.east < b for (a_n, a_e), b in zip(convex["A"], convex["b"], strict=True))
        with client.websocket_connect(f"/api/v1/ws/telemetry?vessel=milliampere&token={OBSERVER}") as late:
            kinds = [json.loads(late.receive_text())["type"] for _ in range(3)]
        assert "convex_set" in kinds
        assert client.post(f"/api/v1/missions/{created['id']}/abort", headers=operator).status_code == 200
        withdrawn = _next_of(ws, "convex_set")
    assert withdrawn["A"] == withdrawn["b"] == withdrawn["contacts"] == []


def test_a_ping_is_answered_by_a_pong_in_the_stream(client):
    """A pong echoes its ping's client_t and fits the schema; what is not a ping is ignored."""
    with client.websocket_connect(f"/api/v1/ws/telemetry?vessel=milliampere&token={OBSERVER}") as ws:
        ws.send_text("not json")
        ws.send_bytes(b"\x00")
        ws.send_text(json.dumps({"type": "ping", "client_t": "soon"}))
        ws.send_text(json.dumps({"type": "ping", "client_t": 1234.5}))
        pong = _next_of(ws, "pong")
        assert TELEMETRY_MESSAGE.validate_python(pong).type == "pong"
        assert pong["client_t"] == 1234.5 and pong["t"] > 0
        ws.send_text(json.dumps({"type": "ping", "client_t": 2}))
        assert _next_of(ws, "pong")["client_t"] == 2


def _next_of(ws, kind: str, limit: int = 3000) -> dict:
    for _ in range(limit):
        message = json.loads(ws.receive_text())
        if message["type"] == kind:
            return message
    raise AssertionError(f"No {kind!r} message in {limit} messages.")


def test_every_message_is_a_telemetry_message_of_the_openapi_document(client, operator):
    """What the stream sends fits the schema the console's types are generated from."""
    kinds = set()
    with client.websocket_connect(f"/api/v1/ws/telemetry?vessel=milliampere&token={OBSERVER}") as ws:
        client.app.state.services.bus.publish(
            keys.event("milliampere"), Event(t=1.0, level="info", source="test", message="Seen.")
        )
        for _ in range(2000):  # health comes once a wall second, among ~100 states
            text = ws.receive_text()
            kinds.add(TELEMETRY_MESSAGE.validate_json(text).type)
            if {"state", "event", "lidar", "health"} <= kinds:
                break
    assert {"state", "event", "lidar", "health"} <= kinds
    with client.websocket_connect("/api/v1/ws/telemetry?vessel=milliampere") as ws:
        assert TELEMETRY_MESSAGE.validate_json(ws.receive_text()).type == "error"
