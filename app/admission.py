"""How many requests use the database at once, and a fast 503 for the rest.

A sync route runs in a worker thread, and FastAPI validates its response in another thread
hop after it returns, while the request's session still holds its connection (the unit of
work commits only after that). With more requests waiting on the pool than there are
threads, every thread waited for a connection and every connection's request waited for a
thread: the service stood still until the pool's timeout (30 s on SQLite, 10 s on
PostgreSQL), then answered 500. So a request takes a database slot here, in the event loop
and before any thread, and there are exactly as many slots as pooled connections
(``PROBEPATH_DB_POOL_SIZE``) and fewer than threads (``PROBEPATH_ROUTE_THREADS``): an admitted
request always finds a connection and a thread, and a request that is not admitted within
``PROBEPATH_QUEUE_SECONDS`` is answered 503 with ``Retry-After`` without touching either.
"""

from __future__ import annotations

from collections.abc import AsyncIterator
from contextlib import asynccontextmanager

import anyio

from app.problems import Overloaded


class Slot:
    """One admitted request's hold on a slot; :meth:`release` gives it back once (in the
    event loop: the semaphore is the loop's)."""

    def __init__(self, free: anyio.Semaphore) -> None:
        self._free = free
        self.held = True

    def release(self) -> None:
        """Give the slot back; again, nothing."""
        if self.held:
            self.held = False
            self._free.release()


class Admission:
    """``slots`` requests at a time; a request waits at most ``wait`` s for one.

    Parameters
    ----------
    slots : int
        Requests that may hold a database session at once (the pool's size).
    wait : float
        Seconds a request waits for a slot before :class:`Overloaded`.
    retry_after : int
        The ``Retry-After`` seconds the refusal advises.
    """

    def __init__(self, slots: int, wait: float, retry_after: int) -> None:
        self.slots = slots
        self.wait = wait
        self.retry_after = retry_after
        self._free = anyio.Semaphore(slots)
        self.waiting = 0
        self.refused = 0

    @property
    def in_use(self) -> int:
        """Slots held now."""
        return self.slots - self._free.value

    @asynccontextmanager
    async def slot(self) -> AsyncIterator[Slot]:
        """Hold one slot for the block (or until its :meth:`Slot.release`);
        :class:`Overloaded` after ``wait`` s without one."""
        self.waiting += 1
        try:
            with anyio.move_on_after(self.wait) as waited:
                await self._free.acquire()
        finally:
            self.waiting -= 1
        if waited.cancelled_caught:  # the acquire was cancelled: it took no slot
            self.refused += 1
            raise Overloaded(f"all {self.slots} database connections stayed busy for "
                             f"{self.wait:g} s; try again in {self.retry_after} s",
                             retry_after=self.retry_after)
        slot = Slot(self._free)
        try:
            yield slot
        finally:
            slot.release()
