"""Uploaded meshes parsed in a process of their own, not in the service's.

Parsing a large mesh is seconds of Python and numpy work that holds the GIL in long
stretches: in a thread of the service it still slows every other request (each of the event
loop's many GIL hand-offs waits for it). In a separate process it uses the other core and
leaves the service's interpreter alone. One process for the whole interpreter (every app
in it shares it), started from a fork server on the first upload and kept until exit.
"""

from __future__ import annotations

import atexit
import os
import threading
from collections.abc import Callable
from concurrent.futures import ProcessPoolExecutor
from typing import Any, TypeVar

from app.processes import service_context
from planner.geometry.body import Body, load_body
from planner.geometry.scene import FixturePart, check_fixture_part, load_fixture_part
from planner.parallel import end_with_owner

T = TypeVar("T")


def checked_fixture(body_data: bytes, body_options: dict[str, Any], data: bytes, name: str,
                    options: dict[str, Any]) -> FixturePart:
    """A fixture part read from its file and checked against the body it is for (far from
    it, or reaching into it, is refused): run in the parsing process, both meshes parsed
    there."""
    body = load_body(body_data, **body_options)
    part = load_fixture_part(data, name, **options)
    check_fixture_part(body, part)
    return part


class MeshParser:
    """``parser(data, units=..., transform=..., file_type=...)`` is :func:`load_body` run in
    a separate process; its errors (:class:`~planner.errors.InputError`) are raised here."""

    def __init__(self) -> None:
        self._pool: ProcessPoolExecutor | None = None
        self._lock = threading.Lock()

    def __call__(self, data: bytes, **options: Any) -> Body:
        return self.run(load_body, data, **options)

    def run(self, function: Callable[..., T], *args: Any, **options: Any) -> T:
        """``function(*args, **options)`` in the parsing process."""
        with self._lock:
            if self._pool is None:
                # ended with its owner: a process that skips its exit handlers (os._exit,
                # SIGKILL) would leave it waiting for ever
                self._pool = ProcessPoolExecutor(1, mp_context=service_context(),
                                                 initializer=end_with_owner,
                                                 initargs=(os.getpid(),))
            pool = self._pool
        return pool.submit(function, *args, **options).result()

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
