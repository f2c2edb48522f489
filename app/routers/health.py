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
"""Threads for readiness probes (``app.state.probes``), apart from the routes': a probe
stuck on a database that does not answer holds one until its connect timeout."""


@router.get("/healthz", operation_id="healthz")
async def healthz() -> dict[str, str]:
    """The process is alive."""
    return {"status": "ok"}


async def _passes(check: Callable[[], object], timeout: float,
                  limiter: anyio.CapacityLimiter) -> bool:
    """Whether ``check()`` returns a true value (None counts) within ``timeout`` s, run in
    a probe thread; one that raises or takes longer fails."""
    with anyio.move_on_after(timeout):
        try:
            answer = await anyio.to_thread.run_sync(check, limiter=limiter,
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
    limiter: anyio.CapacityLimiter = request.app.state.probes
    url, timeout = request.app.state.db.url, settings.ready_timeout
    checks = {"database": await _passes(lambda: ping(url, timeout), timeout, limiter),
              "runner": await _passes(runner.healthy, timeout, limiter)}
    ok = all(checks.values())
    return JSONResponse({"status": "ready" if ok else "not ready", **checks,
                         "requests": {"slots": admission.slots, "in_use": admission.in_use,
                                      "waiting": admission.waiting,
                                      "refused": admission.refused}},
                        status_code=200 if ok else 503)
