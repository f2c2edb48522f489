"""Lower bounds on the tour cost, for the optimality gap."""

from __future__ import annotations

import numba
import numpy as np
import numpy.typing as npt
from scipy.optimize import linear_sum_assignment

from planner.arrays import FloatArray
from planner.sequencing.problem import TourProblem
from planner.tolerances import tol

_RELATIVE = tol.relative  # a plain float: numba freezes it into the kernel


def lower_bound(problem: TourProblem, iterations: int = 20000,
                upper: float | None = None) -> float:
    """A lower bound on the cost of any tour.

    Symmetric costs: the Held-Karp bound (minimum 1-trees with node penalties
    raised by subgradient steps). Asymmetric costs: the assignment bound. A_inf
    legs are left out (a tour that needs one costs infinitely much anyway).

    Parameters
    ----------
    problem : TourProblem
    iterations : int
        Subgradient steps.
    upper : float, optional
        A known tour cost, which sets the step size (Held and Karp's rule).

    Returns
    -------
    float
    """
    c = np.where(np.isfinite(problem.costs), problem.costs, 1e30)
    n = problem.size
    if n <= 2:
        return float(c[0, 1] + c[1, 0]) if n == 2 else 0.0
    if not problem.symmetric:
        big = c.copy()
        np.fill_diagonal(big, 1e30)
        rows, cols = linear_sum_assignment(big)
        return float(big[rows, cols].sum())
    if upper is None or not np.isfinite(upper):
        upper = float(np.sort(c + np.eye(n) * 1e30, axis=1)[:, :2].sum() / 2) * 1.5
    return float(_held_karp(c, iterations, upper))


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
def _held_karp(c: FloatArray, iterations: int, upper: float) -> float:  # pragma: no cover
    n = c.shape[0]
    pi = np.zeros(n)
    best = -np.inf
    lam = 2.0
    since = 0
    period = max(n // 4, 30)
    for _ in range(iterations):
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
                    break
        g = degree - 2
        norm = float((g * g).sum())
        if norm == 0:
            return value  # the 1-tree is a tour: optimal
        pi += lam * (upper - value) / norm * g
    return best
