"""A transit plan's start eased in: the plan's own path, sailed on a clock that speeds up from rest.

    ramped_in(plan, ramp_s) -> Trajectory

Paper F's plan leaves its start at rest with the acceleration its optimum asks for at once (on Paper
H's Transit1 0.5 m/s within 1.5 s), but its planning model has no thruster dynamics (Paper F §V-C).
The azimuths, which the hold before the transit left pointing wherever its last small force did,
turn at 35 deg/s (vessel/params.yaml, Pedersen 2019) and push only along themselves, so for the
seconds they take to come round the vessel gets almost none of the plan's force and falls behind its
reference. Here the plan keeps its path and is sailed on a warped clock s(t), x = (t - t0) / T:

    s(t) = t0 + T (5/2 x^4 - 3 x^5 + x^6)    for 0 <= x < 1,   s(t) = t - T/2 after,
    s'(t) = 10 x^3 - 15 x^4 + 6 x^5          the minimum-jerk blend from 0 to 1 (control.reference),

so the reference starts at rest and unaccelerated, asks little while the thrusters turn, and from
t0 + T on is the plan again, T/2 later. Along the same path the body-frame velocity scales with the
clock's rate:

    eta(t) = eta_p(s),   nu(t) = s' nu_p(s),   nu_dot(t) = s'' nu_p(s) + s'^2 nu_dot_p(s),

and tau is the plan's with the change this makes in M nu_dot + C(nu) nu + D(nu) nu (vessel.kinetics,
thesis eqs. 2.3-2.8; the plan's wind load is kept as it was).
"""

from __future__ import annotations

import numpy as np

from planners.types import Trajectory
from vessel.kinetics import coriolis, damping, mass_matrix

STEP_S = 0.1
"""Choice: the ramp's samples, one per control period (control.config.LOOP_PERIOD_S)."""


def ramped_in(plan: Trajectory, ramp_s: float) -> Trajectory:
    """The plan, its first ramp_s of bus time eased in (at most its whole duration); T/2 longer."""
    ramp = min(ramp_s, plan.duration_s)
    if ramp <= 0.0:
        return plan
    t0 = float(plan.t[0])
    x = np.arange(0.0, 1.0, STEP_S / ramp)
    s = t0 + ramp * (2.5 * x**4 - 3.0 * x**5 + x**6)
    rate = (10.0 * x**3 - 15.0 * x**4 + 6.0 * x**5)[:, None]
    bend = ((30.0 * x**2 - 60.0 * x**3 + 30.0 * x**4) / ramp)[:, None]

    def at(values: np.ndarray) -> np.ndarray:
        return np.column_stack([np.interp(s, plan.t, column) for column in values.T])

    nu_p, nu_dot_p = at(plan.nu), at(plan.nu_dot)
    nu, nu_dot = rate * nu_p, bend * nu_p + rate**2 * nu_dot_p
    change = [_rigid(v, a) - _rigid(vp, ap) for v, a, vp, ap in zip(nu, nu_dot, nu_p, nu_dot_p, strict=True)]
    tau = at(plan.tau) + np.array(change)
    after = plan.t >= t0 + ramp / 2.0  # the plan's samples past where the ramp ends, shifted by T/2
    return Trajectory(
        t=np.concatenate([t0 + ramp * x, plan.t[after] + ramp / 2.0]),
        eta=np.concatenate([at(plan.eta), plan.eta[after]]),
        nu=np.concatenate([nu, plan.nu[after]]),
        nu_dot=np.concatenate([nu_dot, plan.nu_dot[after]]),
        tau=np.concatenate([tau, plan.tau[after]]),
    )


def _rigid(nu: np.ndarray, nu_dot: np.ndarray) -> np.ndarray:
    """M nu_dot + C(nu) nu + D(nu) nu: the force the vessel's own kinetics take at (nu, nu_dot)."""
    return mass_matrix() @ nu_dot + (coriolis(nu) + damping(nu)) @ nu
