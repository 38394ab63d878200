"""Direct collocation on Legendre points, shared by the transit (Paper F) and docking (Paper G) OCPs.

    collocation_coefficients(degree) -> tau, C, D, B

with the Lagrange basis l_j on tau = [0, Legendre roots]: C[j, r] = l_j'(tau_r) (the state's slope
at root r), D[j] = l_j(1) (its end), B[j] = int_0^1 l_j (quadrature weights).
"""

from __future__ import annotations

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
