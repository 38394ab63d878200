"""Force feedback against command: a pod that delivers (ActuatorState) much less force than it has
been commanded (ActuatorCmd): a tripped drive, a fouled propeller.

    ThrustMonitor(pod).command(cmd); .state(state); .check(now, time_scale) -> Condition

The least force commanded over the last THRUST_WINDOW_S (and the commands' latency at numeric time
scales), saturated at f_max as the thruster saturates it, is what a healthy pod delivers by now
within its propeller's lag (thesis Ch. 3.1; vessel/params.yaml: first order in rpm, T_n = 0.3 s);
a delivered force under THRUST_RATIO of it, for a least force of at least THRUST_MIN_N, for
THRUST_DWELL_S, raises.
"""

from __future__ import annotations

from bus.messages import ActuatorCmd, ActuatorState, TimeScale
from missions.config import MONITOR_CLEAR_S, THRUST_DWELL_S, THRUST_MIN_N, THRUST_RATIO, THRUST_WINDOW_S
from missions.monitors.azimuth import POD_NAMES
from missions.monitors.condition import Condition, Monitor
from missions.monitors.window import Window, commanding, commands_in_force, late_s, window_s
from vessel.params import PARAMS, VesselParams


class ThrustMonitor(Monitor):
    def __init__(self, pod: int, p: VesselParams = PARAMS):
        super().__init__(THRUST_DWELL_S, MONITOR_CLEAR_S)
        self.pod, self.key, self.force_max = pod, f"thrust/{pod}", p.thrusters.force_max
        self._commands = Window()
        self._delivered: tuple[float, float] | None = None  # (t, N) of the newest state

    def command(self, cmd: ActuatorCmd) -> None:
        feedback_t = None if self._delivered is None else self._delivered[0]
        self._commands.add(cmd.t, min(cmd.thrusters[self.pod].force, self.force_max), late_s(cmd.t, feedback_t))

    def state(self, state: ActuatorState) -> None:
        self._delivered = (state.t, state.thrusters[self.pod].force)

    def check(self, now: float, time_scale: TimeScale) -> Condition:
        """Judged at the newest state heard, against the commands sent by then, while one is in
        force (as the azimuths are)."""
        symptom = None
        if self._delivered is None or not commanding(self._commands, self._delivered[0], time_scale):
            return self._judge(now, symptom)
        t, delivered = self._delivered
        commands = commands_in_force(self._commands, t - window_s(THRUST_WINDOW_S, time_scale), t, time_scale)
        if commands and (least := min(commands)) >= THRUST_MIN_N:
            if delivered < THRUST_RATIO * least:
                symptom = (
                    f"The {POD_NAMES[self.pod]} thruster delivers {delivered:.0f} N of the at least "
                    f"{least:.0f} N commanded ({delivered / least:.0%})."
                )
        return self._judge(now, symptom)
