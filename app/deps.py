"""Typed dependencies for the routes."""

from __future__ import annotations

import hashlib
import hmac
from collections.abc import Iterator
from typing import Annotated

from fastapi import Depends, Header, Request
from sqlalchemy.orm import Session

from app.artifacts import Artifacts
from app.db import Database
from app.jobs.runner import Runner
from app.models import DEFAULT_TENANT
from app.parsing import MeshParser
from app.problems import Unauthorized
from app.settings import Settings
from app.storage import MeshStore
from app.unit_of_work import UnitOfWork


def _db(request: Request) -> Database:
    db: Database = request.app.state.db
    return db


def get_unit_of_work(request: Request) -> Iterator[UnitOfWork]:
    """The request's unit of work: committed when the route succeeds (before the response
    is sent: the dependency's scope is the route function), rolled back otherwise."""
    with _db(request).sessions() as s:
        uow = UnitOfWork(s)
        try:
            yield uow
        except BaseException:
            uow.rollback()
            raise
        uow.commit()


UnitOfWorkDep = Annotated[UnitOfWork, Depends(get_unit_of_work, scope="function")]


def get_session(uow: UnitOfWorkDep) -> Session:
    """The request's session (its unit of work's)."""
    return uow.session


def _settings(request: Request) -> Settings:
    settings: Settings = request.app.state.settings
    return settings


def _store(request: Request) -> MeshStore:
    store: MeshStore = request.app.state.store
    return store


def _artifacts(request: Request) -> Artifacts:
    artifacts: Artifacts = request.app.state.artifacts
    return artifacts


def _parser(request: Request) -> MeshParser:
    parser: MeshParser = request.app.state.parser
    return parser


def _runner(request: Request) -> Runner:
    runner: Runner = request.app.state.runner
    return runner


def get_tenant(request: Request,
               x_api_key: Annotated[str | None, Header(description="API key")] = None) -> str:
    """The caller's tenant: from the API key when keys are configured, else the default."""
    keys = _settings(request).key_tenants
    if not keys:
        return DEFAULT_TENANT
    if not x_api_key:
        raise Unauthorized("send the API key in the X-API-Key header", "X-API-Key")
    digest = hashlib.sha256(x_api_key.encode()).hexdigest()
    for known, tenant in keys.items():
        if hmac.compare_digest(known, digest):
            return tenant
    raise Unauthorized("the API key is not valid", "X-API-Key")


SessionDep = Annotated[Session, Depends(get_session)]
TenantDep = Annotated[str, Depends(get_tenant)]
SettingsDep = Annotated[Settings, Depends(_settings)]
StoreDep = Annotated[MeshStore, Depends(_store)]
ArtifactsDep = Annotated[Artifacts, Depends(_artifacts)]
ParserDep = Annotated[MeshParser, Depends(_parser)]
RunnerDep = Annotated[Runner, Depends(_runner)]
DatabaseDep = Annotated[Database, Depends(_db)]
