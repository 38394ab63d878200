"""Issue 21: a target that comes onto a collision course, whatever its COLREGs situation (head-on, give
way, stand on, overtaking, being overtaken), turns into an emergency (Paper D §6, future work 2), and
the short-term layer then keeps the safety radius from it."""

from __future__ import annotations

import math

import numpy as np
import pytest

from planners.colav import ColavConfig, ColavPlanner, Situation, TargetTrack
from planners.colav.reference import kinematic_trajectory

OWN_SPEED = 1.5
CFG = ColavConfig()
SITUATIONS = {  # the target's course less the ownship's (deg), and speed (m/s)
    Situation.HEAD_ON: (180.0, 1.5),
    Situation.GIVE_WAY: (-90.0, 1.5),
    Situation.STAND_ON: (90.0, 1.5),
    Situation.OVERTAKING: (0.0, 0.5),
    Situation.OVERTAKEN: (0.0, 2.5),
}


def on_collision_course(course_deg: float, speed: float, t_e: float, offset_m: float = 0.0) -> TargetTrack:
    """A target that, at constant velocity, is offset_m to starboard of the ownship (from the origin
    northwards at OWN_SPEED) t_e seconds from now."""
    course = math.radians(course_deg)
    meet = np.array([OWN_SPEED * t_e, offset_m])
    start = meet - speed * t_e * np.array([math.cos(course), math.sin(course)])
    return TargetTrack("t", float(start[0]), float(start[1]), course, speed)


def closing(course_deg: float, speed: float) -> float:
    """m/s, the target's speed relative to the ownship."""
    course = math.radians(course_deg)
    return float(np.hypot(speed * math.cos(course) - OWN_SPEED, speed * math.sin(course)))


@pytest.fixture(scope="module")
def nominal():
    t = np.arange(0.0, 300.0, 1.0)
    return kinematic_trajectory(t, OWN_SPEED * t, 0 * t, 0 * t, 0 * t + OWN_SPEED, 0 * t)


@pytest.mark.parametrize("situation", list(SITUATIONS), ids=[s.value for s in SITUATIONS])
def test_a_target_on_a_collision_course_is_an_emergency_from_every_situation(situation, nominal):
    course, speed = SITUATIONS[situation]
    planner = ColavPlanner(CFG)
    eta, nu = np.zeros(3), np.array([OWN_SPEED, 0.0, 0.0])
    far = planner.step(0.0, eta, nu, nominal, (on_collision_course(course, speed, 40.0),))
    assert [s.situation for s in far.situations] == [situation]
    # the same target, now where the range falls to d_crit within 2 s, the CPA still dead ahead
    v = closing(course, speed)
    near = on_collision_course(course, speed, (CFG.classifier.d_crit + 2.0 * v) / v)
    now = CFG.short.period_s
    result = planner.step(now, eta, nu, nominal, (near,))
    assert [s.situation for s in result.situations] == [Situation.EMERGENCY]
    # the short-term layer's manoeuvre keeps the safety radius from the target's prediction over its horizon
    tau = np.arange(0.0, CFG.short.horizon_s, CFG.short.sample_s)
    path = np.array([result.trajectory.sample(now + t).eta[:2] for t in tau])
    straight = eta[:2] + tau[:, None] * np.array([OWN_SPEED, 0.0])
    assert np.min(np.hypot(*(straight - near.predict(tau)).T)) < CFG.safety_radius_m  # standing on would collide
    assert np.min(np.hypot(*(path - near.predict(tau)).T)) > CFG.safety_radius_m


@pytest.mark.parametrize("situation", [Situation.HEAD_ON, Situation.GIVE_WAY, Situation.OVERTAKING])
def test_a_duty_passing_wider_than_the_emergency_distance_stays_a_duty(situation, nominal):
    course, speed = SITUATIONS[situation]
    planner = ColavPlanner(CFG)
    eta, nu = np.zeros(3), np.array([OWN_SPEED, 0.0, 0.0])
    planner.step(0.0, eta, nu, nominal, (on_collision_course(course, speed, 40.0),))
    v = closing(course, speed)
    wide = on_collision_course(course, speed, (CFG.classifier.d_crit + 2.0 * v) / v, 1.5 * CFG.classifier.d_em)
    result = planner.step(CFG.short.period_s, eta, nu, nominal, (wide,))
    assert [s.situation for s in result.situations] == [situation]
