"""The ASGI application: ``uvicorn app.main:app``."""

from __future__ import annotations

import io
import logging
from collections.abc import AsyncIterator
from contextlib import asynccontextmanager
from pathlib import Path

import anyio
from fastapi import APIRouter, FastAPI
from fastapi.routing import APIRoute
from fastapi.staticfiles import StaticFiles

from app import problems, repository
from app.admission import Admission
from app.artifacts import Artifacts
from app.db import Database, upgrade
from app.jobs.runner import make_runner
from app.limits import BodyLimit
from app.parsing import shared_parser
from app.request_ids import RequestIds
from app.routers import bodies, health, jobs
from app.service import create_body, create_mp_set
from app.settings import Settings, get_settings
from app.storage import MeshStore

log = logging.getLogger("probepath")
EXAMPLE_NAME = "example"


def log_to_stderr() -> None:
    """Give the service's log (``probepath.*``: every 5xx with its request id) a time-stamped
    stderr handler unless it has one; records still reach the root logger's handlers."""
    if not log.handlers:
        handler = logging.StreamHandler()
        handler.setFormatter(logging.Formatter("%(asctime)s %(levelname)s %(name)s: "
                                               "%(message)s"))
        log.addHandler(handler)
        log.setLevel(logging.INFO)


def _operation_id(route: APIRoute) -> str:
    return route.name


def seed_example(db: Database, store: MeshStore, settings: Settings) -> None:
    """Store the built-in example body and its 543 MPs, once."""
    with db.session() as s:
        if repository.body_named(s, EXAMPLE_NAME):
            return
        import trimesh

        from planner.example import example
        body, mps = example()
        buf = io.BytesIO()
        trimesh.Trimesh(body.vertices, body.faces, process=False).export(buf, file_type="stl")
        row = create_body(s, store, settings, EXAMPLE_NAME, "example_body.stl", buf.getvalue(),
                          "mm", None)
        create_mp_set(s, settings, row.id, EXAMPLE_NAME, [p.model_dump() for p in mps])
        log.info("seeded the example body %s", row.id)


def create_app(settings: Settings | None = None) -> FastAPI:
    """The service, for the given settings (default: from the environment)."""
    settings = settings or get_settings()

    @asynccontextmanager
    async def lifespan(app: FastAPI) -> AsyncIterator[None]:
        settings.data_dir.mkdir(parents=True, exist_ok=True)
        upgrade(settings.sqlalchemy_url)
        # the sync routes' threads outnumber the connections (Settings checks it), and as
        # many requests are admitted as there are connections (app.admission)
        anyio.to_thread.current_default_thread_limiter().total_tokens = settings.route_threads
        app.state.admission = Admission(settings.db_pool_size, settings.queue_seconds,
                                        settings.retry_after_seconds)
        app.state.probes = health.Probes()
        app.state.settings = settings
        app.state.db = Database(settings.sqlalchemy_url, settings.db_pool_size,
                                settings.queue_seconds)
        app.state.store = MeshStore(settings.data_dir)
        app.state.artifacts = Artifacts(settings.data_dir)
        app.state.parser = shared_parser()
        if settings.seed_example:
            seed_example(app.state.db, app.state.store, settings)
        app.state.runner = make_runner(settings)
        app.state.runner.start()
        with app.state.db.session() as s:  # a restart loses no queued job
            for job_id in repository.queued_job_ids(s):
                app.state.runner.submit(job_id)
        yield
        app.state.runner.stop()
        app.state.db.engine.dispose()

    app = FastAPI(title="probepath", version="0.1.0", lifespan=lifespan,
                  description="Collision-free, time-optimal CMM probe paths for car bodies.",
                  generate_unique_id_function=_operation_id)
    problems.install(app, settings.retry_after_seconds)
    app.add_middleware(BodyLimit, limit=settings.max_upload_bytes,
                       json_limit=settings.max_json_bytes)
    app.add_middleware(RequestIds)  # the outermost of ours: a 413 carries the id too
    log_to_stderr()
    api = APIRouter(prefix="/api/v1", responses=problems.responses(
        problems.ProblemError, problems.Invalid, problems.Unauthorized, problems.Unavailable))
    api.include_router(jobs.router)  # first: its status route is the one clients poll
    api.include_router(bodies.router)
    app.include_router(api)
    app.include_router(health.router)
    static = Path(__file__).resolve().parent / "static"
    static.mkdir(exist_ok=True)
    app.mount("/static", StaticFiles(directory=static), name="static")
    return app


app = create_app()
