"""The paper's three sequencing methods: simulated annealing, a genetic algorithm and ant
colony optimisation, as seeded numba kernels run one iteration per call.

They work on a finite cost matrix (A_inf already penalised) and may be asymmetric.
"""

from __future__ import annotations

import numba
import numpy as np

from planner.arrays import FloatArray, IntArray
from planner.tolerances import tol

_TIME = tol.time  # a plain float: numba freezes it into the kernels


@numba.njit(cache=True)
def cycle_cost(tour: IntArray, c: FloatArray) -> float:  # pragma: no cover
    """Cost of the closed tour."""
    total = 0.0
    n = tour.shape[0]
    for k in range(n):
        total += c[tour[k], tour[(k + 1) % n]]
    return float(total)


@numba.njit(cache=True)
def _reverse_delta(tour: IntArray, c: FloatArray, i: int, j: int,
                   symmetric: bool) -> float:  # pragma: no cover
    """Change of cost when tour[i..j] (1 <= i < j <= n-1) is reversed."""
    n = tour.shape[0]
    a, b = tour[i - 1], tour[i]
    d, e = tour[j], tour[(j + 1) % n]
    delta = c[a, d] + c[b, e] - c[a, b] - c[d, e]
    if not symmetric:
        for k in range(i, j):
            delta += c[tour[k + 1], tour[k]] - c[tour[k], tour[k + 1]]
    return float(delta)


@numba.njit(cache=True)
def anneal_epoch(tour: IntArray, cost: float, best: IntArray, best_cost: float,
                 c: FloatArray, temperature: float, moves: int, symmetric: bool,
                 seed: int) -> tuple[float, float]:  # pragma: no cover
    """``moves`` Metropolis steps of random segment reversals at one temperature.

    The first node stays first. Returns the current and best cost; ``tour`` and
    ``best`` are updated in place.
    """
    np.random.seed(seed)
    n = tour.shape[0]
    if n < 4:
        return cost, best_cost
    for _ in range(moves):
        i = np.random.randint(1, n - 1)
        j = np.random.randint(i + 1, n)
        delta = _reverse_delta(tour, c, i, j, symmetric)
        if delta <= 0.0 or np.random.random() < np.exp(-delta / temperature):
            tour[i:j + 1] = tour[i:j + 1][::-1].copy()
            cost += delta
            if cost < best_cost - _TIME:
                best_cost = cost
                best[:] = tour
    return cost, best_cost


@numba.njit(cache=True)
def _order_crossover(p1: IntArray, p2: IntArray, child: IntArray) -> None:  # pragma: no cover
    """OX on positions 1..n-1 (position 0, the start node, is kept)."""
    n = p1.shape[0]
    i = np.random.randint(1, n)
    j = np.random.randint(i, n)
    used = np.zeros(n, dtype=np.bool_)
    child[0] = p1[0]
    used[p1[0]] = True
    for k in range(i, j + 1):
        child[k] = p1[k]
        used[p1[k]] = True
    pos = 1
    for k in range(1, n):
        g = p2[k]
        if used[g]:
            continue
        while i <= pos <= j:
            pos += 1
        child[pos] = g
        used[g] = True
        pos += 1


@numba.njit(cache=True)
def genetic_generation(pop: IntArray, costs: FloatArray, c: FloatArray, mutation: float,
                       tournament: int, elite: int, seed: int) -> None:  # pragma: no cover
    """One generation in place: elitism, tournament selection, OX, inversion mutation."""
    np.random.seed(seed)
    size, n = pop.shape
    order = np.argsort(costs)
    nxt = np.empty_like(pop)
    for e in range(elite):
        nxt[e] = pop[order[e]]
    for k in range(elite, size):
        parents = np.empty(2, dtype=np.int64)
        for p in range(2):
            win = np.random.randint(size)
            for _ in range(tournament - 1):
                cand = np.random.randint(size)
                if costs[cand] < costs[win]:
                    win = cand
            parents[p] = win
        _order_crossover(pop[parents[0]], pop[parents[1]], nxt[k])
        if n > 3 and np.random.random() < mutation:
            i = np.random.randint(1, n - 1)
            j = np.random.randint(i + 1, n)
            nxt[k, i:j + 1] = nxt[k, i:j + 1][::-1].copy()
    pop[:] = nxt
    for k in range(size):
        costs[k] = cycle_cost(pop[k], c)


@numba.njit(cache=True)
def colony_iteration(pher: FloatArray, eta: FloatArray, c: FloatArray, ants: int,
                     alpha: float, beta: float, rho: float, start: int, best: IntArray,
                     best_cost: float, seed: int) -> float:  # pragma: no cover
    """One Ant System iteration: every ant builds a tour, then pheromone evaporates and
    is laid by each ant in proportion to 1 / its tour cost. Returns the best cost."""
    np.random.seed(seed)
    n = c.shape[0]
    weight = (pher ** alpha) * (eta ** beta)
    tours = np.empty((ants, n), dtype=np.int64)
    lengths = np.empty(ants)
    for a in range(ants):
        visited = np.zeros(n, dtype=np.bool_)
        cur = start
        tours[a, 0] = cur
        visited[cur] = True
        for step in range(1, n):
            total = 0.0
            for j in range(n):
                if not visited[j]:
                    total += weight[cur, j]
            r = np.random.random() * total
            nxt = -1
            for j in range(n):
                if not visited[j]:
                    nxt = j
                    r -= weight[cur, j]
                    if r <= 0.0:
                        break
            tours[a, step] = nxt
            visited[nxt] = True
            cur = nxt
        lengths[a] = cycle_cost(tours[a], c)
        if lengths[a] < best_cost:
            best_cost = lengths[a]
            best[:] = tours[a]
    pher *= 1.0 - rho
    for a in range(ants):
        dep = 1.0 / lengths[a]
        for k in range(n):
            pher[tours[a, k], tours[a, (k + 1) % n]] += dep
    return best_cost
