"""Short legs, as the console's click-to-add waypoints make them (about 20 m apart): the search's cruise
at U_nom is shorter than any stop from rest to rest within the force bounds, so the warm start takes
the time of ramping up and down again, and the OCP plans them (they were infeasible)."""

from __future__ import annotations

import numpy as np
import pytest

from planners.transit import plan_transit
from planners.transit.config import BOUNDS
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
