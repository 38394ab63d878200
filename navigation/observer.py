"""The navigation observer: Kalman filters on an IMU-driven kinematic model (navigation.filter),
aided by the GNSS compass through innovation gates (navigation.gate).

    Observer().step(t, fix, imu) -> (Nav | None, sentences)     one instant's sensors, either may be None

Each instant the heading is predicted with the gyro and corrected by the compass, then position and
velocity are predicted with the accelerometer (turned to NED by that heading) and corrected by the
fix. A fix the gate rejects (a jump) is skipped and the estimate coasts on the IMU; a rejected
offset that persists for ACCEPT_AFTER_S is taken. The velocity is a state of the filter, never a
difference of fixes, so a jump puts no spike in it (Paper H saw spikes from naive differencing).

The observer starts from a fix of position and heading, at rest: at its first fix and at a
receiver's restart (a simulator reset). An instant with no valid sensor at all makes the estimate
invalid at once; it coasts on with the covariance of a held velocity, and the next fix of position
and heading is taken whole (nothing is lost by that: the estimate had been given up). Nav.valid is false
until then, and while the deviations exceed VALID_POSITION_STD_M or VALID_HEADING_STD.
"""

from __future__ import annotations

import math

import numpy as np

from bus.messages import GnssFix, ImuSample, Nav, NavQuality
from bus.ticks import EPS_S
from navigation.config import (
    ACCEL_SIGMA,
    COASTING_ACCEL_SIGMA,
    COASTING_RATE_SIGMA,
    GATE_HEADING,
    GATE_POSITION,
    GYRO_SIGMA,
    INITIAL_SPEED_STD,
    MIN_HEADING_STD,
    MIN_POSITION_STD_M,
    VALID_HEADING_STD,
    VALID_POSITION_STD_M,
)
from navigation.filter import KalmanFilter, heading_filter, heading_model, position_filter, position_model
from navigation.gate import Aiding, Said, Verdict
from vessel.angles import wrap_angle
from vessel.kinetics import rotation


def _std(P: np.ndarray) -> float:
    """The deviation along the worse axis of a covariance."""
    return math.sqrt(max(float(np.linalg.eigvalsh(P).max()), 0.0))


def _position_var(fix: GnssFix) -> float:
    return max(fix.position_std, MIN_POSITION_STD_M) ** 2


def _heading_var(fix: GnssFix) -> float:
    return max(fix.heading_std, MIN_HEADING_STD) ** 2


class Observer:
    def __init__(self) -> None:
        self.position: KalmanFilter | None = None
        self.heading: KalmanFilter | None = None
        self.r = 0.0
        self.t = -math.inf
        self.valid = False
        self._given_up = False  # an instant had no valid sensor: the next full fix starts afresh
        self.position_aiding = Aiding("GNSS position", "the IMU", GATE_POSITION, lambda m: f"{m:.1f} m")
        self.heading_aiding = Aiding("GNSS heading", "the gyro", GATE_HEADING, lambda a: f"{math.degrees(a):.1f} deg")

    def step(self, t: float, fix: GnssFix | None, imu: ImuSample | None) -> tuple[Nav | None, list[Said]]:
        """The estimate at t from this instant's sensors (None until the first fix of position and heading)."""
        fix_position = fix is not None and fix.position_valid
        fix_heading = fix is not None and fix.heading_valid
        imu_valid = imu is not None and imu.valid
        if fix is not None and fix_position and fix_heading and (fix.restart or self.position is None):
            return self._start(fix)
        if self.position is None or self.heading is None:
            return None, []
        said: list[Said] = []
        T = t - self.t
        if T <= EPS_S:  # an instant already estimated
            return None, []
        self.t = t
        if fix is not None and fix_position and fix_heading and self._given_up:
            return self._resume(fix, T)
        self.r = imu.r if imu is not None and imu.valid else self.r
        self.heading.predict(*heading_model(T, self.r, GYRO_SIGMA if imu_valid else COASTING_RATE_SIGMA))
        if fix is not None and fix_heading:
            said += self._aid(self.heading, self.heading_aiding, t, np.array([fix.psi]), _heading_var(fix))
        else:
            said += self.heading_aiding.lost(t)
        if imu is not None and imu.valid:
            accel = rotation(self.heading.x[0])[:2, :2] @ np.array([imu.ax, imu.ay])
            self.position.predict(*position_model(T, accel, ACCEL_SIGMA))
        else:
            self.position.predict(*position_model(T, np.zeros(2), COASTING_ACCEL_SIGMA))
        if fix is not None and fix_position:
            said += self._aid(
                self.position, self.position_aiding, t, np.array([fix.north, fix.east]), _position_var(fix)
            )
        else:
            said += self.position_aiding.lost(t)
        return self._nav(has_input=imu_valid or fix_position, said=said)

    def _start(self, fix: GnssFix) -> tuple[Nav, list[Said]]:
        """From the fix, at rest (the first, or a receiver's restart)."""
        was = self.position is not None
        self.t = fix.t
        self.position = position_filter(fix.north, fix.east, _position_var(fix), INITIAL_SPEED_STD**2)
        self.heading = heading_filter(fix.psi, _heading_var(fix))
        self.r = 0.0
        self.valid, self._given_up = True, False
        self.position_aiding.restart()
        self.heading_aiding.restart()
        said: list[Said] = [
            ("info", "Navigation started again: the receiver restarted." if was else "Navigation started.")
        ]
        return self._nav(has_input=True, said=said)

    def _resume(self, fix: GnssFix, T: float) -> tuple[Nav, list[Said]]:
        """After an outage: the pose from the fix, the velocity as coasted through it (its covariance grown)."""
        assert self.position is not None and self.heading is not None
        self.heading.predict(*heading_model(T, self.r, COASTING_RATE_SIGMA))
        self.heading.reset_measured(np.array([fix.psi]), np.eye(1) * _heading_var(fix))
        self.position.predict(*position_model(T, np.zeros(2), COASTING_ACCEL_SIGMA))
        self.position.reset_measured(np.array([fix.north, fix.east]), np.eye(2) * _position_var(fix))
        self._given_up = False
        self.position_aiding.restart()
        self.heading_aiding.restart()
        return self._nav(has_input=True, said=[("info", "Navigation started again from a GNSS fix.")])

    def _aid(self, kf: KalmanFilter, aiding: Aiding, t: float, z: np.ndarray, var: float) -> list[Said]:
        R = np.eye(len(z)) * var
        innovation = kf.innovation(z, R)
        verdict, said = aiding.judge(t, innovation.d2, float(np.linalg.norm(innovation.nu)))
        if verdict is Verdict.USE:
            kf.update(innovation, R)
        elif verdict is Verdict.ACCEPT:
            kf.reset_measured(z, R)
        return said

    def _nav(self, has_input: bool, said: list[Said]) -> tuple[Nav, list[Said]]:
        assert self.position is not None and self.heading is not None
        north, east, n_dot, e_dot = self.position.x
        psi = float(self.heading.x[0])
        u, v = rotation(psi)[:2, :2].T @ np.array([n_dot, e_dot])
        quality = NavQuality(
            position_std=_std(self.position.P[:2, :2]),
            heading_std=math.sqrt(float(self.heading.P[0, 0])),
            speed_std=_std(self.position.P[2:, 2:]),
            position_aiding=self.position_aiding.state if has_input else "lost",
            heading_aiding=self.heading_aiding.state if has_input else "lost",
        )
        valid = has_input and quality.position_std <= VALID_POSITION_STD_M and quality.heading_std <= VALID_HEADING_STD
        if valid != self.valid:
            said.append(
                ("info", "Navigation is valid again.")
                if valid
                else ("warning", f"Navigation is not valid: {self._why_not(has_input, quality)}.")
            )
            self.valid = valid
        if not has_input:
            self._given_up = True
        nav = Nav(
            t=self.t,
            north=float(north),
            east=float(east),
            psi=float(wrap_angle(psi)),
            u=float(u),
            v=float(v),
            r=self.r,
            valid=valid,
            quality=quality,
        )
        return nav, said

    @staticmethod
    def _why_not(has_input: bool, quality: NavQuality) -> str:
        if not has_input:
            return "no valid GNSS fix or IMU sample"
        if quality.position_std > VALID_POSITION_STD_M:
            return f"its position deviation is {quality.position_std:.1f} m, above {VALID_POSITION_STD_M:g} m"
        return (
            f"its heading deviation is {math.degrees(quality.heading_std):.1f} deg, "
            f"above {math.degrees(VALID_HEADING_STD):g} deg"
        )
