"""The Celery application for scale-out workers (``probepath worker``)."""

from __future__ import annotations

import os
import socket

from celery import Celery

from app.settings import Settings, get_settings


def make_celery(settings: Settings) -> Celery:
    """A Celery app on the configured broker, with the job task registered."""
    celery = Celery("probepath", broker=settings.broker_url)
    celery.conf.update(task_acks_late=True, worker_prefetch_multiplier=1,
                       task_reject_on_worker_lost=True, broker_connection_retry_on_startup=True)

    @celery.task(name="probepath.run_job")  # type: ignore[untyped-decorator]
    def run_job_task(job_id: str) -> str:
        from app.db import Database
        from app.execution import run_job
        from app.queue import claim
        db = Database(settings.sqlalchemy_url)
        worker = f"celery-{socket.gethostname()}-{os.getpid()}"
        if claim(db, worker, settings.job_lease_seconds, job_id=job_id) is None:
            return "not claimable"  # done, running elsewhere, or cancelled
        return run_job(db, settings, job_id, worker)

    @celery.task(name="probepath.matrix_help")  # type: ignore[untyped-decorator]
    def matrix_help_task(tag: str) -> int:
        from app.distributed import help_with
        from app.execution import helper_search
        return help_with(settings.broker_url, tag, lambda ctx: helper_search(settings, ctx))

    return celery


celery = make_celery(get_settings())
