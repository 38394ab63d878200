"""CLI: plan one transit and print its summary; optionally draw it.

    python -m planners.transit --map brattora --start=80,-10,-135 --goal=-155,-430,0 [--wind 3,270]
                               [--clearance 10] [--pipeline paper_f|cold|paper_c] [--deadline 60] [--plot out.png]

Poses are NORTH,EAST,HEADING_DEG in the map's NED frame (write --goal=-155,... so that a leading minus is
not read as an option); wind is SPEED,FROM_DEG (the direction it blows from).
"""

from __future__ import annotations

import argparse
import logging
import math

import numpy as np

from maps import load_map
from planners.transit.corridor import corridor
from planners.transit.planner import Pipeline, plan_transit
from planners.transit.plot import draw_plan
from planners.transit.problem import TransitProblem
from vessel.wind import wind_ne_from


def _pose(text: str) -> np.ndarray:
    north, east, heading_deg = (float(v) for v in text.split(","))
    return np.array([north, east, math.radians(heading_deg)])


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m planners.transit", description=(__doc__ or "").partition("\n")[0])
    parser.add_argument("--map", default="brattora")
    parser.add_argument("--start", required=True, type=_pose, help="NORTH,EAST,HEADING_DEG")
    parser.add_argument("--goal", required=True, type=_pose, help="NORTH,EAST,HEADING_DEG")
    parser.add_argument("--wind", default="0,0", help="SPEED,FROM_DEG (m/s, deg)")
    parser.add_argument("--clearance", type=float, help="r_c, m (default: the map's, else Paper F's 10 m)")
    parser.add_argument("--pipeline", default=Pipeline.PAPER_F.value, choices=[p.value for p in Pipeline])
    parser.add_argument("--deadline", type=float, default=math.inf, help="wall-clock budget, s")
    parser.add_argument("--plot", help="write a PNG of the plan here")
    args = parser.parse_args(argv)
    logging.basicConfig(level=logging.INFO, format="%(asctime)s %(message)s")

    speed, from_deg = (float(v) for v in args.wind.split(","))
    harbour = load_map(args.map)
    problem = TransitProblem(
        harbour, args.start, args.goal, wind_ne_from(speed, math.radians(from_deg)), args.clearance
    )
    result = plan_transit(problem, deadline_s=args.deadline, pipeline=Pipeline(args.pipeline))
    times = result.solve_times
    lines = [
        f"status {result.status.value}{': ' + result.message if result.message else ''}",
        f"search {times.get('search_s', 0.0):.2f} s, OCP {times.get('ocp_s', 0.0):.2f} s",
    ]
    trajectory = result.trajectory if result else None
    if trajectory is not None:
        lines.append(
            f"energy {result.energy_wh:.1f} Wh, duration {trajectory.duration_s:.0f} s,"
            f" length {trajectory.length_m:.0f} m"
        )
    print("\n".join(lines))
    if args.plot:
        # a few of the corridor's regions, at evenly spaced points of the plan
        regions = corridor(harbour, trajectory.eta[::120, :2]) if trajectory is not None else ()
        notes = [f"pipeline {args.pipeline}", *(part for line in lines for part in line.split(", "))]
        draw_plan(problem, args.plot, trajectory=trajectory, corridor=regions, notes=notes)
        print(f"plot {args.plot}")
    return 0 if result else 1


if __name__ == "__main__":
    raise SystemExit(main())
