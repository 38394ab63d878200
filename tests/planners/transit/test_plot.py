"""The plan's PNG: the map at the size asked, axes on nice steps, start, goal and land where they are."""

from __future__ import annotations

import math

import numpy as np
from PIL import Image

from maps import load_map
from planners.transit.plot import BOTTOM, GOAL, LAND, LEFT, PANEL, START, TOP, _step, draw_plan
from planners.transit.problem import TransitProblem
from planners.types import Trajectory
from vessel.wind import wind_ne_from


def test_the_plot_draws_the_map_to_scale_with_start_goal_and_land(tmp_path):
    harbour = load_map("brattora")
    start, goal = np.array([80.0, -10.0, math.radians(-135)]), np.array([-155.0, -430.0, 0.0])
    problem = TransitProblem(harbour, start, goal, wind_ne_from(5.0, math.radians(270)))
    s = np.linspace(0.0, 1.0, 400)[:, None]
    eta = np.column_stack([start[:2] + s * (goal[:2] - start[:2]), np.full(400, start[2])])
    track = Trajectory(
        t=s[:, 0] * 400.0, eta=eta, nu=np.zeros((400, 3)), nu_dot=np.zeros((400, 3)), tau=np.zeros((400, 3))
    )
    path = tmp_path / "plan.png"
    draw_plan(problem, path, trajectory=track, notes=["energy 1.0 Wh"], pixels=600)

    image = Image.open(path).convert("RGB")
    n0, e0, n1, e1 = harbour.boundary.bounds
    scale = 600 / max(e1 - e0, n1 - n0)
    assert image.size == (LEFT + round((e1 - e0) * scale) + PANEL, TOP + round((n1 - n0) * scale) + BOTTOM)

    def at(north: float, east: float) -> tuple[int, int, int]:
        return image.getpixel((round(LEFT + (east - e0) * scale), round(TOP + (n1 - north) * scale)))

    assert at(start[0] + 7 / scale, start[1]) == START  # the start's ring, 7 px from its centre
    assert at(goal[0] + 7 / scale, goal[1]) == GOAL
    assert at(-250.0, 100.0) == LAND  # Brattøra's quay


def test_grid_steps_are_nice_and_at_least_80_px_apart():
    assert [_step(scale) for scale in (0.5, 1.0, 1.6, 4.0, 10.0)] == [200, 100, 50, 20, 10]
