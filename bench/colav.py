"""COLREGs collision avoidance (issue 10): the scenario table and the mid-level solve time.

    python -m bench.colav

Runs tests/utils/colav's suites in closed loop (ColavPlanner over the DP controller and the plant):
the open-water one, the two- and three-target encounters (MULTI), then all of them in the harbour maps
with the mid-level's sets of water (issue 21 item 5's set with MULTI), then encounters still running
at a leg's end. Per scenario it prints the least distance, the least
clearance to land, the situations detected per target, the evaluator's verdicts and the time lost
against the nominal plan; per suite the mid-level iteration time (all its homotopy steps, and the
sets of water) p50/p95/max over every solve of every scenario, wall and CPU. Paper D at its scale:
0.60 s mean, 2.1 s max; goal here p95 < 0.2 s. On shared cores the wall time carries the load.
Then the CPU time of the iterations that converged alone (a failed one runs to Ipopt's limits), and
how many mid-level iterations failed and kept the previous plan (Paper D §4.5).
"""

from __future__ import annotations

import numpy as np

from planners.colav import ColavConfig, Situation
from tests.utils.colav import HARBOUR_SUITE, LEG_ENDS, MULTI, SUITE, Scenario, run
from tests.utils.colreg_checks import evaluate

SHORT = {
    Situation.HEAD_ON: "HO",
    Situation.GIVE_WAY: "GW",
    Situation.STAND_ON: "SO",
    Situation.OVERTAKING: "OT",
    Situation.OVERTAKEN: "OTN",
    Situation.EMERGENCY: "EM",
    Situation.SAFE: "SF",
}


def suite(title: str, scenarios: tuple[Scenario, ...], cfg: ColavConfig) -> None:
    wall, cpu, failures, solved = [], [], 0, []
    print(f"\n{title}")
    print(f"{'scenario':<72} {'min d (m)':>9} {'land (m)':>8}  {'situations':<34} {'lost (s)':>8}  verdicts")
    for scenario in scenarios:
        result = run(scenario, cfg)
        evaluation = evaluate(result, cfg)
        wall += result.mid_solve_s
        cpu += result.mid_cpu_s
        failures += result.mid_failures
        solved += result.mid_solved
        situations = " ".join(f"{tid}:{'>'.join(SHORT[s] for s in roles)}" for tid, roles in evaluation.roles.items())
        verdicts = ", ".join(f"{v.target} {v.check} {'ok' if v.passed else 'FAIL'}" for v in evaluation.verdicts[1:])
        collision = "no collision ok" if evaluation.verdicts[0].passed else "COLLISION"
        print(
            f"{scenario.name:<72} {evaluation.min_distance:9.1f} {result.land_clearance_m:8.1f}  {situations:<34} "
            f"{evaluation.time_lost_s:8.1f}  {collision}; {verdicts}",
            flush=True,
        )
    converged = np.array(solved)
    for name, times in (
        ("wall", np.array(wall)),
        ("CPU", np.array(cpu)),
        ("CPU, converged ones", np.array(cpu)[converged]),
    ):
        p50, p95 = np.percentile(times, [50, 95])
        print(
            f"mid-level iteration, {name}: p50 {p50:.3f} s, p95 {p95:.3f} s, max {max(times):.3f} s over {len(times)} "
            f"solves (Paper D: 0.60 s mean, 2.1 s max; goal p95 < 0.2 s)"
        )
    print(f"mid-level iterations that failed and kept the previous plan: {failures} of {len(wall)}")


def main() -> None:
    cfg = ColavConfig()
    suite("open water", SUITE, cfg)
    suite("open water, two and three targets", MULTI, cfg)
    suite("harbours, with the mid-level's sets of water", HARBOUR_SUITE, cfg)
    suite("a leg's end", LEG_ENDS, cfg)


if __name__ == "__main__":
    main()
