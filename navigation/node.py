"""The observer on the bus, vessel side (`python -m navigation`, a process of its own):

    NavigationNode(bus, vessel)   subscribes to sensors/gnss and sensors/imu; publishes nav, events
                                  and a heartbeat (`ferry/{vessel}/heartbeat/observer`)

GNSS and IMU come on separate keys, each on a bus thread of its own. The node gathers them by
instant and steps the observer once per instant, in time order, on a thread of its own: when both
sensors of the instant are in, when a later instant is complete, or when JOIN_WAIT_S of wall time
has passed since the instant's first message (a real vessel whose GNSS falls silent). A receiver's
restart (a simulator reset) is taken at once, and any older instant still waiting is dropped. So
in lockstep the navigation of instant t is out before anything that waits for it acts on t (the DP
node, the mission runner), and a run is the same every time.
"""

from __future__ import annotations

import threading
import time
from dataclasses import dataclass

from bus import keys
from bus.events import EventLog
from bus.heartbeat import Heartbeats
from bus.messages import GnssFix, ImuSample
from bus.session import Bus
from bus.ticks import EPS_S
from navigation.config import JOIN_WAIT_S
from navigation.observer import Observer

SOURCE = "observer"


@dataclass
class Instant:
    t: float
    arrived: float  # time.monotonic() of its first message
    fix: GnssFix | None = None
    imu: ImuSample | None = None

    @property
    def complete(self) -> bool:
        return self.fix is not None and self.imu is not None


class NavigationNode:
    def __init__(self, bus: Bus, vessel: str, observer: Observer | None = None):
        self.bus, self.vessel = bus, keys.check_vessel_id(vessel)
        self.observer = observer or Observer()
        self.events = EventLog(bus, vessel, SOURCE)
        self._pending: dict[float, Instant] = {}
        self._restart: GnssFix | None = None
        self._done_t = -1.0  # the latest instant stepped
        self._closed = False
        self._arrived = threading.Condition()
        bus.subscribe(keys.sensors_gnss(vessel), GnssFix, self._on_gnss)
        bus.subscribe(keys.sensors_imu(vessel), ImuSample, self._on_imu)
        self._thread = threading.Thread(target=self._run, name=f"navigation-{vessel}", daemon=True)
        self._thread.start()
        self.heartbeats = Heartbeats(bus, vessel, SOURCE, self._heartbeat)

    def close(self) -> None:
        self.heartbeats.close()
        with self._arrived:
            self._closed = True
            self._arrived.notify_all()
        self._thread.join(timeout=2.0)

    def _heartbeat(self) -> dict:
        observer = self.observer
        if observer.position is None:
            return {"t": 0.0, "detail": "Waiting for the first GNSS fix."}
        detail = (
            f"GNSS position: {observer.position_aiding.state}, heading: {observer.heading_aiding.state}; "
            f"{'valid' if observer.valid else 'not valid'}."
        )
        return {"t": max(observer.t, 0.0), "detail": detail}

    # ---- bus threads

    def _on_gnss(self, _key: str, fix: GnssFix) -> None:
        with self._arrived:
            if fix.restart:
                self._restart = fix
            elif (instant := self._instant(fix.t)) is not None:
                instant.fix = fix
            self._arrived.notify_all()

    def _on_imu(self, _key: str, sample: ImuSample) -> None:
        with self._arrived:
            if (instant := self._instant(sample.t)) is not None:
                instant.imu = sample
            self._arrived.notify_all()

    def _instant(self, t: float) -> Instant | None:
        """The instant at t, waiting; None for one already stepped (its partner came too late)."""
        if t <= self._done_t + EPS_S:
            return None
        key = round(t, 6)
        if key not in self._pending:
            self._pending[key] = Instant(t, time.monotonic())
        return self._pending[key]

    # ---- the node's thread

    def _run(self) -> None:
        while True:
            with self._arrived:
                work = self._arrived.wait_for(self._next, timeout=JOIN_WAIT_S)
                if self._closed:
                    return
                if not work:
                    continue
                if self._restart is not None:
                    fix, self._restart = self._restart, None
                    self._pending.clear()  # older instants, or another world's
                    step = (fix.t, fix, None)
                else:
                    instant = self._pending.pop(min(self._pending))
                    step = (instant.t, instant.fix, instant.imu)
                self._done_t = step[0]
            self._step(*step)

    def _next(self) -> bool:
        """Whether there is something to step now (under the lock)."""
        if self._closed or self._restart is not None:
            return True
        if not self._pending:
            return False
        first = self._pending[min(self._pending)]
        return (
            first.complete
            or any(i.complete for i in self._pending.values())
            or time.monotonic() - first.arrived >= JOIN_WAIT_S
        )

    def _step(self, t: float, fix: GnssFix | None, imu: ImuSample | None) -> None:
        nav, said = self.observer.step(t, fix, imu)
        if nav is not None:
            self.bus.publish(keys.nav(self.vessel), nav)
        for level, message in said:
            self.events.publish(t, level, message)
