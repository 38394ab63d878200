"""Direct collocation on Legendre points, shared by the transit (Paper F) and docking (Paper G) OCPs.

    collocation_coefficients(degree) -> tau, C, D, B
    collocation_equations(f, points, h, degree) -> residual, end     the defects of one or N intervals
    at_roots(Xc, degree) -> [Xc_1, ..., Xc_d]     the collocation states at each root, (nx, N) each
    interleaved(per_point) -> (nx, len(per_point) N)     the inverse, interval by interval

with the Lagrange basis l_j on tau = [0, Legendre roots]: C[j, r] = l_j'(tau_r) (the state's slope
at root r), D[j] = l_j(1) (its end), B[j] = int_0^1 l_j (quadrature weights).

One index convention: the collocation states Xc are (nx, degree N), interval k's root j (1..degree) in
column degree k + j - 1, so that Xc[:, j - 1::degree] is root j of every interval.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from functools import cache

import casadi as ca
import numpy as np


@cache  # read-only arrays: every solve of every OCP reads them
def collocation_coefficients(degree: int) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """tau = [0, Legendre roots]; C[j, r] = l_j'(tau_r), D[j] = l_j(1), B[j] = int_0^1 l_j (Lagrange basis l_j)."""
    tau = np.array([0.0] + ca.collocation_points(degree, "legendre"))
    C, D, B = np.zeros((degree + 1, degree + 1)), np.zeros(degree + 1), np.zeros(degree + 1)
    for j in range(degree + 1):
        basis = np.poly1d([1.0])
        for r in range(degree + 1):
            if r != j:
                basis *= np.poly1d([1.0, -tau[r]]) / (tau[j] - tau[r])
        D[j] = basis(1.0)
        C[j] = np.polyder(basis)(tau)
        B[j] = np.polyint(basis)(1.0)
    for a in (tau, C, D, B):
        a.flags.writeable = False
    return tau, C, D, B


def collocation_equations(f: Callable, points: Sequence, h, degree: int) -> tuple:
    """With points = [x_0, x_1..x_d] (the interval start and its roots) and f(x) -> x_dot there: the
    defects h f(x_r) - sum_j C[j, r] x_j, r = 1..d, stacked, which collocation sets to zero, and the
    interval's end sum_j D[j] x_j, which continuity sets equal to the next start."""
    _tau, C, D, _B = collocation_coefficients(degree)
    residual = ca.vertcat(
        *[h * f(points[r]) - sum(C[j, r] * points[j] for j in range(degree + 1)) for r in range(1, degree + 1)]
    )
    return residual, sum(D[j] * points[j] for j in range(degree + 1))


def at_roots(Xc, degree: int) -> list:
    """Root j's state of every interval, j = 1..degree, (nx, N) each (numpy or CasADi)."""
    return [Xc[:, j::degree] for j in range(degree)]


def interleaved(per_point: Sequence[np.ndarray]) -> np.ndarray:
    """(nx, N) arrays, one per point of an interval, laid out interval by interval: (nx, len N)."""
    return np.stack(per_point, axis=2).reshape(per_point[0].shape[0], -1)
