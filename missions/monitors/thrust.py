"""Force feedback against command: a pod that delivers (ActuatorState) much less force than its
propeller would from the forces commanded (ActuatorCmd): a tripped drive, a fouled propeller.

    ThrustMonitor(pod).command(cmd); .state(state); .check(now) -> Condition

The propeller is the simulator's and the thesis's structure (Ch. 3.1; vessel/params.yaml): first
order in rpm, n_dot = (n_cmd - n) / T_n, f = k n|n|, the command saturated at f_max. The model's rpm
starts from the first one reported and then follows the commands alone (the newest sent by each
instant), so it expects what a healthy pod would deliver, its lag included; a delivered force under
THRUST_RATIO of that, for an expected force of at least THRUST_MIN_N, for THRUST_DWELL_S, raises.
"""

from __future__ import annotations

import math
from collections import deque

from bus.messages import ActuatorCmd, ActuatorState
from bus.ticks import EPS_S
from missions.config import MONITOR_CLEAR_S, THRUST_DWELL_S, THRUST_MIN_N, THRUST_RATIO
from missions.monitors.azimuth import COMMANDS_KEPT, POD_NAMES
from missions.monitors.condition import Condition, Monitor
from vessel.params import PARAMS, VesselParams
from vessel.thrusters import force_from_rpm, rpm_for_force


class ThrustMonitor(Monitor):
    def __init__(self, pod: int, p: VesselParams = PARAMS):
        super().__init__(THRUST_DWELL_S, MONITOR_CLEAR_S)
        self.pod, self.key, self.p = pod, f"thrust/{pod}", p
        self._commands: deque[tuple[float, float]] = deque(maxlen=COMMANDS_KEPT)
        self._model: tuple[float, float] | None = None  # (t, rpm) of the model at the last state
        self.expected_n = self.delivered_n = 0.0

    def command(self, cmd: ActuatorCmd) -> None:
        self._commands.append((cmd.t, cmd.thrusters[self.pod].force))

    def state(self, state: ActuatorState) -> None:
        reported = state.thrusters[self.pod]
        if self._model is None or state.t < self._model[0] - EPS_S:  # the first, or a new world
            rpm = reported.rpm
        else:
            t0, rpm = self._model
            due = [c for c in self._commands if c[0] <= t0 + EPS_S]
            if due:
                force = min(max(due)[1], self.p.thrusters.force_max)  # saturated at the thruster
                target = float(rpm_for_force(force, self.p))
                rpm = target + (rpm - target) * math.exp(-(state.t - t0) / self.p.thrusters.propeller_time_constant)
        self._model = (state.t, rpm)
        self.expected_n, self.delivered_n = float(force_from_rpm(rpm, self.p)), reported.force

    def check(self, now: float) -> Condition:
        symptom = None
        if self.expected_n >= THRUST_MIN_N and self.delivered_n < THRUST_RATIO * self.expected_n:
            symptom = (
                f"The {POD_NAMES[self.pod]} thruster delivers {self.delivered_n:.0f} N of the "
                f"{self.expected_n:.0f} N its commands ask for ({self.delivered_n / self.expected_n:.0%})."
            )
        return self._judge(now, symptom)
