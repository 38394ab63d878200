"""The planning model: the vessel's own equations (vessel.kinetics.state_dot, Paper F eq. 9) with |.| smoothed.

    planning_dynamics(x (6,), tau (3,), wind_ne (2,)) -> x_dot (6,)      CasADi SX
    bound_velocity_and_force(opti, points (6, M), T (3, N))              Paper F Table 2, eqs. (10c-d), (20c-d)

Built from the same functions and parameters as the simulator, through an `Ops` whose abs is
sqrt(a² + ε²): the damping's |u|, |v|, |r| and the wind load's |γ| have kinks at zero, where a plan's
sway and yaw rate sit most of the time, and Ipopt cycles on a kink instead of converging. ε = 1e-3
(SMOOTH_ABS_EPS, in m/s, rad/s, rad) moves the model by less than the identification's own error. The wind load's angle
of attack is atan2 of the relative wind, whose gradient is 0/0 when the vessel rests in calm air, as
at every plan's start and goal; a wind of WIND_NUDGE_MS keeps it off zero without changing the loads.
"""

from __future__ import annotations

import dataclasses

import casadi as ca

from planners.transit.config import BOUNDS, SMOOTH_ABS_EPS, WIND_NUDGE_MS
from vessel.kinetics import state_dot
from vessel.ops import CASADI

SMOOTH = dataclasses.replace(CASADI, abs=lambda a: ca.sqrt(a**2 + SMOOTH_ABS_EPS**2))


def planning_dynamics(x, tau, wind_ne):
    return state_dot(x, tau, wind_ne + ca.DM(WIND_NUDGE_MS), ops=SMOOTH)


def bound_velocity_and_force(opti: ca.Opti, points, T) -> None:
    """u in [0, 2.5] m/s, |v| <= 1.5 m/s, |r| <= 5 deg/s at every state point; X in [-1000, 1000] N,
    |Y| <= 1000 N, |N| <= 1800 N m (Paper F Table 2)."""
    b = BOUNDS
    opti.subject_to(opti.bounded(b.u_min, points[3, :], b.u_max))
    opti.subject_to(opti.bounded(-b.v_max, points[4, :], b.v_max))
    opti.subject_to(opti.bounded(-b.r_max, points[5, :], b.r_max))
    opti.subject_to(opti.bounded(b.X_min, T[0, :], b.X_max))
    opti.subject_to(opti.bounded(-b.Y_max, T[1, :], b.Y_max))
    opti.subject_to(opti.bounded(-b.N_max, T[2, :], b.N_max))
