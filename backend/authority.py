"""Command authority (issue 22; docs/command-authority.md): per vessel, which client may command it,
held on a lease its holder renews and that lapses on its own.

The rule: a command is accepted from the holder, and from anyone while nobody holds an unexpired
lease (so a script that never takes control works on a vessel no console holds); from anyone else it
is refused with ControlRefused, whose message names the holder and since when.
"""

from __future__ import annotations

import threading
import time
from collections.abc import Callable
from dataclasses import dataclass
from datetime import datetime

from backend.db import now


class ControlRefused(RuntimeError):
    """Another client holds control; the message is the API's one sentence (409)."""


@dataclass(frozen=True)
class Lease:
    client: str
    operator: str
    since: datetime
    """Wall time (UTC) the client took control; a renewal keeps it."""
    renewed: float
    """Monotonic s of the last take or renewal."""


class CommandAuthority:
    """The holders, one per vessel; taking and checking are serialised by one lock, so of two clients
    taking control at once exactly one holds it after."""

    def __init__(self, lease_s: float, clock: Callable[[], float] = time.monotonic):
        self.lease_s = lease_s
        self.clock = clock
        self._leases: dict[str, Lease] = {}
        self._lock = threading.Lock()

    def holder(self, vessel: str) -> Lease | None:
        """The unexpired lease on `vessel`, if any."""
        with self._lock:
            return self._live(vessel)

    def expires_in_s(self, lease: Lease) -> float:
        return max(0.0, lease.renewed + self.lease_s - self.clock())

    def take(self, vessel: str, client: str, operator: str, force: bool) -> Lease:
        """Take or renew control of `vessel`; ControlRefused while another client holds it, unless `force`."""
        with self._lock:
            held = self._live(vessel)
            if held is not None and held.client != client and not force:
                raise ControlRefused(
                    f"{_who(held)} has held control of '{vessel}' since {_clock_time(held.since)}; "
                    "take it over with force: true."
                )
            since = held.since if held is not None and held.client == client else now()
            lease = Lease(client, operator, since, self.clock())
            self._leases[vessel] = lease
            return lease

    def release(self, vessel: str, client: str | None) -> None:
        """Give control of `vessel` back; ControlRefused when another client holds it."""
        with self._lock:
            held = self._live(vessel)
            if held is None:
                return
            if held.client != client:
                raise ControlRefused(f"{_who(held)} holds control of '{vessel}'; only the holder can release it.")
            del self._leases[vessel]

    def require(self, vessel: str, client: str | None) -> None:
        """Return if `client` may command `vessel` now (the module's rule), else ControlRefused."""
        with self._lock:
            held = self._live(vessel)
        if held is None or held.client == client:
            return
        raise ControlRefused(
            f"{_who(held)} has had control of '{vessel}' since {_clock_time(held.since)}; "
            f"take control (POST /api/v1/vessels/{vessel}/control) to command it."
        )

    def _live(self, vessel: str) -> Lease | None:
        lease = self._leases.get(vessel)
        if lease is not None and self.clock() - lease.renewed > self.lease_s:
            del self._leases[vessel]
            return None
        return lease


def _who(lease: Lease) -> str:
    return f"Console '{lease.client}' (operator '{lease.operator}')"


def _clock_time(at: datetime) -> str:
    return at.strftime("%H:%M:%S UTC")
