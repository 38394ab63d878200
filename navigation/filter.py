"""A linear Kalman filter (Brown and Hwang 2012, *Introduction to Random Signals and Applied Kalman
Filtering*, 4th ed., §4.2), and the two kinematic models the observer runs it on, driven by the IMU
as an aided inertial navigation system without sensor biases is (Fossen 2021, *Handbook of Marine
Craft Hydrodynamics and Motion Control*, 2nd ed., §13.4):

    predict   x = F x + u,  P = F P Fᵀ + Q
    innovate  nu = z - H x,  S = H P Hᵀ + R,  d² = nuᵀ S⁻¹ nu   (normalised innovation squared)
    update    K = P Hᵀ S⁻¹,  x = x + K nu,  P = (I - K H) P (I - K H)ᵀ + K R Kᵀ   (Joseph form)

Position and velocity in NED, x = [N, E, N_dot, E_dot], with the IMU's specific force a_n in NED:

    F = [[I, T I], [0, I]],  u = G a_n,  G = [[T²/2 I], [T I]],  Q = G Gᵀ sigma_a²,  H = [I 0]

Heading, a scalar: psi = psi + T r (the gyro's rate), Q = (T sigma_r)², H = 1, the innovation wrapped.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from vessel.angles import wrap_angle


@dataclass
class Innovation:
    nu: np.ndarray
    S: np.ndarray
    d2: float
    """nuᵀ S⁻¹ nu, chi-square distributed with dim(z) degrees of freedom while the model holds."""


@dataclass
class KalmanFilter:
    x: np.ndarray
    P: np.ndarray
    H: np.ndarray
    wrap: tuple[int, ...] = ()
    """Indices of x (and of z) that are angles, wrapped to (-pi, pi]."""

    def predict(self, F: np.ndarray, u: np.ndarray, Q: np.ndarray) -> None:
        self.x = F @ self.x + u
        self.P = F @ self.P @ F.T + Q
        self._wrap_state()

    def innovation(self, z: np.ndarray, R: np.ndarray) -> Innovation:
        nu = z - self.H @ self.x
        for i in self.wrap:
            nu[i] = wrap_angle(nu[i])
        S = self.H @ self.P @ self.H.T + R
        return Innovation(nu, S, float(nu @ np.linalg.solve(S, nu)))

    def update(self, innovation: Innovation, R: np.ndarray) -> None:
        K = np.linalg.solve(innovation.S, self.H @ self.P).T  # P Hᵀ S⁻¹, S and P symmetric
        A = np.eye(len(self.x)) - K @ self.H
        self.x = self.x + K @ innovation.nu
        self.P = A @ self.P @ A.T + K @ R @ K.T
        self._wrap_state()

    def reset_measured(self, z: np.ndarray, R: np.ndarray) -> None:
        """Take the measured part of the state from z, with covariance R and no correlation to the rest."""
        measured = self.H.any(axis=0)
        self.x[measured] = z
        self.P[measured, :] = 0.0
        self.P[:, measured] = 0.0
        self.P[np.ix_(measured, measured)] = R
        self._wrap_state()

    def _wrap_state(self) -> None:
        for i in self.wrap:
            self.x[i] = wrap_angle(self.x[i])


def position_filter(north: float, east: float, position_var: float, speed_var: float) -> KalmanFilter:
    """At rest at (north, east)."""
    return KalmanFilter(
        x=np.array([north, east, 0.0, 0.0]),
        P=np.diag([position_var, position_var, speed_var, speed_var]),
        H=np.hstack([np.eye(2), np.zeros((2, 2))]),
    )


def position_model(T: float, accel_ned: np.ndarray, accel_sigma: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """F, u and Q of the constant-acceleration step over T (the module docstring)."""
    I2 = np.eye(2)
    F = np.block([[I2, T * I2], [np.zeros((2, 2)), I2]])
    G = np.vstack([0.5 * T**2 * I2, T * I2])
    return F, G @ accel_ned, G @ G.T * accel_sigma**2


def heading_filter(psi: float, heading_var: float) -> KalmanFilter:
    return KalmanFilter(x=np.array([psi]), P=np.array([[heading_var]]), H=np.eye(1), wrap=(0,))


def heading_model(T: float, r: float, rate_sigma: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    return np.eye(1), np.array([T * r]), np.array([[(T * rate_sigma) ** 2]])
