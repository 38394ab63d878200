"""Closed-loop DP against the simulator plant: station keeping in wind and the four-corner test."""

from __future__ import annotations

import math

import numpy as np

from control.angles import wrap_angle
from control.dp import DPController, Setpoint
from control.reference import PoseSequence
from vessel.wind import wind_ne_from

SETTLE_S = 100.0


def test_station_keeping_in_3_m_s_wind_from_45_deg_off_the_bow(closed_loop):
    hold = Setpoint.hold([0.0, 0.0, 0.0])
    run = closed_loop(lambda t: hold, 300.0, wind_ne=wind_ne_from(3.0, math.radians(45.0)))
    settled = run.t >= SETTLE_S
    position_error = np.hypot(run.eta[settled, 0], run.eta[settled, 1])
    heading_error = np.abs(wrap_angle(run.eta[settled, 2]))
    print(f"max position error {position_error.max():.3f} m, max heading error {np.degrees(heading_error.max()):.3f} deg")
    assert position_error.max() < 1.0
    assert np.degrees(heading_error.max()) < 3.0


def four_corner_reference() -> PoseSequence:
    """10 m x 10 m box, clockwise; at each corner the vessel turns 90 degrees on the spot."""
    q = math.pi / 2
    poses = [(0, 0, 0), (10, 0, 0), (10, 0, q), (10, 10, q), (10, 10, 2 * q), (0, 10, 2 * q),
             (0, 10, 3 * q), (0, 0, 3 * q), (0, 0, 4 * q)]
    return PoseSequence(poses, [40.0, 30.0] * 4)


def test_four_corner_rms_position_error_below_half_a_metre(closed_loop):
    reference = four_corner_reference()
    run = closed_loop(reference.sample, reference.duration + 20.0)
    error = np.hypot(*(run.eta[:, :2] - run.eta_d[:, :2]).T)
    rms = math.sqrt(np.mean(error**2))
    heading_error = np.degrees(np.abs(wrap_angle(run.eta[:, 2] - run.eta_d[:, 2])))
    print(f"RMS position error {rms:.3f} m, max {error.max():.3f} m, max heading error {heading_error.max():.2f} deg")
    assert rms < 0.5
