"""What `mcap doctor` (the MCAP CLI's check, github.com/foxglove/mcap go/cli/mcap/cmd/doctor.go) says of
a file, with the `mcap` Python library, for a machine without the CLI; plus what Foxglove needs of our
recordings beyond it: every channel with a schema, log times in order per channel.

    diagnose(path) -> Diagnosis(errors, warnings)      empty lists: a file doctor passes without warnings

Checked: the header names its library; schema and channel records are consistent wherever repeated,
and each channel's schema exists; log times never go back (doctor: against the latest in the file);
each chunk's CRC, sizes and time range, and a message index entry for each of its messages; the
DataEnd's data CRC and the summary: statistics (counts, time range), a chunk index per chunk
matching it, the channels and schemas the chunks use repeated there, the summary CRC.
"""

from __future__ import annotations

import struct
import zlib
from collections import Counter
from dataclasses import dataclass, field
from io import BytesIO
from pathlib import Path

from mcap.exceptions import McapError
from mcap.opcode import Opcode
from mcap.records import (
    Channel,
    Chunk,
    ChunkIndex,
    DataEnd,
    Footer,
    Header,
    Message,
    MessageIndex,
    Schema,
    Statistics,
)
from mcap.stream_reader import MAGIC_SIZE, StreamReader, get_chunk_data_stream

WELL_KNOWN_PROFILES = ("", "ros1", "ros2")
FOOTER_BYTES = 1 + 8 + 8 + 8 + 4  # opcode, length, summary_start, summary_offset_start, summary_crc


@dataclass
class Diagnosis:
    errors: list[str] = field(default_factory=list)
    warnings: list[str] = field(default_factory=list)

    def __bool__(self) -> bool:
        """True when there is something to say."""
        return bool(self.errors or self.warnings)


@dataclass
class _Doctor:
    diagnosis: Diagnosis = field(default_factory=Diagnosis)
    schemas: dict[int, Schema] = field(default_factory=dict)  # in the data section
    channels: dict[int, Channel] = field(default_factory=dict)
    summary_schemas: set[int] = field(default_factory=set)
    summary_channels: set[int] = field(default_factory=set)
    in_summary: bool = False
    latest: int = 0  # log time
    latest_per_channel: dict[int, int] = field(default_factory=dict)
    first: int | None = None
    counts: Counter[int] = field(default_factory=Counter)
    chunks: dict[int, tuple[Chunk, int, set[int]]] = field(default_factory=dict)  # offset -> chunk, length, channels
    chunk_indexes: dict[int, ChunkIndex] = field(default_factory=dict)
    statistics: Statistics | None = None

    def error(self, sentence: str) -> None:
        self.diagnosis.errors.append(sentence)

    def warn(self, sentence: str) -> None:
        self.diagnosis.warnings.append(sentence)

    def schema(self, schema: Schema) -> None:
        if schema.id == 0:
            self.error("Schema id 0 is reserved.")
        if not schema.encoding:
            (self.warn if not schema.data else self.error)(f"Schema {schema.id} ({schema.name!r}) has no encoding.")
        previous = self.schemas.get(schema.id)
        if previous is not None and (previous.name, previous.encoding, previous.data) != (
            schema.name,
            schema.encoding,
            schema.data,
        ):
            self.error(f"Two schema records with id {schema.id} differ.")
        if self.in_summary:
            if previous is None:
                self.error(f"Schema {schema.id} in the summary is not in the data section.")
            self.summary_schemas.add(schema.id)
        else:
            if previous is not None:
                self.warn(f"Duplicate schema records in the data section with id {schema.id}.")
            self.schemas[schema.id] = schema

    def channel(self, channel: Channel) -> None:
        previous = self.channels.get(channel.id)
        if previous is not None and previous != channel:
            self.error(f"Two channel records with id {channel.id} differ.")
        if self.in_summary:
            if previous is None:
                self.error(f"Channel {channel.id} in the summary is not in the data section.")
            self.summary_channels.add(channel.id)
        else:
            if previous is not None:
                self.warn(f"Duplicate channel records in the data section with id {channel.id}.")
            self.channels[channel.id] = channel
        if channel.schema_id == 0:
            self.warn(f"Channel {channel.topic!r} has no schema.")
        elif channel.schema_id not in self.schemas:
            self.error(f"Channel {channel.topic!r} refers to unknown schema {channel.schema_id}.")

    def message(self, message: Message) -> None:
        channel = self.channels.get(message.channel_id)
        if channel is None:
            self.error(f"A message on channel {message.channel_id} comes before that channel's record.")
        topic = channel.topic if channel else str(message.channel_id)
        if message.log_time < self.latest:
            self.warn(
                f"Message.log_time {message.log_time} on {topic!r} is less than the latest log time {self.latest}."
            )
        if message.log_time < self.latest_per_channel.get(message.channel_id, 0):
            self.warn(f"Message.log_time {message.log_time} on {topic!r} is less than that channel's previous one.")
        self.latest = max(self.latest, message.log_time)
        self.latest_per_channel[message.channel_id] = message.log_time
        self.first = message.log_time if self.first is None else min(self.first, message.log_time)
        self.counts[message.channel_id] += 1

    def chunk(self, chunk: Chunk, indexes: dict[int, MessageIndex]) -> set[int]:
        """Its records, checked against its own fields and its message indexes; the channels it uses."""
        try:
            stream, size = get_chunk_data_stream(chunk, validate_crc=True)
        except (McapError, ValueError) as error:
            self.error(f"A chunk does not read: {error}.")
            return set()
        if size != chunk.uncompressed_size:
            self.error(f"A chunk holds {size} bytes, not its uncompressed_size {chunk.uncompressed_size}.")
        offsets = {channel: {offset: t for t, offset in index.records} for channel, index in indexes.items()}
        used, times = set(), []
        while stream.count < size:
            offset, opcode, length = stream.count, stream.read1(), stream.read8()
            if opcode == Opcode.SCHEMA:
                self.schema(Schema.read(stream))
            elif opcode == Opcode.CHANNEL:
                self.channel(Channel.read(stream))
            elif opcode == Opcode.MESSAGE:
                message = Message.read(stream, length)
                self.message(message)
                used.add(message.channel_id)
                times.append(message.log_time)
                if message.channel_id not in offsets:
                    self.warn(f"No message index for channel {message.channel_id} in a chunk.")
                elif offsets[message.channel_id].get(offset) != message.log_time:
                    self.warn(f"No message index entry for a message on channel {message.channel_id}.")
            else:
                self.error(f"A chunk holds a record of opcode {opcode}.")
                stream.read(length)
        if times and (min(times), max(times)) != (chunk.message_start_time, chunk.message_end_time):
            self.error("A chunk's message_start_time or message_end_time is not that of its messages.")
        return used

    def summary(self, data: bytes, footer: Footer) -> None:
        if footer.summary_start == 0:
            self.error("The file has no summary section.")
            return
        if footer.summary_crc != 0:
            crc = zlib.crc32(data[footer.summary_start : len(data) - MAGIC_SIZE - 4])
            if crc != footer.summary_crc:
                self.error(f"The summary's CRC is {crc:x}, not the footer's {footer.summary_crc:x}.")
        if self.statistics is None:
            self.error("The summary has no statistics.")
        else:
            s = self.statistics
            if s.message_count != sum(self.counts.values()) or dict(s.channel_message_counts) != {
                c: n for c, n in self.counts.items()
            }:
                self.error("The statistics' message counts are not those of the messages.")
            if self.counts and (s.message_start_time, s.message_end_time) != (self.first, self.latest):
                self.error("The statistics' time range is not that of the messages.")
            if s.chunk_count != len(self.chunks):
                self.error(f"The statistics count {s.chunk_count} chunks, the file has {len(self.chunks)}.")
        for offset, (chunk, length, used) in self.chunks.items():
            index = self.chunk_indexes.get(offset)
            if index is None:
                self.error(f"The chunk at offset {offset} has no chunk index.")
                continue
            fields = (index.chunk_length, index.compression, index.compressed_size, index.uncompressed_size)
            if fields != (length, chunk.compression, len(chunk.data), chunk.uncompressed_size) or (
                index.message_start_time,
                index.message_end_time,
            ) != (chunk.message_start_time, chunk.message_end_time):
                self.error(f"The chunk index of the chunk at offset {offset} does not match it.")
            for channel in used - self.summary_channels:
                self.error(f"Channel {channel}, used in the chunk at offset {offset}, is not in the summary.")
            for channel in used & set(self.channels):
                if self.channels[channel].schema_id not in self.summary_schemas | {0}:
                    self.error(f"The schema of channel {channel} is not in the summary.")
        for offset in set(self.chunk_indexes) - set(self.chunks):
            self.error(f"A chunk index points to offset {offset}, where no chunk starts.")


def diagnose(path: Path) -> Diagnosis:
    """Errors and warnings of the MCAP file at `path`, as `mcap doctor` and Foxglove would see them."""
    data = path.read_bytes()
    doctor = _Doctor()
    reader = StreamReader(BytesIO(data), emit_chunks=True, validate_crcs=True)
    data_end: DataEnd | None = None
    footer: Footer | None = None
    pending: tuple[Chunk, int, int] | None = None  # the chunk whose message indexes follow it
    indexes: dict[int, MessageIndex] = {}

    def examine_pending() -> None:
        nonlocal pending, indexes
        if pending is not None:
            chunk, offset, length = pending
            doctor.chunks[offset] = (chunk, length, doctor.chunk(chunk, indexes))
            pending, indexes = None, {}

    position = MAGIC_SIZE
    try:
        for record in reader.records:
            length = _record_length(data, position)
            if not isinstance(record, MessageIndex):
                examine_pending()
            if isinstance(record, Header):
                if not record.library:
                    doctor.warn("Set the Header.library field to what produced the file.")
                if record.profile not in WELL_KNOWN_PROFILES:
                    doctor.warn(f"Header.profile {record.profile!r} is not a well-known profile.")
            elif isinstance(record, Schema):
                doctor.schema(record)
            elif isinstance(record, Channel):
                doctor.channel(record)
            elif isinstance(record, Message):
                doctor.warn("A message outside any chunk: indexed readers will miss it.")
                doctor.message(record)
            elif isinstance(record, Chunk):
                pending = (record, position, length)
            elif isinstance(record, MessageIndex):
                if pending is None:
                    doctor.error("A message index follows no chunk.")
                elif record.channel_id in indexes:
                    doctor.warn(f"Duplicate message index for channel {record.channel_id}.")
                else:
                    indexes[record.channel_id] = record
            elif isinstance(record, ChunkIndex):
                if record.chunk_start_offset in doctor.chunk_indexes:
                    doctor.error(f"Two chunk indexes for the chunk at offset {record.chunk_start_offset}.")
                doctor.chunk_indexes[record.chunk_start_offset] = record
            elif isinstance(record, Statistics):
                if doctor.statistics is not None:
                    doctor.error("The file holds two statistics records.")
                doctor.statistics = record
            elif isinstance(record, DataEnd):
                data_end, doctor.in_summary = record, True
            elif isinstance(record, Footer):
                footer = record
            position += length
    except (McapError, ValueError, struct.error) as error:  # the reader's CRC check is a ValueError
        doctor.error(f"The file does not read past offset {position}: {type(error).__name__}: {error}.")
    examine_pending()
    if data_end is None:
        doctor.error("The file has no DataEnd record.")
    if footer is None:
        doctor.error("The file has no footer.")
    else:
        doctor.summary(data, footer)
    return doctor.diagnosis


def _record_length(data: bytes, position: int) -> int:
    """Bytes of the record at `position`: opcode, length field and body."""
    (body,) = struct.unpack_from("<Q", data, position + 1)
    return 1 + 8 + body
