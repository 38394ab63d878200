"""The telemetry WebSocket's messages (CONTRACT.md "WebSocket"): JSON `{"type", "t", ...}`, one model
per type, their union discriminated on `type`. The bodies are the REST schemas where one exists. The
OpenAPI document carries the union as the component `TelemetryMessage` (backend/api/openapi.py), so
the console's types of it are generated as the REST client's are; what a client may send (a `ping`)
is `TelemetryClientMessage`."""

from __future__ import annotations

from typing import Annotated, Literal

from pydantic import AwareDatetime, Field, TypeAdapter

from backend.api.schemas import (
    AlarmPublic,
    ConvexSetPublic,
    MissionPublic,
    Number,
    Schema,
    TargetPublic,
    TrackPublic,
    TrajectoryPublic,
    VesselHealth,
    VesselState,
)
from bus.messages import Event, Situations

SentT = Annotated[float, Field(description="bus time it was sent at, s")]


class StateMessage(VesselState):
    """At the navigation rate (10 Hz); the first at once on connecting."""

    type: Literal["state"]


class PlanMessage(TrajectoryPublic):
    """The plan the mission uses, when new; the latest at once on connecting."""

    type: Literal["plan"]
    t: SentT


class MissionMessage(MissionPublic):
    """The mission's document, on each transition and once a second while it runs."""

    type: Literal["mission"]
    t: SentT


class LidarMessage(Schema):
    """Every fifth scan (backend.telemetry.LIDAR_EVERY)."""

    type: Literal["lidar"]
    t: SentT
    points: list[tuple[float, float]] = Field(description="[north, east] m: the scan's hits")


class ObstaclesMessage(Schema):
    """The lidar points the vessel's perception keeps as obstacles the map lacks, what its docking
    planner is handed (missions.perception), twice a second (missions.config.PERCEIVED_PERIOD_S)."""

    type: Literal["obstacles"]
    t: SentT
    points: list[tuple[float, float]] = Field(description="[north, east] m: persistent, off the own hull and the coast")


class TrafficMessage(Schema):
    """The target vessels, as GET /sim/traffic gives them."""

    type: Literal["traffic"]
    t: SentT
    targets: list[TargetPublic]


class TracksMessage(Schema):
    """The other vessels as the ferry tracks them from AIS (GET /traffic/tracks), at each tick they change."""

    type: Literal["tracks"]
    t: SentT
    tracks: list[TrackPublic]


class ConvexSetMessage(ConvexSetPublic):
    """The set the docking plan in use keeps to, when new; no rows once none is."""

    type: Literal["convex_set"]
    t: SentT


class EventMessage(Event):
    """Something a component said, as it is heard; GET /events gives the stored ones."""

    type: Literal["event"]
    at: AwareDatetime = Field(description="wall-clock time the backend heard it, UTC")


class SituationsMessage(Situations):
    """Each target's COLREGs situation while a transit's collision avoidance classifies traffic."""

    type: Literal["situations"]


class HealthMessage(VesselHealth):
    """The vessel side's health, once a second (HEALTH_PUBLISH_S) and at once on a change."""

    type: Literal["health"]
    t: SentT


class AlarmMessage(AlarmPublic):
    """An alarm, at each change of its state (GET /alarms gives them all); those not cleared at once on connecting."""

    type: Literal["alarm"]
    t: SentT


class PingMessage(Schema):
    """From the client: asks for a `pong`, which comes behind the messages already queued for it, so
    the round trip is how late the client's picture is, both ways."""

    type: Literal["ping"]
    client_t: Number = Field(description="the client's own clock when it sent this, echoed unchanged (the console: ms)")


class PongMessage(Schema):
    """The answer to a `ping`, in the order of the stream."""

    type: Literal["pong"]
    t: SentT
    client_t: float = Field(description="the ping's client_t")


class ErrorMessage(Schema):
    """The refusal of a connection, just before the server closes it (4401, 4404)."""

    type: Literal["error"]
    t: None = None
    detail: str = Field(description="one sentence saying what is wrong and how to fix it")


TelemetryMessage = Annotated[
    StateMessage
    | PlanMessage
    | MissionMessage
    | LidarMessage
    | ObstaclesMessage
    | TrafficMessage
    | TracksMessage
    | ConvexSetMessage
    | EventMessage
    | SituationsMessage
    | HealthMessage
    | AlarmMessage
    | PongMessage
    | ErrorMessage,
    Field(discriminator="type"),
]
TELEMETRY_MESSAGE = TypeAdapter(TelemetryMessage)

ClientMessage = PingMessage
"""What a client may send on the stream (the OpenAPI component `TelemetryClientMessage`)."""
