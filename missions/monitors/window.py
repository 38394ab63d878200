"""A window of commands or feedback samples over the last seconds of sim time, as the actuator
monitors (missions.monitors.azimuth, .thrust) hold their pods' commands and states against each other.

    window_s(judged_s, time_scale) -> s      judged_s and the commands' latency at the time scale
    commanding(commands, end, time_scale)    whether a command is in force at `end` (COMMAND_FRESH_S)
    commands_in_force(commands, start, end, time_scale) -> [value] | None   unbroken, heard in time
    Window().add(t, value, late_s); .between(start, end, acted, fresh_s) -> [value] | None; .last_t
"""

from __future__ import annotations

import math
from collections import deque
from itertools import pairwise

from bus.messages import TimeScale
from bus.ticks import EPS_S, sim_seconds_at_least
from missions.config import ACTUATOR_LATENCY_S, COMMAND_FRESH_S


def window_s(judged_s: float, time_scale: TimeScale) -> float:
    """judged_s of sim time and the commands' latency at this time scale (ACTUATOR_LATENCY_S)."""
    return judged_s + sim_seconds_at_least(0.0, ACTUATOR_LATENCY_S, time_scale)


class Window:
    """Samples (t, value) of the last few seconds, and the one before them (in force at their start),
    each with how late it was heard: the sim seconds by which the newest feedback then was past its t."""

    def __init__(self) -> None:
        self.samples: deque[tuple[float, float, float]] = deque()

    def add(self, t: float, value: float, late_s: float = 0.0) -> None:
        if self.samples and t < self.samples[-1][0] - EPS_S:  # a clock that went back: a new world
            self.samples.clear()
        self.samples.append((t, value, late_s))

    @property
    def last_t(self) -> float | None:
        return self.samples[-1][0] if self.samples else None

    def between(self, start: float, end: float, acted: bool = False, fresh_s: float = math.inf) -> list[float] | None:
        """The values in force from `start` to `end`, or None if the samples do not reach back that far.
        `acted`: only those that acted before `end` (a command sent at `end` has not moved anything yet).
        `fresh_s`: a sample heard later than this is left out, and a gap longer than this between the
        rest breaks the reach, as the thrusters' own timeout stops them: the commands of a DP node that
        hung, and the backlog it sends when it wakes, were never in force."""
        while len(self.samples) > 1 and self.samples[1][0] <= start + EPS_S:
            self.samples.popleft()
        last = end - EPS_S if acted else end + EPS_S
        samples = [(t, v) for t, v, late_s in self.samples if late_s <= fresh_s and t <= last]
        if not samples or samples[0][0] > start + EPS_S:
            return None
        if any(later - t > fresh_s for (t, _), (later, _) in pairwise(samples)):
            return None
        return [v for _, v in samples]


def fresh_s(time_scale: TimeScale) -> float:
    """Sim seconds after which a command is no longer in force (COMMAND_FRESH_S and the latency)."""
    return window_s(COMMAND_FRESH_S, time_scale)


def late_s(t: float, feedback_t: float | None) -> float:
    """How late a sample of time t is heard, with the newest feedback heard being of feedback_t."""
    return 0.0 if feedback_t is None else max(0.0, feedback_t - t)


def commanding(commands: Window, end: float, time_scale: TimeScale) -> bool:
    """Whether a command heard in time is recent enough at `end` to be in force (COMMAND_FRESH_S)."""
    fresh = fresh_s(time_scale)
    return any(end - t <= fresh and late <= fresh for t, _, late in commands.samples)


def commands_in_force(commands: Window, start: float, end: float, time_scale: TimeScale) -> list[float] | None:
    """The commands that acted from `start` to `end`, or None unless they ran unbroken over all of it."""
    return commands.between(start, end, acted=True, fresh_s=fresh_s(time_scale))
