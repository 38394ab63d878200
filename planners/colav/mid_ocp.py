"""The mid-level NLP of Paper D eq. (18), built once and re-solved: CasADi SX + Ipopt.

    MidLevelOCP(cfg).solve(params, k_xi, w0, warm) -> MidSolution

Decision vector w (eq. 18): poses η_0..N_p, kinematic velocities x_r = [u_r, r]_0..N_p−1, the Huber
slacks ω_k, μ_k (eq. 21) and the homotopy slack ξ (eq. 29) of every target slot and step. Target slots
are parameters: position and velocity now (predicted at constant velocity), whether its ellipse is a
constraint (SF, OT, HO, GW; not SO or EM: §4.2) and whether its HO or GW potential applies; and,
switched on or off, the least heading at step cfg.min_course_step (Rule 8(b), not in Paper D); and
per step k a convex set of water, K half-planes A_k p <= b_k (planners.colav.water), that both ends of
the plan's segment k keep inside up to a slack σ_k >= 0 weighed by cfg.k_land (issue 21: Paper D's
mid-level knows no land, §6 limitation 7). The ocean current of eq. (17b) is left out: the ferry's world
has wind, not current, and the DP controller under the plan rejects it.
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass

import casadi as ca
import numpy as np

from planners.colav.config import MidLevelConfig
from planners.colav.costs import course_fixed, log_ellipse, q_rate, v_give_way, v_head_on
from planners.nlp import Nlp, Profile
from vessel.integration import rk4_step

SLOT = 8
"""Parameters per target slot: north, east (m), v_N, v_E (m/s), course (rad), constrained, HO, GW (0/1)."""


@dataclass(frozen=True)
class MidParams:
    """One problem instance: the measured pose, the speed it starts from, the relative reference
    p̄_d,1..N_p (eq. 16), the target slots, the stand-on weight K_SO |O_SO| + K_EM |O_EM| and the
    least heading at step cfg.min_course_step (Rule 8), None for none."""

    eta0: np.ndarray  # (3,)
    speed0: float  # m/s
    reference: np.ndarray  # (N_p, 2)
    slots: np.ndarray  # (max_targets, SLOT)
    stand_on_weight: float
    min_heading: float | None = None
    water_A: np.ndarray | None = None  # (N_p, K, 2) each step's set of water; None: open water
    water_b: np.ndarray | None = None  # (N_p, K) m, with the margin taken off
    water_live: np.ndarray | None = None  # (N_p, K) the rows that are constraints; None: all of them


@dataclass(frozen=True)
class MidSolution:
    success: bool
    return_status: str
    iterations: int
    eta: np.ndarray  # (N_p + 1, 3)
    x_r: np.ndarray  # (N_p, 2) u_r, r
    w: np.ndarray  # the whole decision vector, for warm starts
    lam_x: np.ndarray  # and its multipliers
    lam_g: np.ndarray
    cost: float
    max_slack: float  # of the homotopy slack ξ
    ashore_m: float  # the largest water slack σ_k: how far a segment end lies outside its set (0 if none)

    @property
    def seeds(self) -> bool:
        """Good enough to warm-start the next homotopy step: solved, or stopped at the loose step's limit."""
        return self.success or self.return_status == "Maximum_Iterations_Exceeded"


class MidLevelOCP:
    def __init__(self, cfg: MidLevelConfig = MidLevelConfig(), land: bool = False):
        """land: with the sets of water (a harbour); without, in open water, the NLP has none of their
        rows, which would cost every Ipopt iteration time for constraints that are 0 <= 1."""
        self.cfg = cfg
        self.rows = cfg.land_rows if land else 0
        N, M, K, h = cfg.steps, cfg.max_targets, self.rows, cfg.step_s
        # ---- decision variables (eq. 18), and the water slack
        X = ca.SX.sym("eta", 3, N + 1)
        U = ca.SX.sym("x_r", 2, N)
        omega, mu = ca.SX.sym("omega", 2, N), ca.SX.sym("mu", 2, N)
        xi = ca.SX.sym("xi", M, N)
        # The water slack σ_k in cost units, K_land σ_k: so Ipopt's multiplier on its bound is 1, not K_land,
        # which in its scaled stopping test (s_d) let the solves stop at a larger barrier, ξ left at 2e-6.
        ashore = ca.SX.sym("ashore", N)
        north, east, psi = X[0, :], X[1, :], X[2, :]
        u_r = U[0, :]
        # ---- parameters
        eta0, speed0 = ca.SX.sym("eta0", 3), ca.SX.sym("speed0")
        ref = ca.SX.sym("ref", 2, N)
        slots = ca.SX.sym("slots", SLOT, M)
        stand_on, k_xi = ca.SX.sym("stand_on"), ca.SX.sym("k_xi")
        rule_8, min_heading = ca.SX.sym("rule_8"), ca.SX.sym("min_heading")
        water_A, water_b = ca.SX.sym("water_A", K * N, 2), ca.SX.sym("water_b", K * N)  # step k: rows kK..kK+K-1

        # ---- dynamics: η̇ = R(ψ) x_r (eq. 17b), RK4 multiple shooting
        def f(eta, x_r):
            return ca.vertcat(x_r[0] * ca.cos(eta[2]), x_r[0] * ca.sin(eta[2]), x_r[1])

        eta_s, x_r_s = ca.SX.sym("eta_s", 3), ca.SX.sym("x_r_s", 2)
        rk4 = ca.Function("rk4", [eta_s, x_r_s], [rk4_step(lambda eta: f(eta, x_r_s), eta_s, h)])
        self._rollout = rk4.mapaccum(N)
        shooting = [X[:, 0] - eta0] + [X[:, k + 1] - rk4(X[:, k], U[:, k]) for k in range(N)]

        # ---- objective (eq. 18): Huber tracking, Rule 8, COLREGs potentials, homotopy slack
        phi_p = cfg.k_p * (cfg.sigma * ca.sum1(ca.sum2(omega)) + 0.5 * ca.sumsqr(mu))  # eq. (20)
        u_dot = (u_r - ca.horzcat(speed0, u_r[:-1])) / h  # backward difference, choice
        chi_dot = (psi[1:] - psi[:-1]) / h  # forward difference, choice
        rates = cfg.k_u_dot * q_rate(u_dot, cfg.a_u_dot, cfg.b_u_dot, cfg.u_dot_max) + cfg.k_chi_dot * q_rate(
            chi_dot, cfg.a_chi_dot, cfg.b_chi_dot, cfg.chi_dot_max
        )
        phi_c = ca.sum2(rates)  # eq. (22)
        phi_so = stand_on * ca.sum2(rates)  # eqs. (27)-(28)
        phi_colregs, obstacle_rows = 0, []
        for i in range(M):
            n_o, e_o, vn, ve, chi_o, constrained, ho, gw = (slots[j, i] for j in range(SLOT))
            for k in range(1, N + 1):
                c_n, c_e = n_o + k * h * vn, e_o + k * h * ve
                x, y = course_fixed(north[k], east[k], c_n, c_e, chi_o)
                phi_colregs += cfg.k_ho * ho * v_head_on(x, y, cfg) + cfg.k_gw * gw * v_give_way(x, y, cfg)  # eq. (23)
                obstacle_rows.append(
                    constrained * log_ellipse(north[k], east[k], c_n, c_e, cfg.ellipse_axes, chi_o, cfg.ellipse_eps)
                    - xi[i, k - 1]
                )  # eqs. (31), (32)
        phi_xi = k_xi * ca.sum1(ca.sum2(xi))  # eq. (29)
        phi_land = ca.sum1(ashore)

        # ---- constraints: Huber lifting (eq. 21), moving obstacles (eq. 32), Rule 8's least turn (switched by rule_8)
        error = ca.vertcat(north[1:], east[1:]) - ref
        huber_rows = [error - omega - mu, -error - omega - mu]
        turn_row = rule_8 * (min_heading - psi[cfg.min_course_step])
        # ---- constraints: the sets of water, both ends of segment k in set k (p_0, where the vessel is, is given)
        water_rows, water_of = [], []  # and which of the N_p K set rows each is
        for k in range(N):
            A, b = water_A[k * K : (k + 1) * K, :], water_b[k * K : (k + 1) * K]
            ends = [k + 1] if k == 0 else [k, k + 1]
            water_rows += [A @ ca.vertcat(north[j], east[j]) - b - ashore[k] / cfg.k_land for j in ends]
            water_of += [k * K + i for _ in ends for i in range(K)]
        self._water_of = np.array(water_of, dtype=int)

        self._w = ca.veccat(X, U, omega, mu, xi, ashore)
        self._p = ca.veccat(eta0, speed0, ref, slots, stand_on, k_xi, rule_8, min_heading, water_A, water_b)
        g_eq = ca.veccat(*shooting)
        g_in = ca.veccat(*huber_rows, *obstacle_rows, turn_row, *water_rows)
        self._n_eq, self._n_in = g_eq.numel(), g_in.numel()
        nlp = {
            "x": self._w,
            "p": self._p,
            "f": phi_p + phi_c + phi_so + phi_colregs + phi_xi + phi_land,
            "g": ca.vertcat(g_eq, g_in),
        }
        # ---- solvers (planners.nlp): cold, warm from the step before, and the loose finite-K_ξ step
        cold = Profile(max_iter=cfg.max_iterations, max_cpu_s=cfg.max_cpu_s)
        warm = cold.warmed(cfg.warm_mu_init, cfg.warm_bound_push)
        step = dataclasses.replace(warm, max_iter=cfg.homotopy_iterations, tol=cfg.homotopy_tol)
        self._nlp = Nlp("colav_mid", nlp, {"cold": cold, "warm": warm, "step": step})
        # ---- bounds: steady-state velocities (eq. 33), ω ≥ 0 (eq. 21), ξ ≥ 0 (eq. 18), σ ≥ 0
        lb = {
            "X": -np.inf * np.ones((3, N + 1)),
            "U": np.tile([[cfg.speed_bounds[0]], [-cfg.chi_dot_max]], N),
            "omega": np.zeros((2, N)),
            "mu": -np.inf * np.ones((2, N)),
            "xi": np.zeros((M, N)),
            "ashore": np.zeros(N),
        }
        ub = {
            "X": np.inf * np.ones((3, N + 1)),
            "U": np.tile([[cfg.speed_bounds[1]], [cfg.chi_dot_max]], N),
            "omega": np.inf * np.ones((2, N)),
            "mu": np.inf * np.ones((2, N)),
            "xi": np.inf * np.ones((M, N)),
            "ashore": np.inf * np.ones(N),
        }
        self._lbw = np.concatenate([a.ravel(order="F") for a in lb.values()])
        self._ubw = np.concatenate([a.ravel(order="F") for a in ub.values()])
        self._ashore_slice = slice(self._w.numel() - N, self._w.numel())
        self._xi_slice = slice(self._ashore_slice.start - M * N, self._ashore_slice.start)

    @property
    def size(self) -> int:
        return self._w.numel()

    def initial_guess(self, x_r: np.ndarray, params: MidParams) -> np.ndarray:
        """w from velocities x_r (N_p, 2), the poses rolled out from η_0 with them (so the guess meets
        the dynamics), Huber slacks matched to the tracking error, ξ zero (the first homotopy step lets
        the constraints be bent), the water slack zero."""
        N, M = self.cfg.steps, self.cfg.max_targets
        eta = np.vstack([params.eta0, np.asarray(self._rollout(params.eta0, x_r.T)).T])
        error = np.abs(eta[1:, :2] - params.reference).T
        omega = np.maximum(error - self.cfg.sigma, 0.0)
        return np.concatenate(
            [
                eta.ravel(),
                x_r.ravel(),
                omega.ravel(order="F"),
                np.minimum(error, self.cfg.sigma).ravel(order="F"),
                np.zeros(M * N),
                np.zeros(N),
            ]
        )

    def solve(self, params: MidParams, k_xi: float, w0: np.ndarray, warm: MidSolution | None = None) -> MidSolution:
        """One homotopy step of Paper D §4.5: K_ξ finite weighs the slack, K_ξ = ∞ fixes ξ = 0. With
        `warm` (the previous step's solution) Ipopt starts from its primal and dual point at a small
        barrier, and a finite-K_ξ step is solved only loosely: it is a warm start, not a plan; w0 is the
        primal guess otherwise."""
        N, K = self.cfg.steps, self.rows
        water_A = np.zeros((N, K, 2)) if params.water_A is None else params.water_A
        water_b = np.ones((N, K)) if params.water_b is None else params.water_b  # 0 <= 1: no land
        p = np.concatenate(
            [
                params.eta0,
                [params.speed0],
                params.reference.ravel(),
                params.slots.ravel(),
                [params.stand_on_weight, 0.0 if math.isinf(k_xi) else k_xi],
                [0.0, 0.0] if params.min_heading is None else [1.0, params.min_heading],
                water_A.reshape(N * K, 2).ravel(order="F"),
                water_b.ravel(),
            ]
        )
        ubw = self._ubw.copy()
        if math.isinf(k_xi):
            ubw[self._xi_slice] = 0.0
        lbg = np.concatenate([np.zeros(self._n_eq), -np.inf * np.ones(self._n_in)])
        ubg = np.zeros(self._n_eq + self._n_in)
        if params.water_live is not None and len(self._water_of):
            # a row off is free (-inf, inf), which Ipopt leaves out: no work for a face that cannot bind
            ubg[-len(self._water_of) :] = np.where(params.water_live.ravel()[self._water_of], 0.0, np.inf)
        if warm is None:
            result = self._nlp.solve("cold", np.clip(w0, self._lbw, ubw), p, lbx=self._lbw, ubx=ubw, lbg=lbg, ubg=ubg)
        else:
            result = self._nlp.solve(
                "warm" if math.isinf(k_xi) else "step",
                np.clip(warm.w, self._lbw, ubw),
                p,
                lbx=self._lbw,
                ubx=ubw,
                lbg=lbg,
                ubg=ubg,
                lam_x0=warm.lam_x,
                lam_g0=warm.lam_g,
            )
        w = result.w
        eta = w[: 3 * (N + 1)].reshape(N + 1, 3)
        x_r = w[3 * (N + 1) : 3 * (N + 1) + 2 * N].reshape(N, 2)
        return MidSolution(
            result.success,
            result.return_status,
            result.iterations,
            eta,
            x_r,
            w,
            result.lam_x,
            result.lam_g,
            result.cost,
            float(np.max(w[self._xi_slice], initial=0.0)),
            float(np.max(w[self._ashore_slice], initial=0.0)) / self.cfg.k_land,
        )
