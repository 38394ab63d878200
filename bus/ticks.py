"""A participant's own period on the bus clock, which publishes every simulator step, and its part
in the lockstep at time scale 'max' (sim.clock.Lockstep), shared by the DP node and the mission runner.

    Ticks(period).due(t) -> Tick | None     the tick to act on at clock time t, if one is due
    sim_seconds_at_least(sim_s, wall_s, time_scale)   a limit in sim time that is never shorter
                                            than wall_s of wall time at numeric scales
    Participant(bus, name, period, wait_s, lock)
        .due(t) -> Tick | None              its Ticks
        with .arriving(): ...               record an input (under the lock), then wake a wait for it
        .wait_for(ready)                    until ready() holds (checked under the lock), at most wait_s
        .ack(t), .keepalive(), .leave()     acted up to t; the same again while it works; out of the lockstep

The clock can go back: a simulator that restarts (or a new world) begins again at 0. A divider
that only waited for its next tick would then stay silent until the new clock caught up with the
old one, and a DP node would leave the thrusters to their command timeout; so a clock earlier than
the last tick acted on starts the count again, and says so (`Tick.restarted`).
"""

from __future__ import annotations

import threading
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from dataclasses import dataclass

from bus import keys
from bus.messages import ClockAck, TimeScale
from bus.session import Bus

EPS_S = 1e-9
"""Bus times closer than this are the same instant (sums of 0.05 s steps are not exact)."""


def sim_seconds_at_least(sim_s: float, wall_s: float, time_scale: TimeScale) -> float:
    """sim_s of sim time, stretched at numeric time scales to no less than wall_s of wall time, so
    that faster than real time a wall-time hiccup of a live sender is not taken for its loss; in
    lockstep ('max') sim_s, for there the clock waits for whoever is late."""
    return sim_s if time_scale == "max" else max(sim_s, wall_s * time_scale)


@dataclass(frozen=True)
class Tick:
    t: float
    restarted: bool  # the clock went back: state kept from before (references, holds) is from another world


class Ticks:
    def __init__(self, period: float):
        self.period = period
        self.next_t = 0.0
        self._last: float | None = None

    def due(self, t: float) -> Tick | None:
        restarted = self._last is not None and t + EPS_S < self._last
        if not restarted and t + EPS_S < self.next_t:
            return None
        self._last, self.next_t = t, t + self.period
        return Tick(t, restarted)


class Participant:
    """One lockstep participant: the clock does not pass an instant it is due at until it acks it.

    In lockstep the simulator publishes an instant's inputs (navigation, a reference streamed one period
    ahead) before its clock, but they arrive on other subscribers' threads, so a tick waits for them,
    bounded by `wait_s` wall seconds, and an accelerated run is the same every time."""

    def __init__(self, bus: Bus, name: str, period: float, wait_s: float, lock: threading.Lock | None = None):
        """`lock`: the one the participant's inputs are kept under, if it has one already."""
        self.bus, self.name, self.period, self.wait_s = bus, name, period, wait_s
        self.ticks = Ticks(period)
        self.acked_t: float | None = None  # the last instant acked; None: not in the lockstep
        self._arrived = threading.Condition(lock)

    def due(self, t: float) -> Tick | None:
        return self.ticks.due(t)

    @contextmanager
    def arriving(self) -> Iterator[None]:
        with self._arrived:
            yield
            self._arrived.notify_all()

    def wait_for(self, ready: Callable[[], bool]) -> None:
        with self._arrived:
            self._arrived.wait_for(ready, timeout=self.wait_s)

    def ack(self, t: float) -> None:
        """Acted for every instant up to t (and joined the lockstep, if not in it); next due at t + period."""
        self.acked_t = t
        self.keepalive()

    def keepalive(self) -> None:
        """The last ack again: a participant that works on (a planner job due) is not silent."""
        assert self.acked_t is not None  # only a participant in the lockstep keeps it waiting
        self.bus.publish(keys.CLOCK_ACK, ClockAck(participant=self.name, t=self.acked_t, period=self.period))

    def leave(self) -> None:
        """Out of the lockstep, so the clock does not wait for it (until it acks again)."""
        if self.acked_t is None:
            return
        self.bus.publish(
            keys.CLOCK_ACK, ClockAck(participant=self.name, t=self.acked_t, period=self.period, leave=True)
        )
        self.acked_t = None
