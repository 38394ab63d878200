"""Transcriptions of an optimal-control problem into Opti constraints (rockit's `ocp.method(...)`).

    Collocation(degree)          direct collocation, Legendre points (Paper F §IV-B)
    MultipleShooting(rk4_steps)  multiple shooting with RK4 (Paper C eqs. 17-23)
    discretize(opti, method, f, L, X, U, h, p) -> Discretization(objective, points, X, collocation, tau)
    collocation_guess(discretization, X_guess)   X_guess (nx, N+1) interpolated onto the collocation points

f(x, u, p) -> x_dot and L(x, u, p) -> stage cost act on one instant (SX columns); p are parameters (the
wind). X is (nx, N+1) at the interval boundaries, U (nu, N) piecewise constant, h the interval length
(a number or an expression, for free final time). One interval is one SX function mapped over the N
intervals, so CasADi differentiates one small function instead of the expanded whole, which keeps
building the solver to about a second and the derivatives cheap.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import casadi as ca
import numpy as np

from planners.collocation import at_roots, collocation_coefficients, collocation_equations, interleaved
from vessel.integration import rk4_step


@dataclass(frozen=True)
class Collocation:
    degree: int = 3


@dataclass(frozen=True)
class MultipleShooting:
    rk4_steps: int = 1


Method = Collocation | MultipleShooting


@dataclass(frozen=True)
class Discretization:
    objective: ca.MX
    points: ca.MX  # (nx, M): every point at which the state is represented
    X: ca.MX  # (nx, N+1) interval boundaries
    Xc: ca.MX | None = None  # (nx, degree N) collocation states (planners.collocation's convention)
    tau: tuple = ()  # positions of the collocation points in an interval, (0, 1)


def discretize(opti: ca.Opti, method: Method, f: Callable, L: Callable, X, U, h, p) -> Discretization:
    nx, nu, N = X.shape[0], U.shape[0], U.shape[1]
    x, u, hs, ps = ca.SX.sym("x", nx), ca.SX.sym("u", nu), ca.SX.sym("h"), ca.SX.sym("p", p.shape[0])
    spread = (ca.repmat(h, 1, N), ca.repmat(p, 1, N))
    if isinstance(method, Collocation):
        d = method.degree
        tau, _C, _D, B = collocation_coefficients(d)
        xc = ca.SX.sym("xc", nx, d)
        points = [x] + [xc[:, j] for j in range(d)]
        residual, end = collocation_equations(lambda xr: f(xr, u, ps), points, hs, d)
        cost = sum(B[r] * hs * L(points[r], u, ps) for r in range(1, d + 1))
        interval = ca.Function("collocation_interval", [x, xc, u, hs, ps], [residual, end, cost]).map(N)
        Xc = opti.variable(nx, d * N)
        residuals, ends, costs = interval(X[:, :-1], Xc, U, *spread)
        opti.subject_to(ca.vec(residuals) == 0)
        opti.subject_to(ca.vec(X[:, 1:] - ends) == 0)
        return Discretization(ca.sum2(costs), ca.horzcat(X, Xc), X, Xc, tuple(tau[1:]))
    # Paper C: x_{k+1} = RK4(x_k, u_k), the cost integrated by the same RK4 stages (eqs. 18-21): one RK4
    # on the state with its running cost appended.
    z, dt = ca.vertcat(x, 0), hs / method.rk4_steps
    for _ in range(method.rk4_steps):
        z = rk4_step(lambda zs: ca.vertcat(f(zs[:nx], u, ps), L(zs[:nx], u, ps)), z, dt)
    interval = ca.Function("rk4_interval", [x, u, hs, ps], [z[:nx], z[nx]]).map(N)
    ends, costs = interval(X[:, :-1], U, *spread)
    opti.subject_to(ca.vec(X[:, 1:] - ends) == 0)
    return Discretization(ca.sum2(costs), X, X)


def collocation_guess(d: Discretization, X_guess: np.ndarray) -> np.ndarray:
    """The collocation states' initial values, linearly interpolated between the boundary states'."""
    return interleaved([(1 - tau) * X_guess[:, :-1] + tau * X_guess[:, 1:] for tau in d.tau])


def collocation_states(d: Discretization, Xc_value: np.ndarray) -> list[np.ndarray]:
    """The solved collocation states, one (nx, N) array per collocation point."""
    return at_roots(Xc_value, len(d.tau))
