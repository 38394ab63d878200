"""The docking optimal-control problem, Paper G eqs. (10)-(13) with Paper E's planning model.

    DockingOCP(weights, transcription).solve(x0, goal, A, b, warm=None, shift=0.0) -> OcpSolution

    min  ∫ q_xy c_xy(η) + q_ψ c_ψ(η) + νᵀQν + uᵀRu + k_sᵀ s  dt     over t0 .. t0 + T     (10a), (11)
    s.t. ẋ = f(x, u)                                                planning model        (10b)
         A (R(ψ) p_i + p) <= b + s_set,  every footprint corner p_i   the convex set         (10c), (8)
         |ν| <= ν_max (1 + s_speed),  |F_j| <= f_max,  s >= 0                              (10c), (10d)
         x(t0) = x0                                                  the measured state    (10e)

Parameters (units, sources):
    x0 = [north, east, ψ, u, v, r]   m, m, rad, m/s, m/s, rad/s   measured state (Paper G eq. 10e)
    goal = η_d = [north, east, ψ]    m, m, rad                     docking pose
    A (K, 2), b (K,)                 unit normals, m               the convex set, K = 8 (Paper G Table 2)
    f(x, u): vessel.kinetics with inertia S M, S = diag(2.5, 2.5, 5) (Paper E eq. A.10), without wind
    u = [f1x, f1y, f2x, f2y] / f_max the thrusters' force components (Paper E §3.1), fore thruster first;
                                     f_max = 500 N, their rating (Pedersen 2019, vessel/params.yaml)
    weights, T = 120 s, N = 60, d = 3: planners/docking/config.py (Paper G Table 2)

The model is the repository's one identified model, coupled, times S, rather than Paper E's
diagonalised copy (eqs. A.6-A.8): one model, and the coupling the paper lists as missing comes free.
Like Paper E's, it has no wind load: the planner does not know the wind, the DP controller's integral
action takes it.

The solver is built once (planners.nlp, profiles in config.COLD and config.WARM); every solve only
sets the parameters. Warm starts reuse the previous primal and dual solution shifted to the new
start time (planners.nlp.shifted), with a small initial barrier.
"""

from __future__ import annotations

from dataclasses import dataclass

import casadi as ca
import numpy as np

from planners.collocation import at_roots, collocation_coefficients, collocation_equations, interleaved
from planners.docking import config
from planners.docking.config import DockingWeights, Transcription
from planners.nlp import Nlp, NlpResult, TimeBlock, dual_indices, from_opti, indices, shifted
from vessel.footprint import footprint_body
from vessel.kinetics import eta_dot, nu_dot
from vessel.ops import CASADI
from vessel.params import PARAMS
from vessel.thrusters import thrust_matrix

NX, NU, NS = 6, 4, 2  # states, inputs, slacks per node (convex set, speed)


@dataclass(frozen=True)
class OcpSolution:
    """One solve: the samples at every node and collocation point, and what a warm start needs."""

    t: np.ndarray  # (4N+1,) s from t0: nodes and collocation points in time order
    x: np.ndarray  # (4N+1, 6) [η, ν]
    x_dot: np.ndarray  # (4N+1, 6) the planning model's derivative there
    forces: np.ndarray  # (4N+1, 4) N, the input of each sample's interval (held at the end)
    cost: float
    max_slack: float  # largest slack on any node: > 0 means a bent constraint
    violation: float  # largest violation of any constraint of the NLP (its units: m, rad, m/s, ...)
    return_status: str  # Ipopt's
    success: bool
    iterations: int
    w: np.ndarray  # primal solution
    lam_x: np.ndarray  # bound multipliers
    lam_g: np.ndarray  # constraint multipliers


class DockingOCP:
    def __init__(self, weights: DockingWeights = DockingWeights(), transcription: Transcription = Transcription()):
        self.weights, self.transcription = weights, transcription
        N, d, h = transcription.intervals, transcription.degree, transcription.step_s
        K, w = config.HALF_PLANES, weights
        f_max = PARAMS.thrusters.force_max
        opti = ca.Opti()
        constraints: list[tuple[ca.MX, tuple[int, int], int]] = []  # and their shapes and columns per interval

        def subject_to(expression, per_interval: int, equality: bool = False) -> None:
            """expression == 0 or <= 0, element-wise."""
            constraint = ca.vec(expression) == 0 if equality else ca.vec(expression) <= 0
            opti.subject_to(constraint)
            constraints.append((constraint, expression.shape, per_interval))

        X = opti.variable(NX, N + 1)  # states at the nodes
        Xc = opti.variable(NX, N * d)  # states at the collocation points (planners.collocation's order)
        U = opti.variable(NU, N)  # thruster force components / f_max, held over each interval
        S = opti.variable(NS, N)  # slacks at nodes 1..N: [convex set (m), speed (fraction of limit)]
        x0, goal, A, b = opti.parameter(NX), opti.parameter(3), opti.parameter(K, 2), opti.parameter(K)
        B = collocation_coefficients(d)[3]
        at_point = [X[:, :N]] + at_roots(Xc, d)  # (6, N) each: every interval's start, then its roots

        # ---- objective (Paper G eq. 11)
        def stage_cost(x, u):
            north, east, psi, nu = x[0, :], x[1, :], x[2, :], x[3:6, :]
            distance_sq = (north - goal[0]) ** 2 + (east - goal[1]) ** 2
            position = w.delta_m**2 * (ca.sqrt(1 + distance_sq / w.delta_m**2) - 1)  # eq. (12)
            heading = (1 - ca.cos(psi - goal[2])) / 2 * ca.exp(-distance_sq / (2 * w.delta_m**2))  # eq. (13)
            forces = u * (f_max / config.R_FORCE_SCALE_N)
            return w.q_xy * position + w.q_psi * heading + ca.sum1(ca.DM(w.Q) * nu**2) + ca.sum1(ca.DM(w.R) * forces**2)

        objective = h * sum(B[j + 1] * ca.sum2(stage_cost(at_point[j + 1], U)) for j in range(d))
        objective += h * w.k_s * ca.sum1(ca.sum2(S))
        opti.minimize(objective)

        # ---- dynamics (Paper E eq. 4: the inertia scaled by S), collocation on each interval
        f = planning_model().map(N)
        residual, end = collocation_equations(lambda x: f(x, U * f_max), at_point, h, d)
        subject_to(residual, 1, equality=True)
        subject_to(X[:, 1:] - end, 1, equality=True)

        # ---- constraints (Paper G eq. 10c-e, Paper E eqs. 5-8)
        subject_to(X[:, 0] - x0, 0, equality=True)
        # The path constraints act from node 1: node 0 is the measured state, which no slack can move.
        north, east, psi = X[0, 1:], X[1, 1:], X[2, 1:]
        s_set, s_speed = S[0, :], S[1, :]
        corners = []
        for cx, cy in footprint_body(PARAMS):
            corner_north = north + ca.cos(psi) * cx - ca.sin(psi) * cy
            corner_east = east + ca.sin(psi) * cx + ca.cos(psi) * cy
            corners.append(
                ca.mtimes(A[:, 0], corner_north)
                + ca.mtimes(A[:, 1], corner_east)
                - ca.repmat(b, 1, N)
                - ca.repmat(s_set, K, 1)
            )
        subject_to(ca.vertcat(*corners), 1)
        speed = X[3:6, 1:] / ca.repmat(ca.DM(config.SPEED_LIMITS), 1, N)
        bound = 1 + ca.repmat(s_speed, 3, 1)
        subject_to(ca.vertcat(speed - bound, -speed - bound), 1)
        subject_to(ca.vertcat(U[0, :] ** 2 + U[1, :] ** 2, U[2, :] ** 2 + U[3, :] ** 2) - 1, 1)

        # ---- initial guess (cold start): hold the measured state, no thrust, no slack
        self._cold_guess = ca.Function(
            "cold_guess",
            [x0],
            [
                ca.vertcat(
                    ca.vec(ca.repmat(x0, 1, N + 1)),
                    ca.vec(ca.repmat(x0, 1, N * d)),
                    ca.DM.zeros(NU * N),
                    ca.DM.zeros(NS * N),
                )
            ],
        )

        # ---- solvers, built once: cold and warm (planners.nlp); s >= 0 (10d) as bounds on the slacks
        problem, self._bounds = from_opti(opti, ca.vertcat(x0, goal, ca.vec(A), b))
        self._nlp = Nlp("docking", problem, {"cold": config.COLD, "warm": config.WARM})
        at_X, at_Xc, at_U, at_S = indices(opti, X, Xc, U, S)
        self._lbx = np.full(opti.nx, -np.inf)
        self._lbx[at_S.ravel()] = 0.0
        # where the warm start's shift moves each time block, in w and in g
        self._variables = [TimeBlock(at_X, 1), TimeBlock(at_Xc, d), TimeBlock(at_U, 1), TimeBlock(at_S, 1)]
        in_g = dual_indices(opti, *(constraint for constraint, _, _ in constraints))
        self._constraints = [
            TimeBlock(at.reshape(shape, order="F"), per_interval)
            for at, (_, shape, per_interval) in zip(in_g, constraints, strict=True)
            if per_interval
        ]
        self._unpack = ca.Function("unpack", [opti.x], [X, Xc, U, S])
        self._model_at_samples = planning_model().map(N * (d + 1) + 1)

    def solve(
        self,
        x0: np.ndarray,
        goal: np.ndarray,
        A: np.ndarray,
        b: np.ndarray,
        warm: OcpSolution | None = None,
        shift: float = 0.0,
        duals: bool = True,
    ) -> OcpSolution:
        """Solve from x0 (6,) towards goal (3,) inside {p : A p <= b} (K rows); `warm` is the previous
        solution, of which `shift` intervals (a fraction allowed) have passed; without its `duals`, the
        shifted primal starts a solve with the cold start's options."""
        p = np.concatenate([x0, goal, np.asarray(A, float).ravel(order="F"), b])
        lbg, ubg = (np.asarray(v).ravel() for v in self._bounds(p))
        if warm is None or not duals:
            w0 = np.asarray(self._cold_guess(x0)).ravel() if warm is None else shifted(warm.w, self._variables, shift)
            result = self._nlp.solve("cold", w0, p, lbx=self._lbx, lbg=lbg, ubg=ubg)
        else:
            result = self._nlp.solve(
                "warm",
                shifted(warm.w, self._variables, shift),
                p,
                lbx=self._lbx,
                lbg=lbg,
                ubg=ubg,
                lam_x0=shifted(warm.lam_x, self._variables, shift),
                lam_g0=shifted(warm.lam_g, self._constraints, shift),
            )
        return self._solution(result)

    def _solution(self, result: NlpResult) -> OcpSolution:
        N, d, h = self.transcription.intervals, self.transcription.degree, self.transcription.step_s
        X, Xc, U, S = (np.asarray(v) for v in self._unpack(result.w))
        tau_root = collocation_coefficients(d)[0]
        t = np.append((np.arange(N)[:, None] + tau_root[None, :]).ravel() * h, N * h)
        x = np.concatenate([interleaved([X[:, :N]] + at_roots(Xc, d)), X[:, N:]], axis=1).T
        forces = np.repeat(U, d + 1, axis=1).T
        forces = np.concatenate([forces, forces[-1:]]) * PARAMS.thrusters.force_max
        x_dot = np.asarray(self._model_at_samples(x.T, forces.T)).T
        return OcpSolution(
            t=t,
            x=x,
            x_dot=x_dot,
            forces=forces,
            cost=result.cost,
            max_slack=float(S.max()),
            violation=result.violation,
            return_status=result.return_status,
            success=result.success,
            iterations=result.iterations,
            w=result.w,
            lam_x=result.lam_x,
            lam_g=result.lam_g,
        )


def planning_model() -> ca.Function:
    """ẋ = [R(ψ) ν; (S M)⁻¹ (B u - C(ν) ν - D(ν) ν)], Paper E eq. (4), with u = [f1x, f1y, f2x, f2y] (N)."""
    x, forces = ca.SX.sym("x", NX), ca.SX.sym("forces", NU)
    tau = ca.mtimes(ca.DM(thrust_matrix(PARAMS)), forces)
    x_dot = ca.vertcat(
        eta_dot(x[:3], x[3:], CASADI), nu_dot(x[3:], tau, p=PARAMS, ops=CASADI, inertia_scale=config.INERTIA_SCALE)
    )
    return ca.Function("planning_model", [x, forces], [x_dot], ["x", "forces"], ["x_dot"])
