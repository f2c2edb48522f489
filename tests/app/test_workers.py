"""Real worker processes: the embedded runner, a killed worker, and a Celery worker."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time

import pytest
from fastapi.testclient import TestClient

from app.main import create_app
from app.settings import Settings
from tests.app.conftest import add_mps, upload_body
from tests.services import fresh_redis_url

pytestmark = pytest.mark.slow

JOB = {"config": {"home": [100.0, 0.0, 300.0]}, "solver": {"time_limit": 1}}
STALL = 6.0
"""s: the stall tests' limit. A plate's stages report within a second or two; at 2 s a loaded
machine's worker pool start was taken for a stall, and at 5 to 12 s the pools' starts beside
the other test worker's planning, when every small job still started pools."""


def _wait(client: TestClient, job: str, statuses: set[str], seconds: float = 90) -> dict:
    end = time.monotonic() + seconds
    while time.monotonic() < end:
        got = client.get(f"/api/v1/jobs/{job}").json()
        if got["status"] in statuses:
            return got
        time.sleep(0.2)
    raise AssertionError(f"job {job} still {got['status']} after {seconds} s")


def _submit(client: TestClient, config: dict | None = None) -> str:
    body = upload_body(client)
    mps = add_mps(client, body)
    r = client.post("/api/v1/jobs", json={"body_id": body, "mp_set_id": mps,
                                          **JOB, **(config or {})})
    return str(r.json()["id"])


def test_embedded_workers_run_a_job_and_survive_a_sigkill(tmp_path) -> None:
    """The service's own worker runs a job; a worker killed with SIGKILL mid-job is
    restarted and the job goes back to the queue at once (not after its 60 s lease), and
    ends exactly once."""
    s = Settings(data_dir=tmp_path, workers=1, seed_example=False, job_lease_seconds=60,
                 poll_seconds=0.1)
    with TestClient(create_app(s)) as client:
        runner = client.app.state.runner  # type: ignore[attr-defined]
        first = _submit(client)
        assert _wait(client, first, {"succeeded", "failed"})["status"] == "succeeded"
        # a slow job (large sequencing budget), killed while running
        slow = _submit(client, {"solver": {"name": "sa", "time_limit": 4}})  # runs 4 s
        _wait(client, slow, {"running"})
        victim = runner.processes[0].pid
        time.sleep(1.0)
        os.kill(victim, signal.SIGKILL)
        killed = time.monotonic()
        end = killed + 30
        while time.monotonic() < end:
            again = client.get(f"/api/v1/jobs/{slow}").json()
            if again["attempts"] == 2:
                break
            time.sleep(0.2)
        assert again["attempts"] == 2, "the killed worker's job was not tried again"
        assert time.monotonic() - killed < 20, "the job waited for its lease"
        got = _wait(client, slow, {"succeeded", "failed"}, seconds=120)
        assert got["status"] == "succeeded" and got["attempts"] == 2
        assert runner.processes[0].pid != victim


def test_a_stage_that_stops_progressing_ends_its_worker_and_the_job_is_tried_again(
        tmp_path) -> None:
    """The matrix stage hangs on the first attempt (tests.app.hooks): its worker renews no
    lease without progress, gives the job back after stall_seconds and exits; the job
    succeeds on its second attempt."""
    s = Settings(data_dir=tmp_path, workers=1, seed_example=False, poll_seconds=0.1,
                 stall_seconds=STALL, progress_hook="tests.app.hooks:hang_in_matrix")
    with TestClient(create_app(s)) as client:
        runner = client.app.state.runner  # type: ignore[attr-defined]
        job = _submit(client)
        _wait(client, job, {"running"})
        first = runner.processes[0].pid
        got = _wait(client, job, {"succeeded", "failed"}, seconds=150)
        assert got["status"] == "succeeded" and got["attempts"] == 2
        assert runner.processes[0].pid != first


def test_a_job_that_stalls_on_its_last_attempt_fails_naming_the_stage(tmp_path) -> None:
    """With one attempt allowed, the stalled job fails with the stage and the limit."""
    s = Settings(data_dir=tmp_path, workers=1, seed_example=False, poll_seconds=0.1,
                 stall_seconds=STALL, progress_hook="tests.app.hooks:hang_in_matrix",
                 max_attempts=1)
    with TestClient(create_app(s)) as client:
        job = _submit(client)
        got = _wait(client, job, {"succeeded", "failed"}, seconds=120)
        assert got["status"] == "failed"
        assert "stage matrix made no progress" in got["error"]
        assert f"limit {STALL:g} s" in got["error"]


def test_a_search_longer_than_the_stall_limit_is_not_taken_for_a_stall(tmp_path) -> None:
    """A job of 4 s gives its joint orientation search 8 s, mostly ruin and recreate, which
    reports the share of its budget spent as it goes: with stall_seconds at 4 s (the plate's
    other stages report within a second) the job succeeds on its first attempt. Reporting
    nothing until its end, it was given back three times and failed."""
    s = Settings(data_dir=tmp_path, workers=1, seed_example=False, poll_seconds=0.1,
                 stall_seconds=4.0)
    with TestClient(create_app(s)) as client:
        job = _submit(client, {"solver": {"time_limit": 4}})
        got = _wait(client, job, {"succeeded", "failed"}, seconds=120)
        assert got["status"] == "succeeded", got.get("error")
        assert got["attempts"] == 1


def _redis_up() -> bool:
    try:
        import redis
        return bool(redis.Redis(host="127.0.0.1", port=6379, socket_timeout=1).ping())
    except Exception:
        return False


def _celery_worker(env: dict[str, str]) -> subprocess.Popen[bytes]:
    return subprocess.Popen([sys.executable, "-m", "app.cli", "worker", "--pool=solo"],
                            env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)


@pytest.mark.skipif(not _redis_up(), reason="Redis is not reachable on 127.0.0.1:6379")
@pytest.mark.slow(seconds=26)
def test_a_celery_worker_runs_a_job_and_a_killed_one_leaves_it_to_a_new_worker(tmp_path) -> None:
    """With runner=celery, a real `probepath worker` process on the local Redis runs the
    job the service queued; a worker killed during a job leaves it to finish once on a
    restarted worker (the service sends it again after the lease)."""
    broker = fresh_redis_url(0)
    env = {**os.environ, "PROBEPATH_DATA_DIR": str(tmp_path), "PROBEPATH_RUNNER": "celery",
           "PROBEPATH_BROKER_URL": broker,
           "PROBEPATH_SEED_EXAMPLE": "false", "PROBEPATH_JOB_LEASE_SECONDS": "3"}
    s = Settings(data_dir=tmp_path, runner="celery", broker_url=broker,
                 seed_example=False, job_lease_seconds=3)
    with TestClient(create_app(s)) as client:
        job = _submit(client)
        worker = _celery_worker(env)
        try:
            assert _wait(client, job, {"succeeded", "failed"}, seconds=120)["status"] == \
                "succeeded"
            slow = _submit(client, {"solver": {"name": "sa", "time_limit": 4}})
            _wait(client, slow, {"running"})
            worker.kill()
            worker.wait(20)
            worker = _celery_worker(env)
            got = _wait(client, slow, {"succeeded", "failed"}, seconds=120)
        finally:
            worker.terminate()
            worker.wait(20)
        assert got["status"] == "succeeded" and got["attempts"] == 2, got


def test_restarting_the_embedded_service_completes_queued_jobs(tmp_path) -> None:
    """Jobs queued while no worker ran are completed after a restart with workers."""
    s = Settings(data_dir=tmp_path, workers=0, seed_example=False)
    with TestClient(create_app(s)) as client:
        job = _submit(client)
    s = s.model_copy(update={"workers": 1, "poll_seconds": 0.1})
    with TestClient(create_app(s)) as client:
        assert _wait(client, job, {"succeeded", "failed"})["status"] == "succeeded"


def test_cancel_stops_a_running_job_within_seconds_even_inside_the_solver(tmp_path) -> None:
    """A job cancelled while its solver runs (30 s budget) is cancelled within a few
    seconds; the runner replaces the worker and the next job still runs."""
    s = Settings(data_dir=tmp_path, workers=1, seed_example=False, job_lease_seconds=3,
                 poll_seconds=0.1)
    with TestClient(create_app(s)) as client:
        slow = _submit(client, {"solver": {"name": "sa", "time_limit": 30}})
        end = time.monotonic() + 60
        while client.get(f"/api/v1/jobs/{slow}").json()["stage"] != "sequence":
            assert time.monotonic() < end
            time.sleep(0.1)
        t0 = time.monotonic()
        client.post(f"/api/v1/jobs/{slow}/cancel")
        got = _wait(client, slow, {"cancelled", "succeeded", "failed"}, seconds=15)
        assert got["status"] == "cancelled" and time.monotonic() - t0 < 8
        after = _submit(client)
        assert _wait(client, after, {"succeeded", "failed"})["status"] == "succeeded"
