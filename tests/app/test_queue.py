"""The jobs table as a queue: leases, take-over and finishing exactly once."""

from __future__ import annotations

from datetime import timedelta

from fastapi.testclient import TestClient
from sqlalchemy import update

from app.db import Database
from app.execution import work_loop
from app.models import JobRow, now
from app.queue import claim, finish, heartbeat
from app.settings import Settings
from tests.app.conftest import add_mps, upload_body

JOB = {"config": {"home": [100.0, 0.0, 300.0]}, "solver": {"time_limit": 1}}


def _queued(client: TestClient) -> str:
    body = upload_body(client)
    mps = add_mps(client, body)
    r = client.post("/api/v1/jobs", json={"body_id": body, "mp_set_id": mps, **JOB})
    return str(r.json()["id"])


def test_two_workers_never_claim_the_same_job(client: TestClient, settings: Settings) -> None:
    """Once claimed, a job is not claimable again while its lease holds."""
    job = _queued(client)
    db = Database(settings.sqlalchemy_url)
    assert claim(db, "w1", 60) == job
    assert claim(db, "w2", 60) is None


def test_job_of_a_dead_worker_is_taken_over_and_finishes_exactly_once(
        client: TestClient, settings: Settings) -> None:
    """A worker that stopped reporting loses the job after the lease; the new worker
    finishes it, and the dead worker's late result is refused."""
    job = _queued(client)
    db = Database(settings.sqlalchemy_url)
    assert claim(db, "dead", 60) == job
    with db.session() as s:  # the dead worker's last heartbeat was long ago
        s.execute(update(JobRow).where(JobRow.id == job)
                  .values(heartbeat_at=now() - timedelta(seconds=120)))
    work_loop(settings, "alive", once=True)
    got = client.get(f"/api/v1/jobs/{job}").json()
    assert got["status"] == "succeeded" and got["attempts"] == 2
    assert finish(db, job, "dead", "failed", error="late") is False
    assert heartbeat(db, job, "dead") == (False, False)
    assert client.get(f"/api/v1/jobs/{job}").json()["status"] == "succeeded"


def test_cancel_of_a_running_job_is_seen_at_its_next_report(client: TestClient,
                                                            settings: Settings) -> None:
    """A running job asked to cancel reads the request on its next heartbeat."""
    job = _queued(client)
    db = Database(settings.sqlalchemy_url)
    claim(db, "w", 60)
    assert client.post(f"/api/v1/jobs/{job}/cancel").json()["status"] == "running"
    assert heartbeat(db, job, "w") == (True, True)


def test_restart_keeps_queued_jobs(settings: Settings) -> None:
    """Jobs queued before a restart are still queued after it and then run."""
    from app.main import create_app
    with TestClient(create_app(settings)) as c:
        job = _queued(c)
    with TestClient(create_app(settings)) as c:
        assert c.get(f"/api/v1/jobs/{job}").json()["status"] == "queued"
        work_loop(settings, "w", once=True)
        assert c.get(f"/api/v1/jobs/{job}").json()["status"] == "succeeded"
