"""The transit planner (OMPL's planner): a TransitProblem in, a PlanResult out; failure is a status.

    plan_transit(problem, *, deadline_s=inf, on_progress=None, pipeline=Pipeline.PAPER_F) -> PlanResult

Pipelines, one code path with the stage-1 guess and the transcription as the differences:
    PAPER_F   hybrid A* warm start (straightened in its corridor), collocation, free final time (Paper F)
    COLD      the same corridor and OCP, started from the straight line instead of the search (Paper F's
              corridor needs the search, so only the initial guess is taken away)
    PAPER_C   grid A*, waypoint reduction, arcs with artificial speed; multiple-shooting RK4, fixed final
              time (Paper C; its ellipses replaced by the same corridor so that only the method differs)
"""

from __future__ import annotations

import enum
import logging
import math
import time
from typing import Callable

import numpy as np

from planners.transit.clearance import clearance_raster
from planners.transit.config import (COLLOCATION_DEGREE, INTERVAL_CLASSES, MU_INIT_PATH, MU_INIT_WARM, OUTPUT_STEP_S,
                                     PAPER_C_RK4_STEPS, STEP_S)
from planners.transit.corridor import corridor, half_planes
from planners.transit.ocp import OCPInput, sample_solution, transit_ocp
from planners.transit.paper_c import paper_c_guess
from planners.transit.problem import TransitProblem, check_poses
from planners.transit.search import hybrid_a_star
from planners.transit.transcription import Collocation, MultipleShooting
from planners.transit.warm_start import ramped, straightened
from planners.types import PlanResult, PlanStatus, Trajectory
from vessel.angles import wrap_angle
from vessel.kinetics import state_dot

log = logging.getLogger(__name__)


class Pipeline(enum.Enum):
    PAPER_F = "paper_f"
    COLD = "cold"
    PAPER_C = "paper_c"


def plan_transit(problem: TransitProblem, *, deadline_s: float = math.inf,
                 on_progress: Callable[[str], None] | None = None,
                 pipeline: Pipeline = Pipeline.PAPER_F) -> PlanResult:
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
    raster = clearance_raster(problem.harbour, problem.clearance_m)

    # ---- stage 1: the warm start
    progress("stage 1, search")
    if pipeline is Pipeline.PAPER_C:
        guess = paper_c_guess(start, goal, raster)
        outcome = "found" if guess is not None else "exhausted"
    else:
        search = hybrid_a_star(start, goal, problem.wind_ne, raster, deadline)
        outcome, guess = search.outcome, (search.t, search.x, search.tau, search.moving)
    search_s = time.monotonic() - started
    if outcome != "found":
        status = PlanStatus.TIMEOUT if outcome == "timeout" else PlanStatus.INFEASIBLE
        sentence = ("The search ran out of time." if outcome == "timeout" else
                    f"No route keeps {problem.clearance_m:g} m from land between the start and the goal.")
        return PlanResult(status, None, message=sentence, solve_times={"search": search_s, "ocp": 0.0})
    t_guess, x_guess, tau_guess = ramped(*guess)
    tf_guess = float(t_guess[-1])
    N = interval_count(tf_guess)
    X_guess, U_guess = resample(t_guess, x_guess, tau_guess, N)
    progress(f"stage 1 done in {search_s:.2f} s: {tf_guess:.0f} s of warm start, {N} intervals")

    # ---- stage 2: the OCP in the corridor about the warm start
    A_n, A_e, b = half_planes(corridor(problem.harbour, X_guess[:2].T), problem.clearance_m)
    if pipeline is Pipeline.PAPER_F:
        X_guess, U_guess = straightened(X_guess, (A_n, A_e, b), tf_guess / N)
    elif pipeline is Pipeline.COLD:
        X_guess, U_guess = straight_line(start, goal, N, tf_guess)
    method = Collocation(COLLOCATION_DEGREE) if pipeline is not Pipeline.PAPER_C else MultipleShooting(PAPER_C_RK4_STEPS)
    ocp = transit_ocp(N, method, {Pipeline.PAPER_F: MU_INIT_PATH, Pipeline.COLD: None, Pipeline.PAPER_C: MU_INIT_WARM}[pipeline])
    psi_goal = X_guess[2, -1] + wrap_angle(goal[2] - X_guess[2, -1])
    progress(f"stage 2, {type(method).__name__} OCP")
    out = ocp.solve(OCPInput(
        x0=np.r_[start, 0.0, 0.0, 0.0], xf=np.r_[goal[:2], psi_goal, 0.0, 0.0, 0.0],
        wind_ne=np.asarray(problem.wind_ne, float), half_planes=(A_n, A_e, b),
        tf_min=tf_guess if pipeline is Pipeline.PAPER_C else 0.0, tf_max=tf_guess,
        X_guess=X_guess, U_guess=U_guess, tf_guess=tf_guess), deadline)
    times = {"search": search_s, "ocp": time.monotonic() - started - search_s}
    progress(f"stage 2 {out.outcome} in {out.solve_s:.2f} s, {out.iterations} iterations")
    if out.outcome != "solved":
        status = PlanStatus.TIMEOUT if out.outcome == "timeout" else PlanStatus.INFEASIBLE
        sentence = ("The optimisation ran out of time." if out.outcome == "timeout"
                    else "The optimisation found no trajectory in the corridor.")
        return PlanResult(status, None, cost=out.objective, message=sentence, solve_times=times)
    trajectory = to_trajectory(*sample_solution(out, method, OUTPUT_STEP_S), problem.wind_ne)
    return PlanResult(PlanStatus.EXACT, trajectory, cost=out.objective, energy_wh=trajectory.energy_wh,
                      solve_times=times)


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


def straight_line(start: np.ndarray, goal: np.ndarray, N: int, tf: float) -> tuple[np.ndarray, np.ndarray]:
    """The cold start: the pose moving evenly from start to goal, body velocity zero, no force."""
    s = np.linspace(0.0, 1.0, N + 1)
    end = np.r_[goal[:2], start[2] + wrap_angle(goal[2] - start[2])]
    X = np.zeros((6, N + 1))
    X[:3] = start[:, None] + s * (end - start)[:, None]
    return X, np.zeros((3, N))


def to_trajectory(t: np.ndarray, x: np.ndarray, tau: np.ndarray, wind_ne) -> Trajectory:
    """Samples with nu_dot from the planning model (the DP controller's feed-forward, Paper E §3.4)."""
    nu_dot = np.array([state_dot(xi, ti, wind_ne)[3:6] for xi, ti in zip(x, tau)])
    return Trajectory(t=t, eta=x[:, :3], nu=x[:, 3:6], nu_dot=nu_dot, tau=tau)
