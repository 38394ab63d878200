"""Docking from random starts, not only the benchmarked one (issue 20 item 1): at every berth of
Brattøra and Ravnkloa, seeded starts 15-60 m from it, at rest, any heading, the hull in water and
clear of land; per start the docking MPC's closed loop (as bench.docking's, replans every second, in
Paper E's weather) for DURATION_S. Prints per start whether it docked and when, its final errors and
clearance, then over all starts the cold solves' (each start's first plan) and the warm replans'
wall time p50/p95/max against issue 20's goals (cold p95 <= 0.5 s, warm p95 <= 100 ms), and the
failures. The solver is built before the first timed plan (its build is not a solve).

    python -m bench.docking_starts [--starts-per-berth 4] [--seed 0]
"""

from __future__ import annotations

import argparse
import math
from collections import defaultdict

import numpy as np
from shapely.geometry import Polygon

from bench.docking import _report, timing
from maps import load_map
from maps.harbour import HarbourMap
from planners.docking import DockingMPC, DockingProblem
from planners.docking.ocp import DockingOCP
from tests.utils.docking import run_docking
from vessel.footprint import footprint_ned

MAPS = ("brattora", "ravnkloa")
DISTANCE_M = (15.0, 60.0)  # issue 20: starts 15-60 m from each berth
LAND_CLEARANCE_M = 3.0
"""Choice: a start's hull at least this far from land (a vessel does not start a docking touching a quay)."""
DURATION_S = 120.0
REPLAN_PERIOD_S = 1.0
GOALS_S = {"cold": 0.5, "warm": 0.1}  # issue 20: p95 of a cold solve and of a warm replan


def random_starts(harbour: HarbourMap, goal: np.ndarray, count: int, rng: np.random.Generator) -> list[np.ndarray]:
    """`count` poses DISTANCE_M from the berth's position, any heading, the hull in water and clear of land."""
    starts: list[np.ndarray] = []
    while len(starts) < count:
        distance, bearing, heading = (
            rng.uniform(*DISTANCE_M),
            rng.uniform(-math.pi, math.pi),
            rng.uniform(-math.pi, math.pi),
        )
        eta = np.array([goal[0] + distance * math.cos(bearing), goal[1] + distance * math.sin(bearing), heading])
        hull = footprint_ned(*eta)
        if harbour.is_in_water(hull) and harbour.land.distance(Polygon(hull)) >= LAND_CLEARANCE_M:
            starts.append(eta)
    return starts


def main() -> None:
    parser = argparse.ArgumentParser(prog="python -m bench.docking_starts", description=(__doc__ or "").split("\n")[0])
    parser.add_argument("--starts-per-berth", type=int, default=4)
    parser.add_argument("--seed", type=int, default=0)
    args, _ = parser.parse_known_args()
    rng = np.random.default_rng(args.seed)
    cases = []
    for map_id in MAPS:
        harbour = load_map(map_id)
        for berth_id, berth in harbour.berths.items():
            problem = DockingProblem(harbour, berth.eta)
            starts = random_starts(harbour, berth.eta, args.starts_per_berth, rng)
            DockingMPC(problem).replan(0.0, starts[0], np.zeros(3), np.empty((0, 2)))  # any build, untimed
            cases += [(f"{map_id}/{berth_id}", problem, start) for start in starts]
    samples: dict[str, list[tuple[float, float, int]]] = defaultdict(list)
    DockingOCP.solve = timing(samples)
    failures: list[str] = []
    for berth_name, problem, start in cases:
        run = run_docking(problem, start, DURATION_S, replan_period_s=REPLAN_PERIOD_S)
        position, heading, speed = run.errors(problem.goal)
        docked, clearance = run.docked_at(problem.goal), min(run.clearance_m)
        name = (
            f"{berth_name} from ({start[0]:.0f}, {start[1]:.0f}, {math.degrees(start[2]):.0f} deg), "
            f"{np.hypot(*(start[:2] - problem.goal[:2])):.0f} m"
        )
        print(
            f"{name}: docked at {'never' if docked is None else f'{docked:.0f} s'}; final error "
            f"{position:.2f} m, {heading:.1f} deg, {speed:.2f} m/s; min clearance {clearance:.2f} m; "
            f"{sum(1 for r in run.results if not r)} of {len(run.results)} replans failed",
            flush=True,
        )
        if docked is None or clearance <= 0.0:
            failures.append(name)
    for kind, goal_s in GOALS_S.items():
        _p50, p95 = _report(kind, samples[kind])
        print(f"  {kind} goal p95 <= {1e3 * goal_s:g} ms: {'met' if p95 <= 1e3 * goal_s else 'missed'}", flush=True)
    print(f"not docked or in contact: {len(failures)}" + "".join(f"\n  {f}" for f in failures), flush=True)


if __name__ == "__main__":
    main()
