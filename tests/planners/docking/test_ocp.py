"""The docking OCP on its own: limits, the convex set, the transcription against the model, warm starts."""

from __future__ import annotations

import math

import numpy as np
import pytest

from planners.docking import config
from planners.docking.config import DockingWeights, Transcription
from planners.docking.mpc import shared_ocp
from planners.docking.ocp import planning_model
from planners.nlp import TimeBlock, shifted
from vessel.footprint import footprint_ned
from vessel.integration import rk4_step
from vessel.params import PARAMS

GOAL = np.array([0.0, 0.0, math.radians(90.0)])
START = np.array([-30.0, 10.0, 0.0, 0.0, 0.0, 0.0])
# A wall 3.5 m east of the goal (the quay) and far rows elsewhere: the footprint must stay west of it.
A = np.zeros((config.HALF_PLANES, 2))
b = np.full(config.HALF_PLANES, config.INACTIVE_ROW_B_M)
A[:4] = [[0.0, 1.0], [1.0, 0.0], [-1.0, 0.0], [0.0, -1.0]]
b[:4] = [12.0, 100.0, 100.0, 100.0]


@pytest.fixture(scope="module")
def ocp():
    return shared_ocp(DockingWeights(), Transcription())


@pytest.fixture(scope="module")
def cold(ocp):
    return ocp.solve(START, GOAL, A, b)


def test_plan_reaches_the_goal_at_rest(cold):
    assert cold.success
    end = cold.x[-1]
    assert math.hypot(*(end[:2] - GOAL[:2])) < 0.05
    assert abs(math.remainder(end[2] - GOAL[2], 2 * math.pi)) < math.radians(0.5)
    assert np.abs(end[3:]).max() < 1e-3
    assert cold.t[-1] == pytest.approx(120.0)
    assert len(cold.t) == 4 * 60 + 1


def test_plan_keeps_the_speed_and_thrust_limits(cold):
    limits = np.array([1.0, 1.0, math.radians(5.0)])
    assert np.all(np.abs(cold.x[::4, 3:]) <= limits * (1 + 1e-6))  # at the nodes, where they are imposed
    assert np.all(np.abs(cold.x[:, 3:]) <= limits * (1 + 1e-3))  # and nearly so in between
    thrust = np.hypot(cold.forces[:, [0, 2]], cold.forces[:, [1, 3]])
    assert thrust.max() <= PARAMS.thrusters.force_max * (1 + 1e-6)
    assert cold.max_slack < 1e-6


def test_footprint_corners_stay_inside_the_set_at_every_node(cold):
    nodes = cold.x[::4]
    corners = np.concatenate([footprint_ned(*pose[:3]) for pose in nodes])
    assert np.all(corners @ A[:4].T <= b[:4] + 1e-6)


def test_collocation_agrees_with_integrating_the_planning_model(cold):
    """RK4 at 0.05 s of the planning model under the planned, piecewise-constant forces."""
    f, step, x = planning_model(), 0.05, cold.x[0].copy()
    for k in range(round(40.0 / step)):
        forces = cold.forces[min(4 * int(k * step / 2.0), len(cold.forces) - 1)]
        x = rk4_step(lambda xs, forces=forces: np.asarray(f(xs, forces)).ravel(), x, step)
    planned = cold.x[np.argmin(np.abs(cold.t - 40.0))]
    assert np.abs(x[:2] - planned[:2]).max() < 0.05
    assert np.abs(x[3:] - planned[3:]).max() < 0.01


def test_warm_start_from_the_shifted_solution_converges_in_a_few_iterations(ocp, cold):
    x_10s = cold.x[20]  # 5 intervals of 2 s in
    warm = ocp.solve(x_10s, GOAL, A, b, warm=cold, shift=5)
    again = ocp.solve(x_10s, GOAL, A, b)
    assert warm.success and warm.iterations <= 10 < again.iterations
    assert warm.cost == pytest.approx(again.cost, rel=1e-3)
    np.testing.assert_allclose(warm.x[:, :2], again.x[:, :2], atol=0.05)


def test_the_shifted_primal_alone_starts_faster_than_cold(ocp, cold):
    """The fallback when a warm replan does not converge: the shifted solution without its multipliers,
    with the cold start's options, reaches the cold start's optimum in fewer iterations."""
    x_10s = cold.x[20]
    primal = ocp.solve(x_10s, GOAL, A, b, warm=cold, shift=5, duals=False)
    again = ocp.solve(x_10s, GOAL, A, b)
    assert primal.success and primal.iterations < again.iterations
    assert primal.cost == pytest.approx(again.cost, rel=1e-3)


def test_a_warm_start_far_from_the_new_optimum_stops_at_its_budget_and_reports_its_violation(ocp, cold):
    """The goal moved 20 m: more than the warm budget away from the shifted plan. The iterate it stops at
    is still off the dynamics and says by how much, so the MPC falls back instead of using it."""
    capped = ocp.solve(cold.x[20], GOAL + [0.0, -20.0, 0.0], A, b, warm=cold, shift=5)
    assert capped.return_status == "Maximum_Iterations_Exceeded" and capped.iterations == config.WARM_MAX_ITERATIONS
    assert cold.violation < 1e-6 and capped.violation > config.FEASIBILITY_TOL


def test_shift_moves_each_time_block_and_holds_its_last_column():
    # a 2 x 3 block one column per interval, column-major, then two entries not in time
    blocks = [TimeBlock(np.arange(6).reshape(2, 3, order="F"), 1)]
    vector = np.array([1, 10, 2, 20, 3, 30, 7, 70], float)
    np.testing.assert_array_equal(shifted(vector, blocks, 1), [2, 20, 3, 30, 3, 30, 7, 70])
    np.testing.assert_array_equal(shifted(vector, blocks, 0), vector)
    np.testing.assert_array_equal(shifted(vector, blocks, 0.5), [1.5, 15, 2.5, 25, 3, 30, 7, 70])
