"""A vessel in the simulator under the mission runner, in-process at time scale 'max' (lockstep):
simulator, navigation observer, DP node and runner on one loopback bus, with what they say
recorded, and the vessel's true state beside the navigation estimate."""

from __future__ import annotations

import math
import threading
from collections import defaultdict

import numpy as np
from shapely.geometry import Polygon

from bus import keys
from bus.messages import ActuatorCmd, ClockAck, Event, Nav, Reference, VesselMode
from bus.session import Bus
from control.node import ControlNode
from maps.harbour import HarbourMap
from missions.planning import Planners
from missions.runner import MissionRunner
from navigation.node import NavigationNode
from sim.config import SensorSettings, SimConfig
from sim.lidar import LidarConfig
from sim.plant import SimState
from sim.simulator import Simulator
from sim.wind import WindSettings
from tests.utils.waiting import wait_for
from vessel.footprint import footprint_ned

V = "milliampere"


class Harness:
    def __init__(
        self,
        bus: Bus,
        harbour: HarbourMap,
        planners: Planners,
        start,
        wind: WindSettings = WindSettings(),
        sensors: SensorSettings = SensorSettings(),
        lidar: LidarConfig | None = None,
    ):
        """`sensors`: realistic as `make run`'s unless a test that needs ideal data says so. `lidar`:
        scan the map's coast (and unmapped obstacles, once added) at 10 Hz; none by default."""
        self.bus, self.harbour = bus, harbour
        self.sim = Simulator(
            {V: SimState(eta=np.asarray(start, dtype=float))},
            bus=bus,
            config=SimConfig(sensors=sensors, lidar=lidar),
            time_scale="max",
            wind=wind,
            obstacles=harbour.land_edges,
            origin=harbour.origin,
        )
        self.observer = NavigationNode(bus, V)
        self.node = ControlNode(bus, V)
        self.runner = MissionRunner(bus, harbour, planners, [V])
        self.navs: list[Nav] = []
        self.truth: list[Nav] = []
        """The true state at every output instant, as the simulator knows it and no sensor gives it."""
        self.traffic: list[tuple[float, list[tuple[float, float]]]] = []
        """The other vessels' true positions (north, east) at every output instant."""
        self.commands: list[ActuatorCmd] = []
        self.references: list[Reference] = []
        self.events: list[Event] = []
        bus.subscribe(keys.nav(V), Nav, lambda _k, m: self.navs.append(m))
        bus.subscribe(keys.actuators_cmd(V), ActuatorCmd, lambda _k, m: self.commands.append(m))
        bus.subscribe(keys.reference(V), Reference, lambda _k, m: self.references.append(m))
        bus.subscribe(keys.event(V), Event, lambda _k, m: self.events.append(m))
        acks = defaultdict(threading.Event)
        bus.subscribe(keys.CLOCK_ACK, ClockAck, lambda _k, ack: acks[ack.participant].set())
        # Idle from the first tick, as the runner's first tick will say: the node would otherwise
        # hold in 'auto' until that message came, on a bus thread of its own, and begin its hold
        # again then, at one tick or the next, so that no two runs were alike.
        bus.publish(keys.mode(V), VesselMode(t=0.0, mode="idle", reason="The harness starts idle."))
        wait_for(lambda: self.node.vessel_mode == "idle", what="the node to hear the vessel idle")
        self.truth.append(self.sim.truth(V))
        self.sim.step()  # the first tick: the node acts and joins the lockstep, the runner hears nav
        wait_for(
            lambda: (
                acks[self.node.lockstep.name].is_set()
                and self.sim.vessels[V].received is not None  # from then on the clock waits for each command
                and self.runner.current(V) is None
                and self.runner.nav(V) is not None
            ),
            what="the node's first ack and command, and the runner's nav",
        )

    def run_until(self, condition, limit_s: float, chunk_s: float = 2.0) -> bool:
        """Advance sim time in chunks until condition() holds (True) or limit_s has passed (False)."""
        t_end = self.sim.t + limit_s
        while self.sim.t < t_end:
            if condition():
                return True
            self.run_for(chunk_s)
        return bool(condition())

    def run_for(self, duration_s: float) -> None:
        for _ in range(round(duration_s / self.sim.config.step_s)):
            if self.sim.output_due:
                self.truth.append(self.sim.truth(V))
                self.traffic.append((self.sim.t, [(x.north, x.east) for x in self.sim.traffic.values()]))
            self.sim.step()

    def messages(self, level: str | None = None, source: str = "missions") -> list[str]:
        return [e.message for e in self.events if e.source == source and (level is None or e.level == level)]

    def said(self, level: str, matches) -> bool:
        """Whether the runner has said something that `matches` (a sentence, or a predicate) at this
        level; waits for the bus to deliver it (the sim does not wait for event subscribers)."""
        test = matches if callable(matches) else matches.__eq__
        return bool(wait_for(lambda: any(test(m) for m in self.messages(level)), what=f"a {level} event"))

    def min_clearance_m(self, since_t: float = 0.0, until_t: float = math.inf) -> float:
        """Hull to land over the true state at every output instant from since_t to until_t."""
        return min(
            self.harbour.land.distance(Polygon(footprint_ned(n.north, n.east, n.psi)))
            for n in self.truth
            if since_t <= n.t <= until_t
        )

    def close(self) -> None:
        self.runner.close()
        self.node.close()
        self.observer.close()
