"""Reading a recording's Foxglove channels, and checking them against Foxglove's own JSON schemas."""

from __future__ import annotations

import json
from collections import defaultdict
from pathlib import Path

import jsonschema
from mcap.reader import make_reader

from backend import foxglove


def foxglove_messages(path: Path) -> dict[str, list[tuple[int, dict]]]:
    """Per schema name (foxglove.X), the (log time, message) of every message on such a channel."""
    found: dict[str, list[tuple[int, dict]]] = defaultdict(list)
    with path.open("rb") as f:
        for schema, _channel, message in make_reader(f).iter_messages():
            if schema is not None and schema.name.startswith("foxglove."):
                found[schema.name].append((message.log_time, json.loads(message.data)))
    return found


def schema_errors(path: Path) -> list[str]:
    """Every way the file's Foxglove channels differ from Foxglove's schemas: a schema record that is
    not the one Foxglove publishes (backend/foxglove_schemas), a message its schema refuses."""
    errors = []
    with path.open("rb") as f:
        reader = make_reader(f)
        schemas = reader.get_summary().schemas.values()  # pyright: ignore[reportOptionalMemberAccess]
        validators = {}
        for s in schemas:
            if s.name.startswith("foxglove."):
                if json.loads(s.data) != json.loads(foxglove.schema(s.name)):
                    errors.append(f"The schema record of {s.name} is not Foxglove's.")
                validators[s.name] = jsonschema.Draft202012Validator(json.loads(s.data))
        for schema, channel, message in reader.iter_messages():
            if schema is not None and schema.name in validators:
                for error in validators[schema.name].iter_errors(json.loads(message.data)):
                    errors.append(f"{channel.topic} at {message.log_time}: {error.message}")
    return errors
