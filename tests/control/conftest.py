"""Closed loop for the control tests: DP controller and allocation at 10 Hz on the simulator plant
at 20 Hz, in fast sim time (no bus)."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
import pytest

from control.allocation import allocate
from control.config import LOOP_PERIOD_S
from control.dp import DPController
from sim.plant import Plant, SimState, ThrusterCmd
from vessel.setpoint import Setpoint

PLANT_STEP_S = 0.05


@dataclass(frozen=True)
class Run:
    t: np.ndarray
    eta: np.ndarray
    """Measured pose at each control step, rows [north, east, psi]."""
    eta_d: np.ndarray
    force: np.ndarray
    azimuth: np.ndarray


def run_closed_loop(
    setpoint_at: Callable[[float], Setpoint],
    duration_s: float,
    wind_ne=(0.0, 0.0),
    eta0=(0.0, 0.0, 0.0),
    wind_measured: bool = False,
) -> Run:
    """`wind_measured`: the controller is given the wind for its feed-forward, as the node's anemometer."""
    plant, controller = Plant(), DPController()
    state = SimState(eta=np.asarray(eta0, dtype=float))
    allocation = None
    rows = []
    substeps = round(LOOP_PERIOD_S / PLANT_STEP_S)
    for k in range(round(duration_s / LOOP_PERIOD_S)):
        t = k * LOOP_PERIOD_S
        setpoint = setpoint_at(t)
        tau = controller.calc_tau_from_tracking_error(
            state.eta, state.nu, setpoint, wind_ne=wind_ne if wind_measured else None
        )
        allocation = allocate(tau, allocation)
        rows.append((t, *state.eta, *setpoint.eta, *allocation.force, *allocation.azimuth))
        cmd = ThrusterCmd(force=tuple(allocation.force), azimuth=tuple(allocation.azimuth))
        for _ in range(substeps):
            state = plant.step(state, cmd, wind_ne, PLANT_STEP_S)
    a = np.array(rows)
    return Run(t=a[:, 0], eta=a[:, 1:4], eta_d=a[:, 4:7], force=a[:, 7:9], azimuth=a[:, 9:11])


@pytest.fixture
def closed_loop():
    return run_closed_loop
