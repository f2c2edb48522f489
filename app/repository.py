"""Every query the service makes of its own tables, and the one place the tenant is applied.

The service module holds the rules (what is valid, what is refused); the routers translate
HTTP; this module knows the tables. (The job queue's claims and leases live with the job
machinery, in :mod:`app.jobs.queue`.)
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any, TypeVar

from sqlalchemy import ColumnElement, delete, func, select
from sqlalchemy.dialects.postgresql import insert as pg_insert
from sqlalchemy.dialects.sqlite import insert as sqlite_insert
from sqlalchemy.orm import Session

from app.models import BodyRow, FixtureRow, JobRow, MPSetRow

Owned = TypeVar("Owned", BodyRow, FixtureRow, MPSetRow, JobRow)


def by_id(session: Session, model: type[Owned], row_id: str) -> Owned | None:
    """The row with this id, whatever its tenant (for the workers, which act for all)."""
    return session.get(model, row_id)


def owned(session: Session, model: type[Owned], row_id: str, tenant: str) -> Owned | None:
    """The tenant's row of ``model`` with this id; None also for another tenant's row."""
    row = by_id(session, model, row_id)
    return row if row is not None and row.tenant == tenant else None


def page(session: Session, model: type[Owned], tenant: str,
         where: Sequence[ColumnElement[bool]], limit: int,
         offset: int) -> tuple[Sequence[Owned], int]:
    """One page of the tenant's rows (newest first) and the total that match."""
    cond = [model.tenant == tenant, *where]
    rows = session.scalars(select(model).where(*cond).order_by(model.created_at.desc())
                           .limit(limit).offset(offset)).all()
    total = session.scalar(select(func.count()).select_from(model).where(*cond)) or 0
    return rows, int(total)


def add(session: Session, row: Any) -> None:
    """Add a new row and give it its defaults now (ids, timestamps)."""
    session.add(row)
    session.flush()


def jobs_on_body(session: Session, body_id: str,
                 statuses: Sequence[str] | None = None) -> list[str]:
    """Ids of the jobs on a body (with one of ``statuses``, when given)."""
    query = select(JobRow.id).where(JobRow.body_id == body_id)
    if statuses is not None:
        query = query.where(JobRow.status.in_(statuses))
    return list(session.scalars(query))


def delete_body_with_sets_and_jobs(session: Session, row: BodyRow) -> None:
    """Remove a body row with its MP sets, fixture parts and jobs."""
    session.execute(delete(JobRow).where(JobRow.body_id == row.id))
    session.execute(delete(MPSetRow).where(MPSetRow.body_id == row.id))
    session.execute(delete(FixtureRow).where(FixtureRow.body_id == row.id))
    session.delete(row)


def fixtures_of(session: Session, body_id: str) -> list[FixtureRow]:
    """A body's fixture parts (oldest first)."""
    return list(session.scalars(select(FixtureRow).where(FixtureRow.body_id == body_id)
                                .order_by(FixtureRow.created_at)))


def job_by_key(session: Session, key: str, fresh: bool = False) -> JobRow | None:
    """The job with this (tenant-qualified) idempotency key; ``fresh`` reloads it from the
    database rather than from the session."""
    query = select(JobRow).where(JobRow.idempotency_key == key)
    if fresh:
        query = query.execution_options(populate_existing=True)
    return session.scalar(query)


def insert_job_once(session: Session, values: dict[str, Any]) -> bool:
    """Insert a job unless one with its idempotency key exists (``ON CONFLICT DO NOTHING``:
    under concurrency the database picks the one insert that wins); True when inserted."""
    insert = pg_insert if session.get_bind().dialect.name == "postgresql" else sqlite_insert
    done = session.execute(insert(JobRow).values(**values)
                           .on_conflict_do_nothing(index_elements=["idempotency_key"]))
    return bool(done.rowcount == 1)  # type: ignore[attr-defined]


def body_named(session: Session, name: str) -> str | None:
    """The id of a body with this name (any tenant), if one exists."""
    return session.scalar(select(BodyRow.id).where(BodyRow.name == name))


def queued_job_ids(session: Session) -> list[str]:
    """Every queued job's id (oldest first)."""
    return list(session.scalars(select(JobRow.id).where(JobRow.status == "queued")
                                .order_by(JobRow.created_at)))
