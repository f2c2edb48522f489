"""A claimer process for the concurrency tests: it imports only the queue, so that four of
them start in about a second each (the test module imports the whole service)."""

from __future__ import annotations

import time
from typing import Any

from app.db import Database
from app.jobs.queue import claim


def claim_all(db_url: str, worker: str, gate: Any, out: Any) -> None:
    """Claim until nothing is left, starting when every claimer is ready (a barrier, not a
    clock: spawning under load can take longer than any fixed delay), then put
    ``(worker, claimed ids)`` on ``out``."""
    db = Database(db_url)
    gate.wait(timeout=120)
    got = []
    while (job := claim(db, worker, 600)) is not None:
        got.append(job)
        time.sleep(0.05)  # as if starting the job: the others claim meanwhile
    out.put((worker, got))
