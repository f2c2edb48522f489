"""Liveness and readiness.

``/healthz`` is answered in the event loop: no thread, no database, no dependency, so it
answers however busy the route threads and the connection pool are. ``/readyz`` opens a
connection of its own (:func:`app.db.ping`) in a thread of its own, bounded by
``PROBEPATH_READY_TIMEOUT``, and says how many of the database slots are in use.
"""

from __future__ import annotations

from collections.abc import Callable

import anyio
from fastapi import APIRouter, Request
from fastapi.responses import JSONResponse

from app.admission import Admission
from app.db import ping
from app.jobs.runner import Runner
from app.settings import Settings

router = APIRouter(tags=["health"])
PROBE_THREADS = 2
"""Threads for readiness checks (:class:`Probes`), apart from the routes'."""


@router.get("/healthz", operation_id="healthz")
async def healthz() -> dict[str, str]:
    """The process is alive."""
    return {"status": "ok"}


class Probes:
    """The readiness checks' threads (apart from the routes'): a check whose thread from an
    earlier probe still runs (a database that accepted the connection and then stopped
    answering) fails at once rather than starting another thread."""

    def __init__(self) -> None:
        self.limiter = anyio.CapacityLimiter(PROBE_THREADS)
        self.running: set[str] = set()

    async def passes(self, name: str, check: Callable[[], object], timeout: float) -> bool:
        """Whether ``check()`` returns a true value (None counts) within ``timeout`` s; one
        that raises, takes longer or is still running from an earlier probe fails."""
        if name in self.running:
            return False

        def run() -> object:
            try:
                return check()
            finally:
                self.running.discard(name)

        self.running.add(name)
        with anyio.move_on_after(timeout):
            try:
                answer = await anyio.to_thread.run_sync(run, limiter=self.limiter,
                                                        abandon_on_cancel=True)
            except Exception:
                return False
            return answer is None or bool(answer)
        return False


@router.get("/readyz", operation_id="readyz", responses={503: {"description": "not ready"}})
async def readyz(request: Request) -> JSONResponse:
    """The database answers within ``PROBEPATH_READY_TIMEOUT`` and the job runner is up;
    503 otherwise. ``requests`` counts the database slots in use and the requests waiting
    for one."""
    settings: Settings = request.app.state.settings
    runner: Runner = request.app.state.runner
    admission: Admission = request.app.state.admission
    probes: Probes = request.app.state.probes
    url, timeout = request.app.state.db.url, settings.ready_timeout
    checks: dict[str, bool] = {}

    async def check(name: str, call: Callable[[], object]) -> None:
        checks[name] = await probes.passes(name, call, timeout)

    async with anyio.create_task_group() as both:  # at the same time: one timeout in all
        both.start_soon(check, "database", lambda: ping(url, timeout))
        both.start_soon(check, "runner", runner.healthy)
    checks = {"database": checks["database"], "runner": checks["runner"]}
    ok = all(checks.values())
    return JSONResponse({"status": "ready" if ok else "not ready", **checks,
                         "requests": {"slots": admission.slots, "in_use": admission.in_use,
                                      "waiting": admission.waiting,
                                      "refused": admission.refused}},
                        status_code=200 if ok else 503)
