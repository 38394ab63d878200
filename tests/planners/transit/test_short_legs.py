"""Short legs, as the console's click-to-add waypoints make them (about 20 m apart): the search's cruise
at U_nom is shorter than any stop from rest to rest within the force bounds, so the warm start takes
the time of ramping up and down again, and the OCP plans them (they were infeasible). And the stage-2
solver's iteration cap, on the same small problem."""

from __future__ import annotations

import numpy as np
import pytest

from planners.transit import plan_transit
from planners.transit.config import BOUNDS, COLLOCATION_DEGREE, WARM
from planners.transit.ocp import OCPInput, transit_ocp
from planners.transit.transcription import Collocation
from planners.types import PlanStatus
from tests.planners.transit.conftest import pose, problem
from vessel.angles import wrap_angle

OPEN_WATER = (-250.0, -560.0, 0.0)  # the crosswind leg's start, over 100 m from land


@pytest.fixture(scope="module", params=[20.0, 40.0], ids=["20 m", "40 m"])
def short_leg(request):
    leg = (OPEN_WATER, (OPEN_WATER[0] + request.param, OPEN_WATER[1], 0.0))
    return leg, request.param, plan_transit(problem(leg))


def test_short_leg_is_planned_exactly_from_rest_to_rest(short_leg):
    leg, length, result = short_leg
    assert result.status is PlanStatus.EXACT, result.message
    trajectory = result.trajectory
    for index, given in ((0, leg[0]), (-1, leg[1])):
        assert trajectory.eta[index][:2] == pytest.approx(pose(given)[:2], abs=1e-3)
        assert abs(wrap_angle(trajectory.eta[index][2] - pose(given)[2])) < 1e-3
        assert np.abs(trajectory.nu[index]).max() < 1e-3
    assert length <= trajectory.length_m < 1.05 * length
    assert trajectory.nu[:, 0].max() <= BOUNDS.u_nom  # it ramps up and down, it does not race
    assert np.abs(trajectory.tau[:, 0]).max() <= BOUNDS.X_max * (1 + 1e-3)


def test_an_ocp_solve_stops_at_its_iteration_cap(short_leg):
    """The cap that sends a wandering full-grid solve back to its path (planner._coarse_to_fine)."""
    leg, length, _ = short_leg
    N, start, goal = 50, pose(leg[0]), pose(leg[1])
    X = np.zeros((6, N + 1))
    X[:3] = start[:, None] + np.linspace(0.0, 1.0, N + 1) * (goal - start)[:, None]
    A_north, A_east = np.zeros((12, N + 1)), np.zeros((12, N + 1))
    A_north[0], A_north[1], A_east[2], A_east[3] = 1.0, -1.0, 1.0, -1.0
    b = np.abs(np.r_[start[:2], start[:2]]).max() + 100.0 + np.zeros((12, N + 1))
    p = OCPInput(
        np.r_[start, 0, 0, 0],
        np.r_[goal, 0, 0, 0],
        np.zeros(2),
        (A_north, A_east, b),
        0.0,
        40.0,
        X,
        np.zeros((3, N)),
        40.0,
    )
    ocp = transit_ocp(N, Collocation(COLLOCATION_DEGREE), WARM)
    capped, free = ocp.solve(p, max_iterations=3), ocp.solve(p)
    assert (capped.status, capped.iterations) == (PlanStatus.TIMEOUT, 3)
    assert free.status is PlanStatus.EXACT and free.iterations > 3
