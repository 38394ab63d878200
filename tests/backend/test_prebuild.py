"""Issue 20: a plan asked for while its solver is still being built ahead waits for that build, and
succeeds: the wait does not count against its time budget."""

from __future__ import annotations

import asyncio
import time

from backend import plan_jobs
from backend.plan_pool import PlanPool
from planners.transit.config import BUILD_SHOWN_S
from planners.types import PlanResult, PlanStatus

BUDGET_S = 8.0
"""The plan's time budget: about three times what the leg takes on a quiet machine (3 s)."""
BUILD_S = BUDGET_S + 1.0
"""The build it waits for is made longer than its whole budget, so a plan that counted the wait timed out."""
LEG = ((-200.0, -500.0, 0.0), (-100.0, -500.0, 0.0))  # Brattøra's open water, 83 s: 100 intervals
LEG_STEP = "transit 100"  # planners.prebuild's step that builds the leg's size class


def slow_build(step: str) -> None:
    """A prebuild step (in the worker) that takes longer than the plan's budget before building."""
    time.sleep(BUILD_S)
    plan_jobs.prebuild("brattora", step)


async def plan_while_building() -> tuple[PlanResult, float]:
    pool = PlanPool(1, 1, (plan_jobs.__name__,))
    try:
        pool.prebuild(slow_build, [LEG_STEP])
        await asyncio.sleep(0)  # the prebuild submits its step before the plan is asked
        asked = time.monotonic()
        result = await pool.run(plan_jobs.transit, "brattora", *LEG, (0.0, 0.0), None, asked, BUDGET_S)
        return result, time.monotonic() - asked
    finally:
        pool.close()


def test_a_plan_asked_while_its_solver_builds_waits_for_it_and_succeeds():
    result, answered_s = asyncio.run(plan_while_building())
    assert answered_s > BUILD_S  # it waited for the build under way...
    assert result.status is PlanStatus.EXACT, result.message  # ...and was not timed out because of it
    assert result.trajectory is not None and result.trajectory.duration_s > 0.0
    assert result.solve_times["build_s"] < BUILD_SHOWN_S  # its solver was the one it waited for
