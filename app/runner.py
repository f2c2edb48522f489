"""Where jobs run: worker processes the service starts itself, or Celery workers."""

from __future__ import annotations

import multiprocessing as mp
import os
import signal
from multiprocessing.process import BaseProcess
from typing import Any, Protocol

from app.settings import Settings


class Runner(Protocol):
    """Starts the workers and hears about new jobs (after their row has committed)."""

    def start(self) -> None: ...

    def stop(self) -> None: ...

    def submit(self, job_id: str) -> None: ...

    def healthy(self) -> bool: ...


def _embedded_worker(settings_data: dict[str, Any], name: str, parent: int) -> None:
    from app.execution import work_loop
    signal.signal(signal.SIGTERM, lambda *_: os._exit(0))
    work_loop(Settings(**settings_data), name, parent=parent)


class EmbeddedRunner:
    """``settings.workers`` processes that poll the jobs table (nothing else to install)."""

    def __init__(self, settings: Settings) -> None:
        self.settings = settings
        self.processes: list[BaseProcess] = []

    def start(self) -> None:
        """Start the worker processes."""
        ctx = mp.get_context("spawn")
        data = self.settings.model_dump(mode="json")
        for k in range(self.settings.workers):
            # not daemonic: a worker runs the matrix in a process pool of its own; it exits
            # by itself when the service's process goes away
            p = ctx.Process(target=_embedded_worker,
                            args=(data, f"embedded-{os.getpid()}-{k}", os.getpid()),
                            daemon=False, name=f"probepath-worker-{k}")
            p.start()
            self.processes.append(p)

    def stop(self) -> None:
        """Stop them (a job they held is taken over after its lease by the next start)."""
        for p in self.processes:
            p.terminate()
        for p in self.processes:
            p.join(5)
            if p.is_alive():
                p.kill()
        self.processes.clear()

    def submit(self, job_id: str) -> None:
        """Nothing to do: the workers poll."""

    def healthy(self) -> bool:
        """True when every started worker is alive."""
        return all(p.is_alive() for p in self.processes)


class CeleryRunner:
    """Sends each job to Celery workers on a Redis broker (``probepath worker``)."""

    def __init__(self, settings: Settings) -> None:
        from app.celery_app import make_celery
        self.celery = make_celery(settings)

    def start(self) -> None:
        """Nothing to start here: the workers run elsewhere."""

    def stop(self) -> None:
        """Nothing to stop."""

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


def make_runner(settings: Settings) -> Runner:
    """The runner the settings ask for."""
    return CeleryRunner(settings) if settings.runner == "celery" else EmbeddedRunner(settings)
