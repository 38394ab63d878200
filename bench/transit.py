"""Transit planning on the Paper H Brattøra legs: Paper F's warm-started planner against the cold-started
OCP and the Paper C pipeline, in one run (issue 5).

    python -m bench.transit

Goals: each leg <= 5 s in total (thesis: 31 s), the OCP's time cut >= 80 % by the warm start (Paper C:
84 %), energy within 2 % of the best of the three. Each solver is built on its first plan and reused after
(CasADi builds it at its first solve), so every plan runs twice: the first time (with the build) is
shown as "first", the table is of the second. Times are wall seconds; on a shared machine they swing
with its load, so the CPU seconds and the Ipopt iterations of the second plan are shown too (the planner
runs on one thread), and the load average.
"""

from __future__ import annotations

import math
import os
import re
import time
from dataclasses import dataclass

import numpy as np

from maps import load_map
from planners.transit import Pipeline, TransitProblem, plan_transit
from planners.types import PlanResult

LEGS = {
    "transit 1": ((80.0, -10.0, -135.0), (-155.0, -430.0, 0.0)),  # Paper H Table III
    "transit 2": ((-155.0, -430.0, 180.0), (30.0, -70.0, 45.0)),
}
DEADLINE_S = 120.0


def _problem(leg) -> TransitProblem:
    start, goal = (np.array([n, e, math.radians(h)]) for n, e, h in leg)
    return TransitProblem(load_map("brattora"), start, goal)


@dataclass(frozen=True)
class Timed:
    """A problem planned twice: the first plan's wall s (with any solver build), the second's wall and
    CPU s, its Ipopt iterations (-1 if the planner did not say) and its result."""

    first_s: float
    wall_s: float
    cpu_s: float
    iterations: int
    result: PlanResult


def planned_twice(problem: TransitProblem, pipeline: Pipeline = Pipeline.PAPER_F) -> Timed:
    started = time.perf_counter()
    plan_transit(problem, deadline_s=DEADLINE_S, pipeline=pipeline)
    first = time.perf_counter() - started
    messages: list[str] = []
    wall, cpu = time.perf_counter(), time.process_time()
    result = plan_transit(problem, deadline_s=DEADLINE_S, pipeline=pipeline, on_progress=messages.append)
    wall, cpu = time.perf_counter() - wall, time.process_time() - cpu
    found = re.search(r"(\d+) iterations", " ".join(messages))  # planner's "stage 2 ... in s, n iterations"
    return Timed(first, wall, cpu, int(found.group(1)) if found else -1, result)


def load_line() -> str:
    """The machine's load, printed above every timing table (figures from a shared machine swing with it)."""
    return f"load average {' '.join(f'{load:.2f}' for load in os.getloadavg())} on {os.cpu_count()} cores"


def measure() -> list[tuple[str, str, float, float, int, PlanResult]]:
    """(leg, pipeline, first plan's wall s, second plan's CPU s, its Ipopt iterations, its result) per leg
    and pipeline."""
    rows = []
    for pipeline in Pipeline:
        for name, leg in LEGS.items():
            t = planned_twice(_problem(leg), pipeline)
            rows.append((name, pipeline.value, t.first_s, t.cpu_s, t.iterations, t.result))
    return rows


def main() -> None:
    rows = measure()
    print(load_line())
    print(
        f"{'leg':<10} {'pipeline':<8} {'status':<10} {'search s':>8} {'OCP s':>7} {'total s':>7} {'CPU s':>6} "
        f"{'iters':>5} {'first s':>7} {'energy Wh':>9} {'duration s':>10} {'length m':>8}"
    )
    for name, pipeline, first, cpu, iterations, r in rows:
        search, ocp = r.solve_times.get("search_s", math.nan), r.solve_times.get("ocp_s", math.nan)
        trajectory = r.trajectory if r else None
        duration = trajectory.duration_s if trajectory is not None else math.nan
        length = trajectory.length_m if trajectory is not None else math.nan
        print(
            f"{name:<10} {pipeline:<8} {r.status.value:<10} {search:8.2f} {ocp:7.2f} {search + ocp:7.2f} {cpu:6.2f} "
            f"{iterations:5d} {first:7.2f} {r.energy_wh:9.2f} {duration:10.1f} {length:8.1f}"
        )
    for name in LEGS:
        by = {p: r for n, p, _, _, _, r in rows if n == name}
        warm, cold = by[Pipeline.PAPER_F.value], by[Pipeline.COLD.value]
        best = min(r.energy_wh for r in by.values() if r)
        cut = 1 - warm.solve_times["ocp_s"] / cold.solve_times["ocp_s"]
        print(
            f"{name}: warm start cuts the OCP time by {100 * cut:.0f} % (goal >= 80 %); Paper F energy "
            f"{100 * (warm.energy_wh / best - 1):+.1f} % of the best (goal <= 2 %)"
        )


if __name__ == "__main__":
    main()
