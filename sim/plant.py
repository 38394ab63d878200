"""The simulated vessel: rigid-body kinetics plus thruster dynamics, one fixed RK4 step at a time.

    Plant(p).step(state, cmd, wind_ne, dt) -> SimState

State: pose eta and velocity nu (vessel.kinetics), and per thruster the propeller speed n (rpm) and
the azimuth alpha (rad). Thruster dynamics (milliampere-model.md, vessel/params.yaml):

    n_dot     = (n_cmd - n) / T_n                          first-order propeller response
    alpha_dot = rate_max tanh(K_a wrap(alpha_cmd - alpha) / rate_max)   saturated azimuth servo
    f         = k n|n|                                     with n_cmd <= rpm_max, so f <= 500 N

The whole step (all four RK4 stages) is one CasADi function built from the vessel's own equations,
so the simulator runs the exact model the planners see, fast.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import cache

import casadi as ca
import numpy as np

from vessel.angles import wrap_angle
from vessel.integration import rk4_step
from vessel.kinetics import state_dot
from vessel.ops import CASADI
from vessel.params import PARAMS, VesselParams
from vessel.thrusters import force_from_rpm, rpm_for_force, tau_from_thrusters

N_THRUSTERS = 2
_ANGLES = [2, 8, 9]
"""Indices of psi and the two azimuths in the plant state vector."""


@dataclass(frozen=True)
class ThrusterCmd:
    """Commanded force (N, >= 0) and azimuth (rad) per thruster, fore first."""

    force: tuple[float, float] = (0.0, 0.0)
    azimuth: tuple[float, float] = (0.0, 0.0)


@dataclass(frozen=True)
class SimState:
    eta: np.ndarray = field(default_factory=lambda: np.zeros(3))
    nu: np.ndarray = field(default_factory=lambda: np.zeros(3))
    rpm: np.ndarray = field(default_factory=lambda: np.zeros(N_THRUSTERS))
    azimuth: np.ndarray = field(default_factory=lambda: np.zeros(N_THRUSTERS))

    @property
    def thrust(self) -> np.ndarray:
        """Force per thruster (N) from the propeller speed."""
        return force_from_rpm(self.rpm)


def _plant_dot(x, n_cmd, alpha_cmd, wind_ne, p: VesselParams):
    """Full plant derivative (CasADi): vessel eqs. (2.1)+(2.3) and the thruster dynamics above."""
    th = p.thrusters
    n, alpha = x[6:8], x[8:10]
    force = th.k_force * n * ca.fabs(n)
    tau = tau_from_thrusters(force, alpha, p, CASADI)
    error = ca.atan2(ca.sin(alpha_cmd - alpha), ca.cos(alpha_cmd - alpha))
    # A smooth saturation: gain K_a for small errors, never faster than the rate limit, and smooth
    # enough that RK4 keeps its fourth order through the switch (a hard clip does not).
    alpha_dot = th.azimuth_rate_max * ca.tanh(th.azimuth_gain * error / th.azimuth_rate_max)
    n_dot = (n_cmd - n) / th.propeller_time_constant
    return ca.vertcat(state_dot(x[0:6], tau, wind_ne, p, CASADI), n_dot, alpha_dot)


@cache
def rk4_function(p: VesselParams = PARAMS) -> ca.Function:
    """One classical RK4 step of the plant as a CasADi function of z = [x, n_cmd, alpha_cmd, wind, dt]."""
    z = ca.SX.sym("z", 17)
    x, n_cmd, alpha_cmd, wind, dt = z[0:10], z[10:12], z[12:14], z[14:16], z[16]

    x_next = rk4_step(lambda xx: _plant_dot(xx, n_cmd, alpha_cmd, wind, p), x, dt)
    return ca.Function("plant_rk4", [z], [x_next])


class Plant:
    """One vessel's integrator. Calls the CasADi step through preallocated buffers (about 7 us a
    call against 150 us through the ordinary call path), so one instance serves one thread."""

    def __init__(self, p: VesselParams = PARAMS):
        self.p = p
        self._z = np.zeros(17)
        self._x_next = np.zeros(10)
        self._buffer, self._evaluate = rk4_function(p).buffer()
        # CasADi's SWIG signatures take (i, pointer, size); its buffer typemap takes a memoryview alone.
        self._buffer.set_arg(0, memoryview(self._z))  # pyright: ignore[reportCallIssue, reportArgumentType]
        self._buffer.set_res(0, memoryview(self._x_next))  # pyright: ignore[reportCallIssue, reportArgumentType]
        self._cmd: ThrusterCmd | None = None

    def step(self, state: SimState, cmd: ThrusterCmd, wind_ne, dt: float) -> SimState:
        """Advance by dt seconds under a held command and wind [north, east] (m/s)."""
        z = self._z
        if cmd is not self._cmd:  # a held command is converted once, not every step
            # The force command saturates here, at the thruster: 0..force_max.
            force = np.clip(np.asarray(cmd.force, dtype=float), 0.0, self.p.thrusters.force_max)
            z[10:12] = rpm_for_force(force, self.p)
            z[12:14] = cmd.azimuth
            self._cmd = cmd
        z[0:3], z[3:6], z[6:8], z[8:10] = state.eta, state.nu, state.rpm, state.azimuth
        z[14:16] = wind_ne
        z[16] = dt
        self._evaluate()
        x = self._x_next.copy()
        x[_ANGLES] = wrap_angle(x[_ANGLES])
        return SimState(eta=x[0:3], nu=x[3:6], rpm=x[6:8], azimuth=x[8:10])
