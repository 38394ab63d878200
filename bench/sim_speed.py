"""Simulator speed: one vessel, one hour of sim time as fast as possible (goal >= 500x real time).

    python -m bench.sim_speed

Measured twice: the plant alone (RK4 at 0.05 s), and the whole simulator node publishing nav,
actuator state, wind and clock at 10 Hz on a loopback bus.
"""

from __future__ import annotations

import time

from bus.session import Bus, BusConfig
from sim.plant import Plant, SimState, ThrusterCmd
from sim.simulator import Simulator
from sim.wind import WindSettings

SIM_SECONDS = 3600.0
ENDPOINT = "tcp/127.0.0.1:17501"


def real_time_factor(run) -> float:
    start = time.perf_counter()
    run()
    return SIM_SECONDS / (time.perf_counter() - start)


def plant_only() -> None:
    plant, state, cmd = Plant(), SimState(), ThrusterCmd(force=(250.0, 200.0), azimuth=(0.1, -0.1))
    for _ in range(round(SIM_SECONDS / 0.05)):
        state = plant.step(state, cmd, (1.0, 2.0), 0.05)


def main() -> None:
    print("Simulator speed, one vessel, 1 h of sim time (goal >= 500x)")
    print(f"  plant only (RK4, 0.05 s):           {real_time_factor(plant_only):8.0f}x real time")
    with Bus(BusConfig(listen=(ENDPOINT,))) as bus:
        simulator = Simulator(
            {"milliampere": SimState()},
            bus=bus,
            time_scale="max",
            wind=WindSettings(speed=3.0, from_angle=0.8, gust_std=1.0),
        )
        factor = real_time_factor(lambda: simulator.run_for(SIM_SECONDS))
    print(f"  simulator node, publishing on bus:  {factor:8.0f}x real time")


if __name__ == "__main__":
    main()
