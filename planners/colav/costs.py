"""Paper D's cost and constraint functions, written once for floats and CasADi expressions.

    course_fixed(p, p_o, chi_o) -> (x, y)      eq. (25): position in a target's course-fixed frame
    v_head_on(x, y, cfg)                       eq. (24), Rule 14: pass the target on its port side
    v_give_way(x, y, cfg)                      eq. (26), Rule 15: pass astern of the target
    q_rate(rho, a, b, rho_max)                 Paper B eqs. (25)-(26): the Rule-8 rate penalty
    log_ellipse(p, centre, axes, alpha, eps)   eq. (4): <= 0 outside the ellipse

Both potentials take the attenuation factor as (tanh(.) + 1)/2, the corrected reading of the printed
tanh(.)/2 (reference §2.5.3): only so do they lie in (-1, 1) and attenuate rather than flip sign.
"""

from __future__ import annotations

import casadi as ca

from planners.colav.config import MidLevelConfig


def course_fixed(north, east, north_o, east_o, chi_o):
    """Eq. (25): [x, y] = R(χ_o)ᵀ (p − p_o), x along the target's course, y to its starboard."""
    dn, de = north - north_o, east - east_o
    c, s = ca.cos(chi_o), ca.sin(chi_o)
    return c * dn + s * de, -s * dn + c * de


def v_head_on(x, y, cfg: MidLevelConfig):
    """Eq. (24): positive on the target's starboard side, attenuated beyond x_0 ahead of it."""
    a_x, a_y = cfg.alpha_ho
    return (ca.tanh(a_x * (cfg.x0_ho - x)) + 1.0) / 2.0 * ca.tanh(a_y * y)


def v_give_way(x, y, cfg: MidLevelConfig):
    """Eq. (26): positive ahead of the target, attenuated beyond y_0 on its port side."""
    a_x, a_y = cfg.alpha_gw
    return (ca.tanh(a_y * (y - cfg.y0_gw)) + 1.0) / 2.0 * ca.tanh(a_x * x)


def q(rho, a: float, b: float):
    """Paper B eq. (25): q(ρ) = aρ² + 1 − exp(−ρ²/b); the exponential makes small changes dear."""
    return a * rho**2 + 1.0 - ca.exp(-(rho**2) / b)


def q_rate(rho, a: float, b: float, rho_max: float):
    """Paper B eq. (26): q scaled to 100 at ρ_max."""
    return 100.0 / q(rho_max, a, b) * q(rho, a, b)


def log_ellipse(north, east, centre_n, centre_e, axes: tuple[float, float], alpha, eps: float):
    """Eq. (4): −log[(x'/x_a)² + (y'/y_a)² + ε] + log(1 + ε), in the frame turned by α (from north)."""
    x_a, y_a = axes
    dn, de = north - centre_n, east - centre_e
    c, s = ca.cos(alpha), ca.sin(alpha)
    return -ca.log(((c * dn + s * de) / x_a) ** 2 + ((-s * dn + c * de) / y_a) ** 2 + eps) + ca.log(1.0 + eps)
