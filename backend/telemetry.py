"""The latest of everything the bus says, per vessel: what the REST state endpoint and the
WebSocket stream read. Written from the bus's threads, read from the server's; each update
replaces a whole immutable message, so readers never see half of one. Listeners hear every
update, on the bus's thread, and must return quickly."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

from pydantic import BaseModel

from bus import keys
from bus.messages import ActuatorState, Event, LidarScan, Nav, PerceivedPoints, Situations, Tracks, Traffic, Wind
from bus.session import Bus

LIDAR_EVERY = 5
"""Choice: listeners hear every fifth scan (2 Hz): enough to watch, a fifth of the load on browsers."""

Listener = Callable[[str | None, str, BaseModel], None]
"""listener(vessel, kind, message): kind 'nav', 'event', 'lidar', 'obstacles' (the lidar points the
perception keeps), 'situations' or 'tracks' of one vessel, or 'traffic' (vessel None: the simulator's ground
truth)."""


@dataclass
class VesselTelemetry:
    nav: Nav | None = None
    actuators: ActuatorState | None = None


class Telemetry:
    def __init__(self, bus: Bus, vessels: list[str]):
        self.vessels: dict[str, VesselTelemetry] = {v: VesselTelemetry() for v in vessels}
        self.wind: Wind | None = None
        self._scans: dict[str, int] = {}
        self.listeners: list[Listener] = []
        bus.subscribe_latest(f"{keys.ROOT}/*/nav", Nav, self._on_nav)
        bus.subscribe_latest(f"{keys.ROOT}/*/actuators/state", ActuatorState, self._on_actuators)
        bus.subscribe(f"{keys.ROOT}/*/event", Event, self._on_event)
        bus.subscribe_latest(f"{keys.ROOT}/*/lidar", LidarScan, self._on_lidar)
        bus.subscribe(f"{keys.ROOT}/*/situations", Situations, lambda key, m: self._notify(key, "situations", m))
        bus.subscribe(
            f"{keys.ROOT}/*/lidar/obstacles", PerceivedPoints, lambda key, m: self._notify(key, "obstacles", m)
        )
        bus.subscribe(f"{keys.ROOT}/*/tracks", Tracks, lambda key, m: self._notify(key, "tracks", m))
        bus.subscribe(keys.WIND, Wind, lambda _key, wind: setattr(self, "wind", wind))
        bus.subscribe(keys.TRAFFIC, Traffic, self._on_traffic)

    def _vessel(self, key: str) -> VesselTelemetry:
        return self.vessels.setdefault(keys.vessel_of(key), VesselTelemetry())

    def _notify(self, key: str, kind: str, message: BaseModel) -> None:
        vessel = None if key.startswith(f"{keys.ROOT}/world/") else keys.vessel_of(key)
        for listener in self.listeners:
            listener(vessel, kind, message)

    def _on_nav(self, key: str, nav: Nav) -> None:
        self._vessel(key).nav = nav
        self._notify(key, "nav", nav)

    def _on_actuators(self, key: str, state: ActuatorState) -> None:
        self._vessel(key).actuators = state

    def _on_event(self, key: str, event: Event) -> None:
        self._notify(key, "event", event)

    def _on_traffic(self, key: str, traffic: Traffic) -> None:
        self._notify(key, "traffic", traffic)

    def _on_lidar(self, key: str, scan: LidarScan) -> None:
        vessel = keys.vessel_of(key)
        count = self._scans[vessel] = self._scans.get(vessel, -1) + 1
        if count % LIDAR_EVERY == 0:
            self._notify(key, "lidar", scan)
