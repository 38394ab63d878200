"""Stage 2: the energy-optimal trajectory in the convex corridor, free final time (Paper F §IV, eq. 20).

    transit_ocp(N, method, profile) -> TransitOCP        built once per size, method and profile, then re-solved
    TransitOCP.solve(OCPInput, deadline, max_iterations) -> OCPOutput

Parameters (re-set per plan, so one build serves every plan with N intervals):
    x0, xf        [eta; 0_3]          start and goal at rest                     (20e-f)
    wind_ne       [north, east] m/s   air velocity it blows towards               (20b)
    A_n, A_e, b   (12, N+1)           half-planes per interval boundary, b - r_c  (20g)
    tf_min, tf_max   s                0 <= t_f <= t_f* (tf_min = tf_max fixes it)  (20h)
Bounds (Paper F Table 2): u in [0, 2.5] m/s, |v| <= 1.5 m/s, |r| <= 5 deg/s, X in [-1000, 1000] N,
|Y| <= 1000 N, |N| <= 1800 N m. Ipopt's profiles (cold, from the path, warm with Paper F §IV-B's
mu_init = 1e-6) are in planners/transit/config.py; the solver is planners.nlp's.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import casadi as ca
import numpy as np

from planners.collocation import collocation_coefficients
from planners.nlp import Nlp, Profile, from_opti
from planners.symbolic import SYMBOLIC, built_once
from planners.transit.config import MAX_HALF_PLANES
from planners.transit.cost import stage_cost
from planners.transit.model import bound_velocity_and_force, planning_dynamics
from planners.transit.transcription import Collocation, Method, collocation_guess, collocation_states, discretize
from planners.types import PlanStatus


@dataclass(frozen=True)
class OCPInput:
    x0: np.ndarray  # (6,)
    xf: np.ndarray  # (6,) heading unwrapped next to the guess's last
    wind_ne: np.ndarray  # (2,)
    half_planes: tuple  # (A_north, A_east, b), each (12, N+1)
    tf_min: float
    tf_max: float
    X_guess: np.ndarray  # (6, N+1)
    U_guess: np.ndarray  # (3, N)
    tf_guess: float


@dataclass(frozen=True)
class OCPOutput:
    status: PlanStatus  # EXACT when solved; TIMEOUT at the deadline or an iteration limit; else INFEASIBLE
    tf: float
    X: np.ndarray  # (6, N+1)
    U: np.ndarray  # (3, N)
    collocation: tuple  # (6, N) per collocation point (empty for multiple shooting)
    objective: float
    iterations: int
    solve_s: float


class TransitOCP:
    def __init__(self, N: int, method: Method, profile: Profile):
        self.N, self.method = N, method
        opti = ca.Opti()
        X, U, tf = opti.variable(6, N + 1), opti.variable(3, N), opti.variable()
        x0, xf, wind = opti.parameter(6), opti.parameter(6), opti.parameter(2)
        A_n, A_e = opti.parameter(MAX_HALF_PLANES, N + 1), opti.parameter(MAX_HALF_PLANES, N + 1)
        b, tf_min, tf_max = opti.parameter(MAX_HALF_PLANES, N + 1), opti.parameter(), opti.parameter()

        # ---- objective (Paper F eqs. 12, 20a)
        self.d = discretize(
            opti, method, planning_dynamics, lambda x, tau, _wind: stage_cost(x, tau), X, U, tf / N, wind
        )
        opti.minimize(self.d.objective)

        # ---- dynamics: in `discretize`; bounds on every point the state is represented at (20c-d)
        north, east = X[0, :], X[1, :]
        bound_velocity_and_force(opti, self.d.points, U)

        # ---- corridor: A_k p(t_k) <= b_k - r_c at the inner interval boundaries (20g)
        inner = slice(1, N)
        distance_inside = (
            b[:, inner]
            - A_n[:, inner] * ca.repmat(north[inner], MAX_HALF_PLANES, 1)
            - A_e[:, inner] * ca.repmat(east[inner], MAX_HALF_PLANES, 1)
        )
        opti.subject_to(ca.vec(distance_inside) >= 0)  # vec: element-wise, not a matrix inequality

        # ---- boundary conditions: at rest at start and goal (20e-f), free final time (20h)
        opti.subject_to(X[:, 0] == x0)
        opti.subject_to(X[:, N] == xf)
        opti.subject_to(opti.bounded(tf_min, tf, tf_max))

        # ---- solver: the NLP in w = (X, U, t_f, collocation states) and p = (x0, xf, wind, A_n, A_e, b, t_f bounds)
        parameters = ca.vertcat(x0, xf, wind, ca.vec(A_n), ca.vec(A_e), ca.vec(b), tf_min, tf_max)
        problem, self._bounds = from_opti(opti, parameters)
        self._nlp = Nlp(f"transit_{N}", problem, {"solve": profile}, deadline=True, simple_bounds=True)
        blocks = [X, U, tf] if self.d.Xc is None else [X, U, tf, self.d.Xc]
        self._pack = ca.Function("pack", blocks, [opti.x])
        self._unpack = ca.Function("unpack", [opti.x], blocks)

    def solve(self, p: OCPInput, deadline: float = math.inf, max_iterations: float = math.inf) -> OCPOutput:
        """Ends TIMEOUT at the deadline (a time.monotonic() instant) or after max_iterations. Under
        SYMBOLIC, as when it was an Opti solve: the Deadline callback is Python, handed CasADi matrices
        every iteration (planners.symbolic)."""
        A_n, A_e, b = (np.asarray(a, float).ravel(order="F") for a in p.half_planes)
        parameters = np.concatenate([p.x0, p.xf, p.wind_ne, A_n, A_e, b, [p.tf_min, p.tf_max]])
        # ---- initial guess
        guess = [p.X_guess, p.U_guess, p.tf_guess]
        if self.d.Xc is not None:
            guess.append(collocation_guess(self.d, p.X_guess))
        with SYMBOLIC:
            lbg, ubg = (np.asarray(v).ravel() for v in self._bounds(parameters))
            x0 = np.asarray(self._pack(*guess)).ravel()
            result = self._nlp.solve(
                "solve", x0, parameters, lbg=lbg, ubg=ubg, deadline=deadline, max_iterations=max_iterations
            )
            values = [np.atleast_2d(np.asarray(v)) for v in self._unpack(result.w)]
        X, U, tf = values[0], values[1], float(values[2][0, 0])
        collocation = tuple(collocation_states(self.d, values[3])) if self.d.Xc is not None else ()
        return OCPOutput(result.status, tf, X, U, collocation, result.cost, result.iterations, result.solve_s)


@built_once
def transit_ocp(N: int, method: Method, profile: Profile) -> TransitOCP:
    """One solver per interval count, transcription and Ipopt profile, built on first use."""
    return TransitOCP(N, method, profile)


def sample_solution(out: OCPOutput, method: Method, step: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """t (n,), x (n, 6), tau (n, 3) every `step` s: along the collocation polynomials, or linearly between
    shooting nodes; tau is piecewise constant."""
    N = out.U.shape[1]
    h = out.tf / N
    t = np.append(np.arange(0.0, out.tf, step), out.tf)
    k = np.minimum((t / h).astype(int), N - 1)
    s = t / h - k
    if isinstance(method, Collocation):
        tau, _, _, _ = collocation_coefficients(method.degree)
        values = [out.X[:, :-1]] + list(out.collocation)
        x = np.zeros((len(t), 6))
        for j, tau_j in enumerate(tau):
            basis = np.prod([(s - tau_r) / (tau_j - tau_r) for r, tau_r in enumerate(tau) if r != j], axis=0)
            x += basis[:, None] * values[j][:, k].T
    else:
        x = (1 - s)[:, None] * out.X[:, k].T + s[:, None] * out.X[:, k + 1].T
    x[-1] = out.X[:, -1]
    return t, x, out.U[:, k].T
