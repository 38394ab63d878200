"""Transit planning on seeded random legs, not only the two it was tuned on (issue 20).

    python -m bench.transit_legs [--brattora 30] [--ravnkloa 10] [--seed 20] [--no-baseline]

Legs: start and goal in water with the map's clearance r_c and joined by water that keeps it, 80-600 m
apart (as far as the harbour allows), random headings, wind 0-8 m/s from a random direction. Each leg
is planned with Paper F's pipeline (the product's) and, unless --no-baseline, cold-started (the
energy baseline); per leg the status, wall and CPU seconds, Ipopt iterations and energy against the
cold start, then p50/p95/max over the set and every failure. Solvers are built on a leg's first use
of their size class; the table is of the second plan of each leg, and the first plan's wall seconds
are shown beside it. On a shared machine read the CPU seconds and iterations (the load is printed).

Goals (issue 20): no failure or timeout; wall p95 <= 5 s, max <= 10 s, p50 <= 2 s as the stretch;
Paper F's energy within 2 % of the cold start's on every leg.
"""

from __future__ import annotations

import argparse
import math
from dataclasses import dataclass

import numpy as np
import shapely

from bench.transit import DEADLINE_S, Timed, load_line, planned_twice
from maps import HarbourMap, load_map
from planners.transit import Pipeline, TransitProblem, plan_transit
from planners.transit.problem import check_poses
from planners.types import PlanResult, PlanStatus

LEG_M = (80.0, 600.0)  # issue 20's leg lengths
WIND_MS = (0.0, 8.0)  # issue 20's wind speeds
GOALS = {"p50": 2.0, "p95": 5.0, "max": 10.0}  # wall s per leg (issue 20)
ENERGY_GOAL = 0.02  # Paper F's energy at most 2 % above the baseline's


@dataclass(frozen=True)
class Leg:
    harbour: HarbourMap
    start: np.ndarray  # [north, east, psi]
    goal: np.ndarray
    wind_ne: tuple[float, float]  # m/s it blows towards

    def problem(self) -> TransitProblem:
        return TransitProblem(self.harbour, self.start, self.goal, wind_ne=self.wind_ne)

    def __str__(self) -> str:
        (n0, e0, h0), (n1, e1, h1) = self.start, self.goal
        speed, towards = math.hypot(*self.wind_ne), math.degrees(math.atan2(self.wind_ne[1], self.wind_ne[0]))
        return (
            f"({n0:6.1f}, {e0:6.1f}, {math.degrees(h0) % 360:3.0f}) -> ({n1:6.1f}, {e1:6.1f}, "
            f"{math.degrees(h1) % 360:3.0f}) wind {speed:3.1f} from {(towards + 180) % 360:3.0f}"
        )


def random_legs(harbour: HarbourMap, count: int, rng: np.random.Generator) -> list[Leg]:
    """`count` legs as the module docstring says, drawn by rejection from the map's boundary box."""
    probe = TransitProblem(harbour, np.zeros(3), np.zeros(3))
    assert probe.clearance_m is not None
    open_water = harbour.water.buffer(-probe.clearance_m)
    parts = list(getattr(open_water, "geoms", [open_water]))
    south, west, north, east = harbour.boundary.bounds
    span = math.hypot(north - south, east - west)
    shortest, longest = LEG_M[0], min(LEG_M[1], 0.8 * span)

    def pose() -> np.ndarray:
        return np.array([rng.uniform(south, north), rng.uniform(west, east), rng.uniform(-math.pi, math.pi)])

    legs: list[Leg] = []
    while len(legs) < count:
        start, goal = pose(), pose()
        if not shortest <= np.hypot(*(goal[:2] - start[:2])) <= longest:
            continue
        speed, towards = rng.uniform(*WIND_MS), rng.uniform(-math.pi, math.pi)
        leg = Leg(harbour, start, goal, (speed * math.cos(towards), speed * math.sin(towards)))
        joined = any(p.contains(shapely.Point(start[:2])) and p.contains(shapely.Point(goal[:2])) for p in parts)
        if joined and check_poses(leg.problem()) is None:
            legs.append(leg)
    return legs


@dataclass(frozen=True)
class Row:
    leg: Leg
    timed: Timed  # Paper F's pipeline, planned twice
    baseline: PlanResult | None  # the cold start's


def measure(leg: Leg, baseline: bool) -> Row:
    timed = planned_twice(leg.problem())
    cold = plan_transit(leg.problem(), deadline_s=DEADLINE_S, pipeline=Pipeline.COLD) if baseline else None
    return Row(leg, timed, cold)


def energy_excess(row: Row) -> float:
    """Paper F's energy over the cold start's, as a fraction (NaN without both)."""
    if (
        row.baseline is None
        or row.baseline.status is not PlanStatus.EXACT
        or row.timed.result.status is not PlanStatus.EXACT
    ):
        return math.nan
    return row.timed.result.energy_wh / row.baseline.energy_wh - 1.0


def _percent(fraction: float) -> str:
    return "-" if math.isnan(fraction) else f"{100 * fraction:+.1f} %"


def summary(rows: list[Row]) -> list[str]:
    """p50/p95/max of wall and CPU seconds and iterations, the goals, the failures."""
    wall = np.array([r.timed.wall_s for r in rows])
    cpu = np.array([r.timed.cpu_s for r in rows])
    iterations = np.array([r.timed.iterations for r in rows])
    excess = np.array([energy_excess(r) for r in rows])
    failed = [r for r in rows if r.timed.result.status is not PlanStatus.EXACT]
    lines = [
        f"{len(rows)} legs: wall p50 {np.percentile(wall, 50):.2f} s  p95 {np.percentile(wall, 95):.2f} s  "
        f"max {wall.max():.2f} s | CPU p50 {np.percentile(cpu, 50):.2f}  p95 {np.percentile(cpu, 95):.2f}  "
        f"max {cpu.max():.2f} s | iterations p50 {np.percentile(iterations, 50):.0f}  max {iterations.max()}",
        "goals (wall): "
        + ", ".join(
            f"{k} {v:g} s {'met' if (wall.max() if k == 'max' else np.percentile(wall, int(k[1:]))) <= v else 'missed'}"
            for k, v in GOALS.items()
        ),
        f"failures and timeouts: {len(failed)}"
        + "".join(f"\n  {r.leg}: {r.timed.result.status.value}, {r.timed.result.message}" for r in failed),
    ]
    if np.isfinite(excess).any():
        worst = int(np.nanargmax(excess))
        lines.append(
            f"energy against the cold start: p50 {100 * np.nanpercentile(excess, 50):+.1f} %, max "
            f"{100 * excess[worst]:+.1f} % ({rows[worst].leg}); over {100 * ENERGY_GOAL:g} % on "
            f"{int(np.sum(excess > ENERGY_GOAL))} legs"
        )
    return lines


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(
        prog="python -m bench.transit_legs", description="Transit planning on seeded random legs."
    )
    parser.add_argument("--brattora", type=int, default=30, help="random legs on Brattøra (default 30)")
    parser.add_argument("--ravnkloa", type=int, default=10, help="random legs on Ravnkloa (default 10)")
    parser.add_argument("--seed", type=int, default=20, help="the legs' seed (default 20)")
    parser.add_argument("--no-baseline", action="store_true", help="skip the cold-started energy baseline")
    args = parser.parse_args(argv)
    rng = np.random.default_rng(args.seed)
    legs = random_legs(load_map("brattora"), args.brattora, rng) + random_legs(load_map("ravnkloa"), args.ravnkloa, rng)
    print(load_line())
    print(f"{'map':<9} {'leg':<66} {'status':<9} {'wall s':>6} {'CPU s':>6} {'iters':>5} {'first s':>7} {'vs cold':>7}")
    rows = []
    for leg in legs:
        row = measure(leg, baseline=not args.no_baseline)
        rows.append(row)
        t = row.timed
        print(
            f"{leg.harbour.id:<9} {leg!s:<66} {t.result.status.value:<9} {t.wall_s:6.2f} {t.cpu_s:6.2f} "
            f"{t.iterations:5d} {t.first_s:7.2f} {_percent(energy_excess(row)):>7}",
            flush=True,
        )
    for harbour in dict.fromkeys(r.leg.harbour.id for r in rows):
        print(f"-- {harbour}")
        print("\n".join(summary([r for r in rows if r.leg.harbour.id == harbour])))
    print("-- all")
    print("\n".join(summary(rows)))


if __name__ == "__main__":
    main()
