"""Closed-loop DP against the simulator plant: station keeping in wind and the four-corner test."""

from __future__ import annotations

import math

import numpy as np
import pytest

from control.config import CRUISE_GAINS, DP_GAINS, PAPER_E_GAINS, DPGains, GainSchedule
from control.dp import DPController
from control.reference import four_corner
from missions.config import WIND_LIMIT_M_S
from tests.control.conftest import run_closed_loop as closed_loop_run
from vessel.angles import wrap_angle
from vessel.kinetics import damping, mass_matrix
from vessel.setpoint import Setpoint
from vessel.wind import wind_ne_from

SETTLE_S = 100.0


def test_station_keeping_in_3_m_s_wind_from_45_deg_off_the_bow(closed_loop):
    hold = Setpoint.hold([0.0, 0.0, 0.0])
    run = closed_loop(lambda t: hold, 300.0, wind_ne=wind_ne_from(3.0, math.radians(45.0)))
    settled = run.t >= SETTLE_S
    position_error = np.hypot(run.eta[settled, 0], run.eta[settled, 1])
    heading_error = np.abs(wrap_angle(run.eta[settled, 2]))
    print(
        f"max position error {position_error.max():.3f} m, max heading error {np.degrees(heading_error.max()):.3f} deg"
    )
    assert position_error.max() < 1.0
    assert np.degrees(heading_error.max()) < 3.0


@pytest.mark.parametrize("from_deg", [45.0, 90.0, 135.0])
def test_with_the_wind_measured_a_wind_near_the_limit_does_not_push_a_holding_vessel_off(from_deg):
    """The wind's feed-forward takes what Paper E's anti-windup limit (150 N) leaves: 9 m/s off the
    beam loads the hull with some 400 N, and a berth's pose is 0.5 m off its quay."""
    hold = Setpoint.hold([0.0, 0.0, 0.0])
    wind = wind_ne_from(0.9 * WIND_LIMIT_M_S, math.radians(from_deg))
    settled = {}
    for measured in (False, True):
        run = closed_loop_run(lambda t: hold, 2 * SETTLE_S, wind_ne=wind, wind_measured=measured)
        settled[measured] = np.hypot(run.eta[:, 0], run.eta[:, 1])[run.t >= SETTLE_S].max()
    print(f"settled position error without the wind {settled[False]:.2f} m, with it {settled[True]:.2f} m")
    assert settled[False] > 1.0  # the limit is real: the integral alone cannot hold this wind
    assert settled[True] < 0.1


@pytest.mark.parametrize("wind_speed", [0.0, 3.0])
def test_four_corner_rms_position_error_below_half_a_metre(closed_loop, wind_speed):
    reference = four_corner()
    run = closed_loop(reference.sample, reference.duration + 20.0, wind_ne=wind_ne_from(wind_speed, math.radians(45.0)))
    error = np.hypot(*(run.eta[:, :2] - run.eta_d[:, :2]).T)
    rms = math.sqrt(np.mean(error**2))
    heading_error = np.degrees(np.abs(wrap_angle(run.eta[:, 2] - run.eta_d[:, 2])))
    print(f"RMS position error {rms:.3f} m, max {error.max():.3f} m, max heading error {heading_error.max():.2f} deg")
    assert rms < 0.5


def test_on_the_reference_only_the_feed_forward_acts():
    setpoint = Setpoint(
        eta=np.array([5.0, -3.0, 2.0]), nu=np.array([0.8, 0.1, 0.05]), nu_dot=np.array([0.02, -0.01, 0.003])
    )
    tau = DPController().calc_tau_from_tracking_error(setpoint.eta, setpoint.nu, setpoint)
    np.testing.assert_allclose(tau, mass_matrix() @ setpoint.nu_dot + damping(setpoint.nu) @ setpoint.nu)


def test_pose_error_is_rotated_into_the_body_and_heading_error_wrapped():
    # 1 m north of a hold point while heading east: the 100 N correction points south, which is the
    # vessel's starboard side, so Y = +100 N.
    controller = DPController()
    tau = controller.calc_tau_from_tracking_error(
        [1.0, 0.0, math.pi / 2], np.zeros(3), Setpoint.hold([0.0, 0.0, math.pi / 2]), dt=0.0
    )
    np.testing.assert_allclose(tau, [0.0, 100.0, 0.0], atol=1e-9)
    # 350 deg against 10 deg is 20 deg the short way round: N = -200 * (-20 deg).
    tau = controller.calc_tau_from_tracking_error(
        [0.0, 0.0, math.radians(350.0)], np.zeros(3), Setpoint.hold([0.0, 0.0, math.radians(10.0)]), dt=0.0
    )
    np.testing.assert_allclose(tau[2], 200.0 * math.radians(20.0))


def test_integral_contribution_is_held_at_the_anti_windup_limit():
    controller = DPController()
    hold = Setpoint.hold([0.0, 0.0, 0.0])
    for _ in range(1000):  # 100 s of a 10 m, 10 m, 1 rad error: K_i e t far beyond the limits
        tau = controller.calc_tau_from_tracking_error([10.0, 10.0, 1.0], np.zeros(3), hold)
    R_T = np.array([[math.cos(1.0), math.sin(1.0), 0.0], [-math.sin(1.0), math.cos(1.0), 0.0], [0.0, 0.0, 1.0]])
    np.testing.assert_allclose(tau, -R_T @ (np.array([1000.0, 1000.0, 200.0]) + [150.0, 150.0, 200.0]))
    # Anti-windup lets the integral unwind at once: one step of opposite error moves it off the limit.
    controller.calc_tau_from_tracking_error([-10.0, -10.0, -1.0], np.zeros(3), hold)
    assert np.all(np.abs(controller.ki * controller.integral) < [150.0, 150.0, 200.0])


@pytest.mark.parametrize(
    "speed, yaw_kp, yaw_kd",
    [(0.0, 200.0, 1500.0), (0.5, 200.0, 1500.0), (0.75, 600.0, 3250.0), (1.0, 1000.0, 5000.0), (2.0, 1000.0, 5000.0)],
)
def test_heading_gains_are_paper_e_at_docking_speed_and_stiffer_at_transit_speed(speed, yaw_kp, yaw_kd):
    kp, kd = DP_GAINS.at(speed)
    np.testing.assert_allclose(kp, [100.0, 100.0, yaw_kp])
    np.testing.assert_allclose(kd, [1000.0, 1000.0, yaw_kd])


def test_the_reference_speed_over_ground_picks_the_gains():
    # 1 deg of heading error on a 1.2 m/s reference sailing sideways: the transit's heading gain acts.
    setpoint = Setpoint(eta=np.zeros(3), nu=np.array([0.0, 1.2, 0.0]), nu_dot=np.zeros(3))
    tau = DPController().calc_tau_from_tracking_error([0.0, 0.0, math.radians(1.0)], setpoint.nu, setpoint, dt=0.0)
    feed_forward = damping(setpoint.nu) @ setpoint.nu
    assert tau[2] - feed_forward[2] == pytest.approx(-CRUISE_GAINS.kp[2] * math.radians(1.0))


def test_a_schedule_keeps_one_integral_gain():
    other_ki = DPGains(
        kp=CRUISE_GAINS.kp, ki=(20.0, 20.0, 40.0), kd=CRUISE_GAINS.kd, integral_limit=CRUISE_GAINS.integral_limit
    )
    with pytest.raises(ValueError, match="^GainSchedule needs the same ki and integral_limit at both ends"):
        GainSchedule(PAPER_E_GAINS, other_ki, (0.5, 1.0))
