"""Overload: more readers than connections, every connection held, and what a 5xx leaves in
the log. Each answer is 200 or a quick 503 with Retry-After, never a 500 or a long wait."""

from __future__ import annotations

import logging
import threading
import time
from concurrent.futures import ThreadPoolExecutor

import pytest
from fastapi.testclient import TestClient
from pydantic import ValidationError

from app.main import create_app
from app.settings import Settings
from tests.app.conftest import add_mps, upload_body

POOL, THREADS, WAIT = 2, 3, 1.0
SLACK = 2.0  # seconds past the wait that scheduling on two shared cores may add


@pytest.fixture
def tight(settings: Settings) -> Settings:
    """The test database's settings with a pool of two and three route threads."""
    return settings.model_copy(update={"db_pool_size": POOL, "route_threads": THREADS,
                                       "queue_seconds": WAIT})


def _job(client: TestClient) -> str:
    body = upload_body(client)
    r = client.post("/api/v1/jobs", json={"body_id": body, "mp_set_id": add_mps(client, body),
                                          "solver": {"time_limit": 1}})
    assert r.status_code == 202, r.text
    return str(r.json()["id"])


def _read_together(client: TestClient, path: str, n: int) -> list[tuple[int, str | None, float]]:
    """GET ``path`` from n threads released at once: (status, Retry-After, seconds) each."""
    gate = threading.Barrier(n)

    def one(_: int) -> tuple[int, str | None, float]:
        gate.wait()
        t0 = time.monotonic()
        r = client.get(path)
        return r.status_code, r.headers.get("retry-after"), time.monotonic() - t0

    with ThreadPoolExecutor(n) as pool:
        return list(pool.map(one, range(n)))


def test_twenty_concurrent_readers_on_a_pool_of_two_are_served_or_refused_fast(
        tight: Settings) -> None:
    """A pool of two connections and three route threads, twenty readers at once: each is
    served or answered 503 with Retry-After, none waits much past the queue's bound, none
    gets a 500. (Before the admission, the readers waiting for a connection held every
    thread while the two holding one waited for a thread to validate their answer: each
    round stood still for the pool's timeout and ended in 500s.)"""
    with TestClient(create_app(tight)) as client:
        path = f"/api/v1/jobs/{_job(client)}"
        for _ in range(3):
            answers = _read_together(client, path, 20)
            assert {s for s, _, _ in answers} <= {200, 503}, answers
            assert all(retry for s, retry, _ in answers if s == 503), answers
            assert max(t for _, _, t in answers) < WAIT + SLACK, answers
            assert any(s == 200 for s, _, _ in answers), answers


def test_healthz_answers_and_reads_get_a_quick_503_while_every_connection_is_held(
        tight: Settings, caplog: pytest.LogCaptureFixture) -> None:
    """With both pooled connections taken (by a stuck database, here held by the test),
    /healthz still answers at once, and readers get 503 with Retry-After when the pool's
    wait runs out, logged with the pool's TimeoutError; once the connections are back the
    readers are served."""
    with TestClient(create_app(tight)) as client:
        path = f"/api/v1/jobs/{_job(client)}"
        engine = client.app.state.db.engine  # type: ignore[attr-defined]
        held = [engine.connect() for _ in range(POOL)]
        try:
            with ThreadPoolExecutor(8) as pool:
                readers = [pool.submit(client.get, path) for _ in range(8)]
                time.sleep(0.2)  # the readers are waiting: two in the pool, six for a slot
                t0 = time.monotonic()
                assert client.get("/healthz").status_code == 200
                assert time.monotonic() - t0 < 0.5
                answers = [r.result(timeout=WAIT * 3 + SLACK) for r in readers]
        finally:
            for conn in held:
                conn.close()
        assert [r.status_code for r in answers] == [503] * 8
        assert all(r.headers["retry-after"] == "1" for r in answers)
        assert all(r.json()["request_id"] == r.headers["x-request-id"] for r in answers)
        assert any(rec.exc_info and type(rec.exc_info[1]).__name__ == "TimeoutError"
                   for rec in caplog.records), "the pool's timeout was not logged"
        assert client.get(path).status_code == 200


def test_a_5xx_is_logged_with_its_exception_route_and_request_id(
        settings: Settings, caplog: pytest.LogCaptureFixture,
        monkeypatch: pytest.MonkeyPatch) -> None:
    """An unexpected error answers a 500 problem whose request_id is the X-Request-ID the
    caller sent (a new one when it sent none), and the log has one ERROR line with that id,
    the method and route, and the exception with its traceback."""
    import app.routers.jobs as jobs

    def broken(*_: object, **__: object) -> None:
        raise RuntimeError("the disk controller caught fire")

    monkeypatch.setattr(jobs, "get_job", broken)
    with TestClient(create_app(settings), raise_server_exceptions=False) as client:
        r = client.get("/api/v1/jobs/abc", headers={"X-Request-ID": "trace-7f3a"})
        assert r.status_code == 500
        assert r.headers["content-type"].startswith("application/problem+json")
        assert r.json()["request_id"] == "trace-7f3a" == r.headers["x-request-id"]
        assert "trace-7f3a" in r.json()["detail"]
        lines = [rec for rec in caplog.records if rec.levelno >= logging.ERROR
                 and "trace-7f3a" in rec.getMessage()]
        assert len(lines) == 1, [rec.getMessage() for rec in caplog.records]
        assert "GET /api/v1/jobs/{job_id}" in lines[0].getMessage()
        assert lines[0].exc_info is not None
        assert str(lines[0].exc_info[1]) == "the disk controller caught fire"
        unnamed = client.get("/api/v1/jobs/abc", headers={"X-Request-ID": "not sane!"})
        rid = unnamed.json()["request_id"]
        assert rid == unnamed.headers["x-request-id"] and len(rid) == 32 and rid.isalnum()
        assert any(rid in rec.getMessage() for rec in caplog.records)


def test_a_4xx_carries_its_request_id_and_logs_nothing(settings: Settings,
                                                       caplog: pytest.LogCaptureFixture) -> None:
    """A 404 problem names the request's id too (a user can quote it), and is no log line:
    the log is for what the service must answer for."""
    with TestClient(create_app(settings)) as client:
        r = client.get("/api/v1/jobs/nope", headers={"X-Request-ID": "mine-1"})
        assert r.status_code == 404 and r.json()["request_id"] == "mine-1"
        assert not [rec for rec in caplog.records if "mine-1" in rec.getMessage()]


def test_route_threads_must_exceed_the_pool_naming_both_settings() -> None:
    """A thread pool no larger than the connection pool could stall again: refused."""
    with pytest.raises(ValidationError, match="PROBEPATH_ROUTE_THREADS .* must exceed "
                                              "PROBEPATH_DB_POOL_SIZE"):
        Settings(db_pool_size=40, route_threads=40)


def test_each_request_checks_out_at_most_one_connection(settings: Settings) -> None:
    """One session per request: no route, dependency or handler opens a second connection
    beside the request's (which could wait for a connection while holding one)."""
    from sqlalchemy import event

    with TestClient(create_app(settings)) as client:
        job = _job(client)
        engine = client.app.state.db.engine  # type: ignore[attr-defined]
        checkouts: list[int] = []
        event.listen(engine, "checkout", lambda *_: checkouts.append(1))
        body = client.get(f"/api/v1/jobs/{job}").json()["body_id"]
        paths = [f"/api/v1/jobs/{job}", "/api/v1/jobs", "/api/v1/bodies",
                 f"/api/v1/bodies/{body}", f"/api/v1/bodies/{body}/mp-sets",
                 f"/api/v1/jobs/{job}/plan", "/api/v1/jobs/nope"]
        for path in paths:
            before = len(checkouts)
            client.get(path)
            assert len(checkouts) - before <= 1, path
        before = len(checkouts)
        r = client.post(f"/api/v1/jobs/{job}/cancel")
        assert r.status_code == 200 and len(checkouts) - before == 1
