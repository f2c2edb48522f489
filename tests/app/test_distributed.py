"""The matrix shared out through Redis: a helper's chunks merge, a dead helper's chunks
are handed out again, and a Celery job on two workers succeeds."""

from __future__ import annotations

import os
import subprocess
import sys
import threading
import time

import numpy as np
import pytest
import redis as redis_lib
from fastapi.testclient import TestClient

from app.jobs.distributed import _keys, distributed_runner, help_with
from app.main import create_app
from app.settings import Settings
from planner.config import PlanConfig
from planner.paths.localpath import LocalPathSearch
from planner.paths.matrix import build_time_matrix, prepare
from planner.points import MPSet
from tests.app.conftest import upload_body
from tests.app.test_workers import _redis_up, _wait
from tests.scenes import mp, plate_with_wall
from tests.services import fresh_redis_url, redis_url

pytestmark = [pytest.mark.skipif(not _redis_up(), reason="Redis is not reachable"),
              pytest.mark.slow]
URL = redis_url(1)
CFG = PlanConfig(home=(100.0, 0.0, 300.0))


def _grid_mps(n: int) -> MPSet:
    xs = np.linspace(10, 190, n)
    return MPSet([mp(f"S{k}", (float(x), float(10 * (k % 5) - 20), 0.0), (0, 0, 1))
                  for k, x in enumerate(xs)])


def _run_on_celery_workers(client: TestClient, job: str, env: dict[str, str],
                           seconds: float) -> tuple[list[subprocess.Popen[bytes]], dict]:
    """Two real `app.cli worker` processes run until the job ends; they are stopped after.
    Returns them (for their pids) and the ended job."""
    workers = [subprocess.Popen([sys.executable, "-m", "app.cli", "worker", "--pool=solo",
                                 f"--hostname=w{k}@%h"], env=env,
                                stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
               for k in range(2)]
    try:
        return workers, _wait(client, job, {"succeeded", "failed"}, seconds=seconds)
    finally:
        for w in workers:
            w.terminate()
        for w in workers:
            w.wait(20)


def test_helpers_and_a_dead_helper_still_give_the_exact_matrix() -> None:
    """One helper thread takes chunks honestly, another takes one and dies; the
    coordinator re-queues the lost chunk after the lease and the matrix equals the local one."""
    fresh_redis_url(1)
    body, mps = plate_with_wall(30.0), _grid_mps(30)
    checker = prepare(body, CFG)
    ref = build_time_matrix(checker, mps, CFG, workers=1)
    tags: list[str] = []

    def invite(tag: str) -> None:
        tags.append(tag)

    def helpers() -> None:
        while not tags:
            time.sleep(0.01)
        r = redis_lib.Redis.from_url(URL)
        _, todo, _, taken = _keys(tags[0])
        item = r.lpop(todo)  # the dying helper: takes a chunk, never answers
        if item is not None:
            import json
            r.hset(taken, json.loads(item)["i"], time.time())
        help_with(URL, tags[0], lambda ctx: LocalPathSearch(checker, CFG))

    worker = threading.Thread(target=helpers)
    worker.start()
    runner = distributed_runner(URL, {}, lambda: LocalPathSearch(checker, CFG), invite,
                                helpers=1, lease=1.0)
    got = build_time_matrix(checker, mps, CFG, chunk_runner=runner)
    worker.join(30)
    assert np.array_equal(got.times, ref.times)


@pytest.mark.slow(seconds=17)
def test_a_large_job_on_two_celery_workers_succeeds(tmp_path) -> None:
    """With a distribution threshold of 0 every job shares its matrix; two real worker
    processes run it to success."""
    broker = fresh_redis_url(2)
    env = {**os.environ, "PROBEPATH_DATA_DIR": str(tmp_path), "PROBEPATH_RUNNER": "celery",
           "PROBEPATH_BROKER_URL": broker, "PROBEPATH_SEED_EXAMPLE": "0",
           "PROBEPATH_DISTRIBUTE_PAIRS": "0", "PROBEPATH_CHUNK_HELPERS": "2"}
    s = Settings(data_dir=tmp_path, runner="celery", broker_url=broker,
                 seed_example=False)
    with TestClient(create_app(s)) as client:
        body = upload_body(client)
        points = [p.model_dump() for p in _grid_mps(40)]
        mps = client.post(f"/api/v1/bodies/{body}/mp-sets",
                          json={"name": "grid", "points": points}).json()["id"]
        job = client.post("/api/v1/jobs", json={
            "body_id": body, "mp_set_id": mps, "config": {"home": [100.0, 0.0, 300.0]},
            "solver": {"time_limit": 1}}).json()["id"]
        _, got = _run_on_celery_workers(client, job, env, seconds=120)
        assert got["status"] == "succeeded", got
        plan = client.get(f"/api/v1/jobs/{job}/plan").json()
        summary = plan["plan"]["summary"]
        assert len(plan["plan"]["sequence"]) + len(summary["inaccessible"]) == 40
        assert len(plan["plan"]["sequence"]) >= 36


@pytest.mark.slow(seconds=20)
def test_scale_out_on_postgresql_redis_and_two_celery_workers_survives_a_sigkill(
        tmp_path) -> None:
    """The documented scale-out, all real: PostgreSQL, Redis, two `probepath worker`
    processes. Both compute matrix chunks (the ledger counts them per process); the helper
    is SIGKILLed while it holds chunks, nothing is lost (its chunks are handed out again),
    and the job ends once, succeeded, with the exact matrix's plan."""
    from signal import SIGKILL

    from tests.app.conftest import PG_URL, _postgres_up, _reset_postgres
    if not _postgres_up():
        pytest.skip("PostgreSQL is not reachable on 127.0.0.1:5432")
    _reset_postgres()
    broker = fresh_redis_url(3)
    env = {**os.environ, "PROBEPATH_DATA_DIR": str(tmp_path), "PROBEPATH_RUNNER": "celery",
           "PROBEPATH_BROKER_URL": broker, "PROBEPATH_SEED_EXAMPLE": "0",
           "PROBEPATH_DATABASE_URL": PG_URL, "PROBEPATH_DISTRIBUTE_PAIRS": "0",
           "PROBEPATH_CHUNK_HELPERS": "2", "PROBEPATH_JOB_LEASE_SECONDS": "5"}
    s = Settings(data_dir=tmp_path, runner="celery", broker_url=broker, database_url=PG_URL,
                 seed_example=False, job_lease_seconds=5)
    with TestClient(create_app(s)) as client:
        body = upload_body(client)
        points = [p.model_dump() for p in _grid_mps(150)]
        mps = client.post(f"/api/v1/bodies/{body}/mp-sets",
                          json={"name": "grid", "points": points}).json()["id"]
        job = client.post("/api/v1/jobs", json={
            "body_id": body, "mp_set_id": mps, "config": {"home": [100.0, 0.0, 300.0]},
            "solver": {"time_limit": 1}}).json()["id"]
        workers = {subprocess.Popen([sys.executable, "-m", "app.cli", "worker", "--pool=solo",
                                     f"--hostname=w{k}@%h"], env=env,
                                    stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
                   for k in range(2)}
        ledger = redis_lib.Redis.from_url(broker)
        try:
            _wait(client, job, {"running"}, seconds=60)
            from app.db import Database
            from app.models import JobRow
            with Database(PG_URL).session() as db:
                coordinator = str(db.get(JobRow, job).worker)  # type: ignore[union-attr]
            pids = {w.pid: w for w in workers}
            end = time.monotonic() + 60
            helper = None
            while time.monotonic() < end and helper is None:
                counts = {k.decode(): int(v) for k, v in ledger.hgetall(
                    "probepath:matrix:ledger").items()}
                busy = [int(k.rsplit("-", 1)[1]) for k, v in counts.items() if v > 0]
                helper = next((pid for pid in busy if pid in pids
                               and not coordinator.endswith(f"-{pid}")), None)
                time.sleep(0.05)
            assert helper is not None, "the second worker never computed a chunk"
            both = dict(counts)
            os.kill(helper, SIGKILL)
            got = _wait(client, job, {"succeeded", "failed"}, seconds=240)
        finally:
            for w in workers:
                w.kill()
            for w in workers:
                w.wait(20)
        assert got["status"] == "succeeded", got
        assert len([v for v in both.values() if v > 0]) == 2, both
        assert got["attempts"] == 1, "the coordinator's job should not have restarted"
        plan = client.get(f"/api/v1/jobs/{job}/plan").json()
        assert len(plan["plan"]["sequence"]) + len(plan["plan"]["summary"]["inaccessible"]) == 150
        listed = client.get("/api/v1/jobs").json()
        assert listed["total"] == 1 and listed["items"][0]["status"] == "succeeded"


@pytest.mark.slow(seconds=25)
def test_a_lazy_matrix_shares_its_candidate_legs_with_a_second_celery_worker(
        tmp_path) -> None:
    """On a lazy matrix the candidate graph's pairs are the helpers' unit of work: with two
    real worker processes both compute candidate legs (the ledger counts them per
    process), and the job succeeds having computed a fraction of the pairs."""
    broker = fresh_redis_url(1)
    env = {**os.environ, "PROBEPATH_DATA_DIR": str(tmp_path), "PROBEPATH_RUNNER": "celery",
           "PROBEPATH_BROKER_URL": broker, "PROBEPATH_SEED_EXAMPLE": "0",
           "PROBEPATH_DISTRIBUTE_PAIRS": "0", "PROBEPATH_CHUNK_HELPERS": "2"}
    s = Settings(data_dir=tmp_path, runner="celery", broker_url=broker, seed_example=False)
    grid = [(float(x), float(y)) for x in np.linspace(10, 190, 20) if abs(x - 100) > 8
            for y in np.linspace(-45, 45, 12)]
    count = len(grid)
    with TestClient(create_app(s)) as client:
        body = upload_body(client)
        points = [mp(f"G{k}", (x, y, 0.0), (0, 0, 1)) for k, (x, y) in enumerate(grid)]
        mps = client.post(f"/api/v1/bodies/{body}/mp-sets",
                          json={"name": "grid", "points": points}).json()["id"]
        job = client.post("/api/v1/jobs", json={
            "body_id": body, "mp_set_id": mps,
            "config": {"home": [100.0, 0.0, 300.0], "matrix": "lazy",
                       "candidate_neighbours": 60, "orientations": "fixed"},
            "solver": {"time_limit": 1, "bound_seconds": 2}}).json()["id"]
        workers, got = _run_on_celery_workers(client, job, env, seconds=240)
        assert got["status"] == "succeeded", got
        counts = {k.decode(): int(v) for k, v in redis_lib.Redis.from_url(broker).hgetall(
            "probepath:matrix:ledger").items()}
        pids = {f"-{w.pid}" for w in workers}
        assert len([k for k, v in counts.items() if v > 0 and k[k.rindex("-"):] in pids]) == 2, \
            counts
        plan = client.get(f"/api/v1/jobs/{job}/plan").json()
        stats = plan["matrix_stats"]
        assert stats["candidates"] > 0 and stats["pairs"] < stats["all_pairs"] / 2
        assert len(plan["plan"]["sequence"]) + len(plan["plan"]["summary"]["inaccessible"]) \
            == count
