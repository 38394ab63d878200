"""The transit planner (OMPL's planner): a TransitProblem in, a PlanResult out; failure is a status.

    plan_transit(problem, *, deadline_s=inf, on_progress=None, pipeline=Pipeline.PAPER_F) -> PlanResult

The deadline is for planning, not for building: a size class's solvers are built on their first plan
(seconds of CPU each, planners.transit.ocp) unless planners.prebuild built them ahead, and that time,
or the time spent waiting for a build under way in this process, extends the deadline, so a plan asked
for before its solvers exist waits for them instead of timing out because of them (issue 20). The
result's solve_times say it: search_s, build_s and ocp_s (the solve alone).

Pipelines, one code path with the stage-1 guess and the transcription as the differences:
    PAPER_F   hybrid A* warm start (straightened in its corridor), collocation, free final time (Paper F),
              solved on a coarse grid first and then on the full one (config.COARSE_FACTOR)
    COLD      the same corridor and OCP without an initial guess: Ipopt starts from zero with its default
              barrier, as Paper C's cold start did (Paper F's corridor needs the search, so only the guess
              is taken away)
    PAPER_C   grid A*, waypoint reduction, arcs with artificial speed; multiple-shooting RK4, fixed final
              time (Paper C; its ellipses replaced by the same corridor so that only the method differs)
"""

from __future__ import annotations

import dataclasses
import enum
import logging
import math
import time
from collections.abc import Callable

import numpy as np

from planners.symbolic import SYMBOLIC
from planners.transit.clearance import clearance_raster
from planners.transit.config import (
    BUILD_SHOWN_S,
    COARSE_FACTOR,
    COLD,
    COLLOCATION_DEGREE,
    FINE_MAX_ITERATIONS,
    FROM_PATH,
    INTERVAL_CLASSES,
    OUTPUT_STEP_S,
    PAPER_C_RK4_STEPS,
    STEP_S,
    WARM,
)
from planners.transit.corridor import corridor, half_planes
from planners.transit.ocp import OCPInput, TransitOCP, sample_solution, transit_ocp
from planners.transit.paper_c import paper_c_guess
from planners.transit.problem import TransitProblem, check_poses
from planners.transit.search import hybrid_a_star
from planners.transit.transcription import Collocation, MultipleShooting
from planners.transit.warm_start import ramped, straightened
from planners.types import PlanResult, PlanStatus, Trajectory
from vessel.angles import wrap_angle
from vessel.kinetics import state_dot

log = logging.getLogger(__name__)


OUTCOMES = {PlanStatus.EXACT: "solved", PlanStatus.TIMEOUT: "timeout", PlanStatus.INFEASIBLE: "failed"}
"""How the progress messages name a stage-2 solve's end."""


class Pipeline(enum.Enum):
    PAPER_F = "paper_f"
    COLD = "cold"
    PAPER_C = "paper_c"


def plan_transit(
    problem: TransitProblem,
    *,
    deadline_s: float = math.inf,
    on_progress: Callable[[str], None] | None = None,
    pipeline: Pipeline = Pipeline.PAPER_F,
) -> PlanResult:
    """Plan from problem.start to problem.goal, both at rest, within deadline_s seconds of wall time."""
    started = time.monotonic()
    deadline = started + deadline_s

    def progress(message: str) -> None:
        log.info("transit plan (%s): %s", pipeline.value, message)
        if on_progress is not None:
            on_progress(message)

    invalid = check_poses(problem)
    if invalid is not None:
        return PlanResult(invalid[0], None, message=invalid[1])
    start, goal = np.asarray(problem.start, float), np.asarray(problem.goal, float)
    assert problem.clearance_m is not None  # TransitProblem.__post_init__ sets it
    raster = clearance_raster(problem.harbour, problem.clearance_m)

    # ---- stage 1: the warm start
    progress("stage 1, search")
    if pipeline is Pipeline.PAPER_C:
        guess = paper_c_guess(start, goal, raster)
        outcome = "found" if guess is not None else "exhausted"
    else:
        search = hybrid_a_star(start, goal, problem.wind_ne, raster, deadline)
        outcome, guess = search.outcome, search.guess()
    search_s = time.monotonic() - started
    if outcome != "found":
        status = PlanStatus.TIMEOUT if outcome == "timeout" else PlanStatus.INFEASIBLE
        sentence = (
            "The search ran out of time."
            if outcome == "timeout"
            else f"No route keeps {problem.clearance_m:g} m from land between the start and the goal."
        )
        return PlanResult(
            status, None, message=sentence, solve_times={"search_s": search_s, "build_s": 0.0, "ocp_s": 0.0}
        )
    assert guess is not None  # found
    t_guess, x_guess, tau_guess = ramped(*guess)
    tf_guess = float(t_guess[-1])
    N = interval_count(tf_guess)
    X_guess, U_guess = resample(t_guess, x_guess, tau_guess, N)
    progress(f"stage 1 done in {search_s:.2f} s: {tf_guess:.0f} s of warm start, {N} intervals")

    # ---- stage 2: the OCP in the corridor about the warm start
    A_n, A_e, b = half_planes(corridor(problem.harbour, X_guess[:2].T), problem.clearance_m)
    ocp_input = OCPInput(
        x0=np.r_[start, 0.0, 0.0, 0.0],
        xf=np.r_[goal, 0.0, 0.0, 0.0],
        wind_ne=np.asarray(problem.wind_ne, float),
        half_planes=(A_n, A_e, b),
        tf_min=tf_guess if pipeline is Pipeline.PAPER_C else 0.0,
        tf_max=tf_guess,
        X_guess=X_guess,
        U_guess=U_guess,
        tf_guess=tf_guess,
    )
    method = MultipleShooting(PAPER_C_RK4_STEPS) if pipeline is Pipeline.PAPER_C else Collocation(COLLOCATION_DEGREE)
    progress(f"stage 2, {type(method).__name__} OCP")
    building = time.monotonic()
    # SYMBOLIC from here to the end of the solves: waiting for it is waiting for a build under way in
    # this process (planners.prebuild's, or another plan's), so it counts as build time, and no other
    # build can take it between this plan's solves.
    with SYMBOLIC:
        built = solvers(pipeline, method, N)
        build_s = time.monotonic() - building
        deadline += build_s
        if pipeline is Pipeline.PAPER_F:
            coarse_ocp, fine_ocp = built
            out, iterations = _coarse_to_fine(ocp_input, coarse_ocp, fine_ocp, deadline)
        else:
            if (
                pipeline is Pipeline.COLD
            ):  # no guess: every variable where CasADi puts one without, at zero (t_f at t_f*)
                X_guess, U_guess = np.zeros_like(X_guess), np.zeros_like(U_guess)
            out = built[0].solve(_guessing(ocp_input, X_guess, U_guess, tf_guess), deadline)
            iterations = f"{out.iterations} iterations"
    times = {"search_s": search_s, "build_s": build_s, "ocp_s": time.monotonic() - building - build_s}
    waited = f" after {build_s:.2f} s building its solvers" if build_s >= BUILD_SHOWN_S else ""
    progress(f"stage 2 {OUTCOMES[out.status]} in {times['ocp_s']:.2f} s{waited}, {iterations}")
    if out.status is not PlanStatus.EXACT:
        sentence = (
            "The optimisation ran out of time."
            if out.status is PlanStatus.TIMEOUT
            else "The optimisation found no trajectory in the corridor."
        )
        return PlanResult(out.status, None, cost=out.objective, message=sentence, solve_times=times)
    trajectory = to_trajectory(*sample_solution(out, method, OUTPUT_STEP_S), problem.wind_ne)
    return PlanResult(
        PlanStatus.EXACT, trajectory, cost=out.objective, energy_wh=trajectory.energy_wh, solve_times=times
    )


def solvers(pipeline: Pipeline, method: Collocation | MultipleShooting, N: int) -> tuple[TransitOCP, ...]:
    """The stage-2 solvers a pipeline needs for N intervals, built on their first use: Paper F's coarse
    and fine ones, or the one OCP of the others."""
    if pipeline is Pipeline.PAPER_F:
        return transit_ocp(N // COARSE_FACTOR, method, FROM_PATH), transit_ocp(N, method, WARM)
    return (transit_ocp(N, method, WARM if pipeline is Pipeline.PAPER_C else COLD),)


def _coarse_to_fine(fine: OCPInput, coarse_ocp: TransitOCP, ocp: TransitOCP, deadline: float):
    """Paper F's stage 2 solved twice: on every COARSE_FACTOR-th interval boundary from the straightened
    search path (its corridor regions the same), then on the full grid from that solution, sampled
    along its collocation polynomials, with Paper F's mu_init; if that has not converged in
    FINE_MAX_ITERATIONS, once more from the solution's path at rest. See config.COARSE_FACTOR."""
    N = fine.U_guess.shape[1]
    method, every = Collocation(COLLOCATION_DEGREE), slice(None, None, COARSE_FACTOR)
    X_path, U_path = straightened(
        fine.X_guess[:, every], tuple(a[:, every] for a in fine.half_planes), fine.tf_guess * COARSE_FACTOR / N
    )
    coarse = dataclasses.replace(fine, half_planes=tuple(a[:, every] for a in fine.half_planes))
    out = coarse_ocp.solve(_guessing(coarse, X_path, U_path, fine.tf_guess), deadline)
    if out.status is not PlanStatus.EXACT:
        return out, f"{out.iterations} iterations on the coarse grid"
    X, U = resample(*sample_solution(out, method, out.tf / (N * 4)), N)
    refined = ocp.solve(_guessing(fine, X, U, out.tf), deadline, FINE_MAX_ITERATIONS)
    iterations = out.iterations + refined.iterations
    if refined.status is PlanStatus.TIMEOUT and time.monotonic() < deadline:  # the iteration cap, not the deadline
        X[3:], U = 0.0, np.zeros_like(U)
        refined = ocp.solve(_guessing(fine, X, U, out.tf), deadline)
        iterations += refined.iterations
    return refined, f"{iterations} iterations ({out.iterations} on the coarse grid)"


def _guessing(p: OCPInput, X: np.ndarray, U: np.ndarray, tf: float) -> OCPInput:
    """p with the initial guess X, U, tf, and the goal's heading unwrapped next to the guess's end."""
    psi_goal = X[2, -1] + wrap_angle(p.xf[2] - X[2, -1])
    return dataclasses.replace(p, xf=np.r_[p.xf[:2], psi_goal, p.xf[3:]], X_guess=X, U_guess=U, tf_guess=tf)


def interval_count(tf: float) -> int:
    """The smallest size class with N >= floor(t_f*/h*) + 1 (Paper F §IV-B), so that h <= h*."""
    needed = math.floor(tf / STEP_S) + 1
    return next((n for n in INTERVAL_CLASSES if n >= needed), INTERVAL_CLASSES[-1])


def resample(t: np.ndarray, x: np.ndarray, tau: np.ndarray, N: int) -> tuple[np.ndarray, np.ndarray]:
    """The warm start on the OCP's grid t_k = k t_f*/N: states (6, N+1), inputs at interval starts (3, N)."""
    t_k = np.linspace(0.0, t[-1], N + 1)
    X = np.array([np.interp(t_k, t, column) for column in x.T])
    U = np.array([np.interp(t_k[:-1], t, column) for column in tau.T])
    return X, U


def to_trajectory(t: np.ndarray, x: np.ndarray, tau: np.ndarray, wind_ne) -> Trajectory:
    """Samples with nu_dot from the planning model (the DP controller's feed-forward, Paper E §3.4)."""
    nu_dot = np.array([state_dot(xi, ti, wind_ne)[3:6] for xi, ti in zip(x, tau, strict=True)])
    return Trajectory(t=t, eta=x[:, :3], nu=x[:, 3:6], nu_dot=nu_dot, tau=tau)
