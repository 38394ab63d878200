"""Vessel-side messages that outlive their listener: the backend may be down when the vessel says
something, and must still store it once it is back.

    KeptLog(bus, key, kept).publish(make) -> message    make(boot, seq) builds the numbered message
    EventLog(bus, vessel, source).publish(t, level, message) -> Event

Each message goes out on its key numbered with this process's boot id and a sequence number, and the
last `kept` stay in this process (Bus.publish_kept) for a listener that subscribes with
Bus.subscribe_history, which hears them when it (re)joins. (source, boot, seq) names a message once,
so a listener that hears one twice stores it once. Events go out this way, and vessel-side alarms
(bus.alarms) through the same KeptLog.
"""

from __future__ import annotations

import secrets
import threading
from collections.abc import Callable
from typing import TypeVar

from bus import keys
from bus.messages import Event, EventLevel, Message
from bus.session import Bus

EVENTS_KEPT = 256
"""Choice: events a vessel-side process keeps for a listener that was away (a DP node says a few per
mission; 256 outlast a backend restart by far)."""

M = TypeVar("M", bound=Message)


class KeptLog:
    """Numbered messages on one key, the last `kept` kept in the sender."""

    def __init__(self, bus: Bus, key: str, kept: int):
        self.bus, self.key, self.kept = bus, key, kept
        self.boot = secrets.token_hex(4)
        self._seq = 0
        self._lock = threading.Lock()

    def publish(self, make: Callable[[str, int], M]) -> M:
        """Publish `make(boot, seq)`, the message numbered next."""
        with self._lock:
            message = make(self.boot, self._seq)
            self._seq += 1
            self.bus.publish_kept(self.key, message, self.kept)  # under the lock: seq order is publish order
        return message


class EventLog:
    def __init__(self, bus: Bus, vessel: str, source: str):
        self.source = source
        self._log = KeptLog(bus, keys.event(vessel), EVENTS_KEPT)
        self.boot = self._log.boot

    def publish(self, t: float, level: EventLevel, message: str) -> Event:
        return self._log.publish(
            lambda boot, seq: Event(t=t, level=level, source=self.source, message=message, boot=boot, seq=seq)
        )
