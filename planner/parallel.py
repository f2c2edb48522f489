"""Worker processes for the planner's independent pieces of work: matrix chunks, tour legs,
stretches of the verifier's replay.

One place starts them, so how they start is decided here. They start clean: from a fork
server (a fresh interpreter that has only imported the planner), never forked from the
calling process, which may run threads (a job's progress reporting, a web server) whose
locks a fork would copy held, and may have installed signal handlers the children must not
inherit. What every call needs (the prepared geometry among it) is pickled once into a file
that each worker loads in its initializer; objects that hold FCL geometry, which cannot be
pickled, pickle as what they are built from and are rebuilt there (``__reduce__`` on
:class:`~planner.geometry.bvh.BodyBVH` and the verifier's scene). The pool is closed and
joined after normal completion and terminated only on an error.
"""

from __future__ import annotations

import multiprocessing as mp
import os
import pickle
import queue as queues
import shutil
import tempfile
import threading
import time
import traceback
from collections.abc import Callable, Iterator, Mapping, Sequence
from typing import Any, TypeVar

import numpy as np

Item = TypeVar("Item")
Result = TypeVar("Result")

PRELOAD = ["planner.paths.matrix", "planner.paths.legs", "planner.verify.replay"]
"""Imported once by the fork server, so each worker starts with them loaded."""

_PRELOADED = list(PRELOAD)  # what the fork server imports: PRELOAD and what callers added

_STATE: dict[str, Any] = {}
_FAILED = "__probepath_state_failed__"


def worker_count(workers: int | None) -> int:
    """Processes to use: ``workers``, or every core when None."""
    return max(1, workers or os.cpu_count() or 1)


def forkserver_context(preload: Sequence[str] = ()) -> mp.context.ForkServerContext:
    """The fork server's context: processes started from it are forked from a fresh
    interpreter that has imported :data:`PRELOAD` and every module any caller named in
    ``preload`` before the server started (once per process, on its first use; the service
    names its workers' modules, so that starting one costs a fork, not seconds of imports).
    """
    _PRELOADED.extend(m for m in preload if m not in _PRELOADED)
    ctx = mp.get_context("forkserver")
    ctx.set_forkserver_preload(list(_PRELOADED))  # takes effect when the server starts
    return ctx


def _context() -> mp.context.BaseContext:
    return forkserver_context()


SHARED_BYTES = 8 * 1024 * 1024
"""Arrays of the state at least this large are written once as ``.npy`` files beside it
and mapped read-only by every worker, not copied into each: the body's nodes and their box
tree (hundreds of MB for a car body) then take their memory once, not once per worker."""


class _StatePickler(pickle.Pickler):
    """Pickles the state with its large arrays as references to ``.npy`` files."""

    def __init__(self, file: Any, folder: str) -> None:
        super().__init__(file, protocol=pickle.HIGHEST_PROTOCOL)
        self.folder = folder
        self.files: list[str] = []

    def persistent_id(self, obj: Any) -> str | None:
        if (isinstance(obj, np.ndarray) and obj.nbytes >= SHARED_BYTES
                and not obj.dtype.hasobject):
            name = os.path.join(self.folder, f"array-{len(self.files)}.npy")
            np.save(name, obj, allow_pickle=False)
            self.files.append(name)
            return name
        return None


class _StateUnpickler(pickle.Unpickler):
    def persistent_load(self, pid: Any) -> Any:
        return np.load(pid, mmap_mode="r")  # shared pages: every worker maps the same file


OWNER_POLL = 1.0
"""s between a worker's checks that the process that started its pool still runs."""


def end_with_owner(owner: int) -> None:
    """End this process (a pool's worker) once process ``owner`` has gone: a thread checks
    every :data:`OWNER_POLL` s.

    A pool's workers wait for work for ever, and each holds its fork server open: when the
    owner dies without closing the pool (a job's worker killed, or ended with ``os._exit``
    after a stall; a test runner's process that skips its exit handlers), they would stay,
    with the call's state in their memory. Their parent is the fork server, so
    ``os.getppid`` cannot tell; the owner's pid can.
    """
    threading.Thread(target=_watch_owner, args=(owner,), daemon=True).start()


def _watch_owner(owner: int) -> None:
    while True:
        time.sleep(OWNER_POLL)
        try:
            os.kill(owner, 0)
        except ProcessLookupError:
            os._exit(1)
        except PermissionError:  # it runs, as another user
            pass


def _load_state(path: str, owner: int) -> None:
    """Pool initializer: this worker's copy of the call's state (its large arrays mapped
    read-only from the files beside it), and a thread that ends the worker when ``owner``
    (the process that started the pool) has gone.

    A failure is kept and raised by the worker's first item, so it reaches the caller: an
    initializer that raises would make the pool start replacement workers for ever.
    """
    end_with_owner(owner)
    _STATE.clear()
    try:
        with open(path, "rb") as f:
            _STATE.update(_StateUnpickler(f).load())
    except BaseException as exc:  # handed to the caller by _call
        _STATE[_FAILED] = exc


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
        What every call needs: pickled once, loaded by every worker before its first item.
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
    folder = tempfile.mkdtemp(prefix="probepath-state-",
                              dir="/dev/shm" if os.path.isdir("/dev/shm") else None)
    name = os.path.join(folder, "state.pickle")
    try:
        with open(name, "wb") as f:
            _StatePickler(f, folder).dump(dict(state))
        pool = _context().Pool(min(workers, len(items)), initializer=_load_state,
                               initargs=(name, os.getpid()))
        try:
            run = pool.imap if ordered else pool.imap_unordered
            yield from run(_call, [(func, item) for item in items])
            pool.close()
            pool.join()
        finally:
            pool.terminate()  # a no-op after join; on an error or early exit it stops the workers
    finally:
        shutil.rmtree(folder, ignore_errors=True)


def _call(work: tuple[Callable[[Mapping[str, Any], Any], Any], Any]) -> Any:
    func, item = work
    if _FAILED in _STATE:
        raise RuntimeError("a worker could not load the shared state") from _STATE[_FAILED]
    return func(_STATE, item)


Report = Callable[[str, float], None]
"""A side's progress: (stage, fraction of it done)."""

SIDE_POLL = 1.0
"""s between the caller's checks that every side's process still runs."""


def run_side_by_side(func: Callable[[Mapping[str, Any], Item, Report], Result],
                     items: Sequence[Item], state: Mapping[str, Any],
                     progress: Report | None = None, here: bool = False) -> list[Result]:
    """``func(state, item, report)`` for every item at the same time, each in a process of
    its own (with ``here``, the first in this one); their results in the order of ``items``.

    Unlike :func:`map_in_workers` (a pool dealing out many small items), each item here is
    a whole piece of work (a cell's arm) that runs its own pools and reports its progress:
    ``report(stage, fraction)`` in a side reaches ``progress`` in this process, which may
    raise to stop every side (a cancelled job). Processes are not daemons, so a side may
    start pools of its own; a side whose caller is gone ends itself
    (:func:`end_with_owner`), and on any error here every side is terminated.

    With ``here`` the first item runs in this process on ``state`` as given (it begins at
    once) while a thread relays the others' progress, one call at a time; a side's error
    stops the first item at its next report.

    Parameters
    ----------
    func : callable
        A module-level function (sent to the processes by name).
    items : sequence
        Picklable; one process each.
    state : mapping
        What every side needs, pickled once (large arrays mapped, as for the pools).
    progress : callable, optional
        Gets every side's reports, in the order they arrive.
    here : bool
        Run the first item in this process.

    Returns
    -------
    list
        ``func``'s results.

    Raises
    ------
    Exception
        The first side's exception to reach this process (its own type when it pickles),
        or :class:`RuntimeError` for a side that ended without a result.
    """
    if not items:
        return []
    given = report = progress or (lambda stage, f: None)
    if here:
        lock = threading.Lock()

        def report(stage: str, fraction: float) -> None:
            with lock:
                given(stage, fraction)

    away = list(items[1:]) if here else list(items)
    folder = tempfile.mkdtemp(prefix="probepath-state-",
                              dir="/dev/shm" if os.path.isdir("/dev/shm") else None)
    name = os.path.join(folder, "state.pickle")
    ctx = forkserver_context()
    inbox = ctx.Queue()
    sides = [ctx.Process(target=_side, args=(name, os.getpid(), k, func, item, inbox),
                         name=f"probepath-side-{k}") for k, item in enumerate(away)]
    relay: _Relay | None = None
    try:
        with open(name, "wb") as f:
            _StatePickler(f, folder).dump(dict(state))
        for side in sides:
            side.start()
        if not here:
            return _collect(sides, inbox, report)
        relay = _Relay(sides, inbox, report)
        first = func(state, items[0], relay.report)
        return [first, *relay.results()]
    finally:
        for side in sides:
            if side.is_alive():
                side.terminate()
            if side.pid is not None:
                side.join()
        if relay is not None:
            relay.thread.join()  # it sees the sides gone within SIDE_POLL
        inbox.close()
        shutil.rmtree(folder, ignore_errors=True)


class _Relay:
    """The sides' results collected in a thread, their progress relayed meanwhile, while
    this process's thread runs an item of its own and reports through :meth:`report`."""

    def __init__(self, sides: list[Any], inbox: Any, progress: Report) -> None:
        self.progress = progress
        self.got: list[list[Any]] = []
        self.failed: list[BaseException] = []
        self.thread = threading.Thread(target=self._collect, args=(sides, inbox),
                                       name="probepath-side-relay", daemon=True)
        self.thread.start()

    def _collect(self, sides: list[Any], inbox: Any) -> None:
        try:
            self.got.append(_collect(sides, inbox, self.progress))
        except BaseException as exc:  # handed to the caller's thread
            self.failed.append(exc)

    def report(self, stage: str, fraction: float) -> None:
        """The item here reports: a side's error stops it."""
        if self.failed:
            raise self.failed[0]
        self.progress(stage, fraction)

    def results(self) -> list[Any]:
        """The sides' results, once they have all come (or their first error)."""
        self.thread.join()
        if self.failed:
            raise self.failed[0]
        return self.got[0]


def _collect(sides: list[Any], inbox: Any, progress: Report) -> list[Any]:
    """Every side's result from ``inbox``, relaying their progress meanwhile."""
    results: dict[int, Any] = {}
    while len(results) < len(sides):
        try:
            kind, k, payload = inbox.get(timeout=SIDE_POLL)
        except queues.Empty:
            # a side that ended has flushed its messages: one more look, then it is lost
            lost = [k for k, s in enumerate(sides) if k not in results and not s.is_alive()]
            if lost and inbox.empty():
                k = lost[0]
                raise RuntimeError(f"side {k} of {len(sides)} ({sides[k].name}) ended with "
                                   f"exit code {sides[k].exitcode} before its result") from None
            continue
        if kind == "progress":
            progress(*payload)
        elif kind == "result":
            results[k] = payload
        else:
            raise payload
    return [results[k] for k in range(len(sides))]


def _side(path: str, owner: int, k: int, func: Callable[[Mapping[str, Any], Any, Report], Any],
          item: Any, outbox: Any) -> None:
    """A side's process: load the state, run ``func`` and send its result (or its error,
    as a :class:`RuntimeError` with the traceback when the error does not pickle)."""
    end_with_owner(owner)
    try:
        with open(path, "rb") as f:
            state = _StateUnpickler(f).load()
        result = func(state, item, lambda stage, f: outbox.put(("progress", k, (stage, f))))
        outbox.put(("result", k, result))
    except BaseException as exc:  # handed to the caller
        exc.add_note(f"(in {os.getpid()}, side {k}:)\n{traceback.format_exc()}")
        try:
            pickle.dumps(exc)
            error: BaseException = exc
        except Exception:
            error = RuntimeError(f"side {k}: {traceback.format_exc()}")
        outbox.put(("error", k, error))
    finally:
        outbox.close()
        outbox.join_thread()
