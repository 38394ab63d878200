"""The Zenoh session: configuration, typed publish/subscribe and request/reply.

`make run`'s supervisor is a router on loopback (CONTRACT.md: Zenoh on tcp/127.0.0.1:7447), as zenohd
is in docker-compose, and every other process a client of it (`mode="client"`, `connect` to the
router); peer mode serves tests that link a few sessions directly. Multicast scouting is off.
A subscriber decodes every sample into its message type; a sample that does not decode (malformed
JSON, NaN, unknown fields, wrong types) is logged, counted and dropped, and the callback never sees it.
What must not be lost when a listener is away (vessel-side events) goes out with `publish_kept` and is
heard with `subscribe_history` (zenoh.ext's AdvancedPublisher cache and AdvancedSubscriber history).
Each subscription hands its samples on from a thread of its own, so a slow listener delays only
itself; streams where only the present matters (the clock, navigation, lidar) are heard with
`subscribe_latest`, and a listener slower than its stream skips to the newest sample instead of queueing.
"""

from __future__ import annotations

import json
import logging
import os
import threading
from collections import deque
from collections.abc import Callable
from dataclasses import dataclass
from typing import Literal, TypeVar

import zenoh
import zenoh.ext
from pydantic import BaseModel, ValidationError

log = logging.getLogger(__name__)

M = TypeVar("M", bound=BaseModel)
T = TypeVar("T")

FIFO_LIMIT = 100_000
"""Choice: samples a subscription keeps waiting for its listener before it drops the oldest; minutes
of the busiest stream at x10, so it bounds the memory of a listener that has hung, nothing else."""

DEFAULT_ENDPOINT = "tcp/127.0.0.1:7447"


@dataclass(frozen=True)
class BusConfig:
    mode: Literal["peer", "client", "router"] = "peer"
    listen: tuple[str, ...] = (DEFAULT_ENDPOINT,)
    connect: tuple[str, ...] = ()
    multicast_scouting: bool = False

    @classmethod
    def from_env(cls) -> BusConfig:
        """FERRY_ZENOH_MODE, FERRY_ZENOH_LISTEN and FERRY_ZENOH_CONNECT (comma-separated endpoints)."""

        def endpoints(name: str, default: tuple[str, ...]) -> tuple[str, ...]:
            value = os.environ.get(name)
            return default if value is None else tuple(e for e in value.split(",") if e)

        mode = os.environ.get("FERRY_ZENOH_MODE", "peer")
        if mode not in ("peer", "client", "router"):
            raise ValueError(f"FERRY_ZENOH_MODE must be 'peer', 'client' or 'router', not {mode!r}.")
        listen_default = (DEFAULT_ENDPOINT,) if mode != "client" else ()
        return cls(
            mode=mode,
            listen=endpoints("FERRY_ZENOH_LISTEN", listen_default),
            connect=endpoints("FERRY_ZENOH_CONNECT", ()),
        )

    def to_zenoh(self) -> zenoh.Config:
        config = zenoh.Config()
        config.insert_json5("mode", json.dumps(self.mode))
        config.insert_json5("listen/endpoints", json.dumps(list(self.listen)))
        config.insert_json5("connect/endpoints", json.dumps(list(self.connect)))
        config.insert_json5("scouting/multicast/enabled", json.dumps(self.multicast_scouting))
        return config


def decode(payload: bytes, message_type: type[M]) -> M:
    """Parse one payload; raises ValueError (pydantic's ValidationError is one) if it is not valid."""
    return message_type.model_validate_json(payload)


class Bus:
    """One Zenoh session shared by every component of a process."""

    def __init__(self, config: BusConfig = BusConfig()):
        self.config = config
        self._session = zenoh.open(config.to_zenoh())
        self._publishers: dict[str, zenoh.Publisher] = {}
        self._kept: dict[str, zenoh.ext.AdvancedPublisher] = {}
        self._lock = threading.Lock()
        self._handles: list = []
        self._inboxes: list[_Inbox] = []
        self._closed = False
        self.dropped = 0
        """Samples rejected at decoding since the session opened."""

    def publish(self, key: str, message: BaseModel) -> None:
        self.put(key, message.model_dump_json().encode())

    def put(self, key: str, payload: bytes) -> None:
        """Publish raw bytes (a replay, or a test of what receivers do with bad input). After close()
        this does nothing: a component still finishing its last period must not crash on shutdown."""
        if self._closed:
            return
        with self._lock:
            publisher = self._publishers.get(key)
            if publisher is None:
                publisher = self._publishers[key] = self._session.declare_publisher(key)
        publisher.put(payload)

    def publish_kept(self, key: str, message: BaseModel, samples: int) -> None:
        """Publish, and keep the last `samples` on `key` in this process for a `subscribe_history`
        listener that joins later (one cache per key, sized by its first caller). Nothing after close()."""
        if self._closed:
            return
        with self._lock:
            publisher = self._kept.get(key)
            if publisher is None:
                publisher = self._kept[key] = zenoh.ext.declare_advanced_publisher(
                    self._session,
                    key,
                    cache=zenoh.ext.CacheConfig(max_samples=samples),
                    sample_miss_detection=zenoh.ext.MissDetectionConfig(
                        heartbeat=None, sporadic_heartbeat=None
                    ),  # sequence numbers, no timestamping
                    publisher_detection=True,
                )
        publisher.put(message.model_dump_json().encode())

    def subscribe(self, key: str, message_type: type[M], callback: Callable[[str, M], None]) -> None:
        """Call `callback(key, message)` for every valid sample on `key` (wildcards allowed), in order,
        from a thread of this subscription's own (_Fifo)."""
        self._inbox(key, _Fifo(key, self._decoding(message_type, callback)))

    def subscribe_latest(self, key: str, message_type: type[M], callback: Callable[[str, M], None]) -> None:
        """As subscribe, but with only the newest sample on each matching key: one not yet taken when
        a newer one arrives is dropped, so a listener slower than its stream (lidar at x10 is 100 scans
        a wall second) works on the present, not on a queue of the past (_Latest)."""
        self._inbox(key, _Latest(key, self._decoding(message_type, callback)))

    def subscribe_history(self, key: str, message_type: type[M], callback: Callable[[str, M], None]) -> None:
        """As subscribe, and also hear what `publish_kept` publishers on `key` still keep whenever this
        session meets one (at start-up, or once it or the link is back): samples may come twice."""
        self._handles.append(
            zenoh.ext.declare_advanced_subscriber(
                self._session,
                key,
                _from_sample(self._decoding(message_type, callback)),
                history=zenoh.ext.HistoryConfig(detect_late_publishers=True),
            )
        )

    def subscribe_raw(self, key: str, callback: Callable[[str, bytes], None]) -> None:
        """Call `callback(key, payload)` for every sample on `key`, undecoded (recording, replay), as subscribe."""
        self._inbox(key, _Fifo(key, _shielded(callback)))

    def _inbox(self, key: str, inbox: _Inbox) -> None:
        """Zenoh hands a subscriber its samples through a bounded queue, and a full one stalls the
        session's network thread, so one listener slower than its stream held back every other of the
        process (the recorder did so to the runner's clock at x10): the network thread only puts the
        sample in the subscription's own inbox, and the inbox's thread hands it on."""
        self._inboxes.append(inbox)
        callback = zenoh.handlers.Callback(_from_sample(inbox.put), indirect=False)
        self._handles.append(self._session.declare_subscriber(key, callback))

    def serve(
        self,
        key: str,
        request_type: type[M],
        handler: Callable[[M], BaseModel],
        error_reply: Callable[[str], BaseModel],
    ) -> None:
        """Answer queries on `key`: a valid request gets `handler(request)`, another `error_reply(sentence)`."""

        def on_query(query: zenoh.Query) -> None:
            payload = query.payload.to_bytes() if query.payload is not None else b""
            try:
                request = decode(payload, request_type)
            except ValueError as error:
                self._drop(key, request_type, error)
                reply = error_reply(f"Malformed {request_type.__name__}: {_first_error(error)}.")
            else:
                try:
                    reply = handler(request)
                except Exception as error:
                    log.exception("Handler for %s failed", key)
                    reply = error_reply(f"{type(error).__name__}: {error}")
            query.reply(key, reply.model_dump_json())

        self._handles.append(self._session.declare_queryable(key, on_query))

    def request(self, key: str, message: BaseModel, reply_type: type[M], timeout_s: float = 2.0) -> M:
        """Send one query and return the first valid reply; TimeoutError if none arrives in time."""
        for reply in self._session.get(key, payload=message.model_dump_json(), timeout=timeout_s):
            if reply.ok is not None:
                try:
                    return decode(reply.ok.payload.to_bytes(), reply_type)
                except ValueError as error:
                    self._drop(key, reply_type, error)
        raise TimeoutError(f"No reply on {key} within {timeout_s:g} s.")

    def close(self) -> None:
        self._closed = True
        for handle in [*self._handles, *self._kept.values()]:
            handle.undeclare()
        for inbox in self._inboxes:
            inbox.close()
        self._handles.clear()
        self._inboxes.clear()
        self._kept.clear()
        self._session.close()

    def __enter__(self) -> Bus:
        return self

    def __exit__(self, *exc) -> None:
        self.close()

    def _decoding(self, message_type: type[M], callback: Callable[[str, M], None]) -> Callable[[str, bytes], None]:
        """A handler that decodes, drops what does not decode, and shields its thread from the callback."""
        shielded = _shielded(callback)

        def on_payload(key: str, payload: bytes) -> None:
            try:
                message = decode(payload, message_type)
            except ValueError as error:
                self._drop(key, message_type, error)
                return
            shielded(key, message)

        return on_payload

    def _drop(self, key: str, message_type: type, error: ValueError) -> None:
        self.dropped += 1
        log.warning("Dropped a malformed %s on %s: %s", message_type.__name__, key, _first_error(error))


def _first_error(error: ValueError) -> str:
    if isinstance(error, ValidationError):
        first = error.errors()[0]
        where = ".".join(str(part) for part in first["loc"]) or "message"
        return f"{where}: {first['msg']}"
    return str(error)


def _from_sample(handle: Callable[[str, bytes], None]) -> Callable[[zenoh.Sample], None]:
    return lambda sample: handle(str(sample.key_expr), sample.payload.to_bytes())


def _shielded(callback: Callable[[str, T], None]) -> Callable[[str, T], None]:
    def call(key: str, value: T) -> None:
        try:
            callback(key, value)
        except Exception:  # a consumer's bug must not kill its subscription's thread
            log.exception("Handler for %s failed", key)

    return call


class _Inbox:
    """A subscription's samples between the network thread (put) and its own thread (handle)."""

    def __init__(self, key: str, handle: Callable[[str, bytes], None]):
        self._handle = handle
        self._arrived = threading.Condition()
        self._closed = False
        self._thread = threading.Thread(target=self._run, name=f"subscriber {key}", daemon=True)
        self._thread.start()

    def put(self, key: str, payload: bytes) -> None:
        with self._arrived:
            self._keep(key, payload)
            self._arrived.notify()

    def close(self) -> None:
        """Hand on nothing more; the thread ends once the callback it may be in returns. Not joined: a
        callback waiting on its lockstep or a planner would hold up a process's shutdown per inbox."""
        with self._arrived:
            self._closed = True
            self._arrived.notify()

    def _run(self) -> None:
        while True:
            with self._arrived:
                self._arrived.wait_for(lambda: self._waiting() or self._closed)
                if self._closed:
                    return
                samples = self._take()
            for key, payload in samples:
                self._handle(key, payload)

    def _keep(self, key: str, payload: bytes) -> None:
        raise NotImplementedError

    def _waiting(self) -> bool:
        raise NotImplementedError

    def _take(self) -> list[tuple[str, bytes]]:
        raise NotImplementedError


class _Fifo(_Inbox):
    """Every sample, in order. Bounded only against a listener that has stopped for good: past
    FIFO_LIMIT waiting samples the oldest go, counted and logged."""

    def __init__(self, key: str, handle: Callable[[str, bytes], None]):
        self._queue: deque[tuple[str, bytes]] = deque(maxlen=FIFO_LIMIT)
        self.overflowed = 0
        super().__init__(key, handle)

    def _keep(self, key: str, payload: bytes) -> None:
        if len(self._queue) == FIFO_LIMIT:
            self.overflowed += 1
            if self.overflowed == 1:
                log.warning("The listener on %s is %d samples behind: the oldest are dropped.", key, FIFO_LIMIT)
        self._queue.append((key, payload))

    def _waiting(self) -> bool:
        return bool(self._queue)

    def _take(self) -> list[tuple[str, bytes]]:
        samples = list(self._queue)
        self._queue.clear()
        return samples


class _Latest(_Inbox):
    """The newest sample on each key (subscribe_latest)."""

    def __init__(self, key: str, handle: Callable[[str, bytes], None]):
        self._pending: dict[str, bytes] = {}
        super().__init__(key, handle)

    def _keep(self, key: str, payload: bytes) -> None:
        self._pending[key] = payload

    def _waiting(self) -> bool:
        return bool(self._pending)

    def _take(self) -> list[tuple[str, bytes]]:
        samples = list(self._pending.items())
        self._pending.clear()
        return samples
