"""The Celery application for scale-out workers (``probepath worker``)."""

from __future__ import annotations

import os
import socket

from celery import Celery

from app.db import Database
from app.jobs.arms import distributed_arms, help_with_arm
from app.jobs.distributed import distributed_runner, help_with
from app.jobs.execution import (
    ArmRunnerFactory,
    ChunkRunnerFactory,
    helper_arm,
    helper_search,
    run_job,
)
from app.jobs.queue import claim
from app.settings import Settings, get_settings
from planner.cell.arms import ArmRunner
from planner.config import PlanConfig
from planner.geometry.collision import CollisionChecker
from planner.paths.chunks import ChunkRunner
from planner.paths.localpath import LocalPathSearch
from planner.pipeline.clock import Progress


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
        return run_job(db, settings, job_id, worker, share_chunks=shared_chunks(celery, settings),
                       share_arms=shared_arms(celery, settings))

    @celery.task(name="probepath.matrix_help")  # type: ignore[untyped-decorator]
    def matrix_help_task(tag: str) -> int:
        return help_with(settings.broker_url, tag, lambda ctx: helper_search(settings, ctx))

    @celery.task(name="probepath.arm_help")  # type: ignore[untyped-decorator]
    def arm_help_task(tag: str) -> int:
        return help_with_arm(settings.broker_url, tag,
                             lambda ctx, arm, report: helper_arm(settings, ctx, arm, report))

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


def shared_arms(celery: Celery, settings: Settings) -> ArmRunnerFactory:
    """Arm runners that plan a cell job's second arm in a helper task on this Celery app."""

    def make(job_id: str, report: Progress) -> ArmRunner:
        return distributed_arms(
            settings.broker_url, {"job_id": job_id},
            lambda tag: celery.send_task("probepath.arm_help", args=[tag]),
            settings.job_lease_seconds, report)

    return make


celery = make_celery(get_settings())
