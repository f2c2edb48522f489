"""Typed dependencies for the routes.

Every dependency here is ``async def``: FastAPI runs a sync dependency in the route thread
pool, one thread hop each, and none of these blocks (the unit of work's commit goes to a
thread of its own accord).
"""

from __future__ import annotations

import hashlib
import hmac
from collections.abc import AsyncIterator, Callable
from typing import Annotated, TypeVar

import anyio
from fastapi import Depends, Header, Request
from fastapi.concurrency import run_in_threadpool
from sqlalchemy.orm import Session

from app.admission import Admission
from app.artifacts import Artifacts
from app.db import Database
from app.jobs.runner import Runner
from app.models import DEFAULT_TENANT
from app.parsing import MeshParser
from app.problems import Unauthorized
from app.settings import Settings
from app.storage import MeshStore
from app.unit_of_work import UnitOfWork

T = TypeVar("T")


async def _db(request: Request) -> Database:
    db: Database = request.app.state.db
    return db


async def get_tenant(request: Request,
                     x_api_key: Annotated[str | None, Header(description="API key")] = None) -> str:
    """The caller's tenant: from the API key when keys are configured, else the default."""
    keys = (await _settings(request)).key_tenants
    if not keys:
        return DEFAULT_TENANT
    if not x_api_key:
        raise Unauthorized("send the API key in the X-API-Key header", "X-API-Key")
    digest = hashlib.sha256(x_api_key.encode()).hexdigest()
    for known, tenant in keys.items():
        if hmac.compare_digest(known, digest):
            return tenant
    raise Unauthorized("the API key is not valid", "X-API-Key")


async def get_unit_of_work(request: Request, _: Annotated[str, Depends(get_tenant)]
                           ) -> AsyncIterator[UnitOfWork]:
    """The request's unit of work, its one session: committed when the route succeeds
    (before the response is sent: the dependency's scope is the route function), rolled
    back otherwise, and closed, its connection back in the pool, before the response.

    It first takes one of the service's database slots (:mod:`app.admission`), so it never
    waits in the pool; with none free within ``PROBEPATH_QUEUE_SECONDS`` the request is
    answered 503 with ``Retry-After``. The caller's key is checked before (a 401 takes no
    slot).
    """
    admission: Admission = request.app.state.admission
    db: Database = request.app.state.db
    async with admission.slot() as slot:
        uow = UnitOfWork(db.sessions(), slot.release)
        try:
            yield uow
        except BaseException:
            if not uow.closed:
                with anyio.CancelScope(shield=True):  # a cancelled request still gives back
                    await run_in_threadpool(uow.end, False)
            raise
        if not uow.closed:  # a route that ran its work with UnitOfWork.run has ended it
            with anyio.CancelScope(shield=True):
                await run_in_threadpool(uow.end, True)


async def run_unit(uow: UnitOfWork, work: Callable[[Session], T]) -> T:
    """``work(session)``, the commit and the close in one thread hop (:meth:`UnitOfWork.run`),
    then the request's database slot given back: what the route does afterwards (decoding a
    plan, writing a DMIS program, rendering) holds neither a connection nor a slot."""
    try:
        return await run_in_threadpool(uow.run, work)
    finally:
        if uow.closed:
            uow.release()


UnitOfWorkDep = Annotated[UnitOfWork, Depends(get_unit_of_work, scope="function")]


async def get_session(uow: UnitOfWorkDep) -> Session:
    """The request's session (its unit of work's)."""
    return uow.session


async def _settings(request: Request) -> Settings:
    settings: Settings = request.app.state.settings
    return settings


async def _store(request: Request) -> MeshStore:
    store: MeshStore = request.app.state.store
    return store


async def _artifacts(request: Request) -> Artifacts:
    artifacts: Artifacts = request.app.state.artifacts
    return artifacts


async def _parser(request: Request) -> MeshParser:
    parser: MeshParser = request.app.state.parser
    return parser


async def _runner(request: Request) -> Runner:
    runner: Runner = request.app.state.runner
    return runner


SessionDep = Annotated[Session, Depends(get_session)]
TenantDep = Annotated[str, Depends(get_tenant)]
SettingsDep = Annotated[Settings, Depends(_settings)]
StoreDep = Annotated[MeshStore, Depends(_store)]
ArtifactsDep = Annotated[Artifacts, Depends(_artifacts)]
ParserDep = Annotated[MeshParser, Depends(_parser)]
RunnerDep = Annotated[Runner, Depends(_runner)]
DatabaseDep = Annotated[Database, Depends(_db)]
