"""missions.ramp: a transit plan's start eased in keeps the plan's path, starts at rest and
unaccelerated, asks little while the azimuths turn, and is the plan again, T/2 later, after T."""

from __future__ import annotations

import numpy as np
import pytest

from missions.ramp import ramped_in
from planners.types import Trajectory

RAMP_S = 10.0
ACCELERATION = 0.33  # m/s2, Paper H's Transit1: 0.5 m/s within 1.5 s


def straight(duration_s: float = 40.0, t0: float = 3.0) -> Trajectory:
    """A straight along heading 1.2 rad from rest to rest that, as Paper F's plans do, leaves at full
    acceleration at once: 0.33 m/s2 to 1 m/s, and as hard a stop; its start at the planner's t0."""
    t = np.arange(0.0, duration_s + 1e-9, 0.1)
    u = np.minimum.reduce([ACCELERATION * t, np.ones_like(t), ACCELERATION * (duration_s - t)])
    u_dot = np.gradient(u, t)
    along = np.concatenate([[0.0], np.cumsum(0.5 * (u[1:] + u[:-1]) * np.diff(t))])
    eta = np.column_stack([along * np.cos(1.2), along * np.sin(1.2), np.full_like(t, 1.2)])
    zeros = np.zeros_like(t)
    nu, nu_dot = np.column_stack([u, zeros, zeros]), np.column_stack([u_dot, zeros, zeros])
    return Trajectory(t=t + t0, eta=eta, nu=nu, nu_dot=nu_dot, tau=np.zeros((len(t), 3)))


@pytest.fixture(scope="module")
def plan():
    return straight()


def test_the_eased_plan_keeps_the_path_and_starts_at_rest(plan):
    eased = ramped_in(plan, RAMP_S)
    assert eased.t[0] == plan.t[0] and eased.duration_s == pytest.approx(plan.duration_s + RAMP_S / 2)
    assert eased.length_m == pytest.approx(plan.length_m, rel=1e-3)
    assert np.all(np.diff(eased.t) > 0.0)
    start = eased.sample(float(eased.t[0]))
    np.testing.assert_allclose(start.eta, plan.eta[0])
    np.testing.assert_allclose([start.nu, start.nu_dot], 0.0, atol=1e-12)


def test_after_the_ramp_it_is_the_plan_half_the_ramp_later(plan):
    eased = ramped_in(plan, RAMP_S)
    for t in np.arange(plan.t[0] + RAMP_S, plan.t[-1], 0.7):
        late, on_time = eased.sample(t + RAMP_S / 2), plan.sample(t)
        np.testing.assert_allclose(late.eta, on_time.eta, atol=1e-9)
        np.testing.assert_allclose(late.nu, on_time.nu, atol=1e-9)


def test_the_eased_reference_is_continuous_and_gentle_while_the_azimuths_turn(plan):
    """Velocity and acceleration continuous where the ramp ends; in the first 5.1 s, while an azimuth
    turns half a circle at 35 deg/s, the reference moves 0.11 m, where the plan moves 3.6 m."""
    eased = ramped_in(plan, RAMP_S)
    end = float(eased.t[0]) + RAMP_S
    before, after = eased.sample(end - 1e-6), eased.sample(end + 1e-6)
    np.testing.assert_allclose(before.nu, after.nu, atol=1e-3)
    np.testing.assert_allclose(before.nu_dot, after.nu_dot, atol=0.02)
    turned = float(eased.t[0]) + 5.1
    moved = np.hypot(*(eased.sample(turned).eta[:2] - plan.eta[0, :2]))
    assert moved < 0.15 and np.hypot(*(plan.sample(turned).eta[:2] - plan.eta[0, :2])) > 3.5


def test_a_plan_shorter_than_the_ramp_is_eased_over_its_whole_duration():
    short = straight(duration_s=6.0)
    eased = ramped_in(short, RAMP_S)
    assert eased.duration_s == pytest.approx(1.5 * short.duration_s)
    np.testing.assert_allclose(eased.eta[-1], short.eta[-1])
