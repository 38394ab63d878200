"""Persistence: missions, their state transitions, events, alarms and the operator audit log.

SQLAlchemy Core over SQLite by default (`<FERRY_DATA_DIR>/ferry.db`); a PostgreSQL URL in
FERRY_DATABASE_URL works unchanged. Every write is its own transaction, committed before the call
returns, so a crash loses nothing that was acknowledged. There are no migrations: a database made by
an older version gets the columns and indexes added since (all nullable) when it is opened.
"""

from __future__ import annotations

import json
from datetime import UTC, datetime
from pathlib import Path
from typing import Any

from sqlalchemy import (
    JSON,
    Boolean,
    Column,
    DateTime,
    Float,
    Index,
    Integer,
    MetaData,
    String,
    Table,
    Text,
    create_engine,
    event,
    insert,
    inspect,
    select,
    text,
    update,
)
from sqlalchemy.engine import Connection, Engine
from sqlalchemy.exc import IntegrityError
from sqlalchemy.types import TypeDecorator

BODY_LIMIT = 4096
"""Choice: the audit log keeps at most this many characters of a command's body."""


class UtcDateTime(TypeDecorator):
    """A UTC time that comes back with its time zone: SQLite stores none and returns naive times."""

    impl = DateTime(timezone=True)
    cache_ok = True

    def process_bind_param(self, value: datetime | None, dialect) -> datetime | None:
        return None if value is None else value.astimezone(UTC)

    def process_result_value(self, value: datetime | None, dialect) -> datetime | None:
        if value is None:
            return None
        return value.replace(tzinfo=UTC) if value.tzinfo is None else value.astimezone(UTC)


metadata = MetaData()

audit = Table(
    "audit",
    metadata,
    Column("id", Integer, primary_key=True),
    Column("at", UtcDateTime, nullable=False),
    Column("role", String(16), nullable=False),
    Column("client", String(64), nullable=False),
    Column("method", String(8), nullable=False),
    Column("path", String(512), nullable=False),
    Column("body", Text, nullable=False),
    Column("status", Integer, nullable=False),
    Column("accepted", Boolean, nullable=False),
    Column("detail", Text),
)

events = Table(
    "events",
    metadata,
    Column("id", Integer, primary_key=True),
    Column("at", UtcDateTime, nullable=False),
    Column("vessel", String(64), nullable=False),
    Column("t", Float, nullable=False),
    Column("level", String(16), nullable=False),
    Column("source", String(64), nullable=False),
    Column("message", Text, nullable=False),
    Column("boot", String(32)),
    Column("seq", Integer),
    Index("events_once", "source", "boot", "seq", unique=True),  # NULLs differ: unnumbered events never clash
)

missions = Table(
    "missions",
    metadata,
    Column("id", String(64), primary_key=True),
    Column("vessel", String(64), nullable=False),
    Column("kind", String(32), nullable=False),
    Column("state", String(64), nullable=False),
    Column("created_at", UtcDateTime, nullable=False),
    Column("updated_at", UtcDateTime, nullable=False),
    Column("document", JSON, nullable=False),
    Column("t", Float),  # the bus time it was kept at: where an interrupted mission's history ends
)

transitions = Table(
    "transitions",
    metadata,
    Column("id", Integer, primary_key=True),
    Column("mission_id", String(64), nullable=False, index=True),
    Column("state", String(64), nullable=False),
    Column("entered_t", Float, nullable=False),
    Column("left_t", Float),
)


alarms = Table(
    "alarms",
    metadata,
    Column("id", Integer, primary_key=True),
    Column("vessel", String(64), nullable=False),
    Column("key", String(200), nullable=False),
    Column("source", String(64), nullable=False),
    Column("severity", String(16), nullable=False),
    Column("state", String(32), nullable=False),
    Column("text", Text, nullable=False),
    Column("revision", Integer, nullable=False),
    Column("raised_t", Float, nullable=False),
    Column("raised_at", UtcDateTime, nullable=False),
    Column("acknowledged_t", Float),
    Column("acknowledged_at", UtcDateTime),
    Column("acknowledged_by", String(64)),
    Column("rectified_t", Float),
    Column("rectified_at", UtcDateTime),
    Column("cleared_t", Float),
    Column("cleared_at", UtcDateTime),
)
_not_cleared = alarms.c.state != "cleared"
Index(
    "alarms_live", alarms.c.vessel, alarms.c.key, unique=True, sqlite_where=_not_cleared, postgresql_where=_not_cleared
)
"""One alarm per condition (vessel, key) until it is cleared (backend/alarms.py)."""

alarm_reports = Table(
    "alarm_reports",
    metadata,
    Column("id", Integer, primary_key=True),
    Column("at", UtcDateTime, nullable=False),
    Column("vessel", String(64), nullable=False),
    Column("source", String(64), nullable=False),
    Column("key", String(128), nullable=False),
    Column("boot", String(32), nullable=False),
    Column("seq", Integer, nullable=False),
    Index("alarm_reports_once", "source", "boot", "seq", unique=True),
)
"""The vessel-side alarm reports applied (bus.alarms), each once."""


def now() -> datetime:
    return datetime.now(UTC)


def database_url(data_dir: Path, url: str | None) -> str:
    if url:
        return url
    data_dir.mkdir(parents=True, exist_ok=True)
    return f"sqlite:///{data_dir / 'ferry.db'}"


class Database:
    def __init__(self, url: str):
        sqlite = url.startswith("sqlite")
        self.engine: Engine = create_engine(url, connect_args={"check_same_thread": False} if sqlite else {})
        if sqlite:
            event.listen(self.engine, "connect", _sqlite_pragmas)
        with self.engine.begin() as connection:
            metadata.create_all(connection)
            _add_missing(connection)

    def record_command(
        self, *, role: str, client: str, method: str, path: str, body: str, status: int, detail: str | None
    ) -> None:
        self._insert(
            audit,
            at=now(),
            role=role,
            client=client,
            method=method,
            path=path,
            body=body[:BODY_LIMIT],
            status=status,
            accepted=status < 400,
            detail=detail,
        )

    def record_event(
        self,
        *,
        vessel: str,
        t: float,
        level: str,
        source: str,
        message: str,
        boot: str | None = None,
        seq: int | None = None,
    ) -> bool:
        """Store an event; a numbered one (boot, seq) only once: False if it was already stored."""
        values = dict(vessel=vessel, t=t, level=level, source=source, message=message, boot=boot, seq=seq)
        try:
            self._insert(events, at=now(), **values)
        except IntegrityError:
            return False
        return True

    def save_alarm(self, values: dict[str, Any]) -> int:
        """Insert an alarm (values without an id) or replace the one with values' id; its id."""
        with self.engine.begin() as connection:
            if values.get("id") is None:
                row = {k: v for k, v in values.items() if k != "id"}
                key = connection.execute(insert(alarms).values(**row)).inserted_primary_key
                assert key is not None  # an INSERT of one row
                return key[0]
            connection.execute(update(alarms).where(alarms.c.id == values["id"]).values(**values))
            return values["id"]

    def live_alarms(self) -> list[dict[str, Any]]:
        """The alarms not yet cleared, oldest first."""
        with self.engine.connect() as connection:
            return [
                dict(row._mapping)
                for row in connection.execute(select(alarms).where(_not_cleared).order_by(alarms.c.id))
            ]

    def record_alarm_report(self, *, vessel: str, source: str, key: str, boot: str, seq: int) -> bool:
        """Store a vessel-side alarm report once by (source, boot, seq): False if it was stored
        already, or if a later one of the same boot on the same key was (it says an older state)."""
        values = dict(at=now(), vessel=vessel, source=source, key=key, boot=boot, seq=seq)
        try:
            with self.engine.begin() as connection:
                later = select(alarm_reports.c.id).where(
                    (alarm_reports.c.source == source)
                    & (alarm_reports.c.boot == boot)
                    & (alarm_reports.c.key == key)
                    & (alarm_reports.c.seq > seq)
                )
                connection.execute(insert(alarm_reports).values(**values))
                return connection.execute(later.limit(1)).first() is None
        except IntegrityError:
            return False

    def save_mission(self, document: dict[str, Any], t: float | None = None) -> None:
        """Insert or replace a mission's public document (its id, vessel, kind and state inside), as
        it was at bus time t."""
        row = dict(
            vessel=document["vessel"],
            kind=document["kind"],
            state=document["state"],
            updated_at=now(),
            document=json.loads(json.dumps(document)),
            t=t,
        )
        with self.engine.begin() as connection:
            if connection.execute(update(missions).where(missions.c.id == document["id"]).values(**row)).rowcount == 0:
                connection.execute(insert(missions).values(id=document["id"], created_at=row["updated_at"], **row))

    def record_transition(self, mission_id: str, state: str, t: float) -> None:
        """The mission entered `state` at bus time t, leaving the state it was in."""
        with self.engine.begin() as connection:
            connection.execute(
                update(transitions)
                .where((transitions.c.mission_id == mission_id) & transitions.c.left_t.is_(None))
                .values(left_t=t)
            )
            connection.execute(insert(transitions).values(mission_id=mission_id, state=state, entered_t=t))

    def rows(self, table: Table, limit: int = 100, **where) -> list[dict[str, Any]]:
        """The newest `limit` rows of a table (newest first), filtered by equality on columns."""
        order = missions.c.updated_at if table is missions else table.c.id
        query = select(table).order_by(order.desc()).limit(limit)
        for column, value in where.items():
            if value is not None:
                query = query.where(table.c[column] == value)
        with self.engine.connect() as connection:
            return [dict(row._mapping) for row in connection.execute(query)]

    def close(self) -> None:
        self.engine.dispose()

    def _insert(self, table: Table, **values) -> None:
        with self.engine.begin() as connection:
            connection.execute(insert(table).values(**values))


def _add_missing(connection: Connection) -> None:
    """Bring a database made by an older version up to these tables: add the (nullable) columns and
    the indexes it lacks."""
    inspector = inspect(connection)
    quote = connection.dialect.identifier_preparer.quote
    for table in metadata.sorted_tables:
        present = {c["name"] for c in inspector.get_columns(table.name)}
        for column in table.columns:
            if column.name not in present:
                kind = column.type.compile(dialect=connection.dialect)
                connection.execute(text(f"ALTER TABLE {quote(table.name)} ADD COLUMN {quote(column.name)} {kind}"))
        for index in table.indexes:
            index.create(connection, checkfirst=True)


def _sqlite_pragmas(connection, _record) -> None:
    # WAL: readers never block the writer; synchronous=NORMAL is still crash-safe in WAL mode.
    cursor = connection.cursor()
    cursor.execute("PRAGMA journal_mode=WAL")
    cursor.execute("PRAGMA synchronous=NORMAL")
    cursor.close()
