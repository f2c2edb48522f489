"""The jobs table as a queue: claiming with a lease, heartbeats, and finishing exactly once.

A worker claims a job with a conditional update, so two workers never both win it. A
running job whose worker stops sending heartbeats for longer than the lease is claimed
again; the first worker's late writes are then refused, because every write names the
worker that holds the job.
"""

from __future__ import annotations

from datetime import UTC, datetime, timedelta

from sqlalchemy import and_, or_, select, update
from sqlalchemy.orm import Session

from app.db import Database
from app.models import JobRow, now


def _claimable(lease_seconds: float, job_id: str | None = None):  # type: ignore[no-untyped-def]
    cutoff = datetime.now(UTC) - timedelta(seconds=lease_seconds)
    cond = or_(JobRow.status == "queued",
               and_(JobRow.status == "running", JobRow.heartbeat_at < cutoff))
    return and_(cond, JobRow.id == job_id) if job_id else cond


def claim(db: Database, worker: str, lease_seconds: float, job_id: str | None = None,
          max_attempts: int | None = None) -> str | None:
    """Take the oldest claimable job (or the given one); its id, or None.

    With ``max_attempts``, a running job whose lease ran out after that many attempts is
    failed (its workers keep dying) rather than claimed again.
    """
    if max_attempts is not None:
        cutoff = datetime.now(UTC) - timedelta(seconds=lease_seconds)
        with db.session() as s:
            s.execute(update(JobRow).where(JobRow.status == "running",
                                           JobRow.heartbeat_at < cutoff,
                                           JobRow.attempts >= max_attempts)
                      .values(status="failed", stage="failed", finished_at=now(),
                              error=f"its worker stopped reporting on each of "
                                    f"{max_attempts} attempts"))
    while True:  # a lost race (another worker took the row between select and update)
        with db.session() as s:  # tries the next claimable job, not a poll interval later
            query = select(JobRow.id).where(_claimable(lease_seconds, job_id))
            query = query.order_by(JobRow.created_at).limit(1)
            if db.engine.dialect.name == "postgresql":
                query = query.with_for_update(skip_locked=True)
            found = s.scalar(query)
            if found is None:
                return None
            t = now()
            res = s.execute(update(JobRow).where(JobRow.id == found, _claimable(lease_seconds))
                            .values(status="running", worker=worker, heartbeat_at=t,
                                    attempts=JobRow.attempts + 1, stage="starting",
                                    started_at=t))
            if res.rowcount == 1:  # type: ignore[attr-defined]
                return found
            if job_id is not None:
                return None


def heartbeat(db: Database, job_id: str, worker: str, stage: str | None = None,
              progress: float | None = None,
              arms: dict[str, dict[str, object]] | None = None) -> tuple[bool, bool]:
    """Record that the worker is alive (and its progress, and a cell's arms').

    Returns
    -------
    still_ours : bool
        False when the job was taken over or ended.
    cancel : bool
        True when a cancel was asked for.
    """
    values: dict[str, object] = {"heartbeat_at": now()}
    if stage is not None:
        values["stage"] = stage
    if progress is not None:
        values["progress"] = float(progress)
    if arms is not None:
        values["arms"] = arms
    with db.session() as s:
        res = s.execute(update(JobRow).where(JobRow.id == job_id, JobRow.worker == worker,
                                             JobRow.status == "running").values(**values))
        if res.rowcount != 1:  # type: ignore[attr-defined]
            return False, False
        cancel = s.scalar(select(JobRow.cancel_requested).where(JobRow.id == job_id))
        return True, bool(cancel)


def finish(db: Database, job_id: str, worker: str, status: str, result: str | None = None,
           error: str | None = None) -> bool:
    """End the job once; False when this worker no longer holds it."""
    with db.session() as s:
        res = s.execute(update(JobRow).where(JobRow.id == job_id, JobRow.worker == worker,
                                             JobRow.status == "running")
                        .values(status=status, result=result, error=error, finished_at=now(),
                                progress=1.0 if status == "succeeded" else JobRow.progress,
                                stage=status))
        done: bool = res.rowcount == 1  # type: ignore[attr-defined]
        return done


def give_back(db: Database, job_id: str, worker: str, reason: str, max_attempts: int) -> str:
    """The job's worker cannot go on (it stalled, or its process died): queue the job for
    another attempt, or fail it with ``reason`` after ``max_attempts``. Returns the new
    status ("queued", "failed"), or "" when ``worker`` no longer held the job."""
    with db.session() as s:
        attempts = s.scalar(select(JobRow.attempts).where(
            JobRow.id == job_id, JobRow.worker == worker, JobRow.status == "running"))
        if attempts is None:
            return ""
        if attempts < max_attempts:
            values: dict[str, object] = {"status": "queued", "stage": "queued", "worker": None,
                                         "error": f"attempt {attempts}: {reason}; tried again"}
        else:
            values = {"status": "failed", "stage": "failed", "finished_at": now(),
                      "error": f"{reason} (attempt {attempts} of {max_attempts})"}
        res = s.execute(update(JobRow).where(JobRow.id == job_id, JobRow.worker == worker,
                                             JobRow.status == "running").values(**values))
        return str(values["status"]) if res.rowcount == 1 else ""  # type: ignore[attr-defined]


def held_by(db: Database, worker: str) -> list[str]:
    """The running jobs ``worker`` holds."""
    with db.session() as s:
        return list(s.scalars(select(JobRow.id).where(JobRow.worker == worker,
                                                      JobRow.status == "running")))


def to_send_again(db: Database, lease_seconds: float) -> list[str]:
    """Jobs a Celery runner sends again: running ones whose worker went silent past the
    lease, and queued ones that waited a lease unclaimed (a lost message)."""
    cutoff = datetime.now(UTC) - timedelta(seconds=lease_seconds)
    with db.session() as s:
        return list(s.scalars(select(JobRow.id).where(or_(
            and_(JobRow.status == "running", JobRow.heartbeat_at < cutoff),
            and_(JobRow.status == "queued", JobRow.created_at < cutoff)))))


def request_cancel(db: Database, job_id: str) -> str:
    """Ask a job to stop: a queued job is cancelled at once, a running one at its next
    report. Returns the status after the request."""
    with db.session() as s:
        return cancel(s, job_id)


def cancel(session: Session, job_id: str) -> str:
    """:func:`request_cancel` in the caller's transaction (committed with it)."""
    session.execute(update(JobRow).where(JobRow.id == job_id, JobRow.status == "queued")
                    .values(status="cancelled", stage="cancelled", finished_at=now()))
    session.execute(update(JobRow).where(JobRow.id == job_id, JobRow.status == "running")
                    .values(cancel_requested=1))
    status: str = session.scalar(select(JobRow.status).where(JobRow.id == job_id)) or "missing"
    return status
