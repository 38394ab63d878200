"""The vessel side in the test's own process: the simulator, and a navigation observer and a DP
node per vessel, on a bus session of their own, as `make run` runs them in child processes
(backend/run.py). API tests use it
under a TestClient; tests of process failures start the real processes instead."""

from __future__ import annotations

from contextlib import contextmanager

from bus.messages import TimeScale
from bus.session import Bus
from control.node import ControlNode
from maps.loader import load_map
from navigation.node import NavigationNode
from sim.config import SensorSettings, SimConfig
from sim.lidar import LidarConfig
from sim.plant import SimState
from sim.simulator import Simulator
from tests.utils.network import peer_config


@contextmanager
def vessel_side(
    map_id: str, vessels: list[str], time_scale: TimeScale, listen: str, sensors: SensorSettings = SensorSettings()
):
    """Simulator (lidar on, vessels at the map's first berth, `sensors` as `make run`'s unless given),
    observers and DP nodes, listening on `listen`."""
    harbour = load_map(map_id)
    start = next(iter(harbour.berths.values()))
    with Bus(peer_config(listen=listen)) as bus:
        simulator = Simulator(
            {v: SimState(eta=start.eta) for v in vessels},
            bus=bus,
            config=SimConfig(lidar=LidarConfig(), sensors=sensors),
            time_scale=time_scale,
            obstacles=harbour.land_edges,
            origin=harbour.origin,
        )
        observers = [NavigationNode(bus, v) for v in vessels]
        nodes = [ControlNode(bus, v) for v in vessels]
        simulator.start()
        try:
            yield simulator
        finally:
            for node in nodes:
                node.close()
            simulator.stop()
            for observer in observers:
                observer.close()
