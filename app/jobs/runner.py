"""Where jobs run: worker processes the service starts itself, or Celery workers."""

from __future__ import annotations

import logging
import os
import signal
import threading
from multiprocessing.process import BaseProcess
from typing import Any, Protocol

from app.processes import service_context
from app.settings import Settings

log = logging.getLogger("probepath.runner")


class Runner(Protocol):
    """Starts the workers and hears about new jobs (after their row has committed)."""

    def start(self) -> None: ...

    def stop(self) -> None: ...

    def submit(self, job_id: str) -> None: ...

    def healthy(self) -> bool: ...


def _embedded_worker(settings_data: dict[str, Any], name: str, parent: int) -> None:
    from app.jobs.execution import work_loop
    signal.signal(signal.SIGTERM, lambda *_: os._exit(0))
    settings = Settings(**settings_data)
    # the pools and arms it starts come from its own fork server, started after this, so
    # they run at its niceness too (the service's fork server stays at the service's)
    os.nice(settings.worker_nice)
    work_loop(settings, name, parent=parent)


class EmbeddedRunner:
    """``settings.workers`` processes that poll the jobs table (nothing else to install).

    A supervisor thread restarts a worker that died and gives the job it held back to the
    queue at once (or fails it after ``max_attempts``), rather than after its lease.
    """

    def __init__(self, settings: Settings) -> None:
        self.settings = settings
        self.processes: list[BaseProcess] = []
        self.names: list[str] = []
        self._stop = threading.Event()
        self._supervisor: threading.Thread | None = None
        self._started = 0

    def _spawn(self) -> tuple[BaseProcess, str]:
        self._started += 1
        name = f"embedded-{os.getpid()}-{self._started}"
        # not daemonic: a worker runs the matrix in a process pool of its own; it exits
        # by itself when the service's process goes away
        p = service_context().Process(target=_embedded_worker,
                        args=(self.settings.model_dump(mode="json"), name, os.getpid()),
                        daemon=False, name=f"probepath-worker-{self._started}")
        p.start()
        return p, name

    def _supervise(self) -> None:
        from app.db import Database
        from app.jobs.queue import give_back, held_by
        db = Database(self.settings.sqlalchemy_url)
        while not self._stop.wait(0.5):
            for k, p in enumerate(self.processes):
                if not p.is_alive() and not self._stop.is_set():
                    dead = self.names[k]
                    try:
                        for job_id in held_by(db, dead):
                            give_back(db, job_id, dead, f"its worker process ended (exit code "
                                      f"{p.exitcode})", self.settings.max_attempts)
                    except Exception:  # the database is away: the lease hands it on later
                        pass
                    self.processes[k], self.names[k] = self._spawn()

    def start(self) -> None:
        """Start the worker processes and their supervisor."""
        started = [self._spawn() for _ in range(self.settings.workers)]
        self.processes = [p for p, _ in started]
        self.names = [n for _, n in started]
        if self.processes:
            self._supervisor = threading.Thread(target=self._supervise, daemon=True)
            self._supervisor.start()

    def stop(self) -> None:
        """Stop them (a job they held is taken over after its lease by the next start)."""
        self._stop.set()
        if self._supervisor is not None:
            self._supervisor.join(5)
        for p in self.processes:
            p.terminate()
        for p in self.processes:
            p.join(5)
            if p.is_alive():
                p.kill()
        self.processes.clear()
        self.names.clear()

    def submit(self, job_id: str) -> None:
        """Nothing to do: the workers poll."""

    def healthy(self) -> bool:
        """True when the workers are up (a dead one is being restarted)."""
        return self._stop.is_set() is False


class CeleryRunner:
    """Sends each job to Celery workers on a Redis broker (``probepath worker``).

    A reaper thread sends a job again when its worker went silent past the lease, or when
    it has waited a lease without being claimed (a lost message); the claim in the
    database makes a repeated message harmless.
    """

    def __init__(self, settings: Settings) -> None:
        from app.jobs.celery_app import make_celery
        self.settings = settings
        self.celery = make_celery(settings)
        self._stop = threading.Event()
        self._reaper: threading.Thread | None = None

    def start(self) -> None:
        """Start the reaper (the workers run elsewhere)."""
        self._reaper = threading.Thread(target=self._reap, daemon=True)
        self._reaper.start()

    def _reap(self) -> None:
        from app.db import Database
        from app.jobs.queue import to_send_again
        db = Database(self.settings.sqlalchemy_url)
        lease = self.settings.job_lease_seconds
        while not self._stop.wait(max(lease / 2, 0.5)):
            try:
                for job_id in to_send_again(db, lease):
                    self.submit(job_id)
            except Exception:  # the database or broker is away for a while: try again later
                continue

    def stop(self) -> None:
        """Stop the reaper."""
        self._stop.set()
        if self._reaper is not None:
            self._reaper.join(5)

    def submit(self, job_id: str) -> None:
        """Queue the job's task."""
        self.celery.send_task("probepath.run_job", args=[job_id])

    def healthy(self) -> bool:
        """True when the broker answers."""
        try:
            with self.celery.connection_for_write() as conn:
                conn.ensure_connection(max_retries=1, timeout=2)
            return True
        except Exception:
            return False


def hand_to_runner(runner: Runner, job_id: str) -> None:
    """Tell the runner about a committed job. A broker that is away loses nothing: the job
    is queued in the database, and the Celery runner's reaper sends it once the lease has
    passed (the embedded workers poll the table)."""
    try:
        runner.submit(job_id)
    except Exception:
        log.warning("job %s is queued but the runner could not be told now; it is sent "
                    "again later", job_id, exc_info=True)


def make_runner(settings: Settings) -> Runner:
    """The runner the settings ask for."""
    return CeleryRunner(settings) if settings.runner == "celery" else EmbeddedRunner(settings)
