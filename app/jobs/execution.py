"""Running one job: load its inputs from the database, plan, store the result."""

from __future__ import annotations

import json
import logging
import os
import threading
import time
import traceback
from collections.abc import Callable

from app import repository
from app.db import Database
from app.jobs.geometry import GeometryCache, geometry_key
from app.jobs.queue import claim, finish, give_back, heartbeat
from app.models import STAGE_LENGTH, BodyRow, JobRow, MPSetRow
from app.service import load_scene, load_stored_body
from app.settings import Settings
from app.storage import MeshStore
from planner.cell import CellResult, plan_cell
from planner.config import PlanConfig
from planner.errors import InputError, PlanningError
from planner.geometry.collision import CollisionChecker
from planner.paths.chunks import ChunkRunner
from planner.paths.localpath import LocalPathSearch
from planner.planning import PlanResult, plan
from planner.points import MPSet
from planner.sequencing import MaxRuntime

log = logging.getLogger("probepath.worker")

ChunkRunnerFactory = Callable[[str, dict[str, object], CollisionChecker, PlanConfig], ChunkRunner]
"""Makes the chunk runner a large job shares its matrix through: called with the job's id,
the job's stored configuration, the prepared checker and the configuration. The runner that
starts the worker hands it in (Celery's, see ``app.jobs.celery_app``); execution knows no queue."""


_CACHES: dict[str, GeometryCache] = {}


def _cache(settings: Settings) -> GeometryCache:
    """This process's geometry cache for the data directory."""
    key = str(settings.data_dir.resolve())
    if key not in _CACHES:
        _CACHES[key] = GeometryCache(settings.data_dir)
    return _CACHES[key]


def helper_search(settings: Settings, context: dict[str, object]) -> LocalPathSearch:
    """A helper's local-path search for a shared matrix: the job's body among its fixture
    and table from the database, prepared through this process's geometry cache."""
    db = Database(settings.sqlalchemy_url)
    with db.session() as s:
        job = repository.by_id(s, JobRow, str(context["job_id"]))
        assert job is not None
        row = repository.by_id(s, BodyRow, job.body_id)
        assert row is not None
        snapshot = job.scene
    config = PlanConfig.from_dict(dict(context["config"]))  # type: ignore[call-overload]
    store = MeshStore(settings.data_dir)
    scene = load_scene(load_stored_body(row, store), snapshot, store)
    key = geometry_key(row.sha256, row.units, row.transform, config, snapshot)
    return LocalPathSearch(_cache(settings).checker(key, scene, config), config)


class JobStopped(Exception):
    """The job was cancelled, or another worker took it over."""


def run_job(db: Database, settings: Settings, job_id: str, worker: str,
            share_chunks: ChunkRunnerFactory | None = None) -> str:
    """Plan the claimed job and record how it ended; returns the final status.

    With ``share_chunks``, a job of more than ``settings.distribute_pairs`` pairs computes
    its matrix through the chunk runner it makes.
    """
    with db.session() as s:
        job = repository.by_id(s, JobRow, job_id)
        assert job is not None
        body_row = repository.by_id(s, BodyRow, job.body_id)
        mp_row = repository.by_id(s, MPSetRow, job.mp_set_id)
        config_data, solver = dict(job.config), dict(job.solver)
        snapshot = job.scene
        attempt = job.attempts
    state: dict[str, str] = {"stop": ""}
    last = [0.0]
    last_stage = [""]
    progressed_at, progressed_in = [time.monotonic()], ["starting"]  # the work's last report
    lock = threading.Lock()

    def report(stage: str, fraction: float) -> None:
        stage = stage[:STAGE_LENGTH]  # a cell's stages carry the machine's name
        if state["stop"]:
            raise JobStopped(state["stop"])
        t = time.monotonic()
        progressed_at[0], progressed_in[0] = t, stage
        if stage == settings.hang_stage and attempt <= 1:
            while True:  # the test hook: this stage makes no progress on the first attempt
                time.sleep(3600)
        if t - last[0] < 0.25 and fraction < 1.0 and stage == last_stage[0]:
            return  # a new stage is always recorded
        last[0], last_stage[0] = t, stage
        with lock:
            ours, cancel = heartbeat(db, job_id, worker, stage, fraction)
        if not ours:
            state["stop"] = "taken over"
        elif cancel:
            state["stop"] = "cancelled"
        if state["stop"]:
            raise JobStopped(str(state["stop"]))

    done = threading.Event()

    def beat() -> None:
        """Keeps the lease while the work progresses, and makes a cancel take effect
        within seconds.

        The lease is renewed only while the work has reported progress within
        ``settings.stall_seconds``: a stage stuck that long (a hung pool, a deadlock)
        gives the job back for another attempt (or fails it after
        ``settings.max_attempts``) and ends this worker process, which the runner
        replaces. A stage that does not stop by itself on a cancel (a solver call) is
        ended the same way, after the job is marked cancelled."""
        seen_cancel = None
        started = time.monotonic()
        while not done.wait(min(settings.job_lease_seconds / 4, 1.0)):
            if time.monotonic() - started > settings.job_time_limit:
                finish(db, job_id, worker, "failed", error=f"stopped: the job exceeded its "
                       f"wall-clock limit of {settings.job_time_limit:g} s")
                os._exit(0)
            stalled = time.monotonic() - progressed_at[0]
            if stalled > settings.stall_seconds:
                give_back(db, job_id, worker, f"stage {progressed_in[0]} made no progress for "
                          f"{stalled:.0f} s (limit {settings.stall_seconds:g} s)",
                          settings.max_attempts)
                log.error("job %s stalled in stage %s: ending worker %s", job_id,
                          progressed_in[0], worker)
                os._exit(3)
            with lock:
                ours, cancel = heartbeat(db, job_id, worker)
            if not ours:
                state["stop"] = "taken over"
            elif cancel:
                state["stop"] = "cancelled"
                seen_cancel = seen_cancel or time.monotonic()
                if (settings.hard_cancel_seconds is not None
                        and time.monotonic() - seen_cancel > settings.hard_cancel_seconds):
                    finish(db, job_id, worker, "cancelled", error="cancelled on request")
                    os._exit(0)

    beater = threading.Thread(target=beat, daemon=True)
    beater.start()
    try:
        if body_row is None or mp_row is None:
            raise InputError("job", "its body or MP set no longer exists")
        config = PlanConfig.from_dict(config_data)
        store = MeshStore(settings.data_dir)
        body = load_scene(load_stored_body(body_row, store), snapshot, store)
        mps = MPSet(mp_row.points)
        report("prepare", 0.0)
        key = geometry_key(body_row.sha256, body_row.units, body_row.transform, config,
                           snapshot)
        checker = _cache(settings).checker(key, body, config,
                                           lambda f: report("prepare", f))
        runner = None
        n = len(mps) + 1
        if share_chunks is not None and n * (n - 1) // 2 > settings.distribute_pairs:
            runner = share_chunks(job_id, config_data, checker, config)
        result: PlanResult | CellResult
        if config.cell is not None:  # each machine's matrix in this worker's own pool
            result = plan_cell(body, mps, config, solver=solver["name"],
                               stop=MaxRuntime(solver["time_limit"]), seed=solver["seed"],
                               progress=report, checker=checker, params=solver.get("params"),
                               bound_seconds=solver.get("bound_seconds", 30.0))
        else:
            result = plan(body, mps, config, solver=solver["name"],
                          stop=MaxRuntime(solver["time_limit"]), seed=solver["seed"],
                          progress=report, checker=checker, chunk_runner=runner,
                          compare_seconds=solver.get("compare_seconds"),
                          params=solver.get("params"),
                          bound_seconds=solver.get("bound_seconds", 30.0))
        status = "succeeded"
        finish(db, job_id, worker, status, result=json.dumps(result.to_dict()))
    except JobStopped as stop:
        status = "cancelled" if str(stop) == "cancelled" else "taken over"
        if status == "cancelled":
            finish(db, job_id, worker, "cancelled", error="cancelled on request")
    except (InputError, PlanningError) as exc:  # the reason is for the user, not a bug
        status = "failed"
        finish(db, job_id, worker, status, error=str(exc))
    except Exception as exc:  # a bug must still end the job, with its trace for the log
        log.exception("job %s failed", job_id)
        status = "failed"
        finish(db, job_id, worker, status, error=f"{type(exc).__name__}: {exc}\n"
                                                 f"{traceback.format_exc(limit=5)}")
    finally:
        done.set()
    return status


def work_loop(settings: Settings, worker: str, stop: threading.Event | None = None,
              once: bool = False, parent: int | None = None) -> None:
    """Claim and run jobs until ``stop`` is set, the ``parent`` process is gone, or (with
    ``once``) no job is waiting."""
    db = Database(settings.sqlalchemy_url)
    while (stop is None or not stop.is_set()) and (parent is None or os.getppid() == parent):
        job_id = claim(db, worker, settings.job_lease_seconds,
                       max_attempts=settings.max_attempts)
        if job_id is not None:
            run_job(db, settings, job_id, worker)
            continue
        if once:
            return
        time.sleep(settings.poll_seconds)
