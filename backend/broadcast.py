"""Fan-out of telemetry to WebSocket clients without ever holding up the bus.

Bus callbacks run on Zenoh's threads; `publish` hands each message to the server's event loop
once (call_soon_threadsafe) and returns. In the loop, every client has a bounded queue: when a
client reads slower than messages arrive, the oldest ones are dropped (decimation), and a client
that has dropped more than `DROP_LIMIT` in a row without reading is disconnected.
"""

from __future__ import annotations

import asyncio
from collections import Counter, deque
from dataclasses import dataclass, field

CLIENT_QUEUE = 64
"""Choice: messages buffered per client (about 3 s of 10 Hz state plus the rest)."""

DROP_LIMIT = 600
"""Choice: a client that has not read for this many dropped messages (about a minute) is closed."""


@dataclass(eq=False)
class Client:
    vessel: str
    operator: bool = False
    """connected with the operator's token (the link monitor counts these, missions.monitors.link)"""
    queue: deque[str] = field(default_factory=lambda: deque(maxlen=CLIENT_QUEUE))
    ready: asyncio.Event = field(default_factory=asyncio.Event)
    dropped_in_a_row: int = 0
    closed: bool = False

    def offer(self, text: str) -> None:
        if len(self.queue) == self.queue.maxlen:
            self.dropped_in_a_row += 1
            if self.dropped_in_a_row > DROP_LIMIT:
                self.closed = True
        self.queue.append(text)
        self.ready.set()

    def close(self) -> None:
        """End `next` now: the client has gone."""
        self.closed = True
        self.ready.set()

    async def next(self) -> str | None:
        """The next message, or None once this client has gone or been dropped for being too slow."""
        while not self.queue and not self.closed:
            self.ready.clear()
            await self.ready.wait()
        if self.closed:
            return None
        self.dropped_in_a_row = 0
        return self.queue.popleft()


class Broadcaster:
    def __init__(self, loop: asyncio.AbstractEventLoop):
        self._loop = loop
        self._clients: set[Client] = set()
        self._operators: Counter[str] = Counter()

    def publish(self, vessel: str | None, text: str) -> None:
        """Send to every client of `vessel` (None: of every vessel). Safe from any thread."""
        if self._clients:
            self._loop.call_soon_threadsafe(self._fan_out, vessel, text)

    def _fan_out(self, vessel: str | None, text: str) -> None:
        for client in self._clients:
            if vessel is None or client.vessel == vessel:
                client.offer(text)

    def connect(self, vessel: str, operator: bool = False) -> Client:
        client = Client(vessel, operator)
        self._clients.add(client)
        self._operators[vessel] += operator
        return client

    def operators(self, vessel: str) -> int:
        """The vessel's clients connected with the operator's token now (from any thread: one read)."""
        return self._operators[vessel]

    def disconnect(self, client: Client) -> None:
        if client in self._clients:
            self._clients.discard(client)
            self._operators[client.vessel] -= client.operator
