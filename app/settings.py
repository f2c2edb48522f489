"""Service settings, read from ``PROBEPATH_*`` environment variables."""

from __future__ import annotations

from functools import lru_cache
from pathlib import Path
from typing import Literal

from pydantic import Field, field_validator, model_validator
from pydantic_settings import BaseSettings, SettingsConfigDict


def parse_api_keys(value: str) -> dict[str, str]:
    """``tenant:sha256hex`` entries, comma-separated, to digest -> tenant.

    Raises
    ------
    ValueError
        Naming the first malformed entry.

    Examples
    --------
    >>> parse_api_keys("acme:" + "ab" * 32)["ab" * 32]
    'acme'
    """
    out = {}
    for entry in filter(None, (e.strip() for e in value.split(","))):
        tenant, _, digest = entry.partition(":")
        digest = digest.strip().lower()
        if not tenant.strip() or len(digest) != 64 or any(c not in "0123456789abcdef"
                                                          for c in digest):
            shown = entry if len(entry) <= 24 else entry[:21] + "..."
            raise ValueError(f"PROBEPATH_API_KEYS entry {shown!r} is not tenant:sha256hex "
                             "(64 hex digits; `probepath hash-key KEY` prints one)")
        out[digest] = tenant.strip()
    return out


class Settings(BaseSettings):
    """Everything the service reads from its environment.

    Each field ``name`` is set by ``PROBEPATH_NAME``.
    """

    model_config = SettingsConfigDict(env_prefix="PROBEPATH_", extra="ignore")

    data_dir: Path = Field(Path("data"), description="meshes, the SQLite file, results")
    database_url: str | None = Field(None, description="SQLAlchemy URL; SQLite in data_dir "
                                                       "when unset")
    runner: Literal["embedded", "celery"] = "embedded"
    workers: int = Field(1, ge=0, le=64, description="embedded worker processes (0: none)")
    broker_url: str = "redis://127.0.0.1:6379/0"
    seed_example: bool = Field(True, description="load the example body and MPs at start")
    max_upload_bytes: int = Field(200 * 1024 * 1024, gt=0)
    max_json_bytes: int = Field(8 * 1024 * 1024, gt=0, description="a JSON request body's "
                                "limit (MP sets and jobs as JSON; uploads have their own)")
    max_triangles: int = Field(5_000_000, gt=0)
    max_mps: int = Field(5000, gt=0)
    job_lease_seconds: float = Field(60.0, gt=0, description="a running job whose worker has "
                                                             "not reported for this long is "
                                                             "taken over")
    poll_seconds: float = Field(0.5, gt=0)
    hard_cancel_seconds: float | None = Field(
        2.0, ge=0, description="a cancelled job that has not stopped after this long ends its "
                               "worker process (none: wait for it)")
    distribute_pairs: int = Field(20000, ge=0, description="with runner=celery, jobs with more "
                                                          "pairs share the matrix out")
    chunk_helpers: int = Field(4, ge=0, le=256, description="helper tasks invited per job")
    api_keys: str = Field("", description="comma-separated tenant:sha256-of-key entries; "
                                          "empty: no keys, localhost only")
    mp_margin: float = Field(1000.0, gt=0, description="MPs farther outside the body's box "
                                                       "are refused (mm)")
    job_time_limit: float = Field(3600.0, gt=0, description="wall-clock limit of a job (s)")
    stall_seconds: float = Field(600.0, gt=0, description="a job whose stage reports no "
                                                          "progress for this long ends its "
                                                          "worker and is tried again (s)")
    max_attempts: int = Field(3, ge=1, le=100, description="a job is tried at most this often "
                                                           "(its worker died or stalled) "
                                                           "before it fails")
    progress_hook: str | None = Field(None, description="an importable module:function "
                                        "called in the worker with (job id, attempt, stage, "
                                        "fraction) on every progress report of a job: for "
                                        "monitoring (a test stalls a stage with it)")
    db_pool_size: int = Field(10, ge=1, le=1000, description="database connections the "
                              "service's process keeps, and so how many requests use the "
                              "database at once; the others wait (queue_seconds)")
    route_threads: int = Field(40, ge=2, le=10000, description="threads that run the sync "
                               "routes; more than db_pool_size, so a request that holds a "
                               "connection always finds a thread")
    queue_seconds: float = Field(0.5, gt=0, le=60, description="how long a request waits for "
                                 "one of the db_pool_size connections before it is answered "
                                 "503 with Retry-After (s)")
    retry_after_seconds: int = Field(1, ge=1, le=3600, description="the Retry-After of a 503 "
                                     "(overloaded, or the database away) (s)")
    ready_timeout: float = Field(1.0, gt=0, le=60, description="/readyz gives the database "
                                 "this long to answer (s)")
    worker_nice: int = Field(10, ge=0, le=19, description="the embedded workers' CPU "
                             "niceness: planning yields the cores to the API's requests")
    host: str = "127.0.0.1"
    port: int = 8000

    @model_validator(mode="after")
    def _threads_exceed_connections(self) -> Settings:
        if self.route_threads <= self.db_pool_size:
            raise ValueError(f"PROBEPATH_ROUTE_THREADS ({self.route_threads}) must exceed "
                             f"PROBEPATH_DB_POOL_SIZE ({self.db_pool_size}): a request that "
                             "holds a connection must always find a thread")
        return self

    @field_validator("api_keys")
    @classmethod
    def _check_api_keys(cls, value: str) -> str:
        parse_api_keys(value)  # refused when the settings are read: at start-up
        return value

    @property
    def key_tenants(self) -> dict[str, str]:
        """SHA-256 hex digest of each accepted API key -> its tenant."""
        return parse_api_keys(self.api_keys)

    @property
    def sqlalchemy_url(self) -> str:
        """The database URL, defaulting to ``data_dir/probepath.db``."""
        if self.database_url:
            return self.database_url
        return f"sqlite:///{(self.data_dir / 'probepath.db').resolve()}"


@lru_cache
def get_settings() -> Settings:
    """The process-wide settings (read once)."""
    return Settings()
