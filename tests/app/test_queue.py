"""The jobs table as a queue: leases, take-over and finishing exactly once."""

from __future__ import annotations

from datetime import timedelta

from fastapi.testclient import TestClient
from sqlalchemy import update

from app.db import Database
from app.jobs.execution import work_loop
from app.jobs.queue import claim, finish, give_back, heartbeat
from app.models import JobRow, now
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


def test_a_job_whose_workers_died_on_every_attempt_fails_instead_of_being_claimed(
        client: TestClient, settings: Settings) -> None:
    """After max_attempts claims whose leases ran out, the job fails saying so."""
    job = _queued(client)
    db = Database(settings.sqlalchemy_url)
    for k in range(3):
        assert claim(db, f"w{k}", 60, max_attempts=3) == job
        with db.session() as s:
            s.execute(update(JobRow).where(JobRow.id == job)
                      .values(heartbeat_at=now() - timedelta(seconds=120)))
    assert claim(db, "w3", 60, max_attempts=3) is None
    got = client.get(f"/api/v1/jobs/{job}").json()
    assert got["status"] == "failed" and "on each of 3 attempts" in got["error"]


def test_a_job_given_back_is_queued_until_its_last_attempt(client: TestClient,
                                                          settings: Settings) -> None:
    """give_back queues the job again (with the reason) and fails it on the last attempt;
    a worker that no longer holds it changes nothing."""
    job = _queued(client)
    db = Database(settings.sqlalchemy_url)
    assert claim(db, "w1", 60) == job
    assert give_back(db, job, "other", "stalled", max_attempts=2) == ""
    assert give_back(db, job, "w1", "stalled", max_attempts=2) == "queued"
    assert "attempt 1: stalled" in client.get(f"/api/v1/jobs/{job}").json()["error"]
    assert claim(db, "w2", 60) == job
    assert give_back(db, job, "w2", "stalled", max_attempts=2) == "failed"
    got = client.get(f"/api/v1/jobs/{job}").json()
    assert got["status"] == "failed" and got["error"] == "stalled (attempt 2 of 2)"


def test_a_cells_two_arms_reporting_in_turn_are_recorded_each_and_not_on_every_turn(
        client: TestClient, settings: Settings, monkeypatch) -> None:
    import app.jobs.lease as lease_module
    from app.jobs.lease import Lease
    db = Database(settings.sqlalchemy_url)
    job = _queued(client)
    assert claim(db, "w1", 60.0) == job
    writes: list[str | None] = []
    real = lease_module.heartbeat

    def counted(*args, **kwargs):  # type: ignore[no-untyped-def]
        writes.append(args[3] if len(args) > 3 else kwargs.get("stage"))
        return real(*args, **kwargs)

    monkeypatch.setattr(lease_module, "heartbeat", counted)
    with Lease(db, settings, job, "w1", 1, cell=True) as lease:
        for k in range(200):  # both arms report in turn, within a fraction of a second
            lease.report("left matrix" if k % 2 else "right legs", k / 200)
        lease.report("left done", 1.0)
    assert writes.count("left matrix") == 1 and writes.count("right legs") == 1
    assert len([w for w in writes if w is not None]) <= 4
    got = client.get(f"/api/v1/jobs/{job}").json()
    assert got["arms"] == {"left": {"stage": "done", "progress": 1.0},
                           "right": {"stage": "legs", "progress": 198 / 200}}
