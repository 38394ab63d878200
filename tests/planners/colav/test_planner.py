"""ColavPlanner.step, the API a transit phase calls: layer rates, situations, the nominal handed back."""

from __future__ import annotations

import math

import numpy as np
import pytest

from planners.colav import ColavConfig, ColavPlanner, Situation, TargetTrack
from planners.colav.reference import closest_time, kinematic_trajectory, relative_reference, translation
from planners.types import PlanStatus

NU = np.array([1.5, 0.0, 0.0])


@pytest.fixture(scope="module")
def nominal():
    """Northwards at 1.5 m/s on a clock of its own (it starts at t = 1000 s)."""
    t = np.arange(0.0, 300.0, 1.0)
    return kinematic_trajectory(1000.0 + t, 1.5 * t, 0 * t, 0 * t, 0 * t + 1.5, 0 * t)


def test_closest_time_projects_onto_the_nominal_and_only_moves_forward(nominal):
    assert closest_time(nominal, [30.0, 4.0]) == pytest.approx(1020.0)
    assert closest_time(nominal, [30.0, 4.0], after=1050.0) == pytest.approx(1050.0)
    reference = relative_reference(nominal, 1020.0, np.array([0.0, 10.0, 1e4]))
    assert reference.ravel().tolist() == pytest.approx([30.0, 0.0, 45.0, 0.0, 1.5 * 299.0, 0.0])


def test_without_traffic_the_nominal_comes_back_on_the_callers_clock(nominal):
    result = ColavPlanner().step(5.0, np.array([7.5, 0.0, 0.0]), NU, nominal, ())
    assert result.status is PlanStatus.EXACT and result.mid is None and result.situations == ()
    assert result.trajectory.sample(5.0).eta[:2] == pytest.approx([7.5, 0.0])
    assert result.lag_s == 0.0


def test_with_traffic_it_classifies_plans_and_keeps_its_plan_between_periods(nominal):
    planner = ColavPlanner()
    target = TargetTrack("ho", 120.0, 1.0, math.pi, 1.5)
    first = planner.step(0.0, np.zeros(3), NU, nominal, (target,))
    assert first.mid is not None and first.mid.status is PlanStatus.EXACT
    assert [s.situation for s in first.situations] == [Situation.HEAD_ON]
    assert first.situations[0].encounter.t_cpa == pytest.approx(40.0, abs=0.1)
    between = planner.step(0.1, np.array([0.15, 0.0, 0.0]), NU, nominal, (target,))
    assert between.mid is None and between.trajectory is first.trajectory  # the short-term period is 1.25 s
    later = planner.step(planner.cfg.short.period_s, np.array([1.9, 0.0, 0.0]), NU, nominal, (target,))
    assert later.mid is None and later.trajectory.sample(2.0).eta[1] > 0.0  # no new situation, no mid-level solve


def test_the_lag_is_the_time_lost_against_the_nominal(nominal):
    planner = ColavPlanner()
    planner.step(0.0, np.zeros(3), NU, nominal, ())
    late = planner.step(20.0, np.array([15.0, 0.0, 0.0]), NU, nominal, ())  # 15 m in 20 s: 10 s behind
    assert late.lag_s == pytest.approx(10.0)
    assert late.trajectory.sample(20.0).eta[0] == pytest.approx(15.0)


def test_clear_when_every_target_is_safe_and_the_vessel_is_on_the_nominal(nominal):
    """The transit phase's cue to track the nominal directly again."""
    far = TargetTrack("far", -200.0, 300.0, 0.0, 1.0)  # astern, off to starboard, going away
    head_on = TargetTrack("ho", 120.0, 1.0, math.pi, 1.5)
    assert ColavPlanner().step(0.0, np.zeros(3), NU, nominal, (far,)).clear
    assert not ColavPlanner().step(0.0, np.array([0.0, 5.0, 0.0]), NU, nominal, (far,)).clear  # 5 m off it
    assert not ColavPlanner().step(0.0, np.zeros(3), NU, nominal, (head_on,)).clear
    assert ColavPlanner().step(0.0, np.zeros(3), NU, nominal, ()).clear


def test_a_report_is_brought_up_to_now_at_constant_velocity():
    moved = TargetTrack("t", 10.0, 20.0, math.pi / 2, 2.0, 8.0).moved(1.5)
    assert (moved.north, moved.east, moved.course, moved.speed, moved.length) == pytest.approx(
        (10.0, 23.0, math.pi / 2, 2.0, 8.0)
    )


def test_the_move_to_a_legs_end_goes_straight_there_within_its_limits_and_stops():
    speed, acceleration = ColavConfig().leg_end
    start, goal = np.array([10.0, 20.0, math.radians(170.0)]), np.array([0.0, 0.0, math.radians(-170.0)])
    move = translation(5.0, start, goal, speed, acceleration)
    assert move.t[0] == 5.0 and np.allclose(move.eta[0], start)
    assert np.allclose(move.eta[-1, :2], goal[:2]) and math.isclose(move.eta[-1, 2], math.radians(190.0))  # short way
    d = goal[:2] - start[:2]
    off = move.eta[:, :2] - start[:2]
    assert np.allclose(off[:, 0] * d[1] - off[:, 1] * d[0], 0.0, atol=1e-9)  # on the straight line
    ground = np.hypot(*np.gradient(move.eta[:, :2], move.t, axis=0).T)
    assert ground.max() <= speed + 1e-3 and np.all(np.abs(np.diff(ground) / np.diff(move.t)) <= acceleration + 0.05)
    assert np.allclose(np.hypot(move.nu[:-1, 0], move.nu[:-1, 1]), ground[:-1], atol=1e-9)  # that motion, in the body
    assert np.allclose(move.nu[-1], 0.0)
