"""Trajectory-tracking DP controller: PID on the pose error plus model feed-forward, Paper E §3.4.

    tau_c  = tau_ff + tau_fb                                                  eq. (9)
    tau_ff = M nu_dot_d + D(nu_d) nu_d          (no Coriolis term)            eq. (10)
    tau_fb = -R(psi)^T (K_p eta~ + K_i int eta~ dt + K_d d/dt eta~),
             eta~ = eta - eta_d, heading error wrapped to (-pi, pi]           eq. (11)

K_p and K_d are scheduled on the reference speed (control.config.DP_GAINS): Paper E's at docking
speeds, a stiffer heading loop at transit speed, where Paper E's gains limit-cycle.

The derivative acts on the body-frame velocity error, from the measured velocity instead of a
differentiated pose: R(psi)^T d/dt eta~ = nu - R(psi)^T R(psi_d) nu_d. With equal surge and sway
gains R(psi) commutes with K_p and K_d, so K_d (nu - R^T R_d nu_d) is eq. (11)'s derivative term
exactly. The integral is of the NED error, as in eq. (11), so a steady wind's share is not rotated
away when the heading changes; each element of K_i int eta~ is held within the anti-windup limit.

Wind feed-forward (a choice, as DP systems commonly have from their anemometer): with the
measured wind w, tau_ff gains -(tau_wind(nu, psi, w) - tau_wind(nu, psi, 0)) of vessel.wind, the
load the wind adds to the hull's own air drag in the Blendermann model the simulator and Paper F's
planner use, so the integral is left only the model's error to find; at the measured heading and
velocity, and in full only while the reference is at rest (fading out by WIND_FEEDFORWARD_FADE_M_S:
station keeping is where it is needed). Without it a beam wind above some 6 m/s outgrows Paper E's
anti-windup limit (150 N) and a vessel holding 0.5 m off its quay is pushed onto it.

Feed-forward uses the identified M and D(nu) of vessel.kinetics (thesis eqs. 2.4, 2.7-2.8) rather
than Paper E's diagonalised planning copies (eqs. A.6, A.8): one model in the repository, and the
coupling the paper lists as missing (Paper E §5) comes for free.
"""

from __future__ import annotations

import numpy as np

from control.config import DP_GAINS, LOOP_PERIOD_S, WIND_FEEDFORWARD_FADE_M_S, DPGains, GainSchedule
from vessel.angles import wrap_angle
from vessel.kinetics import damping, mass_matrix, rotation
from vessel.params import PARAMS, VesselParams
from vessel.setpoint import Setpoint
from vessel.wind import wind_load


class DPController:
    """Paper E's DP controller; it keeps the integral of the pose error between calls."""

    def __init__(self, gains: DPGains | GainSchedule = DP_GAINS, p: VesselParams = PARAMS):
        """`gains`: a schedule, or one set of gains at every speed."""
        self.schedule = gains if isinstance(gains, GainSchedule) else GainSchedule(gains, gains, (0.0, 1.0))
        self.ki = np.asarray(self.schedule.slow.ki)
        self.integral_limit = np.asarray(self.schedule.slow.integral_limit)
        self.M = mass_matrix(p)
        self.p = p
        self.integral = np.zeros(3)
        """int eta~ dt, NED (m s, m s, rad s)."""

    def reset(self) -> None:
        self.integral = np.zeros(3)

    def calc_tau_from_tracking_error(
        self, eta, nu, setpoint: Setpoint, dt: float = LOOP_PERIOD_S, wind_ne=None
    ) -> np.ndarray:
        """tau_c = tau_ff + tau_fb, eqs. (9)-(11), for measured pose eta and body velocity nu, less the
        wind's load where the wind [north, east] (m/s, towards) is measured and the reference at rest;
        advances the integral by dt."""
        eta_error = np.asarray(eta, dtype=float) - setpoint.eta
        eta_error[2] = wrap_angle(eta_error[2])
        R_T = rotation(eta[2]).T
        nu_error = np.asarray(nu, dtype=float) - R_T @ rotation(setpoint.eta[2]) @ setpoint.nu
        self.integral = self.integral + eta_error * dt
        # Anti-windup: the integral is held where its contribution reaches the limit, so it unwinds at once.
        self.integral = np.clip(self.integral, -self.integral_limit / self.ki, self.integral_limit / self.ki)
        speed_d = float(np.hypot(setpoint.nu[0], setpoint.nu[1]))
        kp, kd = self.schedule.at(speed_d)
        tau_fb = -(R_T @ (kp * eta_error + self.ki * self.integral) + kd * nu_error)
        tau_ff = self.M @ setpoint.nu_dot + damping(setpoint.nu, self.p) @ setpoint.nu
        if wind_ne is not None:
            share = float(np.interp(speed_d, (0.0, WIND_FEEDFORWARD_FADE_M_S), (1.0, 0.0)))
            # The load on the hull as it lies: taken at psi_d, it pushes a hull off its heading askew.
            # Only the wind's part: the hull's own drag through still air fed back would undamp it.
            load = wind_load(nu, eta[2], wind_ne, self.p) - wind_load(nu, eta[2], (0.0, 0.0), self.p)
            tau_ff = tau_ff - share * load
        return tau_ff + tau_fb
