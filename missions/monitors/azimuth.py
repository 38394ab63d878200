"""Azimuth feedback against command: a pod whose reported angle (ActuatorState) stands still while
every angle commanded (ActuatorCmd) is away from it, a seized slewing gear.

    AzimuthMonitor(pod).command(cmd); .state(state); .check(now, time_scale) -> Condition

Over the last AZIMUTH_WINDOW_S (and, at numeric time scales, the commands' latency: any of them may
be the one in force), every command is more than AZIMUTH_ERROR_RAD from where the azimuth stands,
and it has moved less than half that: a healthy servo (thesis Ch. 3.1; vessel/params.yaml: a
saturated proportional loop) would have closed most of the gap or be slewing. A pod stuck where its
command stays shows nothing, as on a real vessel: it then gives what it is asked for.
"""

from __future__ import annotations

import math

from bus.messages import ActuatorCmd, ActuatorState, TimeScale
from missions.config import AZIMUTH_ERROR_RAD, AZIMUTH_WINDOW_S, MONITOR_CLEAR_S
from missions.monitors.condition import Condition, Monitor
from missions.monitors.window import Window, commanding, commands_in_force, late_s, window_s
from vessel.angles import wrap_angle

POD_NAMES = ("fore", "aft")


class AzimuthMonitor(Monitor):
    def __init__(self, pod: int):
        super().__init__(0.0, MONITOR_CLEAR_S)  # the window is the dwell
        self.pod, self.key = pod, f"azimuth/{pod}"
        self._commands, self._angles = Window(), Window()

    def command(self, cmd: ActuatorCmd) -> None:
        self._commands.add(cmd.t, cmd.thrusters[self.pod].azimuth, late_s(cmd.t, self._angles.last_t))

    def state(self, state: ActuatorState) -> None:
        self._angles.add(state.t, state.thrusters[self.pod].azimuth)

    def check(self, now: float, time_scale: TimeScale) -> Condition:
        """Judged at the newest state heard, against the commands sent by then: a state that comes
        late (a loaded machine) must not meet commands it could not yet have answered. Without a
        command in force (window.commanding) nothing is judged."""
        end, symptom = self._angles.last_t, None
        if end is not None and commanding(self._commands, end, time_scale):
            start = end - window_s(AZIMUTH_WINDOW_S, time_scale)
            commands = commands_in_force(self._commands, start, end, time_scale)
            angles = self._angles.between(start, end)
            if commands and angles:
                symptom = self._symptom(commands, angles)
        return self._judge(now, symptom)

    def _symptom(self, commands: list[float], angles: list[float]) -> str | None:
        at = angles[-1]
        away = min(abs(wrap_angle(c - at)) for c in commands)
        moved = max(abs(wrap_angle(a - at)) for a in angles)
        if away <= AZIMUTH_ERROR_RAD or moved >= AZIMUTH_ERROR_RAD / 2:
            return None
        return (
            f"The {POD_NAMES[self.pod]} thruster's azimuth does not follow its command: it stands at "
            f"{math.degrees(at):.0f} deg, commanded {math.degrees(commands[-1]):.0f} deg."
        )
