"""milliAmpere's two pods run by the simulator's plant under a DP-like command, in the test's process
(no bus), with a fault of sim.faults acting on what drives them from an onset: the ActuatorCmd and
ActuatorState messages a monitor hears, in the order the lockstep gives them (each instant's state,
then the command sent at it)."""

from __future__ import annotations

import math
from collections.abc import Iterator

import numpy as np

from bus.messages import ActuatorCmd, ActuatorState, ThrusterCommand, ThrusterState
from sim.faults import Fault
from sim.plant import Plant, SimState, ThrusterCmd

STEP_S, PERIOD_S = 0.05, 0.1


def commanded(t: float, rng: np.random.Generator) -> ThrusterCmd:
    """A transit's commands: forces of 60-180 N and azimuths weaving by +-30 deg at under the 35 deg/s
    servo rate, with the tick-to-tick jitter of a DP loop on noisy navigation (5 N, 0.5 deg)."""
    swing = math.radians(30.0) * math.sin(2 * math.pi * t / 12.0)
    force = 120.0 + 60.0 * math.sin(2 * math.pi * t / 20.0) + rng.normal(0.0, 5.0, 2)
    azimuth = np.array([swing, -swing]) + rng.normal(0.0, math.radians(0.5), 2)
    return ThrusterCmd(force=(float(force[0]), float(force[1])), azimuth=(float(azimuth[0]), float(azimuth[1])))


def pods(
    duration_s: float, fault: Fault | None = None, onset_s: float = math.inf, end_s: float = math.inf, seed: int = 2
) -> Iterator:
    """(t, ActuatorState at t, ActuatorCmd sent at t) every 0.1 s for duration_s, the fault acting from
    onset_s to end_s."""
    plant, rng = Plant(), np.random.default_rng(seed)
    state = SimState(eta=np.zeros(3), rpm=np.full(2, 400.0))
    for k in range(round(duration_s / PERIOD_S) + 1):
        t = k * PERIOD_S
        reported = ActuatorState(
            t=t,
            thrusters=(
                ThrusterState(force=float(state.thrust[0]), azimuth=float(state.azimuth[0]), rpm=float(state.rpm[0])),
                ThrusterState(force=float(state.thrust[1]), azimuth=float(state.azimuth[1]), rpm=float(state.rpm[1])),
            ),
        )
        cmd = commanded(t, rng)
        message = ActuatorCmd(
            t=t,
            thrusters=(
                ThrusterCommand(force=cmd.force[0], azimuth=cmd.azimuth[0]),
                ThrusterCommand(force=cmd.force[1], azimuth=cmd.azimuth[1]),
            ),
        )
        yield t, reported, message
        for _ in range(round(PERIOD_S / STEP_S)):
            acting = fault.thrusters(cmd, state) if fault is not None and onset_s - 1e-9 <= t < end_s - 1e-9 else cmd
            state = plant.step(state, acting, np.zeros(2), STEP_S)
