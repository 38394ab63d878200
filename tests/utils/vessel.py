"""Factories for vessel-model tests: analytic steady states and the thruster command for a tau."""

from __future__ import annotations

import numpy as np

from sim.plant import ThrusterCmd
from vessel.kinetics import coriolis, damping
from vessel.params import PARAMS
from vessel.wind import wind_load


def positive_root(cubic: list[float]) -> float:
    """The one positive real root of a polynomial (highest power first)."""
    roots = [z.real for z in np.roots(cubic) if abs(z.imag) < 1e-9 and z.real > 0]
    assert len(roots) == 1, roots
    return roots[0]


def steady_tau(nu: np.ndarray) -> np.ndarray:
    """The tau that holds nu constant in still air: C(nu) nu + D(nu) nu - tau_wind (thesis eq. 2.3
    with nu_dot = 0; moving through still air is a relative wind too)."""
    return coriolis(nu) @ nu + damping(nu) @ nu - wind_load(nu, 0.0, np.zeros(2))


def cmd_for_tau(tau: np.ndarray) -> ThrusterCmd:
    """Forces and azimuths of the two centre-line thrusters that give tau exactly: the sway forces
    follow from Y and N, the surge force is split evenly."""
    x1, x2 = PARAMS.geometry.thruster_x
    X, Y, N = tau
    fy1 = (N - x2 * Y) / (x1 - x2)
    fy = np.array([fy1, Y - fy1])
    fx = np.array([X / 2, X / 2])
    return ThrusterCmd(force=tuple(np.hypot(fx, fy)), azimuth=tuple(np.arctan2(fy, fx)))
