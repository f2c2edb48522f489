"""Uploaded meshes parsed in a process of their own, not in the service's.

Parsing a large mesh is seconds of Python and numpy work that holds the GIL in long
stretches: in a thread of the service it still slows every other request (each of the event
loop's many GIL hand-offs waits for it). In a separate process it uses the other core and
leaves the service's interpreter alone. One process for the whole interpreter (every app
in it shares it), started from a fork server on the first upload and kept until exit.
"""

from __future__ import annotations

import atexit
import multiprocessing as mp
import threading
from concurrent.futures import ProcessPoolExecutor
from typing import Any

from planner.geometry.body import Body, load_body
from planner.parallel import PRELOAD


class MeshParser:
    """``parser(data, units=..., transform=..., file_type=...)`` is :func:`load_body` run in
    a separate process; its errors (:class:`~planner.errors.InputError`) are raised here."""

    def __init__(self) -> None:
        self._pool: ProcessPoolExecutor | None = None
        self._lock = threading.Lock()

    def __call__(self, data: bytes, **options: Any) -> Body:
        with self._lock:
            if self._pool is None:
                ctx = mp.get_context("forkserver")
                ctx.set_forkserver_preload([*PRELOAD, "planner.geometry.body"])
                self._pool = ProcessPoolExecutor(1, mp_context=ctx)
            pool = self._pool
        return pool.submit(load_body, data, **options).result()

    def close(self) -> None:
        """Stop the parsing process."""
        with self._lock:
            if self._pool is not None:
                self._pool.shutdown(wait=True, cancel_futures=True)
                self._pool = None


_SHARED = MeshParser()
atexit.register(_SHARED.close)


def shared_parser() -> MeshParser:
    """The interpreter's one mesh parser."""
    return _SHARED
