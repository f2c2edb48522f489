"""The Celery application for scale-out workers (``probepath worker``)."""

from __future__ import annotations

import os
import socket

from celery import Celery

from app.db import Database
from app.jobs.distributed import distributed_runner, help_with
from app.jobs.execution import ChunkRunnerFactory, helper_search, run_job
from app.jobs.queue import claim
from app.settings import Settings, get_settings
from planner.config import PlanConfig
from planner.geometry.collision import CollisionChecker
from planner.paths.chunks import ChunkRunner
from planner.paths.localpath import LocalPathSearch


def make_celery(settings: Settings) -> Celery:
    """A Celery app on the configured broker, with the job task registered."""
    celery = Celery("probepath", broker=settings.broker_url)
    celery.conf.update(task_acks_late=True, worker_prefetch_multiplier=1,
                       task_reject_on_worker_lost=True, broker_connection_retry_on_startup=True)

    @celery.task(name="probepath.run_job")  # type: ignore[untyped-decorator]
    def run_job_task(job_id: str) -> str:
        db = Database(settings.sqlalchemy_url)
        worker = f"celery-{socket.gethostname()}-{os.getpid()}"
        if claim(db, worker, settings.job_lease_seconds, job_id=job_id,
                 max_attempts=settings.max_attempts) is None:
            return "not claimable"  # done, running elsewhere, or cancelled
        return run_job(db, settings, job_id, worker, share_chunks=shared_chunks(celery, settings))

    @celery.task(name="probepath.matrix_help")  # type: ignore[untyped-decorator]
    def matrix_help_task(tag: str) -> int:
        return help_with(settings.broker_url, tag, lambda ctx: helper_search(settings, ctx))

    return celery


def shared_chunks(celery: Celery, settings: Settings) -> ChunkRunnerFactory:
    """Chunk runners that share a job's matrix with helper tasks on this Celery app."""

    def make(job_id: str, checker: CollisionChecker, config: PlanConfig) -> ChunkRunner:
        return distributed_runner(
            settings.broker_url, {"job_id": job_id},
            lambda: LocalPathSearch(checker, config),
            lambda tag: celery.send_task("probepath.matrix_help", args=[tag]),
            settings.chunk_helpers, settings.job_lease_seconds)

    return make


celery = make_celery(get_settings())
