"""The latest of everything the bus says, per vessel: what the REST state endpoint and (later) the
WebSocket read. Written from the bus's threads, read from the server's; each update replaces a
whole immutable message, so readers never see half of one."""

from __future__ import annotations

from dataclasses import dataclass

from bus import keys
from bus.messages import ActuatorState, Clock, Nav, Wind
from bus.session import Bus


@dataclass
class VesselTelemetry:
    nav: Nav | None = None
    actuators: ActuatorState | None = None


class Telemetry:
    def __init__(self, bus: Bus, vessels: list[str]):
        self.vessels: dict[str, VesselTelemetry] = {v: VesselTelemetry() for v in vessels}
        self.clock: Clock | None = None
        self.wind: Wind | None = None
        bus.subscribe(f"{keys.ROOT}/*/nav", Nav, self._on_nav)
        bus.subscribe(f"{keys.ROOT}/*/actuators/state", ActuatorState, self._on_actuators)
        bus.subscribe(keys.CLOCK, Clock, lambda _key, clock: setattr(self, "clock", clock))
        bus.subscribe(keys.WIND, Wind, lambda _key, wind: setattr(self, "wind", wind))

    def _vessel(self, key: str) -> VesselTelemetry:
        return self.vessels.setdefault(keys.vessel_of(key), VesselTelemetry())

    def _on_nav(self, key: str, nav: Nav) -> None:
        self._vessel(key).nav = nav

    def _on_actuators(self, key: str, state: ActuatorState) -> None:
        self._vessel(key).actuators = state
