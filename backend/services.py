"""What the API talks to, opened once per server: the bus, the telemetry cache, the simulator's
control channel and, in the embedded default, the simulator itself."""

from __future__ import annotations

import logging
from dataclasses import dataclass

from bus import keys
from bus.messages import GetClock, SimReply, SimRequest
from bus.session import Bus, BusConfig
from backend.core.config import Settings
from backend.telemetry import Telemetry
from sim.plant import SimState
from sim.simulator import Simulator

log = logging.getLogger(__name__)

SIM_REQUEST_TIMEOUT_S = 2.0


class SimUnavailable(RuntimeError):
    pass


@dataclass
class Services:
    settings: Settings
    bus: Bus
    telemetry: Telemetry
    simulator: Simulator | None

    @classmethod
    def open(cls, settings: Settings, bus_config: BusConfig | None = None) -> "Services":
        bus = Bus(bus_config or BusConfig.from_env())
        simulator = None
        if settings.embedded_sim:
            simulator = Simulator({v: SimState() for v in settings.vessels}, bus=bus,
                                  time_scale=settings.time_scale)
            simulator.start()
        return cls(settings, bus, Telemetry(bus, settings.vessels), simulator)

    def sim_request(self, request) -> SimReply:
        """Send one control request to the simulator, wherever it runs."""
        try:
            return self.bus.request(keys.SIM_CONTROL, SimRequest(request=request), SimReply,
                                    timeout_s=SIM_REQUEST_TIMEOUT_S)
        except TimeoutError as error:
            raise SimUnavailable(f"The simulator did not answer within {SIM_REQUEST_TIMEOUT_S:g} s; "
                                 "is it running?") from error

    def clock(self):
        return self.sim_request(GetClock()).clock

    def close(self) -> None:
        if self.simulator is not None:
            self.simulator.stop()
        self.bus.close()
