"""Paper F's planner on the Paper H legs: clear of land, within bounds, at rest at the given poses;
the crosswind case; and the DP controller tracking a plan in the simulator."""

from __future__ import annotations

import threading
import time

import numpy as np
import pytest

from maps import load_map
from planners.transit import TransitProblem, plan_transit, planner
from planners.transit.clearance import distance_to_obstacles
from planners.transit.config import BOUNDS, CLEARANCE_M
from planners.types import PlanStatus
from tests.planners.transit.conftest import CROSSWIND_NE, PAPER_H_LEGS, REORIENT, TRANSIT_2, pose, problem
from tests.utils.tracking import track
from vessel.angles import wrap_angle

LEGS = list(PAPER_H_LEGS)
SAMPLE_S = 0.5
BOUND_TOLERANCE = 1e-3  # the solver's constraint tolerance, relative to a bound


@pytest.mark.parametrize("leg", LEGS)
def test_paper_h_leg_keeps_clear_of_land(paper_h_plans, leg):
    result = paper_h_plans[leg]
    assert result.status is PlanStatus.EXACT and result
    trajectory = result.trajectory
    brattora = load_map("brattora")
    samples = np.arange(0.0, trajectory.duration_s, SAMPLE_S)
    clearance = [distance_to_obstacles(brattora, trajectory.sample(t).eta[:2]) for t in samples]
    assert min(clearance) >= CLEARANCE_M - 0.5
    assert 450.0 < trajectory.length_m < 600.0  # each leg is about 520 m of sailing (Paper H)


@pytest.mark.parametrize("leg", LEGS)
def test_paper_h_leg_respects_the_bounds(paper_h_plans, leg):
    trajectory, b = paper_h_plans[leg].trajectory, BOUNDS
    u, v, r = trajectory.nu.T
    X, Y, N = trajectory.tau.T
    tol = 1 + BOUND_TOLERANCE
    assert u.min() >= -BOUND_TOLERANCE and u.max() <= b.u_max * tol
    assert np.abs(v).max() <= b.v_max * tol and np.abs(r).max() <= b.r_max * tol
    assert X.min() >= b.X_min * tol and X.max() <= b.X_max * tol
    assert np.abs(Y).max() <= b.Y_max * tol and np.abs(N).max() <= b.N_max * tol


@pytest.mark.parametrize("leg", LEGS)
def test_paper_h_leg_starts_and_ends_at_rest_at_the_poses(paper_h_plans, leg):
    trajectory = paper_h_plans[leg].trajectory
    for index, given in ((0, PAPER_H_LEGS[leg][0]), (-1, PAPER_H_LEGS[leg][1])):
        eta, nu = trajectory.eta[index], trajectory.nu[index]
        assert eta[:2] == pytest.approx(pose(given)[:2], abs=1e-3)
        assert abs(wrap_angle(eta[2] - pose(given)[2])) < 1e-3
        assert np.abs(nu).max() < 1e-3


def test_paper_h_legs_report_energy_and_stage_times(paper_h_plans):
    for result in paper_h_plans.values():
        # Steady cruise at 1.5 m/s costs ~500 W, so ~520 m costs ~50 Wh (Paper F: 52 Wh); slower is cheaper.
        assert 20.0 < result.energy_wh < 60.0
        assert result.energy_wh == pytest.approx(result.trajectory.energy_wh)
        times = result.solve_times
        assert set(times) == {"search_s", "build_s", "ocp_s"} and times["search_s"] > 0 and times["ocp_s"] > 0
        assert times["build_s"] >= 0  # a size class's first plan builds its solvers, a later one finds them


def test_wind_aware_plan_costs_no_more_in_the_crosswind(crosswind_plans):
    """Paper F §V-B: 164 Wh with the wind known against 170 Wh without, both tracked in the wind. Here the
    two tie: with the sway velocity held near zero, the sway force that a crosswind asks for costs
    nothing in |nu|ᵀ|tau|, so knowing the wind buys little on a straight leg (Paper F too judges the
    3.5 % not worth the wind estimate)."""
    assert all(crosswind_plans.values())
    aware = track(crosswind_plans["aware"].trajectory, CROSSWIND_NE).energy_wh
    ignorant = track(crosswind_plans["ignorant"].trajectory, CROSSWIND_NE).energy_wh
    assert aware <= ignorant * 1.005
    assert aware == pytest.approx(crosswind_plans["aware"].energy_wh, rel=0.05)  # the plan knew what it would cost


def test_dp_tracks_a_planned_leg_within_2_m(paper_h_plans):
    """Paper F §VI: within 1.5 m at sea, apart from the start and the stop, where the plan's accelerations
    cannot be followed (unmodelled thruster dynamics, Paper F §V-C). The tracked energy is the plan's."""
    result = paper_h_plans["transit_1"]
    run = track(result.trajectory)
    cruising = (run.t > 30.0) & (run.t < result.trajectory.duration_s - 30.0)
    assert run.position_error[cruising].max() < 2.0
    assert run.position_error.max() < 5.0
    assert run.energy_wh == pytest.approx(result.energy_wh, rel=0.05)


def test_time_budget_is_honoured(paper_h_plans):
    started = time.monotonic()
    result = plan_transit(problem((REORIENT, TRANSIT_2)), deadline_s=2.0)
    assert result.status is PlanStatus.TIMEOUT and not result
    assert time.monotonic() - started < 3.0


def test_a_solver_build_does_not_count_against_the_deadline(paper_h_plans, monkeypatch):
    """A size class's first plan builds its solvers: the plan waits for them and is not timed out
    because of them (issue 20). Here each build takes 1000 s of a monotonic clock moved on by it."""
    real_monotonic, build, skipped = time.monotonic, planner.transit_ocp, [0.0]

    def slow_build(*key):
        skipped[0] += 1000.0
        return build(*key)

    monkeypatch.setattr(time, "monotonic", lambda: real_monotonic() + skipped[0])
    monkeypatch.setattr(planner, "transit_ocp", slow_build)
    result = plan_transit(problem(PAPER_H_LEGS["transit_2"]), deadline_s=60.0)
    assert result.status is PlanStatus.EXACT, result.message
    assert result.solve_times["build_s"] >= 2000.0 > result.solve_times["ocp_s"]


def test_waiting_for_a_build_under_way_does_not_count_against_the_deadline(paper_h_plans, monkeypatch):
    """A plan whose solvers are built, asked while another build holds SYMBOLIC in this process (a
    server's prebuild, backend.prebuild), waits for it and is not timed out because of it (issue 20).
    The build holds it for 1000 s of a monotonic clock moved on while the plan waits."""
    real_monotonic, real_lock, skipped = time.monotonic, planner.SYMBOLIC, [0.0]
    waiting, held = threading.Event(), threading.Event()

    class Watched:
        """planner.SYMBOLIC, saying when the plan starts to wait for it."""

        def __enter__(self):
            waiting.set()
            return real_lock.__enter__()

        def __exit__(self, *exc):
            return real_lock.__exit__(*exc)

    def build_under_way():
        with real_lock:
            held.set()
            waiting.wait(timeout=30.0)
            skipped[0] += 1000.0

    monkeypatch.setattr(time, "monotonic", lambda: real_monotonic() + skipped[0])
    monkeypatch.setattr(planner, "SYMBOLIC", Watched())
    builder = threading.Thread(target=build_under_way)
    builder.start()
    held.wait(timeout=30.0)
    result = plan_transit(problem(PAPER_H_LEGS["transit_2"]), deadline_s=60.0)
    builder.join()
    assert waiting.is_set() and result.status is PlanStatus.EXACT, result.message
    assert result.solve_times["build_s"] >= 1000.0 > result.solve_times["ocp_s"]


def test_unreachable_goal_is_infeasible_at_once():
    """box_harbour's outer ring (the goal 11.7 m from land) is walled off from its centre at r_c = 8 m."""
    started = time.monotonic()
    result = plan_transit(
        TransitProblem(load_map("box_harbour"), np.zeros(3), np.array([88.3, 88.3, 0.0]), clearance_m=8.0)
    )
    assert result.status is PlanStatus.INFEASIBLE and result.trajectory is None
    assert result.message == "No route keeps 8 m from land between the start and the goal."
    assert time.monotonic() - started < 2.0


def test_poses_just_outside_the_clearance_are_planned():
    """A to_berth crossing's stand-offs lie 12.9-13 m from the quays, under a grid step beyond r_c = 10 m,
    so the grid nodes nearest them are closer than r_c to land: the search starts and ends off the grid."""
    brattora = load_map("brattora")
    start, goal = np.array([34.8, 32.9, -1.5]), np.array([44.2, -68.0, 2.4])
    assert all(10.0 < distance_to_obstacles(brattora, p[:2]) < 13.5 for p in (start, goal))
    result = plan_transit(TransitProblem(brattora, start, goal))
    assert result.status is PlanStatus.EXACT
    samples = np.arange(0.0, result.trajectory.duration_s, SAMPLE_S)
    assert (
        min(distance_to_obstacles(brattora, result.trajectory.sample(t).eta[:2]) for t in samples) >= CLEARANCE_M - 0.5
    )
