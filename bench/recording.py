"""The mission recorder's CPU per message: a minute of one vessel's bus traffic, as a crossing sends
it (10 Hz navigation, actuators, clock, reference, command and lidar scans at Brattøra; heartbeats,
wind, events and mission states at their rates), fed to `backend.recording.Recorder` on this thread.

    python -m bench.recording

The figure that matters is CPU per simulated second at time scale 1: the share of a core the
recorder takes from the backend process while a mission runs.
"""

from __future__ import annotations

import math
import os
import tempfile
import time
from pathlib import Path

import numpy as np

from backend.recording import Recorder
from bench._harbour import harbour
from bus import keys
from bus.messages import (
    ActuatorCmd,
    ActuatorState,
    Clock,
    Event,
    Heartbeat,
    LidarScan,
    Message,
    MissionState,
    Nav,
    Reference,
    ThrusterCommand,
    ThrusterState,
    Wind,
)
from sim.lidar import Lidar

V = "milliampere"
SIM_SECONDS, STEP_S, REPEATS = 60.0, 0.1, 5
START, SPEED = np.array([80.0, -10.0]), np.array([-1.0, -1.0])  # off the first berth, 1.4 m/s south-west


class _NoBus:
    """The recorder hears nothing by itself here: the benchmark hands it each sample."""

    def subscribe_raw(self, _key: str, _callback) -> None:
        pass


def traffic() -> list[tuple[str, bytes]]:
    """The (key, payload) samples of SIM_SECONDS of a crossing, in the order they are sent."""
    lidar, world, rng = Lidar(), harbour().land_edges, np.random.default_rng(0)
    samples: list[tuple[str, Message]] = []
    for step in range(round(SIM_SECONDS / STEP_S)):
        t = step * STEP_S
        north, east = START + SPEED * t
        psi = math.atan2(SPEED[1], SPEED[0])
        thruster, command = (
            ThrusterState(force=120.0, azimuth=0.1, rpm=800.0),
            ThrusterCommand(force=120.0, azimuth=0.1),
        )
        samples += [
            (keys.nav(V), Nav(t=t, north=north, east=east, psi=psi, u=1.4, v=0.0, r=0.0)),
            (keys.actuators_state(V), ActuatorState(t=t, thrusters=(thruster, thruster))),
            (keys.CLOCK, Clock(t=t, time_scale=1.0, running=True)),
            (keys.reference(V), Reference(t=t + STEP_S, north=north, east=east, psi=psi, u=1.4)),
            (keys.actuators_cmd(V), ActuatorCmd(t=t, thrusters=(command, command))),
        ]
        scan = lidar.scan(np.array([north, east, psi]), world, rng)
        points = tuple(map(tuple, np.round(scan.points_ned, 3)))
        samples.append((keys.lidar(V), LidarScan(t=t, north=north, east=east, psi=psi, points=points)))
        if step % 2 == 0:  # every 0.2 s of wall time at scale 1
            for component in ("simulator", "control", "runner"):
                beat = Heartbeat(component=component, boot="b", seq=step, t=t)
                samples.append((keys.heartbeat(V, component), beat))
        if step % 10 == 0:
            samples.append((keys.WIND, Wind(t=t, speed=5.0, from_angle=math.pi)))
        if step % 50 == 0:
            samples.append((keys.event(V), Event(t=t, level="info", source="bench", message="Something happened.")))
            state = MissionState(t=t, id="m1", kind="crossing", state="Transit1", active_states=("Transit1",))
            samples.append((keys.mission(V), state))
    return [(key, message.model_dump_json().encode()) for key, message in samples]


def record(samples: list[tuple[str, bytes]], path: Path) -> tuple[float, int]:
    """CPU seconds of recording the samples to a new file, and the messages written."""
    recorder = Recorder(_NoBus(), harbour())  # pyright: ignore[reportArgumentType]  # only subscribe_raw is used
    recorder.start(path)
    cpu = time.thread_time()
    for key, payload in samples:
        recorder._on_sample(key, payload)
    recorder.stop()
    return time.thread_time() - cpu, recorder.messages + recorder.foxglove_messages


def measure(name: str, samples: list[tuple[str, bytes]]) -> None:
    with tempfile.TemporaryDirectory() as folder:
        path = Path(folder) / "bench.mcap"
        runs = [record(samples, path) for _ in range(REPEATS)]
        cpu, written = float(np.median([c for c, _w in runs])), runs[0][1]
        size = path.stat().st_size
    payload_bytes = sum(len(p) for _k, p in samples)
    print(
        f"  {name}: {len(samples)} messages in ({payload_bytes / 1e6:.2f} MB), {written} written (with Foxglove's),"
        f" file {size / 1e6:.2f} MB; CPU (median of {REPEATS}) {cpu * 1e6 / len(samples):.1f} us per message in,"
        f" {cpu * 1e3 / SIM_SECONDS:.2f} ms per simulated second"
    )


def main() -> None:
    samples = traffic()
    print(f"Recorder, {SIM_SECONDS:g} s of one vessel's traffic (load average {os.getloadavg()[0]:.1f})")
    measure("all", samples)
    measure("without lidar", [(key, payload) for key, payload in samples if key != keys.lidar(V)])


if __name__ == "__main__":
    main()
