"""The one NLP layer under the transit, docking and colav OCPs: Ipopt set-ups, deadline, result, status.

    Profile(max_iter, tol, max_cpu_s, mu_init, mumps).warmed(mu_init, bound_push, ...)   one Ipopt set-up
    Nlp(name, problem, profiles, deadline=False, simple_bounds=False)   one nlpsol per profile, built once
        .solve(profile, x0, p, lbx, ubx, lbg, ubg, lam_x0, lam_g0, deadline, max_iterations) -> NlpResult
    from_opti(opti, parameters) -> (problem, bounds)   an Opti's NLP expanded to SX; lbg, ubg of p
    indices(opti, *variables) / dual_indices(opti, *constraints)   where they sit in w and in g
    shifted(vector, time_blocks, intervals)          a receding horizon's warm start, moved on in time
    NlpResult(w, lam_x, lam_g, cost, return_status, success, iterations, violation, solve_s).status
    plan_status(return_status, success) -> PlanStatus

An OCP states its problem (Opti or raw SX, rockit's and CasADi's examples' order) and its profiles'
values (its config.py: thesis values cited, the rest named as choices); this module turns them into
solvers. A problem's solvers are built once and share one lock: a numeric solve needs no other
(planners.symbolic); warm starts and stats belong to the solver.
"""

from __future__ import annotations

import dataclasses
import math
import threading
import time
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field

import casadi as ca
import numpy as np

from planners.types import PlanStatus

IPOPT_STOPS = frozenset(
    {"Maximum_CpuTime_Exceeded", "Maximum_Iterations_Exceeded", "Maximum_WallTime_Exceeded", "User_Requested_Stop"}
)
"""Ipopt's return statuses for a solve stopped by a limit: its own, or the Deadline callback's."""


def plan_status(return_status: str, success: bool) -> PlanStatus:
    """EXACT if solved; TIMEOUT if a limit (iterations, CPU, the deadline) came first; else INFEASIBLE."""
    if success:
        return PlanStatus.EXACT
    return PlanStatus.TIMEOUT if return_status in IPOPT_STOPS else PlanStatus.INFEASIBLE


@dataclass(frozen=True)
class Profile:
    """One Ipopt set-up; None leaves Ipopt's default. Warm profiles start from a given primal (and dual)
    point with a small barrier (Paper F §IV-B's mu_init = 1e-6)."""

    max_iter: int
    tol: float | None = None
    max_cpu_s: float | None = None
    mu_init: float | None = None
    mumps: Mapping[str, int] = field(default_factory=dict, hash=False)  # MUMPS's ordering and scalings
    warm_start: bool = False  # warm_start_init_point: Ipopt takes the given multipliers too
    bound_push: float | None = None  # warm_start_bound_push and warm_start_mult_bound_push
    slack_bound_push: float | None = None  # warm_start_slack_bound_push

    def warmed(self, mu_init: float, bound_push: float, **changes) -> Profile:
        """This profile starting warm: from the given point and multipliers, at barrier mu_init."""
        return dataclasses.replace(self, warm_start=True, mu_init=mu_init, bound_push=bound_push, **changes)

    def ipopt(self) -> dict:
        options = {"print_level": 0, "sb": "yes", "max_iter": self.max_iter, **self.mumps}
        for name, value in (("tol", self.tol), ("max_cpu_time", self.max_cpu_s), ("mu_init", self.mu_init)):
            if value is not None:
                options[name] = value
        if self.warm_start:
            options["warm_start_init_point"] = "yes"
        if self.bound_push is not None:
            options["warm_start_bound_push"] = options["warm_start_mult_bound_push"] = self.bound_push
        if self.slack_bound_push is not None:
            options["warm_start_slack_bound_push"] = self.slack_bound_push
        return options


@dataclass(frozen=True)
class NlpResult:
    """One solve: the primal point w, its multipliers, and how it ended."""

    w: np.ndarray
    lam_x: np.ndarray  # bound multipliers
    lam_g: np.ndarray  # constraint multipliers
    cost: float
    return_status: str  # Ipopt's
    success: bool
    iterations: int
    violation: float  # largest violation of any bound or constraint (the NLP's own units)
    solve_s: float  # wall seconds of the solver call

    @property
    def status(self) -> PlanStatus:
        return plan_status(self.return_status, self.success)


class Deadline(ca.Callback):
    """Ipopt's iteration callback: a non-zero return stops the solve (CasADi: User_Requested_Stop), at
    the deadline (a time.monotonic() instant) or after `iterations_left` more iterations."""

    def __init__(self, nx: int, ng: int, np_: int):
        ca.Callback.__init__(self)
        self.sizes = {"x": nx, "lam_x": nx, "g": ng, "lam_g": ng, "f": 1, "lam_p": np_}
        self.deadline, self.iterations_left = math.inf, math.inf
        self.construct("deadline", {})

    def get_n_in(self):
        return ca.nlpsol_n_out()

    def get_n_out(self):
        return 1

    def get_name_in(self, i):
        return ca.nlpsol_out(i)

    def get_name_out(self, i):
        return "stop"

    def get_sparsity_in(self, i):
        return ca.Sparsity.dense(self.sizes.get(ca.nlpsol_out(i), 0), 1)

    def eval(self, _args):
        self.iterations_left -= 1
        return [1.0 if time.monotonic() > self.deadline or self.iterations_left < 0 else 0.0]


class Nlp:
    """One NLP {x, p, f, g} (SX) with a built Ipopt solver per profile. `deadline`: solves take a wall
    deadline and an iteration budget (Deadline); `simple_bounds`: constraints on a lone variable become
    its bounds (CasADi's detect_simple_bounds)."""

    def __init__(
        self,
        name: str,
        problem: dict,
        profiles: Mapping[str, Profile],
        *,
        deadline: bool = False,
        simple_bounds: bool = False,
    ):
        self.nx, self.ng = problem["x"].numel(), problem["g"].numel()
        options: dict = {"print_time": False}
        self._deadline = None
        if deadline:
            self._deadline = Deadline(self.nx, self.ng, problem["p"].numel())
            options |= {"iteration_callback": self._deadline, "iteration_callback_step": 1}
        if simple_bounds:
            options["detect_simple_bounds"] = True
        self._solvers = {
            key: ca.nlpsol(f"{name}_{key}", "ipopt", problem, options | {"ipopt": profile.ipopt()})
            for key, profile in profiles.items()
        }
        self._lock = threading.Lock()  # one solver per profile, shared by every caller across threads

    def solve(
        self,
        profile: str,
        x0: np.ndarray,
        p: np.ndarray,
        *,
        lbg: np.ndarray,
        ubg: np.ndarray,
        lbx: np.ndarray | float = -np.inf,
        ubx: np.ndarray | float = np.inf,
        lam_x0: np.ndarray | None = None,
        lam_g0: np.ndarray | None = None,
        deadline: float = math.inf,
        max_iterations: float = math.inf,
    ) -> NlpResult:
        """Solve from x0 (and, warm, the multipliers); with a Deadline, stop at `deadline` (a
        time.monotonic() instant) or after `max_iterations`."""
        solver = self._solvers[profile]
        args = dict(x0=x0, p=p, lbx=lbx, ubx=ubx, lbg=lbg, ubg=ubg)
        if lam_x0 is not None:
            args["lam_x0"] = lam_x0
        if lam_g0 is not None:
            args["lam_g0"] = lam_g0
        with self._lock:
            if self._deadline is not None:
                self._deadline.deadline, self._deadline.iterations_left = deadline, max_iterations
            started = time.perf_counter()
            out = solver(**args)
            solve_s = time.perf_counter() - started
            stats = solver.stats()
        w, g, lam_x, lam_g = (np.asarray(out[key]).ravel() for key in ("x", "g", "lam_x", "lam_g"))
        lbx, ubx = np.broadcast_to(lbx, w.shape), np.broadcast_to(ubx, w.shape)
        violation = float(max(np.max(np.maximum(lbg - g, g - ubg), initial=0.0), np.max(lbx - w), np.max(w - ubx), 0.0))
        return NlpResult(
            w,
            lam_x,
            lam_g,
            float(out["f"]),
            str(stats["return_status"]),
            bool(stats["success"]),
            int(stats["iter_count"]),
            violation,
            solve_s,
        )


@dataclass(frozen=True)
class TimeBlock:
    """A matrix of decision variables or of constraints laid out in time: where each entry sits in its
    vector (w or g), its columns running in time, `per_interval` of them to a control interval."""

    at: np.ndarray  # (rows, cols) indices
    per_interval: int


def shifted(vector: np.ndarray, blocks: Sequence[TimeBlock], intervals: float) -> np.ndarray:
    """A receding horizon's warm start: the vector with each time block moved `intervals` control
    intervals earlier, interpolating linearly between intervals for a fractional shift; its last column
    fills the freed tail (the plan holds its end)."""
    whole, part = divmod(intervals, 1.0)
    moved = vector.copy()
    for block in blocks:
        cols = block.at.shape[1]
        base = np.minimum(np.arange(cols) + int(whole) * block.per_interval, cols - 1)
        after = np.minimum(base + block.per_interval, cols - 1)
        moved[block.at] = (1 - part) * vector[block.at[:, base]] + part * vector[block.at[:, after]]
    return moved


def from_opti(opti: ca.Opti, parameters: ca.MX) -> tuple[dict, ca.Function]:
    """An Opti's NLP in the decision vector opti.x and the parameter vector `parameters` (its
    parameters stacked), expanded to scalar expressions: SX derivatives evaluate about 3x faster than
    MX ones, a price paid once, at the build. And its constraint bounds as a function of `parameters`."""
    nlp = ca.Function("nlp", [opti.x, parameters], [opti.f, opti.g]).expand()
    w, p = ca.SX.sym("w", opti.nx), ca.SX.sym("p", parameters.numel())
    f, g = nlp(w, p)
    return {"x": w, "p": p, "f": f, "g": g}, ca.Function("bounds", [parameters], [opti.lbg, opti.ubg])


def indices(opti: ca.Opti, *variables: ca.MX) -> list[np.ndarray]:
    """Where each of an Opti's variables sits in its decision vector w: an index array of its shape."""
    where = ca.Function("indices", [opti.x], list(variables))(np.arange(opti.nx, dtype=float))
    return [np.asarray(a, dtype=int).reshape(v.shape) for a, v in zip(_listed(where), variables, strict=True)]


def dual_indices(opti: ca.Opti, *constraints: ca.MX) -> list[np.ndarray]:
    """Where each constraint (as given to subject_to) sits in g: an index array, one entry a row."""
    where = ca.Function("dual_indices", [opti.lam_g], [opti.dual(c) for c in constraints])(
        np.arange(opti.ng, dtype=float)
    )
    return [np.asarray(a, dtype=int).ravel() for a in _listed(where)]


def _listed(values) -> list:
    return list(values) if isinstance(values, (list, tuple)) else [values]
