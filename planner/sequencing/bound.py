"""Lower bounds on the tour cost, for the optimality gap."""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass

import numba
import numpy as np
import numpy.typing as npt
from scipy.optimize import linear_sum_assignment

from planner.arrays import FloatArray
from planner.sequencing.problem import TourProblem
from planner.tolerances import tol

_RELATIVE = tol.relative  # a plain float: numba freezes it into the kernel


@dataclass(frozen=True)
class Bound:
    """A lower bound and how its search ended.

    Attributes
    ----------
    value : float
    complete : bool
        False when the time budget ended the subgradient steps before they converged (the
        value is still a valid bound, only a looser one).
    iterations : int
        Subgradient steps taken.
    seconds : float
    """

    value: float
    complete: bool
    iterations: int
    seconds: float


BLOCK_WORK = 4_000_000
"""About this many 1-tree edge looks (n^2 per step) between two looks at the clock: a few
milliseconds, whatever the size."""


def lower_bound(problem: TourProblem, iterations: int = 20000,
                upper: float | None = None, seconds: float | None = None) -> float:
    """A lower bound on the cost of any tour (the value of :func:`tour_bound`)."""
    return tour_bound(problem, iterations, upper, seconds).value


def tour_bound(problem: TourProblem, iterations: int = 20000, upper: float | None = None,
               seconds: float | None = None,
               progress: Callable[[float], None] | None = None) -> Bound:
    """A lower bound on the cost of any tour.

    Symmetric costs: the Held-Karp bound (minimum 1-trees with node penalties
    raised by subgradient steps). Asymmetric costs: the assignment bound. A_inf
    legs are left out (a tour that needs one costs infinitely much anyway).

    Parameters
    ----------
    problem : TourProblem
    iterations : int
        Most subgradient steps.
    upper : float, optional
        A known tour cost, which sets the step size (Held and Karp's rule).
    seconds : float, optional
        A time budget for the subgradient steps, looked at between blocks of
        :data:`BLOCK_WORK` (the first block always runs, so the bound is finite); when it
        ends them early the bound so far is returned, marked incomplete.
    progress : callable, optional
        Called between blocks with the share done: of ``seconds`` when given, else of
        ``iterations`` (the steps often converge before either runs out).

    Returns
    -------
    Bound
    """
    t0 = time.perf_counter()
    c = np.where(np.isfinite(problem.costs), problem.costs, 1e30)
    n = problem.size
    if n <= 2:
        value = float(c[0, 1] + c[1, 0]) if n == 2 else 0.0
        return Bound(value, True, 0, time.perf_counter() - t0)
    if not problem.symmetric:
        big = c.copy()
        np.fill_diagonal(big, 1e30)
        rows, cols = linear_sum_assignment(big)
        return Bound(float(big[rows, cols].sum()), True, 0, time.perf_counter() - t0)
    if upper is None or not np.isfinite(upper):
        upper = float(np.sort(c + np.eye(n) * 1e30, axis=1)[:, :2].sum() / 2) * 1.5
    pi = np.zeros(n)
    state = np.array([-np.inf, 2.0, 0.0])  # best so far, step factor, steps since it rose
    done, taken = False, 0
    block = max(1, BLOCK_WORK // (n * n))
    while not done and taken < iterations:
        if taken and seconds is not None and time.perf_counter() - t0 >= seconds:
            break
        steps = min(block, iterations - taken)
        done, used = _held_karp(c, pi, state, steps, upper)
        taken += used
        if progress is not None:
            progress(min(1.0, (time.perf_counter() - t0) / seconds) if seconds
                     else taken / iterations)
    complete = done or taken >= iterations
    return Bound(float(state[0]), complete, taken, time.perf_counter() - t0)


@numba.njit(cache=True)
def _one_tree(c: FloatArray, pi: FloatArray) -> tuple[float, npt.NDArray[np.int64]]:
    """Cost and node degrees of a minimum 1-tree under penalties pi (node 0 is special)."""
    n = c.shape[0]
    in_tree = np.zeros(n, dtype=np.bool_)
    dist = np.full(n, np.inf)
    parent = np.full(n, -1)
    degree = np.zeros(n, dtype=np.int64)
    dist[1] = 0.0
    total = 0.0
    for _ in range(n - 1):
        u, best = -1, np.inf
        for v in range(1, n):
            if not in_tree[v] and dist[v] < best:
                u, best = v, dist[v]
        in_tree[u] = True
        total += best
        if parent[u] >= 0:
            degree[u] += 1
            degree[parent[u]] += 1
        for v in range(1, n):
            w = c[u, v] + pi[u] + pi[v]
            if not in_tree[v] and w < dist[v]:
                dist[v], parent[v] = w, u
    # node 0 joins by its two cheapest edges
    first, second, a, b = np.inf, np.inf, -1, -1
    for v in range(1, n):
        w = c[0, v] + pi[0] + pi[v]
        if w < first:
            second, b = first, a
            first, a = w, v
        elif w < second:
            second, b = w, v
    total += first + second
    degree[0] = 2
    degree[a] += 1
    degree[b] += 1
    return total - 2.0 * pi.sum(), degree


@numba.njit(cache=True)
def _held_karp(c: FloatArray, pi: FloatArray, state: FloatArray, steps: int,
               upper: float) -> tuple[bool, int]:  # pragma: no cover
    """``steps`` subgradient steps from penalties ``pi`` and ``state`` (best bound, step
    factor, steps since the bound last rose), both updated in place. Returns whether the
    search has ended (converged, or the 1-tree is a tour) and the steps taken."""
    n = c.shape[0]
    best, lam, since = state[0], state[1], int(state[2])
    period = max(n // 4, 30)
    for k in range(steps):
        value, degree = _one_tree(c, pi)
        if best == -np.inf or value > best + _RELATIVE * abs(best):
            best = value
            since = 0
        else:
            since += 1
            if since >= period:
                lam *= 0.5
                since = 0
                if lam < 1e-5:
                    state[0], state[1], state[2] = best, lam, since
                    return True, k + 1
        g = degree - 2
        norm = float((g * g).sum())
        if norm == 0:  # the 1-tree is a tour: optimal
            state[0], state[1], state[2] = value, lam, since
            return True, k + 1
        pi += lam * (upper - value) / norm * g
    state[0], state[1], state[2] = best, lam, since
    return False, steps
