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


def _db(request: Request) -> Database:
    db: Database = request.app.state.db
    return db


def get_session(request: Request) -> Iterator[Session]:
    """The request's session: committed when the route succeeds, rolled back otherwise."""
    with _db(request).session() as s:
        yield s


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
