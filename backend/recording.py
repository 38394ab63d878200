"""Recordings: a mission's bus traffic written to an MCAP file, raw and as Foxglove's own messages,
to be replayed or opened in Foxglove as it is (docs/recordings.md).

Every sample on the recorded keys is written as it arrives, on its own channel (the key is the topic),
as the JSON it was sent in with the schema of its message type from `bus.catalog`; beside those,
`backend.foxglove` makes Foxglove's messages (location, transforms, scene, map, log) of the types it
knows, and of a mission's plan and convex set (`show_mission`). Log times are bus time (sim time in
simulation, `RecordingClock`), in order through a file. The chunk being filled is finished and handed
to the OS every FLUSH_PERIOD_S, so a crash of the process loses at most that much of the traffic;
`stop()` writes the summary that makes the file indexable. A file a crash left without one is made
whole again by `recover` (the archive does so at start-up), from the chunks that were written.
"""

from __future__ import annotations

import json
import logging
import os
import threading
import time
from collections.abc import Callable
from pathlib import Path

from mcap.records import Channel, Message, Schema
from mcap.stream_reader import StreamReader
from mcap.writer import MCAP0_MAGIC, CompressionType, Writer

from backend import foxglove
from bus import catalog, keys
from bus.messages import Clock, Nav
from bus.messages import Message as BusMessage
from bus.session import Bus, decode
from maps.harbour import HarbourMap
from planners.convex_set import ConvexSet
from planners.types import Trajectory

log = logging.getLogger(__name__)

CHUNK_BYTES = 64 * 1024
"""Choice: MCAP chunk size (a larger chunk compresses better)."""
FLUSH_PERIOD_S = 1.0
"""Choice: wall seconds of traffic a crash of the backend can lose from a recording at most."""
CLOCK_TYPES = (Clock, Nav)
"""The messages whose time is the bus clock now: the simulator's clock, and navigation, which the
simulator sends just before the clock of the same instant (and a real vessel without it)."""


class RecordingClock:
    """The recording's log time: the bus clock as last heard, never going back within a file.

    Each source (key) says its times in order, but two sources reach the recorder on different bus
    threads, one of them late by a second or more of sim time under load: a sample older than the
    clock is logged at the clock. Only a source whose own time goes back means that the clock
    started again (a restarted simulator counts from 0). That does not start the file again: from
    there the recording's time is bus time plus an offset that continues from where it was, so one
    mission stays one file (its API download and its replay) in time order, with the time the clock
    ran; the raw messages keep the bus time they were sent with, and the file's log says so.
    """

    def __init__(self) -> None:
        self.offset = 0.0  # s added to bus time in this file
        self.now = 0.0  # s, recording time: the latest bus time heard plus the offset
        self._last: dict[str, float] = {}  # source -> the bus time it said last

    def begin_file(self) -> None:
        """A new file's time is bus time again, from the bus time last heard."""
        self.now, self.offset = self.now - self.offset, 0.0

    def heard(self, source: str, t: float) -> bool:
        """Bus time t was heard from a source; True when it means that the bus clock started again."""
        restarted = t < self._last.get(source, t)
        if restarted:
            self.offset, self._last = self.now - t, {}  # every source's times are of the new clock now
        self._last[source] = t
        self.now = max(self.now, t + self.offset)
        return restarted

    def stamp(self, t: float) -> dict:
        """A message's own bus time t on the recording's time line, as a Foxglove time."""
        return foxglove.time_of(max(0.0, t + self.offset))

    @property
    def log_time(self) -> int:
        return round(self.now * 1e9)


class Recorder:
    """Records what is said on some keys from start(path) to stop(). Handles samples from any thread."""

    def __init__(self, bus: Bus, harbour: HarbourMap, key_expressions: tuple[str, ...] = (f"{keys.ROOT}/**",)):
        self.path: Path | None = None
        self.foxglove = foxglove.Channels(harbour)
        self.clock = RecordingClock()
        self._lock = threading.Lock()
        self._file = None
        self._writer: Writer | None = None
        self._channels: dict[str, int] = {}
        self._schemas: dict[str, int] = {}
        self._flushed = 0.0
        self.messages = 0
        """Bus samples written to the current file."""
        self.foxglove_messages = 0
        """Foxglove messages written to the current file."""
        for key_expression in key_expressions:
            bus.subscribe_raw(key_expression, self._on_sample)

    def start(self, path: Path) -> None:
        """Begin a new file (ending the current one, if any)."""
        self.stop()
        path.parent.mkdir(parents=True, exist_ok=True)
        with self._lock:
            self.path, self.messages, self.foxglove_messages = path, 0, 0
            self._channels, self._schemas = {}, {}
            self._file = path.open("wb")
            self._writer = _writer(self._file)
            self._flushed = time.monotonic()
            self.clock.begin_file()
            self._write_foxglove(self.foxglove.start(self.clock.stamp, self.clock.now))

    def stop(self) -> None:
        with self._lock:
            if self._writer is not None:
                self._writer.finish()
                assert self._file is not None  # opened with the writer
                self._file.close()
            self._writer = self._file = None

    def show_mission(self, vessel: str, t: float, plan: Trajectory | None, convex: ConvexSet | None) -> None:
        """A mission's plan and convex set at bus time t, recorded when they differ from those recorded."""
        with self._lock:
            if self._writer is not None:
                self._write_foxglove(self.foxglove.mission(vessel, t, plan, convex, self.clock.stamp))

    def _on_sample(self, key: str, payload: bytes) -> None:
        message_type = catalog.message_type(key)
        message = None
        shown = self._writer is not None and message_type in self.foxglove.from_bus  # unlocked: a hint
        if message_type in CLOCK_TYPES or shown:
            assert message_type is not None  # both hold types
            try:
                message = decode(payload, message_type)
            except ValueError:  # recorded raw as it came; nothing made of it
                pass
        with self._lock:
            if isinstance(message, CLOCK_TYPES):
                self._clock_heard(key, message.t)
            if self._writer is None:
                return
            channel = self._channels.get(key)
            if channel is None:
                channel = self._channel(key, "json", self._schema_for(message_type))
            log_time = self.clock.log_time
            self._writer.add_message(channel_id=channel, log_time=log_time, publish_time=log_time, data=payload)
            self.messages += 1
            if message is not None and type(message) in self.foxglove.from_bus:
                self._write_foxglove(self.foxglove.from_bus[type(message)](key, message, self.clock.stamp))
            if time.monotonic() - self._flushed >= FLUSH_PERIOD_S:
                self._writer.flush()  # finishes the chunk and writes it through to the OS
                self._flushed = time.monotonic()

    def _clock_heard(self, key: str, t: float) -> None:
        last = self.clock.now - self.clock.offset  # the bus time heard last
        if self.clock.heard(key, t) and self._writer is not None:
            sentence = (
                f"The bus clock went back from {last:.1f} s to {t:.1f} s (a restarted simulator): from here"
                f" this recording's time is bus time plus {self.clock.offset:.1f} s."
            )
            warning = foxglove.LOG_LEVELS["warning"]
            self._write_foxglove([foxglove.log(self.clock.stamp, t, warning, "recorder", sentence)])

    def _write_foxglove(self, messages: list[foxglove.Out]) -> None:
        assert self._writer is not None  # only while recording
        log_time = self.clock.log_time
        for out in messages:
            channel = self._channels.get(out.topic)
            if channel is None:
                schema = self._schema(out.schema, lambda name=out.schema: foxglove.schema(name))
                channel = self._channel(out.topic, "json", schema)
            data = foxglove.encode(out.message)
            self._writer.add_message(channel_id=channel, log_time=log_time, publish_time=log_time, data=data)
            self.foxglove_messages += 1

    def _channel(self, topic: str, encoding: str, schema_id: int) -> int:
        assert self._writer is not None  # only while recording
        self._channels[topic] = self._writer.register_channel(
            topic=topic, message_encoding=encoding, schema_id=schema_id
        )
        return self._channels[topic]

    def _schema_for(self, message_type: type[BusMessage] | None) -> int:
        """The schema of a bus message type (an empty one for a key nobody declared)."""
        if message_type is None:
            return self._schema("Unknown", lambda: b"{}")
        return self._schema(message_type.__name__, lambda: json.dumps(message_type.model_json_schema()).encode())

    def _schema(self, name: str, data: Callable[[], bytes]) -> int:
        assert self._writer is not None  # only while recording
        if name not in self._schemas:
            self._schemas[name] = self._writer.register_schema(name=name, encoding="jsonschema", data=data())
        return self._schemas[name]


def _writer(file) -> Writer:
    writer = Writer(file, chunk_size=CHUNK_BYTES, compression=CompressionType.ZSTD)
    writer.start(profile="", library="ferry")
    return writer


def finished(path: Path) -> bool:
    """Whether the file ends as a finished MCAP file does (its closing magic), i.e. stop() ran."""
    with path.open("rb") as f:
        if f.seek(0, os.SEEK_END) < 2 * len(MCAP0_MAGIC):
            return False
        f.seek(-len(MCAP0_MAGIC), os.SEEK_END)
        return f.read() == MCAP0_MAGIC


def recover(path: Path) -> int:
    """Rewrite an unfinished recording as a finished one holding every message up to the first
    record that does not read (a chunk torn by the crash); returns how many messages it keeps."""
    scratch = path.with_name(path.name + ".recovering")
    schemas: dict[int, int] = {}  # id in the torn file -> id in the new one
    channels: dict[int, int] = {}
    kept = 0
    with path.open("rb") as source, scratch.open("wb") as target:
        writer = _writer(target)
        try:
            for record in StreamReader(source, validate_crcs=True).records:
                if isinstance(record, Schema):
                    schemas[record.id] = writer.register_schema(record.name, record.encoding, record.data)
                elif isinstance(record, Channel):
                    channels[record.id] = writer.register_channel(
                        record.topic, record.message_encoding, schemas.get(record.schema_id, 0), record.metadata
                    )
                elif isinstance(record, Message) and record.channel_id in channels:
                    writer.add_message(
                        channels[record.channel_id], record.log_time, record.data, record.publish_time, record.sequence
                    )
                    kept += 1
        except Exception as error:  # whatever does not read is where the crash tore the file
            log.info("Recording %s ends in a torn record (%s: %s)", path.name, type(error).__name__, error)
        writer.finish()
    os.replace(scratch, path)
    log.warning("Recovered %d messages of the unfinished recording %s", kept, path)
    return kept
