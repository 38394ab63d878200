"""Docking MPC: per-replan solve time, warm and cold, p50/p95 (goal: warm p50 <= 50 ms, p95 <= 150 ms),
and the closed-loop docking time and final errors (issue 6).

    python -m bench.docking

Closed loop as in tests/planners/docking (Paper E's weather, Brattøra): docking from 43 m at the 10 s
period of the thesis and at the fastest period allowed (1 s), and undocking. Warm times are the
replans of those runs; cold times re-solve each replan's measured state from scratch.
"""

from __future__ import annotations

import math

import numpy as np

from maps import load_map
from planners.docking import DockingMPC, DockingProblem
from tests.utils.docking import run_docking

START = np.array([20.0, -45.0, math.radians(45.0)])
UNDOCK = np.array([80.0, -10.0, math.radians(-135.0)])  # Paper H Table III
DURATION_S = 150.0


def scenarios():
    brattora = load_map("brattora")
    dock, quay = brattora.berths["breakwater_quay"].eta, brattora.berths["brattora_quay"].eta
    yield "docking, replan every 10 s", DockingProblem(brattora, dock), START, 10.0
    yield "docking, replan every 1 s", DockingProblem(brattora, dock), START, 1.0
    yield "undocking, replan every 10 s", DockingProblem(brattora, UNDOCK), quay, 10.0


def main() -> None:
    warm_s, cold_s = [], []
    for name, problem, start, period in scenarios():
        run = run_docking(problem, start, DURATION_S, replan_period_s=period)
        warm = [r.solve_times["ocp_warm_s"] for r in run.results if "ocp_warm_s" in r.solve_times]
        fallbacks = sum("ocp_warm_s" in r.solve_times and "ocp_cold_s" in r.solve_times for r in run.results)
        warm_s += warm
        cold_s += [DockingMPC(problem).replan(t, eta, nu, points).solve_times["ocp_cold_s"]
                   for (t, eta, nu), points in list(zip(run.starts, run.points))[::max(1, round(10 / period))]]
        position, heading, speed = run.errors(problem.goal)
        docked = run.docked_at(problem.goal)
        print(f"{name}: docked at {docked if docked is None else f'{docked:.1f}'} s; final error {position:.3f} m, "
              f"{heading:.2f} deg, {speed:.3f} m/s; min clearance {min(run.clearance_m):.2f} m; "
              f"{len(run.results)} replans, {fallbacks} warm starts fell back to cold", flush=True)
    for name, samples in (("warm", warm_s), ("cold", cold_s)):
        ms = np.asarray(samples) * 1e3
        print(f"{name:>5} solve: p50 {np.percentile(ms, 50):7.1f} ms   p95 {np.percentile(ms, 95):7.1f} ms   "
              f"max {ms.max():7.1f} ms   ({ms.size} solves)")


if __name__ == "__main__":
    main()
