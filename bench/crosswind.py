"""Paper F §V-B, the crosswind case: a long south-to-north leg in wind V_w = [0, 3] m/s (N, E), planned
knowing the wind and ignoring it, both tracked by the DP controller in the simulator plant in that
wind (issue 20 item 4).

    python -m bench.crosswind

Paper F measured 170 Wh tracked without the wind against 164 Wh with it (3.5 %, "mostly from a heading
difference during transit"). Its route's length is not given; ours is the longest south-to-north line
Brattøra's open water holds (510 m), so compare the ratio, not the watt-hours.
"""

from __future__ import annotations

import math

import numpy as np

from bench.transit import load_line
from maps import load_map
from planners.transit import TransitProblem, plan_transit
from tests.utils.tracking import track

START, GOAL = np.array([-290.0, -500.0, 0.0]), np.array([220.0, -500.0, 0.0])
WIND_NE = (0.0, 3.0)  # Paper F §V-B
PAPER_F_WH = {"ignorant": 170.0, "aware": 164.0}


def main() -> None:
    brattora = load_map("brattora")
    print(load_line())
    tracked = {}
    for name, planned_wind in (("aware", WIND_NE), ("ignorant", (0.0, 0.0))):
        result = plan_transit(TransitProblem(brattora, START, GOAL, wind_ne=planned_wind))
        if result.trajectory is None:
            print(f"{name}: {result.status.value}: {result.message}")
            return
        run = track(result.trajectory, WIND_NE)
        heading = np.degrees(np.mean(np.abs([math.remainder(p, 2 * math.pi) for p in run.eta[:, 2]])))
        tracked[name] = run.energy_wh
        print(
            f"planned {name:<8} of the wind: planned {result.energy_wh:6.2f} Wh, tracked in the wind "
            f"{run.energy_wh:6.2f} Wh, {result.trajectory.duration_s:5.1f} s, mean |heading| {heading:4.1f} deg "
            f"(Paper F: {PAPER_F_WH[name]:.0f} Wh)"
        )
    saving = 1 - tracked["aware"] / tracked["ignorant"]
    paper = 1 - PAPER_F_WH["aware"] / PAPER_F_WH["ignorant"]
    print(f"knowing the wind saves {100 * saving:.1f} % of the tracked energy (Paper F: {100 * paper:.1f} %)")


if __name__ == "__main__":
    main()
