"""WebSocket telemetry (CONTRACT.md): `/api/v1/ws/telemetry?vessel={id}&token={token}` streams JSON
messages `{"type", "t", ...}`: `state` at the navigation rate (10 Hz), `event` as they happen, and
`plan`, `mission`, `lidar`, `traffic`, `convex_set` (the set the docking plan in use keeps to; no
rows once none is), `situations` (each target's COLREGs situation while a transit's collision
avoidance classifies traffic: `bus.messages.Situations`) and `alarm` (at each change of an alarm's
state). A client that connects gets the latest state, plan and convex set, and the alarms not yet
cleared, at once. Each message is one of backend.api.messages' models, whose union
is the OpenAPI component `TelemetryMessage`. The client may send a `ping` (`TelemetryClientMessage`):
its `pong` is queued behind what the client has not yet read, so the round trip it measures is how
late its picture is; anything else it sends is ignored. A browser cannot set headers on a WebSocket, so the
token travels in the query (the URL is bounded: backend/http_protocol.py)."""

from __future__ import annotations

import asyncio
import json

from fastapi import APIRouter, WebSocket, WebSocketDisconnect
from pydantic import TypeAdapter, ValidationError

from backend.api.deps import Role, role_of, unknown_vessel
from backend.api.messages import ClientMessage
from backend.broadcast import Client
from backend.services import Services

router = APIRouter(prefix="/ws", tags=["telemetry"])

CLOSE_UNAUTHORIZED, CLOSE_NOT_FOUND = 4401, 4404
PING = TypeAdapter(ClientMessage)


async def _refuse(websocket: WebSocket, code: int, detail: str) -> None:
    await websocket.send_text(json.dumps({"type": "error", "t": None, "detail": detail}))
    await websocket.close(code=code, reason=detail)


@router.websocket("/telemetry")
async def telemetry(websocket: WebSocket, vessel: str = "", token: str = "") -> None:
    services: Services = websocket.app.state.services
    await websocket.accept()
    role = role_of(token, services) if token else None
    if role is None:
        return await _refuse(websocket, CLOSE_UNAUTHORIZED, "A valid token is needed: add ?token=<token>.")
    if vessel not in services.telemetry.vessels:
        return await _refuse(websocket, CLOSE_NOT_FOUND, unknown_vessel(vessel))
    client = services.broadcaster.connect(vessel, operator=role is Role.operator)
    answering: asyncio.Task[None] | None = None
    try:
        state = services.states.get(vessel)
        if state is not None:  # a first picture at once, not at the next tick
            await websocket.send_text(json.dumps({"type": "state", **state.model_dump()}))
        for text in list(services.retained.get(vessel, {}).values()):  # and the plan and set in use
            await websocket.send_text(text)
        for alarm in services.alarms.live(vessel):  # and the alarms the operator still has to see
            await websocket.send_text(services.alarm_message(alarm))
        # The client's pings are read beside the stream; whichever ends first (a drop, a close) ends both.
        answering = asyncio.create_task(_answer_pings(websocket, services, client))
        while not answering.done() and (text := await client.next()) is not None:
            await websocket.send_text(text)
        if not answering.done():
            await websocket.close(code=1008, reason="This client read too slowly and was dropped.")
    except WebSocketDisconnect:
        pass
    finally:
        services.broadcaster.disconnect(client)
        if answering is not None:
            answering.cancel()


async def _answer_pings(websocket: WebSocket, services: Services, client: Client) -> None:
    """Queue a pong for each ping until the client goes; then wake the sender, which stops."""
    try:
        while (message := await websocket.receive())["type"] != "websocket.disconnect":
            try:
                ping = PING.validate_json(message.get("text") or "")  # a binary frame is not a ping either
            except ValidationError:
                continue
            client.offer(services.pong_message(client.vessel, ping.client_t))
    finally:
        client.close()
