"""Trajectories for the DP controller from kinematic plans, and the relative reference of Paper B.

    closest_time(nominal, p, after) -> t_b          Paper B eq. (13): the nominal's time nearest p
    relative_reference(nominal, t_b, times) -> (n, 2)  Paper D eq. (16): p̄_d(t) = p_d(t + t_b)
    kinematic_trajectory(t, north, east, psi, u, r) -> Trajectory
    translation(t0, eta, goal, speed, acceleration) -> Trajectory   straight to a pose, turning as it goes

A kinematic plan has the heading along the course and no sway (Paper D eq. 17b); the DP controller
gets its velocities and the model feed-forward force M ν̇ + D(ν) ν (Paper E eq. 10) with it.
"""

from __future__ import annotations

import numpy as np

from planners.types import Trajectory
from vessel.angles import wrap_angle
from vessel.kinetics import damping, mass_matrix


def closest_time(nominal: Trajectory, p, after: float = -np.inf) -> float:
    """Paper B eq. (13), t_b = argmin_t |p_d(t) − p|, by projecting p on every segment of the nominal
    that ends after `after`: the search moves forward only, so a path that bends back on itself
    cannot pull the match backwards."""
    a, b = nominal.eta[:-1, :2], nominal.eta[1:, :2]
    d = b - a
    s = np.clip(
        np.einsum("ij,ij->i", np.asarray(p, float) - a, d) / np.maximum(np.einsum("ij,ij->i", d, d), 1e-12), 0.0, 1.0
    )
    distance = np.hypot(*(a + s[:, None] * d - p).T)
    t = nominal.t[:-1] + s * np.diff(nominal.t)
    distance[t < after] = np.inf
    if not np.isfinite(distance).any():
        return float(nominal.t[-1])
    return float(t[np.argmin(distance)])


def relative_reference(nominal: Trajectory, t_b: float, offsets: np.ndarray) -> np.ndarray:
    """Paper D eq. (16): the nominal positions at t_b + offsets (held at its end)."""
    times = np.clip(t_b + offsets, nominal.t[0], nominal.t[-1])
    return np.column_stack([np.interp(times, nominal.t, nominal.eta[:, i]) for i in range(2)])


def kinematic_trajectory(t, north, east, psi, u, r) -> Trajectory:
    """Samples of a unicycle motion (sway zero) as a Trajectory with the model feed-forward force."""
    t = np.asarray(t, float)
    eta = np.column_stack([north, east, psi])
    nu = np.column_stack([u, np.zeros_like(t), r])
    nu_dot = np.gradient(nu, t, axis=0)
    M = mass_matrix()
    tau = np.array([M @ a + damping(v) @ v for v, a in zip(nu, nu_dot, strict=True)])
    return Trajectory(t=t, eta=eta, nu=nu, nu_dot=nu_dot, tau=tau)


def translation(t0: float, eta, goal, speed: float, acceleration: float, dt: float = 0.5) -> Trajectory:
    """From pose eta at time t0 straight to pose goal, at up to `speed` (m/s) along the line, speeding
    up and slowing down at `acceleration` (m/s²), the heading turned evenly on the way, at rest at the
    end: a DP move such as the docking's (milliAmpere's azimuths give it sway), with the body
    velocities of that motion and the model feed-forward force."""
    eta, goal = np.asarray(eta, float), np.asarray(goal, float)
    length = float(np.hypot(*(goal[:2] - eta[:2])))
    ramp = min(speed / acceleration, np.sqrt(length / acceleration))  # s to full speed, or to half-way
    top = acceleration * ramp
    duration = max(2 * ramp + (length - top * ramp) / top if top > 0.0 else 0.0, dt)
    t = np.append(np.arange(0.0, duration, dt), duration)
    v = np.clip(np.minimum(acceleration * t, acceleration * (duration - t)), 0.0, top)
    s = np.concatenate([[0.0], np.cumsum(0.5 * (v[1:] + v[:-1]) * np.diff(t))])
    fraction = s / s[-1] if s[-1] > 0.0 else t / duration
    pose = eta + fraction[:, None] * np.append(goal[:2] - eta[:2], wrap_angle(goal[2] - eta[2]))
    rate = np.gradient(pose, t, axis=0)
    c, si = np.cos(pose[:, 2]), np.sin(pose[:, 2])
    nu = np.column_stack([c * rate[:, 0] + si * rate[:, 1], -si * rate[:, 0] + c * rate[:, 1], rate[:, 2]])
    nu[-1] = 0.0
    nu_dot = np.gradient(nu, t, axis=0)
    M = mass_matrix()
    tau = np.array([M @ a + damping(n) @ n for n, a in zip(nu, nu_dot, strict=True)])
    return Trajectory(t=t0 + t, eta=pose, nu=nu, nu_dot=nu_dot, tau=tau)
