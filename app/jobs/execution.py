"""Running one job: load its inputs from the database, plan, store the result."""

from __future__ import annotations

import json
import logging
import os
import threading
import time
import traceback
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

from app import repository
from app.db import Database
from app.jobs.geometry import GeometryCache, geometry_key
from app.jobs.lease import JobStopped, Lease
from app.jobs.queue import claim, finish
from app.models import BodyRow, JobRow, MPSetRow
from app.schemas import SolverOptions
from app.service import job_config, job_solver, load_scene, load_stored_body
from app.settings import Settings
from app.storage import MeshStore
from planner.cell.arms import Arm, ArmPlan, ArmRunner, plan_arm
from planner.config import PlanConfig
from planner.errors import InputError, PlanningError
from planner.geometry.collision import CollisionChecker
from planner.geometry.scene import Scene
from planner.paths.chunks import ChunkRunner
from planner.paths.localpath import LocalPathSearch
from planner.pipeline import PlanOptions, Problem, Progress, Result, plan
from planner.pipeline.clock import StageReport
from planner.points import MPSet
from planner.sequencing import MaxRuntime

log = logging.getLogger("probepath.worker")

ChunkRunnerFactory = Callable[[str, CollisionChecker, PlanConfig], ChunkRunner]
"""Makes the chunk runner a large job shares its matrix through: called with the job's id,
the prepared checker and the job's configuration. The runner that starts the worker hands
it in (Celery's, see ``app.jobs.celery_app``); execution knows no queue."""

ArmRunnerFactory = Callable[[str, Progress], ArmRunner]
"""Makes the arm runner a cell job shares its two arms through: called with the job's id
and its progress callback (Celery's, see ``app.jobs.celery_app``)."""


_CACHES: dict[str, GeometryCache] = {}


def _cache(settings: Settings) -> GeometryCache:
    """This process's geometry cache for the data directory."""
    key = str(settings.data_dir.resolve())
    if key not in _CACHES:
        _CACHES[key] = GeometryCache(settings.data_dir)
    return _CACHES[key]


@dataclass(frozen=True)
class JobInputs:
    """What a job plans, read from the database at the start of its attempt."""

    job_id: str
    body: BodyRow | None
    mps: MPSetRow | None
    config: PlanConfig
    solver: SolverOptions
    scene: dict[str, Any] | None
    attempt: int


def read_job(db: Database, job_id: str) -> JobInputs:
    """The claimed job's inputs (its body or MP set None when since deleted)."""
    with db.session() as s:
        job = repository.by_id(s, JobRow, job_id)
        assert job is not None
        return JobInputs(job_id, repository.by_id(s, BodyRow, job.body_id),
                         repository.by_id(s, MPSetRow, job.mp_set_id), job_config(job),
                         job_solver(job), job.scene, job.attempts)


def helper_search(settings: Settings, context: dict[str, object]) -> LocalPathSearch:
    """A helper's local-path search for a shared matrix: the job's body among its fixture
    and table from the database, prepared through this process's geometry cache."""
    inputs = read_job(Database(settings.sqlalchemy_url), str(context["job_id"]))
    assert inputs.body is not None
    store = MeshStore(settings.data_dir)
    scene = load_scene(load_stored_body(inputs.body, store), inputs.scene, store)
    return LocalPathSearch(_checker(settings, inputs, scene), inputs.config)


def _checker(settings: Settings, inputs: JobInputs, scene: Scene,
             progress: StageReport | None = None) -> CollisionChecker:
    """The job's prepared scene, from this process's geometry cache."""
    body = inputs.body
    assert body is not None
    key = geometry_key(body.sha256, body.units, body.transform, inputs.config, inputs.scene)
    return _cache(settings).checker(key, scene, inputs.config, progress)


def helper_arm(settings: Settings, context: dict[str, Any], arm: dict[str, Any],
               report: Progress) -> ArmPlan:
    """A helper's plan of one arm of a cell job (:mod:`app.jobs.arms`): the job's scene
    from the database through this process's geometry cache, the arm's MPs out of the job's
    MP set, the job's solver."""
    inputs = read_job(Database(settings.sqlalchemy_url), str(context["job_id"]))
    if inputs.body is None or inputs.mps is None:
        raise InputError("job", "its body or MP set no longer exists")
    store = MeshStore(settings.data_dir)
    scene = load_scene(load_stored_body(inputs.body, store), inputs.scene, store)
    checker = _checker(settings, inputs, scene)
    ids = set(arm["mp_ids"])
    mine = Arm(str(arm["name"]), PlanConfig.model_validate(arm["config"]),
               MPSet([m for m in MPSet(inputs.mps.points) if m.id in ids]))
    solver = inputs.solver
    options = PlanOptions(solver=solver.name, params=solver.params,
                          bound_seconds=solver.bound_seconds)
    return plan_arm(mine, scene, checker, MaxRuntime(solver.time_limit), solver.seed, options,
                    report)


def execute(settings: Settings, inputs: JobInputs, report: Progress,
            share_chunks: ChunkRunnerFactory | None = None,
            share_arms: ArmRunnerFactory | None = None) -> Result:
    """Plan the job: its scene prepared through the geometry cache, its matrix shared
    through ``share_chunks`` when it has more than ``settings.distribute_pairs`` pairs, a
    cell's arms through ``share_arms``.

    Raises
    ------
    InputError
        When its body or MP set no longer exists, or its inputs are refused.
    PlanningError
        When no plan can be made.
    """
    if inputs.body is None or inputs.mps is None:
        raise InputError("job", "its body or MP set no longer exists")
    store = MeshStore(settings.data_dir)
    body = load_scene(load_stored_body(inputs.body, store), inputs.scene, store)
    mps = MPSet(inputs.mps.points)
    report("prepare", 0.0)
    checker = _checker(settings, inputs, body, lambda f: report("prepare", f))
    n = len(mps) + 1
    runner = None
    if share_chunks is not None and n * (n - 1) // 2 > settings.distribute_pairs:
        runner = share_chunks(inputs.job_id, checker, inputs.config)
    solver = inputs.solver
    # a cell plans each machine's matrix in this worker's own pool
    arms = (share_arms(inputs.job_id, report)
            if share_arms is not None and inputs.config.cell is not None else None)
    options = PlanOptions(solver=solver.name, params=solver.params, progress=report,
                          checker=checker, chunk_runner=runner,
                          compare_seconds=solver.compare_seconds,
                          bound_seconds=solver.bound_seconds, arm_runner=arms)
    return plan(Problem(body, mps), inputs.config, MaxRuntime(solver.time_limit), solver.seed,
                options)


def record(db: Database, job_id: str, worker: str, work: Callable[[], Result]) -> str:
    """Run ``work`` and record how it ended; the job's final status (``taken over`` when
    another worker holds it now: nothing is recorded then)."""
    try:
        result = work()
    except JobStopped as stop:
        if str(stop) != "cancelled":
            return "taken over"
        finish(db, job_id, worker, "cancelled", error="cancelled on request")
        return "cancelled"
    except (InputError, PlanningError) as exc:  # the reason is for the user, not a bug
        finish(db, job_id, worker, "failed", error=str(exc))
        return "failed"
    except Exception as exc:  # a bug must still end the job, with its trace for the log
        log.exception("job %s failed", job_id)
        finish(db, job_id, worker, "failed", error=f"{type(exc).__name__}: {exc}\n"
                                                   f"{traceback.format_exc(limit=5)}")
        return "failed"
    finish(db, job_id, worker, "succeeded", result=json.dumps(result.to_dict()))
    return "succeeded"


def run_job(db: Database, settings: Settings, job_id: str, worker: str,
            share_chunks: ChunkRunnerFactory | None = None,
            share_arms: ArmRunnerFactory | None = None) -> str:
    """Plan the claimed job under its lease and record how it ended; the final status.

    With ``share_chunks``, a job of more than ``settings.distribute_pairs`` pairs computes
    its matrix through the chunk runner it makes; with ``share_arms`` a cell job's arms
    are planned through the arm runner it makes.
    """
    inputs = read_job(db, job_id)
    with Lease(db, settings, job_id, worker, inputs.attempt,
               cell=inputs.config.cell is not None) as lease:
        return record(db, job_id, worker,
                      lambda: execute(settings, inputs, lease.report, share_chunks,
                                      share_arms))


def _alive(pid: int) -> bool:
    """Whether process ``pid`` still runs (a worker's parent is the fork server it was
    forked from, not the service that asked for it: ``os.getppid`` cannot tell)."""
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:  # it runs, as another user
        return True
    return True


def work_loop(settings: Settings, worker: str, stop: threading.Event | None = None,
              once: bool = False, parent: int | None = None) -> None:
    """Claim and run jobs until ``stop`` is set, the ``parent`` process is gone, or (with
    ``once``) no job is waiting."""
    db = Database(settings.sqlalchemy_url)
    while (stop is None or not stop.is_set()) and (parent is None or _alive(parent)):
        job_id = claim(db, worker, settings.job_lease_seconds,
                       max_attempts=settings.max_attempts)
        if job_id is not None:
            run_job(db, settings, job_id, worker)
            continue
        if once:
            return
        time.sleep(settings.poll_seconds)
