"""Thrust allocation: exact where attainable, limits never violated, documented saturation."""

from __future__ import annotations

import math

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from control.allocation import Allocation, allocate, saturate
from control.config import LOOP_PERIOD_S
from vessel.angles import wrap_angle
from vessel.params import PARAMS
from vessel.thrusters import tau_from_thrusters

F_MAX = PARAMS.thrusters.force_max
BUDGET = PARAMS.thrusters.azimuth_rate_max * LOOP_PERIOD_S

forces = st.floats(0.0, F_MAX)
angles = st.floats(-math.pi, math.pi)
rate_fractions = st.floats(-1.0, 1.0)


def assert_achieves(allocation: Allocation, tau) -> None:
    """Within 1 % of the demand (or 10 mN for demands near zero)."""
    tau = np.asarray(tau)
    assert np.linalg.norm(allocation.achieved_tau - tau) <= 0.01 * np.linalg.norm(tau) + 0.01
    np.testing.assert_allclose(allocation.residual, tau - allocation.achieved_tau)


def command(force, azimuth) -> Allocation:
    """A previous command, as allocate would have returned it."""
    tau = tau_from_thrusters(force, azimuth)
    return Allocation(force=np.asarray(force), azimuth=np.asarray(azimuth), achieved_tau=tau, residual=np.zeros(3))


@settings(max_examples=300, deadline=None)
@given(st.tuples(forces, forces), st.tuples(angles, angles))
def test_attainable_demand_is_met_with_free_azimuths(force, azimuth):
    tau = tau_from_thrusters(force, azimuth)
    assert_achieves(allocate(tau), tau)


@settings(max_examples=300, deadline=None)
@given(st.tuples(forces, forces), st.tuples(angles, angles), st.tuples(rate_fractions, rate_fractions))
def test_demand_reachable_within_one_step_of_rate_is_met(force, last_azimuth, turn):
    """Any tau the thrusters can produce after turning at most rate_max dt is met exactly: the
    allocation finds the nearby solution instead of flipping to the unconstrained optimum."""
    previous = command((100.0, 100.0), last_azimuth)
    tau = tau_from_thrusters(force, np.asarray(last_azimuth) + BUDGET * np.asarray(turn))
    allocation = allocate(tau, previous)
    assert_achieves(allocation, tau)
    assert np.all(np.abs(wrap_angle(allocation.azimuth - previous.azimuth)) <= BUDGET + 1e-12)


demands = st.tuples(*(st.floats(-5000.0, 5000.0),) * 3)


@settings(max_examples=100, deadline=None)
@given(st.lists(demands, min_size=2, max_size=30))
def test_force_and_rate_limits_hold_for_any_demand_sequence(sequence):
    allocation = None
    for tau in sequence:
        new = allocate(tau, allocation)
        assert np.all(np.isfinite(new.force)) and np.all(np.isfinite(new.azimuth))
        assert np.all(new.force >= 0.0) and np.all(new.force <= F_MAX)
        assert np.all(new.azimuth > -math.pi) and np.all(new.azimuth <= math.pi)
        if allocation is not None:
            assert np.all(np.abs(wrap_angle(new.azimuth - allocation.azimuth)) <= BUDGET + 1e-12)
        allocation = new


def test_saturation_keeps_yaw_then_sway_then_surge():
    # Yaw alone beyond 2 f_max 1.8 m: all lateral force goes to the moment, none to translation.
    np.testing.assert_allclose(saturate([300.0, 200.0, 5000.0]), [0.0, 0.0, 1800.0], atol=1e-9)
    # 900 N m takes 250 N of each thruster's lateral range, leaving |Y| <= 500 N.
    np.testing.assert_allclose(saturate([0.0, 1500.0, 900.0]), [0.0, 500.0, 900.0])
    # 250 N lateral per thruster leaves sqrt(500^2 - 250^2) = 433 N of surge each.
    np.testing.assert_allclose(saturate([2000.0, 500.0, 0.0]), [2 * math.sqrt(500**2 - 250**2), 500.0, 0.0])
    np.testing.assert_allclose(saturate([-2000.0, 0.0, 0.0]), [-1000.0, 0.0, 0.0])


def test_infeasible_demand_delivers_the_saturated_tau_and_reports_the_rest():
    tau = np.array([2000.0, 500.0, 0.0])
    allocation = allocate(tau)
    np.testing.assert_allclose(allocation.achieved_tau, saturate(tau), atol=1e-9)
    np.testing.assert_allclose(allocation.residual, [2000.0 - 2 * math.sqrt(500**2 - 250**2), 0.0, 0.0], atol=1e-9)
    np.testing.assert_allclose(allocation.force, [F_MAX, F_MAX])


def test_even_surge_split_minimises_power():
    allocation = allocate([400.0, 0.0, 0.0])
    np.testing.assert_allclose(allocation.force, [200.0, 200.0])
    np.testing.assert_allclose(allocation.azimuth, [0.0, 0.0])


def test_reversed_demand_turns_at_the_rate_limit_without_pushing_the_wrong_way():
    allocation = allocate([400.0, 0.0, 0.0])
    steps = 0
    while np.linalg.norm(allocation.residual) > 1e-6 or steps == 0:
        allocation = allocate([-400.0, 0.0, 0.0], allocation)
        steps += 1
        assert allocation.achieved_tau[0] <= 1e-9
    assert steps == math.ceil(math.pi / BUDGET)
    np.testing.assert_allclose(allocation.force, [200.0, 200.0])


def test_zero_demand_keeps_the_azimuths():
    previous = command((50.0, 50.0), (0.7, -2.0))
    allocation = allocate([0.0, 0.0, 0.0], previous)
    np.testing.assert_allclose(allocation.azimuth, previous.azimuth)
    np.testing.assert_allclose(allocation.force, [0.0, 0.0])
