"""The API's plans as jobs for a worker process: a map id and poses in, the planner's result out.

Only maps and planners are imported, so a worker starts without the bus or the web stack; each worker
keeps its loaded maps and built solvers between jobs, and builds the map's ahead when asked
(`prebuild`, planners.prebuild's steps, one job each).
"""

from __future__ import annotations

import logging
import math
import time

import numpy as np

from maps import load_map
from planners import prebuild as prebuilt
from planners.convex_set import ConvexSet
from planners.docking import DockingMPC, DockingProblem
from planners.transit import TransitProblem, plan_transit
from planners.types import PlanResult

log = logging.getLogger(__name__)

_built_until = -math.inf
"""When this worker's last prebuild step ended (time.monotonic()): a plan asked before then queued
behind a build (the steps come one at a time, so behind the one under way), which its deadline does
not count."""


def prebuild(map_id: str, step: str) -> float:
    """Build one of planners.prebuild's steps for plans on `map_id`; its wall seconds."""
    global _built_until
    started = time.monotonic()
    prebuilt.build(load_map(map_id), step)
    _built_until = time.monotonic()
    log.info("built %s in %.2f s", step, _built_until - started)
    return _built_until - started


def transit(
    map_id: str,
    start: tuple[float, float, float],
    goal: tuple[float, float, float],
    wind_ne: tuple[float, float],
    clearance_m: float | None,
    asked_at: float,
    budget_s: float,
) -> PlanResult:
    """Paper F's plan, done `budget_s` after `asked_at` (a time.monotonic() instant: the time spent
    queued counts, except waiting for a prebuild step, as the planner's own builds do not)."""
    problem = TransitProblem(load_map(map_id), np.array(start), np.array(goal), wind_ne, clearance_m)
    deadline_at = max(asked_at, _built_until) + budget_s
    return plan_transit(problem, deadline_s=max(0.0, deadline_at - time.monotonic()), on_progress=log.info)


def docking(
    map_id: str, start: np.ndarray, goal: np.ndarray, obstacle_points: np.ndarray
) -> tuple[PlanResult, ConvexSet | None]:
    """One solve of Paper G's docking MPC from start at rest, and the convex set it kept to."""
    mpc = DockingMPC(DockingProblem(load_map(map_id), goal))
    result = mpc.replan(0.0, start, np.zeros(3), obstacle_points)
    return result, mpc.convex_set
