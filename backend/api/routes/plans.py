"""Planning queries: pure computations on a map, commanding nothing, so an observer token suffices.

`POST /plans/transit` runs Paper F's planner (planners.transit). Its seconds of CPU run in a planner
worker process (backend.plan_pool), awaited, so the event loop keeps serving telemetry and no plan
shares a process with a 10 Hz loop; progress goes to the workers' log. A start or goal that cannot
be planned from is a 422 with the planner's sentence; an unreachable goal or a spent time budget (the
time queued counts, but not waiting for a solver's build) is a 200 whose status says so, with no points.

`POST /plans/docking` runs one solve of Paper G's docking MPC (planners.docking) from the start at
rest, and returns the convex set it kept to; a goal outside that set gives status "approximate" and
a plan that stops short of it.

Both are 503 with a sentence and Retry-After while the planners are busy (PLAN_MAX_WAITING plans
waiting) or when a worker died during the plan.
"""

from __future__ import annotations

import math
import time

import numpy as np
from fastapi import APIRouter, HTTPException, status

from backend import plan_jobs
from backend.api.deps import CurrentObserver, ServicesDep
from backend.api.schemas import DockingPlanCreate, DockingPlanPublic, PlanStages, TransitPlanCreate, TransitPlanPublic
from backend.views import convex_set_public, trajectory_points
from maps import MapNotFound, load_map
from planners.types import PlanResult, PlanStatus
from vessel.wind import wind_ne_from

router = APIRouter(prefix="/plans", tags=["plans"])
BUSY = {503: {"description": "The planners are busy, or a worker stopped during the plan; try again after Retry-After"}}


@router.post(
    "/transit",
    response_model=TransitPlanPublic,
    responses={422: {"description": "Unknown map, or a start or goal outside the map, on land or too near it"}, **BUSY},
)
async def plan_transit_leg(body: TransitPlanCreate, _role: CurrentObserver, services: ServicesDep) -> TransitPlanPublic:
    """An energy-optimal trajectory from start to goal, at rest at both, keeping clearance_m from land."""
    asked_at = time.monotonic()
    _harbour(body.map)
    wind = body.wind
    wind_ne = wind_ne_from(wind.speed, math.radians(wind.from_deg)) if wind is not None else (0.0, 0.0)
    start, goal = ((p.north, p.east, p.psi) for p in (body.start, body.goal))
    result = await services.plans.run(
        plan_jobs.transit, body.map, start, goal, wind_ne, body.clearance_m, asked_at, body.time_budget_s
    )
    if result.status in (PlanStatus.INVALID_START, PlanStatus.INVALID_GOAL):
        raise HTTPException(status.HTTP_422_UNPROCESSABLE_CONTENT, result.message)
    return _public(result)


def _public(result: PlanResult) -> TransitPlanPublic:
    times = result.solve_times
    stages = PlanStages(
        search_s=times.get("search_s", 0.0), build_s=times.get("build_s", 0.0), ocp_s=times.get("ocp_s", 0.0)
    )
    trajectory = result.trajectory if result else None
    return TransitPlanPublic(
        points=trajectory_points(trajectory),
        duration_s=trajectory.duration_s if trajectory else 0.0,
        energy_wh=result.energy_wh if trajectory else 0.0,
        length_m=trajectory.length_m if trajectory else 0.0,
        solve_time_s=stages.search_s + stages.build_s + stages.ocp_s,
        status=result.status.value,
        stages=stages,
    )


@router.post(
    "/docking",
    response_model=DockingPlanPublic,
    responses={422: {"description": "Unknown map, or a start or goal on land or outside the map"}, **BUSY},
)
async def plan_docking(body: DockingPlanCreate, _role: CurrentObserver, services: ServicesDep) -> DockingPlanPublic:
    """A docking (or undocking) trajectory from start, at rest, towards goal inside the convex set about the start."""
    _harbour(body.map)
    start, goal = (np.array([p.north, p.east, p.psi]) for p in (body.start, body.goal))
    points = np.reshape(np.array(body.obstacle_points, dtype=float), (-1, 2))
    result, convex = await services.plans.run(plan_jobs.docking, body.map, start, goal, points)
    if result.status in (PlanStatus.INVALID_START, PlanStatus.INVALID_GOAL):
        raise HTTPException(status.HTTP_422_UNPROCESSABLE_CONTENT, result.message)
    trajectory = result.trajectory if result else None
    return DockingPlanPublic(
        points=trajectory_points(trajectory),
        duration_s=trajectory.duration_s if trajectory else 0.0,
        energy_wh=result.energy_wh if trajectory else 0.0,
        length_m=trajectory.length_m if trajectory else 0.0,
        solve_time_s=sum(result.solve_times.values()),
        status=result.status.value,
        convex_set=None if convex is None else convex_set_public(convex),
        message=result.message,
    )


def _harbour(map_id: str) -> None:
    """A 422 for an unknown map before a worker is asked (the server's maps are loaded once, cached)."""
    try:
        load_map(map_id)
    except MapNotFound as error:
        raise HTTPException(status.HTTP_422_UNPROCESSABLE_CONTENT, str(error)) from error
