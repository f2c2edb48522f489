"""Stopping criteria: tiny callables asked once per iteration with the best cost so far."""

from __future__ import annotations

import time
from typing import Protocol


class StoppingCriterion(Protocol):
    """Returns True when the search should stop."""

    def __call__(self, best_cost: float) -> bool: ...


def passed(deadline: float | None) -> bool:
    """True once ``time.monotonic()`` is past ``deadline`` (None: no deadline, never).

    Examples
    --------
    >>> passed(None), passed(0.0)
    (False, True)
    """
    return deadline is not None and time.monotonic() > deadline


class MaxRuntime:
    """Stop after ``seconds`` of wall-clock time from the first call.

    Examples
    --------
    >>> MaxRuntime(0.0)(1.0)
    True
    """

    def __init__(self, seconds: float) -> None:
        if seconds < 0:
            raise ValueError("seconds must be >= 0")
        self.seconds = float(seconds)
        self._start: float | None = None

    def __call__(self, best_cost: float) -> bool:
        if self._start is None:
            self._start = time.perf_counter()
        return time.perf_counter() - self._start >= self.seconds


class MaxIterations:
    """Stop after ``iterations`` calls.

    Examples
    --------
    >>> stop = MaxIterations(2)
    >>> [stop(1.0), stop(1.0), stop(1.0)]
    [False, False, True]
    """

    def __init__(self, iterations: int) -> None:
        if iterations < 0:
            raise ValueError("iterations must be >= 0")
        self.iterations = int(iterations)
        self._count = 0

    def __call__(self, best_cost: float) -> bool:
        self._count += 1
        return self._count > self.iterations


class NoImprovement:
    """Stop after ``iterations`` calls in a row without a better best cost.

    Examples
    --------
    >>> stop = NoImprovement(1)
    >>> [stop(3.0), stop(2.0), stop(2.0), stop(2.0)]
    [False, False, False, True]
    """

    def __init__(self, iterations: int) -> None:
        if iterations < 0:
            raise ValueError("iterations must be >= 0")
        self.iterations = int(iterations)
        self._best = float("inf")
        self._since = 0

    def __call__(self, best_cost: float) -> bool:
        if best_cost < self._best:
            self._best = best_cost
            self._since = 0
            return False
        self._since += 1
        return self._since > self.iterations


class FirstOf:
    """Stop as soon as any of the criteria says so (each is asked every time)."""

    def __init__(self, *criteria: StoppingCriterion) -> None:
        if not criteria:
            raise ValueError("give at least one criterion")
        self.criteria = criteria

    def __call__(self, best_cost: float) -> bool:
        return any([c(best_cost) for c in self.criteria])
