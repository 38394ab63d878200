"""A window of commands or feedback samples over the last seconds of sim time, as the actuator
monitors (missions.monitors.azimuth, .thrust) hold their pods' commands and states against each other.

    window_s(judged_s, time_scale) -> s      judged_s and the commands' latency at the time scale
    commanding(commands, end, time_scale)    whether a command is in force at `end` (COMMAND_FRESH_S)
    Window().add(t, value); .between(start, end, acted=False) -> [value] | None; .last_t
"""

from __future__ import annotations

from collections import deque

from bus.messages import TimeScale
from bus.ticks import EPS_S, sim_seconds_at_least
from missions.config import ACTUATOR_LATENCY_S, COMMAND_FRESH_S


def window_s(judged_s: float, time_scale: TimeScale) -> float:
    """judged_s of sim time and the commands' latency at this time scale (ACTUATOR_LATENCY_S)."""
    return judged_s + sim_seconds_at_least(0.0, ACTUATOR_LATENCY_S, time_scale)


class Window:
    """Samples (t, value) of the last few seconds, and the one before them (in force at their start)."""

    def __init__(self) -> None:
        self.samples: deque[tuple[float, float]] = deque()

    def add(self, t: float, value: float) -> None:
        if self.samples and t < self.samples[-1][0] - EPS_S:  # a clock that went back: a new world
            self.samples.clear()
        self.samples.append((t, value))

    @property
    def last_t(self) -> float | None:
        return self.samples[-1][0] if self.samples else None

    def between(self, start: float, end: float, acted: bool = False) -> list[float] | None:
        """The values in force from `start` to `end`, or None if the samples do not reach back that far.
        `acted`: only those that acted before `end` (a command sent at `end` has not moved anything yet)."""
        while len(self.samples) > 1 and self.samples[1][0] <= start + EPS_S:
            self.samples.popleft()
        if not self.samples or self.samples[0][0] > start + EPS_S:
            return None
        last = end - EPS_S if acted else end + EPS_S
        return [v for t, v in self.samples if t <= last]


def commanding(commands: Window, end: float, time_scale: TimeScale) -> bool:
    """Whether the newest command is recent enough at `end` to be in force (COMMAND_FRESH_S)."""
    last = commands.last_t
    return last is not None and end - last <= window_s(COMMAND_FRESH_S, time_scale)
