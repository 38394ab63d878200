"""The stage-1 guess made to start and stop at rest (Paper F leaves open how the guess, cruising at U_nom,
meets the OCP's zero end velocities, §IV-B).

    ramped(t, x, tau, moving) -> (t, x, tau)

The motion between the turns at rest, `moving` = (t_a, t_b), is retimed along its own path: the speed
ramps linearly from rest over RAMP_S, cruises, and ramps down to rest, in the same time, so the guess
keeps its route and duration and has the OCP's boundary values; r follows the path's curvature, and
the surge force is the one that holds and accelerates that speed.
"""

from __future__ import annotations

import numpy as np

from planners.transit.config import RAMP_S
from vessel.kinetics import damping
from vessel.params import PARAMS



def ramped(t: np.ndarray, x: np.ndarray, tau: np.ndarray, moving: tuple[float, float]):
    t_a, t_b = moving
    inside = (t >= t_a) & (t <= t_b)
    tm, xm = t[inside], x[inside]
    if len(tm) < 3:
        return t, x, tau
    s_path = np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(xm[:, :2], axis=0).T))])
    duration = tm[-1] - tm[0]
    ramp = min(RAMP_S, duration / 3)
    tau_rel = tm - tm[0]
    peak = s_path[-1] / (duration - ramp)
    speed = peak * np.minimum(1.0, np.minimum(tau_rel, duration - tau_rel) / ramp)
    accel = np.gradient(speed, tau_rel)
    s = np.concatenate([[0.0], np.cumsum(0.5 * (speed[1:] + speed[:-1]) * np.diff(tau_rel))])
    s *= s_path[-1] / s[-1]
    new = xm.copy()
    for i in (0, 1, 2):
        new[:, i] = np.interp(s, s_path, xm[:, i])
    new[:, 3], new[:, 4] = speed, 0.0
    new[:, 5] = np.gradient(new[:, 2], tau_rel)
    surge = np.array([damping(np.array([u, 0.0, 0.0]))[0, 0] * u for u in speed]) + PARAMS.inertia.m11 * accel
    new_tau = tau[inside].copy()
    new_tau[:, 0] = surge
    for i in (1, 2):
        new_tau[:, i] = np.interp(s, s_path, tau[inside][:, i])
    x, tau = x.copy(), tau.copy()
    x[inside], tau[inside] = new, new_tau
    return t, x, tau
