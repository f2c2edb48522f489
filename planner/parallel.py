"""Worker processes for the planner's independent pieces of work: matrix chunks, tour legs,
stretches of the verifier's replay.

One place starts them, so how they start is decided here: forked, so the prepared geometry
(node tree, FCL BVH), which cannot be pickled, is inherited rather than rebuilt. The pool is
closed and joined after normal completion and terminated only on an error.
"""

from __future__ import annotations

import multiprocessing as mp
import os
from collections.abc import Callable, Iterator, Mapping, Sequence
from typing import Any, TypeVar

Item = TypeVar("Item")
Result = TypeVar("Result")

_STATE: dict[str, Any] = {}


def worker_count(workers: int | None) -> int:
    """Processes to use: ``workers``, or every core when None."""
    return max(1, workers or os.cpu_count() or 1)


def map_in_workers(func: Callable[[Mapping[str, Any], Item], Result], items: Sequence[Item],
                   state: Mapping[str, Any], workers: int,
                   ordered: bool = True) -> Iterator[Result]:
    """``func(state, item)`` for every item, in ``workers`` processes when more than one.

    Parameters
    ----------
    func : callable
        A module-level function (it is sent to the workers by name).
    items : sequence
        Picklable pieces of work; their results must be picklable too.
    state : mapping
        What every call needs; inherited by the workers, never pickled.
    workers : int
    ordered : bool
        Yield results in the order of ``items`` (else as they finish).

    Yields
    ------
    Result
    """
    if workers <= 1 or len(items) <= 1:
        for item in items:
            yield func(state, item)
        return
    _STATE.clear()
    _STATE.update(state)
    pool = mp.get_context("fork").Pool(min(workers, len(items)))
    try:
        run = pool.imap if ordered else pool.imap_unordered
        yield from run(_call, [(func, item) for item in items])
        pool.close()
        pool.join()
    finally:
        pool.terminate()  # a no-op after join; on an error or early exit it stops the workers
        _STATE.clear()


def _call(work: tuple[Callable[[Mapping[str, Any], Any], Any], Any]) -> Any:
    func, item = work
    return func(_STATE, item)
