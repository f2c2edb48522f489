"""A worker's hold on a claimed job: progress recorded, the lease renewed while the work
progresses, and a cancel or a take-over made to stop the work."""

from __future__ import annotations

import importlib
import logging
import os
import threading
import time
from collections.abc import Callable
from types import TracebackType

from app.db import Database
from app.jobs.queue import finish, give_back, heartbeat
from app.models import STAGE_LENGTH
from app.settings import Settings

CELL_STAGES = frozenset({"prepare", "reach", "done"})
"""A cell's own stages; its others are "<machine> <stage>" (machine names have no spaces)."""

log = logging.getLogger("probepath.worker")

ProgressHook = Callable[[str, int, str, float], None]
"""``settings.progress_hook``: called with (job id, attempt, stage, fraction) on every
progress report of a job, in its worker."""


class JobStopped(Exception):
    """The job was cancelled, or another worker took it over."""


def load_hook(spec: str | None) -> ProgressHook | None:
    """The ``module:function`` a progress hook names (None without one).

    Raises
    ------
    ValueError
        When it is not ``module:function`` or cannot be imported.
    """
    if not spec:
        return None
    module, _, name = spec.partition(":")
    try:
        hook: ProgressHook = getattr(importlib.import_module(module), name)
    except (ImportError, AttributeError, ValueError) as exc:
        raise ValueError(f"progress_hook {spec!r} is not an importable module:function "
                         f"({exc})") from exc
    return hook


class Lease:
    """The worker's lease on job ``job_id`` while its work runs (a context manager).

    :meth:`report` is the work's progress callback: it records the stage and fraction
    (at most every 0.25 s within a stage) and raises :class:`JobStopped` once the job is
    cancelled or taken over. A thread renews the lease meanwhile, but only while the work
    has reported within ``settings.stall_seconds``: a stage stuck that long (a hung pool, a
    deadlock) gives the job back for another attempt (or fails it after
    ``settings.max_attempts``) and ends this worker process, which the runner replaces. A
    stage that does not stop by itself on a cancel (a solver call) is ended the same way,
    after the job is marked cancelled; a job past ``settings.job_time_limit`` fails.
    """

    def __init__(self, db: Database, settings: Settings, job_id: str, worker: str,
                 attempt: int, cell: bool = False) -> None:
        self.db, self.settings, self.job_id, self.worker = db, settings, job_id, worker
        self.attempt, self.cell = attempt, cell
        self._arms: dict[str, dict[str, object]] = {}
        self.stop = ""  # why the work must stop: "cancelled" or "taken over"
        self.hook = load_hook(settings.progress_hook)
        self._last, self._stages = 0.0, set[str]()
        self._progressed_at, self._progressed_in = time.monotonic(), "starting"
        self._lock = threading.Lock()
        self._done = threading.Event()
        self._thread = threading.Thread(target=self._beat, daemon=True)

    def __enter__(self) -> Lease:
        self._thread.start()
        return self

    def __exit__(self, kind: type[BaseException] | None, exc: BaseException | None,
                 tb: TracebackType | None) -> None:
        self._done.set()

    def report(self, stage: str, fraction: float) -> None:
        """The work's progress (a cell's stages carry the machine's name: each machine's
        last stage is kept in the job's ``arms``)."""
        machine, _, own = stage.partition(" ")
        if own and self.cell and machine not in CELL_STAGES:
            with self._lock:
                self._arms[machine] = {"stage": own, "progress": float(fraction)}
        stage = stage[:STAGE_LENGTH]
        if self.stop:
            raise JobStopped(self.stop)
        t = time.monotonic()
        self._progressed_at, self._progressed_in = t, stage
        if self.hook is not None:
            self.hook(self.job_id, self.attempt, stage, fraction)
        if t - self._last < 0.25 and fraction < 1.0 and stage in self._stages:
            return  # a stage's first report is always recorded (a cell's two arms
            # report in turn: alternating between them is not a new stage)
        self._last = t
        self._stages.add(stage)
        self._renew(stage, fraction)
        if self.stop:
            raise JobStopped(self.stop)

    def _renew(self, stage: str | None = None, fraction: float | None = None) -> bool:
        """Renew the lease (with the progress); True when a cancel was asked for."""
        with self._lock:
            ours, cancel = heartbeat(self.db, self.job_id, self.worker, stage, fraction,
                                 dict(self._arms) if self._arms else None)
        if not ours:
            self.stop = "taken over"
        elif cancel:
            self.stop = "cancelled"
        return bool(ours and cancel)

    def _beat(self) -> None:
        s = self.settings
        seen_cancel = None
        started = time.monotonic()
        while not self._done.wait(min(s.job_lease_seconds / 4, 1.0)):
            if time.monotonic() - started > s.job_time_limit:
                finish(self.db, self.job_id, self.worker, "failed", error=f"stopped: the job "
                       f"exceeded its wall-clock limit of {s.job_time_limit:g} s")
                os._exit(0)
            stalled = time.monotonic() - self._progressed_at
            if stalled > s.stall_seconds:
                give_back(self.db, self.job_id, self.worker, f"stage {self._progressed_in} "
                          f"made no progress for {stalled:.0f} s (limit "
                          f"{s.stall_seconds:g} s)", s.max_attempts)
                log.error("job %s stalled in stage %s: ending worker %s", self.job_id,
                          self._progressed_in, self.worker)
                os._exit(3)
            if self._renew():
                seen_cancel = seen_cancel or time.monotonic()
                if (s.hard_cancel_seconds is not None
                        and time.monotonic() - seen_cancel > s.hard_cancel_seconds):
                    finish(self.db, self.job_id, self.worker, "cancelled",
                           error="cancelled on request")
                    os._exit(0)
