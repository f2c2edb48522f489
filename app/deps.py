"""Typed dependencies for the routes."""

from __future__ import annotations

from collections.abc import Iterator
from typing import Annotated

from fastapi import Depends, Request
from sqlalchemy.orm import Session

from app.db import Database
from app.runner import Runner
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


def _runner(request: Request) -> Runner:
    runner: Runner = request.app.state.runner
    return runner


SessionDep = Annotated[Session, Depends(get_session)]
SettingsDep = Annotated[Settings, Depends(_settings)]
StoreDep = Annotated[MeshStore, Depends(_store)]
RunnerDep = Annotated[Runner, Depends(_runner)]
DatabaseDep = Annotated[Database, Depends(_db)]
