"""The stored rows: bodies, their fixture parts and MP sets, and jobs."""

from __future__ import annotations

import uuid
from datetime import UTC, datetime
from typing import Any

from sqlalchemy import (
    JSON,
    Boolean,
    DateTime,
    Dialect,
    Float,
    ForeignKey,
    Integer,
    String,
    Text,
    UniqueConstraint,
)
from sqlalchemy.orm import DeclarativeBase, Mapped, mapped_column
from sqlalchemy.types import TypeDecorator

DEFAULT_TENANT = "default"
"""The tenant of every row while no API keys are configured."""

STAGE_LENGTH = 32
"""The longest stage name a job row holds (a cell's stages are cut to it)."""


def new_id() -> str:
    """A random id for a new row."""
    return uuid.uuid4().hex


def now() -> datetime:
    """The current UTC time."""
    return datetime.now(UTC)


class UTCDateTime(TypeDecorator[datetime]):
    """A timestamp stored in UTC and read back aware, in UTC, on every database.

    SQLite keeps no offset and hands back naive datetimes; PostgreSQL's ``timestamptz``
    hands them back in the session's zone. Written by hand because SQLAlchemy leaves this
    to the application (its DateTime only passes ``timezone`` to the database).
    """

    impl = DateTime(timezone=True)
    cache_ok = True

    def process_bind_param(self, value: datetime | None, dialect: Dialect) -> datetime | None:
        if value is not None and value.tzinfo is not None:
            value = value.astimezone(UTC)
        return value

    def process_result_value(self, value: datetime | None,
                             dialect: Dialect) -> datetime | None:
        if value is None:
            return None
        return value.replace(tzinfo=UTC) if value.tzinfo is None else value.astimezone(UTC)


class Base(DeclarativeBase):
    """Base of every model."""


class BodyRow(Base):
    """A stored mesh: the file is content-addressed on disk, the row holds what was checked."""

    __tablename__ = "bodies"
    id: Mapped[str] = mapped_column(String(32), primary_key=True, default=new_id)
    tenant: Mapped[str] = mapped_column(String(64), index=True, default=DEFAULT_TENANT)
    name: Mapped[str] = mapped_column(String(200))
    units: Mapped[str] = mapped_column(String(8))
    transform: Mapped[list[list[float]] | None] = mapped_column(JSON, nullable=True)
    file_type: Mapped[str] = mapped_column(String(16))
    sha256: Mapped[str] = mapped_column(String(64), index=True)
    triangles: Mapped[int] = mapped_column(Integer)
    bounds: Mapped[list[list[float]]] = mapped_column(JSON)
    area: Mapped[float] = mapped_column(Float)
    created_at: Mapped[datetime] = mapped_column(UTCDateTime(), default=now)


class FixtureRow(Base):
    """A fixture part attached to a body: its file content-addressed like a body's, the row
    holds what was checked (against that body)."""

    __tablename__ = "fixtures"
    __table_args__ = (UniqueConstraint("body_id", "name", name="uq_fixtures_body_name"),)
    id: Mapped[str] = mapped_column(String(32), primary_key=True, default=new_id)
    tenant: Mapped[str] = mapped_column(String(64), index=True, default=DEFAULT_TENANT)
    body_id: Mapped[str] = mapped_column(ForeignKey("bodies.id", ondelete="CASCADE"), index=True)
    name: Mapped[str] = mapped_column(String(100))
    units: Mapped[str] = mapped_column(String(8))
    transform: Mapped[list[list[float]] | None] = mapped_column(JSON, nullable=True)
    file_type: Mapped[str] = mapped_column(String(16))
    sha256: Mapped[str] = mapped_column(String(64), index=True)
    triangles: Mapped[int] = mapped_column(Integer)
    bounds: Mapped[list[list[float]]] = mapped_column(JSON)
    closed: Mapped[bool] = mapped_column(Boolean)
    created_at: Mapped[datetime] = mapped_column(UTCDateTime(), default=now)


class MPSetRow(Base):
    """A validated list of MPs for one body, stored as given (after normalisation)."""

    __tablename__ = "mp_sets"
    id: Mapped[str] = mapped_column(String(32), primary_key=True, default=new_id)
    tenant: Mapped[str] = mapped_column(String(64), index=True, default=DEFAULT_TENANT)
    body_id: Mapped[str] = mapped_column(ForeignKey("bodies.id", ondelete="CASCADE"), index=True)
    name: Mapped[str] = mapped_column(String(200))
    count: Mapped[int] = mapped_column(Integer)
    points: Mapped[list[dict[str, Any]]] = mapped_column(JSON)
    created_at: Mapped[datetime] = mapped_column(UTCDateTime(), default=now)


class JobRow(Base):
    """A planning job; the row is the source of truth for its state."""

    __tablename__ = "jobs"
    id: Mapped[str] = mapped_column(String(32), primary_key=True, default=new_id)
    tenant: Mapped[str] = mapped_column(String(64), index=True, default=DEFAULT_TENANT)
    body_id: Mapped[str] = mapped_column(ForeignKey("bodies.id"), index=True)
    mp_set_id: Mapped[str] = mapped_column(ForeignKey("mp_sets.id"), index=True)
    config: Mapped[dict[str, Any]] = mapped_column(JSON)
    solver: Mapped[dict[str, Any]] = mapped_column(JSON)
    scene: Mapped[dict[str, Any] | None] = mapped_column(JSON, nullable=True)
    """The body's fixture parts (file digests, units, transforms) and the table as they were
    when the job was made: what it plans among."""
    idempotency_key: Mapped[str | None] = mapped_column(String(200), unique=True, nullable=True)
    status: Mapped[str] = mapped_column(String(16), index=True, default="queued")
    stage: Mapped[str] = mapped_column(String(STAGE_LENGTH), default="queued")
    progress: Mapped[float] = mapped_column(Float, default=0.0)
    arms: Mapped[dict[str, Any] | None] = mapped_column(JSON, nullable=True)
    """A cell job's machines, each its last stage and progress ({name: {stage, progress}}):
    its two arms are planned at the same time."""
    cancel_requested: Mapped[int] = mapped_column(Integer, default=0)
    attempts: Mapped[int] = mapped_column(Integer, default=0)
    worker: Mapped[str | None] = mapped_column(String(100), nullable=True)
    heartbeat_at: Mapped[datetime | None] = mapped_column(UTCDateTime(), nullable=True)
    error: Mapped[str | None] = mapped_column(Text, nullable=True)
    result: Mapped[str | None] = mapped_column(Text, nullable=True, deferred=True)
    """The plan as JSON (megabytes for a cell's job): loaded only when read, not with every
    status poll or page of jobs."""
    created_at: Mapped[datetime] = mapped_column(UTCDateTime(), default=now)
    started_at: Mapped[datetime | None] = mapped_column(UTCDateTime(), nullable=True)
    finished_at: Mapped[datetime | None] = mapped_column(UTCDateTime(), nullable=True)
