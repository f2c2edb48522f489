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

from sqlalchemy.orm import Session

log = logging.getLogger("probepath.service")


class UnitOfWork:
    """A session and what to do once its transaction has committed.

    Parameters
    ----------
    session : Session
    """

    def __init__(self, session: Session) -> None:
        self.session = session
        self._after: list[Callable[[], None]] = []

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
