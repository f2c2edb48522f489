"""The compiled steps of ruin and recreate (:mod:`planner.sequencing.ruin`).

One step takes MPs out of the tour, puts each back where, in whichever of its candidates,
it adds least, prices the new tour with its exact orientations and keeps it or not as
simulated annealing does. Compiled as a whole (numba) because a step's insertions are many
small scans: in numpy, one step of 300 DrivAer MPs with up to 111 candidates each took about
7 ms, most of it in the per-MP insertions' array set-up.

The arrays, for ``N`` matrix nodes, ``W`` the most candidates of one MP and ``P`` the
distinct head angles: ``cand`` (N, W) each node's candidates as rows of ``turn`` (P, P), the
rotation times (``into`` its transpose, C-ordered: the exact assignment's inner loop then
reads one row, not a column); ``lean`` (N, W) their touch costs; ``count`` (N,) how many each has;
``translation`` (N, N); ``near`` (N, K) each node's nearest on the tour, nearest first;
``home`` the row of home's angles.
"""

from __future__ import annotations

import numba
import numpy as np

from planner.arrays import FloatArray, IntArray
from planner.sequencing.assign_tables import adopt, extend, price_window, window

BROKEN = 1e9
"""What a leg without a local path counts as when a step fills it (s): any finite place
beats it."""

MEDIAN_OF = 200
"""The annealing temperature follows the median of this many of the latest worsening steps."""


@numba.njit(cache=True)
def assign(order: IntArray, cand: IntArray, lean: FloatArray, count: IntArray,
           turn: FloatArray, into: FloatArray, home: int,
           pick: IntArray) -> float:  # pragma: no cover
    """The exact orientations of ``order`` (home first): each MP's candidate in ``pick``
    (indexed by node), and the rotation plus touch cost they give (inf: none finite)."""
    n, width = len(order), cand.shape[1]
    cost = np.full(width, np.inf)
    back = np.zeros((n, width), dtype=np.int64)
    v = order[1]
    for c in range(count[v]):
        cost[c] = turn[home, cand[v, c]] + lean[v, c]
    for i in range(2, n):
        u, v = order[i - 1], order[i]
        new = np.full(width, np.inf)
        froms = cand[u, :count[u]]
        for c in range(count[v]):
            best, at = np.inf, 0
            row = into[cand[v, c]]
            for a in range(count[u]):
                x = cost[a] + row[froms[a]]
                if x < best:
                    best, at = x, a
            new[c] = best + lean[v, c]
            back[i, c] = at
        cost = new
    v = order[n - 1]
    best, at = np.inf, 0
    for c in range(count[v]):
        x = cost[c] + turn[cand[v, c], home]
        if x < best:
            best, at = x, c
    pick[v] = at
    for i in range(n - 1, 1, -1):
        at = back[i, at]
        pick[order[i - 1]] = at
    return best


@numba.njit(cache=True)
def price(order: IntArray, pick: IntArray, cand: IntArray, lean: FloatArray,
          count: IntArray, turn: FloatArray, into: FloatArray, home: int,
          translation: FloatArray) -> float:  # pragma: no cover
    """``order``'s translation round the tour plus its exact rotation and touch costs
    (``pick`` set to them)."""
    n = len(order)
    t = 0.0
    for i in range(n):
        t += translation[order[i], order[(i + 1) % n]]
    return t + assign(order, cand, lean, count, turn, into, home, pick)


@numba.njit(cache=True)
def seed_steps(seed: int) -> None:  # pragma: no cover
    """Seed the compiled steps' random numbers (numba keeps its own generator)."""
    np.random.seed(seed)


@numba.njit(cache=True)
def _ruined(order: IntArray, pick: IntArray, cand: IntArray, near: IntArray,
            low: int, high: int) -> IntArray:  # pragma: no cover
    """The nodes one step takes out: a region's nearest, a stretch of the tour, or the run
    (one orientation) that holds a random place."""
    n = len(order)
    size = np.random.randint(low, high + 1)
    way = np.random.randint(3)
    if way == 0:
        seed = order[np.random.randint(1, n)]
        out = [seed]
        for k in range(min(size, near.shape[1])):
            if near[seed, k] >= 0 and near[seed, k] != seed:
                out.append(near[seed, k])
        return np.array(out)
    if way == 1:
        start = np.random.randint(1, max(2, n - size))
        return order[start:min(n, start + size)].copy()
    place = np.random.randint(1, n)
    angle = cand[order[place], pick[order[place]]]
    lo = hi = place
    while lo > 1 and cand[order[lo - 1], pick[order[lo - 1]]] == angle:
        lo -= 1
    while hi + 1 < n and cand[order[hi + 1], pick[order[hi + 1]]] == angle:
        hi += 1
    return order[lo:hi + 1].copy()


@numba.njit(cache=True)
def _insert(line: IntArray, at: IntArray, size: int, v: int, pick: IntArray, cand: IntArray,
            lean: FloatArray, count: IntArray, turn: FloatArray,
            translation: FloatArray) -> bool:  # pragma: no cover
    """Put ``v`` into the first ``size`` places of ``line`` (their angles' rows ``at``)
    where, in whichever candidate, it adds least; False when no place is finite."""
    best, where, which = np.inf, -1, -1
    for g in range(size):
        u, w = line[g], line[(g + 1) % size]
        here, there = at[g], at[(g + 1) % size]
        now = translation[u, w]
        if not np.isfinite(now):
            now = BROKEN  # a gap the ruin left without a local path is worth filling first
        gap = translation[u, v] + translation[v, w] - now - turn[here, there]
        if not gap < best:
            continue
        for k in range(count[v]):
            c = cand[v, k]
            x = gap + turn[here, c] + turn[c, there] + lean[v, k]
            if x < best:
                best, where, which = x, g, k
    if where < 0:
        return False
    line[where + 2:size + 1] = line[where + 1:size].copy()
    at[where + 2:size + 1] = at[where + 1:size].copy()
    line[where + 1] = v
    at[where + 1] = cand[v, which]
    pick[v] = which
    return True


@numba.njit(cache=True)
def _reshaped(order: IntArray) -> IntArray:  # pragma: no cover
    """``order`` with a random stretch moved to a random place, reversed or not (as a
    whole: the tour's large-scale shape, such as which way round the head sweeps B, changes
    in one step, where taking MPs out and back one at a time would not change it)."""
    n = len(order)
    i = np.random.randint(1, n)
    j = np.random.randint(i, n)
    stretch = order[i:j + 1].copy()
    if np.random.random() < 0.5:
        stretch = stretch[::-1].copy()
    rest = np.concatenate((order[:i], order[j + 1:]))
    at = np.random.randint(0, len(rest))  # the stretch goes after rest[at]
    return np.concatenate((rest[:at + 1], stretch, rest[at + 1:]))


@numba.njit(cache=True)
def _recreated(order: IntArray, pick: IntArray, trial_pick: IntArray, cand: IntArray,
               lean: FloatArray, count: IntArray, turn: FloatArray, home: int,
               translation: FloatArray, near: IntArray, low: int,
               high: int) -> IntArray:  # pragma: no cover
    """One step's tour (empty when an MP taken out has no finite place); ``trial_pick``
    gets the inserted MPs' candidates."""
    n = len(order)
    out = _ruined(order, pick, cand, near, low, high)
    gone = np.zeros(translation.shape[0], dtype=np.bool_)
    for v in out:
        gone[v] = True
    line = np.empty(n, dtype=np.int64)
    at = np.empty(n, dtype=np.int64)
    size = 0
    for v in order:
        if not gone[v]:
            line[size] = v
            at[size] = home if v == 0 else cand[v, pick[v]]
            size += 1
    back = np.unique(out)
    np.random.shuffle(back)
    for v in back:
        if not _insert(line, at, size, v, trial_pick, cand, lean, count, turn, translation):
            return np.empty(0, dtype=np.int64)
        size += 1
    return line


@numba.njit(cache=True)
def run_steps(order: IntArray, pick: IntArray, best_order: IntArray, best_pick: IntArray,
              state: FloatArray, worse: FloatArray, steps: int, left: FloatArray,
              temperature: float, cand: IntArray, lean: FloatArray, count: IntArray,
              turn: FloatArray, into: FloatArray, home: int, translation: FloatArray,
              near: IntArray, low: int, high: int,
              reshape: float) -> None:  # pragma: no cover
    """``steps`` steps from ``order`` (its orientations ``pick``, in place), the best tour
    seen kept in ``best_order`` and ``best_pick``; a share ``reshape`` of them moves a
    stretch (:func:`_reshaped`), kept only when cheaper and left out of the temperature's
    median (most such moves cost far more than a ruin's: counted, they made the search
    wander), the rest ruin and recreate.

    ``state`` holds the current cost, the best, and how many worsening steps ``worse`` (a
    ring of :data:`MEDIAN_OF`) has seen; the temperature is ``temperature`` times their
    median times the share of the search still to come, from ``left[0]`` at the first step
    to ``left[1]`` after the last. A trial is priced over the places it changed only
    (:mod:`planner.sequencing.assign_tables`, whose tables of ``order`` live for the call).
    """
    n, width = len(order), cand.shape[1]
    fore, rest = np.empty((n, width)), np.empty((n, width))
    back = np.zeros((n, width), dtype=np.int64)
    trial_fore, trial_back = np.empty((n, width)), np.zeros((n, width), dtype=np.int64)
    valid = np.array([1, n])  # the tables hold no place of ``order`` yet
    for k in range(steps):
        if not np.isfinite(state[0]):
            return
        trial_pick = pick.copy()
        reshaping = np.random.random() < reshape
        if reshaping:
            trial = _reshaped(order)
        else:
            trial = _recreated(order, pick, trial_pick, cand, lean, count, turn, home,
                               translation, near, low, high)
        if len(trial) == 0:
            continue
        p, q = window(order, trial)
        if p > q:
            continue
        extend(order, p, q, fore, back, rest, valid, cand, lean, count, turn, into, home)
        turning, at, after = price_window(trial, p, q, fore, rest, trial_fore, trial_back,
                                          cand, lean, count, turn, into, home)
        value = turning
        for i in range(n):
            value += translation[trial[i], trial[(i + 1) % n]]
        seen = int(state[2])
        if value > state[0] and not reshaping:
            worse[seen % MEDIAN_OF] = value - state[0]
            seen += 1
            state[2] = seen
        heat = 0.0
        if seen and not reshaping:
            share = left[0] + (left[1] - left[0]) * k / steps
            heat = temperature * np.median(worse[:min(seen, MEDIAN_OF)]) * share
        if value < state[0] or (heat > 0 and
                                np.random.random() < np.exp(-(value - state[0]) / heat)):
            adopt(order, trial, p, q, at, after, fore, back, rest, trial_fore, trial_back,
                  valid, pick, cand, count, turn)
            state[0] = value
            if value < state[1]:
                state[1] = value
                best_order[:] = order
                best_pick[:] = pick
