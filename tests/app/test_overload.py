"""Overload: more readers than connections, every connection held, and what a 5xx leaves in
the log. Each answer is 200 or a quick 503 with Retry-After, never a 500 or a long wait."""

from __future__ import annotations

import json
import logging
import socket
import threading
import time
from collections.abc import Iterator
from concurrent.futures import ThreadPoolExecutor
from contextlib import contextmanager

import httpx
import pytest
from fastapi.testclient import TestClient
from pydantic import ValidationError

from app.main import create_app
from app.settings import Settings
from tests.app.conftest import MPS, add_mps, upload_body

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
        job = _job(client)
        body = client.get(f"/api/v1/jobs/{job}").json()["body_id"]
        # a sync route (its read, its answer's validation and its commit: three thread
        # hops) and the polled one (one hop)
        for path in (f"/api/v1/bodies/{body}", f"/api/v1/jobs/{job}"):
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


def test_with_every_slot_taken_a_request_is_refused_after_the_wait_without_a_connection(
        tight: Settings, caplog: pytest.LogCaptureFixture) -> None:
    """Both database slots held (two slow requests): the next request waits the queue's
    bound, is answered 503 with Retry-After, never checks out a connection, and leaves one
    WARNING line naming the refusal; once the slots are back it is served."""
    from sqlalchemy import event

    with TestClient(create_app(tight)) as client:
        path = f"/api/v1/jobs/{_job(client)}"
        app = client.app
        free = app.state.admission._free  # type: ignore[attr-defined]  # the slots themselves
        checkouts: list[int] = []
        event.listen(app.state.db.engine, "checkout",  # type: ignore[attr-defined]
                     lambda *_: checkouts.append(1))
        for _ in range(POOL):
            client.portal.call(free.acquire)  # type: ignore[union-attr]
        try:
            t0 = time.monotonic()
            r = client.get(path, headers={"X-Request-ID": "queued-1"})
            waited = time.monotonic() - t0
        finally:
            for _ in range(POOL):
                client.portal.call(free.release)  # type: ignore[union-attr]
        assert r.status_code == 503 and r.headers["retry-after"] == "1"
        assert WAIT * 0.9 <= waited < WAIT + SLACK
        assert checkouts == []
        refusals = [rec for rec in caplog.records if "queued-1" in rec.getMessage()]
        assert [rec.levelno for rec in refusals] == [logging.WARNING]
        assert "Overloaded" in refusals[0].getMessage()
        assert client.get(path).status_code == 200


@contextmanager
def _serving(settings: Settings) -> Iterator[tuple[str, int]]:
    """(host, port) of the app served by uvicorn in a thread of this process: real HTTP,
    so a client can send a body as slowly as it likes (TestClient reads it whole first)."""
    import uvicorn

    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        port = int(s.getsockname()[1])
    server = uvicorn.Server(uvicorn.Config(create_app(settings), host="127.0.0.1", port=port,
                                           log_level="warning"))
    thread = threading.Thread(target=server.run, daemon=True)
    thread.start()
    try:
        deadline = time.monotonic() + 30
        while not server.started and time.monotonic() < deadline:
            time.sleep(0.05)
        assert server.started, "uvicorn did not start"
        yield "127.0.0.1", port
    finally:
        server.should_exit = True
        thread.join(30)


def test_a_slow_upload_of_mps_holds_no_database_slot(tight: Settings) -> None:
    """While a client sends an MP set's JSON body slowly, a pool of one still serves other
    readers at once: the body is read before the request takes its slot (it took the slot
    first, and the reader got 503 after the queue's wait)."""
    one = tight.model_copy(update={"db_pool_size": 1, "route_threads": 2})
    with TestClient(create_app(one)) as client:
        body = upload_body(client)
    with _serving(one) as (host, port):
        payload = json.dumps({"name": "slow", "points": MPS}).encode()
        with socket.create_connection((host, port), timeout=30) as slow:
            slow.sendall(f"POST /api/v1/bodies/{body}/mp-sets HTTP/1.1\r\nHost: {host}\r\n"
                         f"Content-Type: application/json\r\nContent-Length: {len(payload)}"
                         f"\r\n\r\n".encode() + payload[:10])
            time.sleep(0.3)  # the request is in, its body not
            t0 = time.monotonic()
            r = httpx.get(f"http://{host}:{port}/api/v1/bodies/{body}", timeout=30)
            assert r.status_code == 200 and time.monotonic() - t0 < WAIT
            slow.sendall(payload[10:])
            assert slow.recv(64).startswith(b"HTTP/1.1 201")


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
