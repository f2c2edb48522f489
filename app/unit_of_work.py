"""The request's unit of work: one transaction, committed once, then its after-commit hooks.

Routes change rows through the request's session and never commit: the dependency
(:func:`app.deps.get_unit_of_work`, scope ``function``) commits after the route returns and
before the response is sent, so what a 201 or 202 names is visible to every reader by
then, and a failed commit answers with its error having stored nothing. What must follow
only a commit (handing a job to the runner, forgetting a deleted job's artifacts) is
registered with :meth:`UnitOfWork.after_commit`; a route that fails runs none of it.
"""

from __future__ import annotations

import logging
from collections.abc import Callable
from typing import TypeVar

from sqlalchemy.orm import Session

log = logging.getLogger("probepath.service")
T = TypeVar("T")


class UnitOfWork:
    """A session and what to do once its transaction has committed.

    Parameters
    ----------
    session : Session
    release : callable, optional
        Gives back the request's database slot (:mod:`app.admission`), called from the
        event loop once the unit of work has ended (:func:`app.deps.run_unit`).
    """

    def __init__(self, session: Session, release: Callable[[], None] | None = None) -> None:
        self.session = session
        self.release = release or (lambda: None)
        self._after: list[Callable[[], None]] = []
        self.closed = False

    def after_commit(self, hook: Callable[[], None]) -> None:
        """Run ``hook`` once the transaction has committed (never when it does not)."""
        self._after.append(hook)

    def commit(self) -> None:
        """Commit, then run the hooks in the order given. A hook that fails is logged and
        the others still run: the data is stored, and each hook's work is one the service
        also does later by itself (the runner's reaper sends a queued job again; a stale
        artifact is made again from the stored result)."""
        self.session.commit()
        hooks, self._after = self._after, []
        for hook in hooks:
            try:
                hook()
            except Exception:
                log.exception("an after-commit hook failed")

    def rollback(self) -> None:
        """Roll back and drop the hooks."""
        self._after.clear()
        self.session.rollback()

    def end(self, commit: bool) -> None:
        """Commit (else roll back), then close: the connection goes back to the pool
        whatever the commit did. Ending twice does nothing."""
        if self.closed:
            return
        self.closed = True
        try:
            if commit:
                self.commit()
            else:
                self.rollback()
        finally:
            self.session.close()

    def run(self, work: Callable[[Session], T]) -> T:
        """``work(session)``, then the commit and the close, in the caller's thread: a
        route that polls does its reads and ends its unit of work in one thread hop
        (the dependency then has nothing left to do). Rolled back when ``work`` raises."""
        try:
            result = work(self.session)
        except BaseException:
            self.end(commit=False)
            raise
        self.end(commit=True)
        return result
