"""Faults: the database away, a full disk, a job over its time limit."""

from __future__ import annotations

import errno
import time

from fastapi.testclient import TestClient

from app.db import Database
from app.main import create_app
from app.settings import Settings
from tests.app.conftest import plate_stl
from tests.app.test_workers import _submit, _wait


def test_requests_get_503_quickly_while_the_database_is_away(client: TestClient) -> None:
    """With the database unreachable, API requests answer 503 problems within seconds,
    and the service answers again once it is back."""
    app = client.app
    saved = app.state.db  # type: ignore[attr-defined]
    app.state.db = Database("postgresql+psycopg://nobody@127.0.0.1:1/none")  # type: ignore[attr-defined]
    try:
        t0 = time.monotonic()
        r = client.get("/api/v1/bodies")
        assert r.status_code == 503 and r.json()["title"] == "Service unavailable"
        assert time.monotonic() - t0 < 15
    finally:
        app.state.db = saved  # type: ignore[attr-defined]
    assert client.get("/api/v1/bodies").status_code == 200


def test_disk_full_while_storing_a_mesh_leaves_no_file_and_no_row(client: TestClient,
                                                                  monkeypatch) -> None:
    """ENOSPC during the write answers 507; no partial file and no body row remain."""
    import os

    def full(fd: int) -> None:
        raise OSError(errno.ENOSPC, "No space left on device")

    monkeypatch.setattr(os, "fsync", full)
    r = client.post("/api/v1/bodies", files={"file": ("p.stl", plate_stl())})
    assert r.status_code == 507 and "nothing was stored" in r.json()["detail"]
    monkeypatch.undo()
    store = client.app.state.store  # type: ignore[attr-defined]
    left = [p for p in store.root.rglob("*") if p.is_file()] if store.root.exists() else []
    assert left == []
    assert client.get("/api/v1/bodies").json()["total"] == 0


def test_a_job_over_its_wall_clock_limit_fails_with_that_reason(tmp_path) -> None:
    """A job running past job_time_limit is stopped and marked failed, saying why (its
    matrix stage hangs: tests.app.hooks)."""
    s = Settings(data_dir=tmp_path, workers=1, seed_example=False, job_time_limit=3,
                 poll_seconds=0.1, job_lease_seconds=3,
                 progress_hook="tests.app.hooks:hang_in_matrix")
    with TestClient(create_app(s)) as client:
        # budgets of 2 s in all: accepted under the 3 s limit (tests/app/test_api.py)
        job = _submit(client, {"config": {"home": [100.0, 0.0, 300.0],
                                          "orientations": "fixed"},
                               "solver": {"name": "sa", "time_limit": 1, "bound_seconds": 1}})
        got = _wait(client, job, {"succeeded", "failed", "cancelled"}, seconds=40)
        assert got["status"] == "failed" and "wall-clock limit of 3 s" in got["error"]
