"""The local PostgreSQL and Redis, one share of each per pytest-xdist worker.

`make test` runs the suite in three worker processes (pytest-xdist). Tests that reset a
database or flush a Redis database must not meet another worker's: each worker gets its own
PostgreSQL database (``test`` for the first, ``test_gw1`` and so on for the others, made on
first use)
and its own Redis database numbers (a test names a slot, each worker has its own block; a
worker runs one test at a time, so tests may share a slot when each starts from an empty one:
:func:`fresh_redis_url`).
"""

from __future__ import annotations

import os

from sqlalchemy import create_engine, text

PG_SERVER = "postgresql+psycopg://postgres@127.0.0.1:5432"
REDIS_SLOTS = 4  # the Redis databases one worker may use (tests name slots 0 to 3): up to four
# workers fit in Redis's 16
REDIS_DATABASES = 16  # Redis's default


def worker_index() -> int:
    """This process's pytest-xdist worker (``gw1`` is 1), 0 outside xdist."""
    name = os.environ.get("PYTEST_XDIST_WORKER", "gw0")
    return int(name.removeprefix("gw"))


def pg_url() -> str:
    """This worker's PostgreSQL database URL (``test`` on the first worker)."""
    k = worker_index()
    return f"{PG_SERVER}/test" if k == 0 else f"{PG_SERVER}/test_gw{k}"


def postgres_up() -> bool:
    """Whether PostgreSQL answers; on a later worker its database is made if missing."""
    try:
        with create_engine(f"{PG_SERVER}/test", connect_args={"connect_timeout": 2},
                           isolation_level="AUTOCOMMIT").connect() as c:
            name = pg_url().rsplit("/", 1)[1]
            if not c.execute(text("SELECT 1 FROM pg_database WHERE datname = :n"),
                             {"n": name}).first():
                c.execute(text(f'CREATE DATABASE "{name}"'))
        return True
    except Exception:
        return False


def reset_postgres() -> None:
    """Empty this worker's database (its public schema dropped and made again)."""
    engine = create_engine(pg_url())
    with engine.begin() as c:
        c.execute(text("DROP SCHEMA public CASCADE"))
        c.execute(text("CREATE SCHEMA public"))
    engine.dispose()


def redis_url(slot: int) -> str:
    """This worker's Redis database for `slot` (0 to 3): the top block of 16 for worker 0."""
    if not 0 <= slot < REDIS_SLOTS:
        raise ValueError(f"slot must be in 0..{REDIS_SLOTS - 1}, got {slot}")
    db = REDIS_DATABASES - 1 - slot - REDIS_SLOTS * worker_index()
    if db < 0:
        raise RuntimeError(f"Redis has {REDIS_DATABASES} databases: too few for worker "
                           f"{worker_index()} (run the suite with at most "
                           f"{REDIS_DATABASES // REDIS_SLOTS} workers)")
    return f"redis://127.0.0.1:6379/{db}"


def fresh_redis_url(slot: int) -> str:
    """:func:`redis_url` of `slot`, emptied first (nothing an earlier test queued there is
    left for this test's workers)."""
    import redis

    url = redis_url(slot)
    redis.Redis.from_url(url).flushdb()
    return url
