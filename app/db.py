"""Database engine, sessions and the Alembic upgrade."""

from __future__ import annotations

import math
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import Any

from alembic import command
from alembic.config import Config
from sqlalchemy import Engine, create_engine, event, make_url, text
from sqlalchemy.orm import Session, sessionmaker
from sqlalchemy.pool import NullPool

_HERE = Path(__file__).resolve().parent
MIGRATIONS = next((p for p in (_HERE / "migrations", _HERE.parent / "migrations") if p.is_dir()),
                  _HERE.parent / "migrations")
"""The Alembic scripts: inside the installed package (the wheel ships them as
``app/migrations``), else ``migrations/`` beside ``app/`` in a source checkout."""


def make_engine(url: str, pool_size: int | None = None, pool_timeout: float = 10.0) -> Engine:
    """An engine; SQLite gets WAL, foreign keys and a busy timeout for several processes.

    Parameters
    ----------
    url : str
        SQLAlchemy URL.
    pool_size : int, optional
        Connections kept, and the most open at once (no overflow: the service admits as many
        requests as it has connections, :mod:`app.admission`). None: SQLAlchemy's pool of 5
        and 10 more on demand, as the workers use it.
    pool_timeout : float
        How long a checkout waits for a free connection before ``sqlalchemy.exc.TimeoutError``
        (answered 503 with Retry-After).
    """
    pool: dict[str, Any] = {"pool_timeout": pool_timeout}
    if pool_size is not None:
        pool.update(pool_size=pool_size, max_overflow=0)
    if url.startswith("sqlite"):
        if make_url(url).database in (None, "", ":memory:"):
            pool = {}  # an in-memory database: SQLAlchemy's own pool for it
        engine = create_engine(url, connect_args={"check_same_thread": False, "timeout": 30},
                               **pool)

        @event.listens_for(engine, "connect")
        def _pragmas(dbapi_conn, _record):  # type: ignore[no-untyped-def]
            cur = dbapi_conn.cursor()
            cur.execute("PRAGMA journal_mode=WAL")
            cur.execute("PRAGMA foreign_keys=ON")
            cur.execute("PRAGMA busy_timeout=30000")
            cur.close()

        return engine
    connect = {"connect_timeout": 5} if url.startswith("postgresql") else {}
    return create_engine(url, pool_pre_ping=True, connect_args=connect, **pool)


def ping(url: str, timeout: float) -> None:
    """Open a connection of its own (no pool: never one a request is waiting for) and run
    ``SELECT 1``; raises when the database does not answer within about ``timeout`` s."""
    if url.startswith("sqlite"):
        connect: dict[str, Any] = {"timeout": timeout}
    elif url.startswith("postgresql"):  # libpq counts whole seconds, at least 2
        connect = {"connect_timeout": max(2, math.ceil(timeout)),
                   "options": f"-c statement_timeout={max(1, int(timeout * 1000))}"}
    else:
        connect = {}
    engine = create_engine(url, poolclass=NullPool, connect_args=connect)
    try:
        with engine.connect() as conn:
            conn.execute(text("SELECT 1"))
    finally:
        engine.dispose()


def upgrade(url: str) -> None:
    """Run the Alembic migrations up to head."""
    cfg = Config()
    cfg.set_main_option("script_location", str(MIGRATIONS))
    cfg.set_main_option("sqlalchemy.url", url.replace("%", "%%"))
    command.upgrade(cfg, "head")


class Database:
    """An engine with its session factory."""

    def __init__(self, url: str, pool_size: int | None = None,
                 pool_timeout: float = 10.0) -> None:
        self.url = url
        self.engine = make_engine(url, pool_size, pool_timeout)
        self.sessions = sessionmaker(self.engine, expire_on_commit=False)

    @contextmanager
    def session(self) -> Iterator[Session]:
        """A session that commits on success and rolls back on error."""
        with self.sessions() as s:
            try:
                yield s
                s.commit()
            except BaseException:
                s.rollback()
                raise
