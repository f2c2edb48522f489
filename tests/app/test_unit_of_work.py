"""The request's unit of work: one commit, after the route, then the after-commit hooks."""

from __future__ import annotations

import logging

import pytest
from fastapi.testclient import TestClient
from sqlalchemy import create_engine, text

from app.models import JobRow
from app.unit_of_work import UnitOfWork
from tests.app.conftest import add_mps, upload_body

JOB = {"config": {"home": [100.0, 0.0, 300.0]}, "solver": {"time_limit": 1}}


class _Session:
    def __init__(self, fail: bool = False) -> None:
        self.calls: list[str] = []
        self.fail = fail

    def commit(self) -> None:
        if self.fail:
            raise RuntimeError("the database refused")
        self.calls.append("commit")

    def rollback(self) -> None:
        self.calls.append("rollback")

    def close(self) -> None:
        self.calls.append("close")


def test_hooks_run_after_the_commit_in_order_and_a_failing_one_does_not_stop_the_rest(
        caplog: pytest.LogCaptureFixture) -> None:
    session = _Session()
    uow = UnitOfWork(session)  # type: ignore[arg-type]
    uow.after_commit(lambda: session.calls.append("first"))
    uow.after_commit(lambda: 1 / 0)  # type: ignore[func-returns-value]
    uow.after_commit(lambda: session.calls.append("third"))
    assert session.calls == []  # nothing runs before the commit
    with caplog.at_level(logging.ERROR, "probepath.service"):
        uow.commit()
    assert session.calls == ["commit", "first", "third"]
    assert "after-commit hook failed" in caplog.text


def test_run_does_the_work_then_commits_its_hooks_and_closes_once() -> None:
    """``run`` is the work, the commit, the hooks and the close in that order; ending the
    unit of work again (the dependency's exit) does nothing more."""
    session = _Session()
    uow = UnitOfWork(session)  # type: ignore[arg-type]
    uow.after_commit(lambda: session.calls.append("hook"))

    def work(s: _Session) -> int:
        s.calls.append("work")
        return 42

    assert uow.run(work) == 42  # type: ignore[arg-type]
    uow.end(commit=True)
    assert session.calls == ["work", "commit", "hook", "close"]


def test_run_rolls_back_and_closes_when_the_work_raises_and_runs_no_hook() -> None:
    session = _Session()
    uow = UnitOfWork(session)  # type: ignore[arg-type]
    uow.after_commit(lambda: session.calls.append("hook"))
    with pytest.raises(ZeroDivisionError):
        uow.run(lambda s: 1 / 0)
    assert session.calls == ["rollback", "close"] and uow.closed


def test_a_failed_commit_at_the_end_still_closes_the_session() -> None:
    session = _Session(fail=True)
    uow = UnitOfWork(session)  # type: ignore[arg-type]
    with pytest.raises(RuntimeError):
        uow.end(commit=True)
    assert session.calls == ["close"]


def test_a_failed_commit_or_a_rollback_runs_no_hook() -> None:
    failing = _Session(fail=True)
    uow = UnitOfWork(failing)  # type: ignore[arg-type]
    uow.after_commit(lambda: failing.calls.append("hook"))
    with pytest.raises(RuntimeError):
        uow.commit()
    assert failing.calls == []
    session = _Session()
    uow = UnitOfWork(session)  # type: ignore[arg-type]
    uow.after_commit(lambda: session.calls.append("hook"))
    uow.rollback()
    uow.commit()
    assert session.calls == ["rollback", "commit"]


def test_a_job_reaches_the_runner_only_once_its_row_is_committed(
        client: TestClient, settings) -> None:
    """The runner's submit looks for the job on a connection of its own: the row is there
    (committed before the hand-off); a job the request fails to create reaches no runner."""
    body = upload_body(client)
    mps = add_mps(client, body)
    seen: list[tuple[str, int]] = []
    engine = create_engine(settings.sqlalchemy_url)

    def submit(job_id: str) -> None:
        with engine.connect() as c:
            found = c.execute(text(f"SELECT count(*) FROM {JobRow.__tablename__} "
                                   "WHERE id = :id"), {"id": job_id}).scalar_one()
        seen.append((job_id, int(found)))

    client.app.state.runner.submit = submit  # type: ignore[attr-defined]
    r = client.post("/api/v1/jobs", json={**JOB, "body_id": body, "mp_set_id": mps})
    assert r.status_code == 202, r.text
    assert seen == [(r.json()["id"], 1)]
    bad = client.post("/api/v1/jobs", json={**JOB, "body_id": body, "mp_set_id": "missing"})
    assert bad.status_code == 404 and len(seen) == 1
    engine.dispose()
