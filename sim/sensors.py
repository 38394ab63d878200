"""The vessel's raw navigation sensors as the simulator gives them, from its true state with seeded
white noise (sim.config.SensorSettings): a dual-antenna GNSS compass and an IMU.

    gnss(t, state, sensors, rng, restart) -> GnssFix
    imu(t, state, before, period, sensors, rng) -> ImuSample

Noise is drawn only where its deviation is non-zero, so ideal sensors consume no random numbers.
"""

from __future__ import annotations

import numpy as np

from bus.messages import GnssFix, ImuSample, Nav
from sim.config import SensorSettings
from sim.plant import SimState
from vessel.angles import wrap_angle
from vessel.kinetics import rotation


def _noisy(values: np.ndarray, std: float, rng: np.random.Generator) -> np.ndarray:
    return values + rng.normal(0.0, std, values.shape) if std > 0.0 else values


def gnss(t: float, state: SimState, sensors: SensorSettings, rng: np.random.Generator, restart: bool) -> GnssFix:
    """Position and heading as the receiver reports them: the truth plus white noise, with the
    deviations it knows itself to have (a receiver estimates its own; it cannot see a jump)."""
    north, east = _noisy(state.eta[:2], sensors.gnss_sigma_m, rng)
    psi = wrap_angle(_noisy(state.eta[2:3], sensors.heading_sigma_rad, rng)[0])
    return GnssFix(
        t=t,
        north=north,
        east=east,
        psi=psi,
        position_std=sensors.gnss_sigma_m,
        heading_std=sensors.heading_sigma_rad,
        restart=restart,
    )


def velocity_ned(state: SimState) -> np.ndarray:
    """[N_dot, E_dot] = R(psi) [u, v] (thesis eq. 2.1)."""
    return (rotation(state.eta[2]) @ state.nu)[:2]


def imu(
    t: float, state: SimState, before: SimState, period: float, sensors: SensorSettings, rng: np.random.Generator
) -> ImuSample:
    """The mean specific force and yaw rate over the `period` from `before` to `state`: the change of
    the NED velocity over the period, in the body axes at its end, and the heading's change. That is
    what an accelerometer's delta-velocity and a gyro's delta-angle give on a level hull."""
    accel_ned = (velocity_ned(state) - velocity_ned(before)) / period
    ax, ay = _noisy(rotation(state.eta[2])[:2, :2].T @ accel_ned, sensors.accel_sigma, rng)
    r = _noisy(np.array([wrap_angle(state.eta[2] - before.eta[2]) / period]), sensors.gyro_sigma, rng)[0]
    return ImuSample(t=t, period=period, ax=ax, ay=ay, r=r)


def truth(t: float, state: SimState) -> Nav:
    """The true state as a navigation message: what no sensor gives, for tests and benchmarks."""
    return Nav(
        t=t, north=state.eta[0], east=state.eta[1], psi=state.eta[2], u=state.nu[0], v=state.nu[1], r=state.nu[2]
    )
