"""Azimuth feedback against command: a pod whose reported angle (ActuatorState) does not do what its
servo would make of the angle commanded (ActuatorCmd), a seized slewing gear.

    AzimuthMonitor(pod).command(cmd); .state(state); .check(now) -> Condition

The servo is the simulator's and the thesis's structure (Ch. 3.1; vessel/params.yaml): a saturated
proportional loop, alpha_dot = rate_max tanh(K_a wrap(alpha_cmd - alpha) / rate_max). From each
reported angle the model predicts the next one under the command in force then (the newest sent by
that instant); the shortfall of what was reported, summed over AZIMUTH_WINDOW_S, is the lag. A servo
only falls behind while its command moves away from it: a pod stuck where it is commanded to stay
shows nothing, as on a real vessel.
"""

from __future__ import annotations

import math
from collections import deque

from bus.messages import ActuatorCmd, ActuatorState
from bus.ticks import EPS_S
from control.config import LOOP_PERIOD_S
from missions.config import AZIMUTH_LAG_RAD, AZIMUTH_WINDOW_S, MONITOR_CLEAR_S
from missions.monitors.condition import Condition, Monitor
from vessel.angles import wrap_angle
from vessel.params import PARAMS, VesselParams

POD_NAMES = ("fore", "aft")
COMMANDS_KEPT = 4
"""The last few commands, enough to find the one in force at the previous state's instant."""
SERVO_STEP_S = 0.01
"""The model's integration step: a hundredth of a second keeps Euler's error far below a degree."""


def servo(alpha: float, alpha_cmd: float, dt: float, p: VesselParams = PARAMS) -> float:
    """The azimuth after dt s of the servo from alpha towards alpha_cmd (rad)."""
    rate_max, gain = p.thrusters.azimuth_rate_max, p.thrusters.azimuth_gain
    steps = max(1, math.ceil(dt / SERVO_STEP_S - EPS_S))
    for _ in range(steps):
        alpha += dt / steps * rate_max * math.tanh(gain * wrap_angle(alpha_cmd - alpha) / rate_max)
    return alpha


class AzimuthMonitor(Monitor):
    def __init__(self, pod: int):
        super().__init__(0.0, MONITOR_CLEAR_S)  # the window is the dwell
        self.pod, self.key = pod, f"azimuth/{pod}"
        self._commands: deque[tuple[float, float]] = deque(maxlen=COMMANDS_KEPT)
        self._last: tuple[float, float] | None = None  # the previous state's (t, azimuth)
        self._lags: deque[tuple[float, float]] = deque()  # (t, rad behind the model over the period before t)

    def command(self, cmd: ActuatorCmd) -> None:
        self._commands.append((cmd.t, cmd.thrusters[self.pod].azimuth))

    def state(self, state: ActuatorState) -> None:
        alpha = state.thrusters[self.pod].azimuth
        if self._last is not None and state.t < self._last[0] - EPS_S:  # a clock that went back: a new world
            self._lags.clear()
        elif self._last is not None:
            t0, alpha0 = self._last
            commanded = self._command_at(t0)
            # Consecutive samples only: across a gap (or a clock that went back) the command in force is unknown.
            if commanded is not None and EPS_S < state.t - t0 <= LOOP_PERIOD_S + EPS_S:
                predicted = servo(alpha0, commanded, state.t - t0)
                self._lags.append((state.t, wrap_angle(predicted - alpha) * math.copysign(1.0, predicted - alpha0)))
        self._last = (state.t, alpha)

    def _command_at(self, t: float) -> float | None:
        due = [c for c in self._commands if c[0] <= t + EPS_S]
        return max(due)[1] if due else None

    def check(self, now: float) -> Condition:
        while self._lags and self._lags[0][0] <= now - AZIMUTH_WINDOW_S + EPS_S:
            self._lags.popleft()
        lag = sum(lag for _, lag in self._lags)
        symptom = None
        if lag > AZIMUTH_LAG_RAD and self._last is not None and self._commands:
            symptom = (
                f"The {POD_NAMES[self.pod]} thruster's azimuth does not follow its command: it stands at "
                f"{math.degrees(self._last[1]):.0f} deg, commanded {math.degrees(self._commands[-1][1]):.0f} deg, "
                f"{math.degrees(lag):.0f} deg behind its servo over {AZIMUTH_WINDOW_S:g} s."
            )
        return self._judge(now, symptom)
