"""The exact orientation assignment kept as prefix and suffix tables, so that a search step
prices only the stretch of the tour it changed.

:func:`planner.sequencing.ruin_steps.assign` runs the dynamic programme over the whole tour:
per place, every candidate of the MP against every candidate of the one before, and that was
93% of a ruin-and-recreate step. A step changes the tour between two places ``p`` and ``q``
only (the first and last place where the new order differs), so the tables of the current
order are kept:

- ``fore[i, c]``: the least rotation and touch cost from home through place ``i`` with the
  MP there in its candidate ``c`` (and ``back[i, c]`` the candidate before it on that way);
- ``rest[i, c]``: the least cost from place ``i`` in ``c`` through the rest of the tour and
  home.

A trial is priced from ``fore[p - 1]`` through its own places ``p .. q`` and joined to
``rest[q + 1]``. The tables are filled lazily (``valid``: ``fore`` holds the places before
``valid[0]``, ``rest`` those from ``valid[1]``), so a step pays for the places its window
needs beyond those already known; a kept step's window becomes part of ``fore`` and both
tables end at its last place. Its orientations come back without a second pass: along
``back`` from ``q`` to home, then forward from ``q + 1``, each place taking the candidate
that ``rest`` says leads on cheapest from the one before.

Arrays as in :mod:`planner.sequencing.ruin_steps`; ``order`` holds home at place 0 and the
tour returns to it after its last place.
"""

from __future__ import annotations

import numba
import numpy as np

from planner.arrays import FloatArray, IntArray


@numba.njit(cache=True)
def _fore_row(order: IntArray, i: int, fore: FloatArray, back: IntArray, cand: IntArray,
              lean: FloatArray, count: IntArray, turn: FloatArray, into: FloatArray,
              home: int) -> None:  # pragma: no cover
    """``fore[i]`` and ``back[i]`` of ``order`` from ``fore[i - 1]`` (home's at place 1)."""
    v = order[i]
    if i == 1:
        for c in range(count[v]):
            fore[i, c] = turn[home, cand[v, c]] + lean[v, c]
        return
    u = order[i - 1]
    froms = cand[u, :count[u]]
    for c in range(count[v]):
        best, at = np.inf, 0
        row = into[cand[v, c]]
        for a in range(count[u]):
            x = fore[i - 1, a] + row[froms[a]]
            if x < best:
                best, at = x, a
        fore[i, c] = best + lean[v, c]
        back[i, c] = at


@numba.njit(cache=True)
def _rest_row(order: IntArray, i: int, rest: FloatArray, cand: IntArray, lean: FloatArray,
              count: IntArray, turn: FloatArray, home: int) -> None:  # pragma: no cover
    """``rest[i]`` of ``order`` from ``rest[i + 1]`` (home's after the last place)."""
    u = order[i]
    if i == len(order) - 1:
        for c in range(count[u]):
            rest[i, c] = lean[u, c] + turn[cand[u, c], home]
        return
    v = order[i + 1]
    tos = cand[v, :count[v]]
    for c in range(count[u]):
        row = turn[cand[u, c]]
        best = np.inf
        for d in range(count[v]):
            x = row[tos[d]] + rest[i + 1, d]
            if x < best:
                best = x
        rest[i, c] = best + lean[u, c]


@numba.njit(cache=True)
def window(order: IntArray, trial: IntArray) -> tuple[int, int]:  # pragma: no cover
    """The first and last place where ``trial`` differs from ``order`` (p > q: none)."""
    n = len(order)
    p = 1
    while p < n and trial[p] == order[p]:
        p += 1
    q = n - 1
    while q >= p and trial[q] == order[q]:
        q -= 1
    return p, q


@numba.njit(cache=True)
def extend(order: IntArray, p: int, q: int, fore: FloatArray, back: IntArray,
           rest: FloatArray, valid: IntArray, cand: IntArray, lean: FloatArray,
           count: IntArray, turn: FloatArray, into: FloatArray,
           home: int) -> None:  # pragma: no cover
    """Fill ``order``'s tables so that ``fore`` holds the places before ``p`` and ``rest``
    those after ``q``."""
    while valid[0] < p:
        _fore_row(order, valid[0], fore, back, cand, lean, count, turn, into, home)
        valid[0] += 1
    while valid[1] > q + 1:
        valid[1] -= 1
        _rest_row(order, valid[1], rest, cand, lean, count, turn, home)


@numba.njit(cache=True)
def price_window(trial: IntArray, p: int, q: int, fore: FloatArray, rest: FloatArray,
                 trial_fore: FloatArray, trial_back: IntArray, cand: IntArray,
                 lean: FloatArray, count: IntArray, turn: FloatArray, into: FloatArray,
                 home: int) -> tuple[float, int, int]:  # pragma: no cover
    """The rotation and touch cost of ``trial``, equal to the current order outside places
    ``p .. q`` (its tables filled by :func:`extend`): its places ``p .. q`` go into
    ``trial_fore`` and ``trial_back`` (their other rows hold ``fore``'s place ``p - 1``).
    Returns the cost, the candidate at ``q`` and the one after it on the cheapest way
    (-1 when ``q`` is the last place)."""
    n = len(trial)
    trial_fore[p - 1] = fore[p - 1]
    for i in range(p, q + 1):
        _fore_row(trial, i, trial_fore, trial_back, cand, lean, count, turn, into, home)
    u = trial[q]
    best, at, after = np.inf, 0, -1
    if q == n - 1:
        for c in range(count[u]):
            x = trial_fore[q, c] + turn[cand[u, c], home]
            if x < best:
                best, at = x, c
        return best, at, after
    v = trial[q + 1]
    tos = cand[v, :count[v]]
    for c in range(count[u]):
        row = turn[cand[u, c]]
        for d in range(count[v]):
            x = trial_fore[q, c] + row[tos[d]] + rest[q + 1, d]
            if x < best:
                best, at, after = x, c, d
    return best, at, after


@numba.njit(cache=True)
def adopt(order: IntArray, trial: IntArray, p: int, q: int, at: int, after: int,
          fore: FloatArray, back: IntArray, rest: FloatArray, trial_fore: FloatArray,
          trial_back: IntArray, valid: IntArray, pick: IntArray, cand: IntArray,
          count: IntArray, turn: FloatArray) -> None:  # pragma: no cover
    """Make ``trial`` (priced by :func:`price_window`, which gave ``at`` and ``after``)
    the current order: its window joins ``fore``, and ``pick`` gets every MP's exact
    candidate."""
    fore[p:q + 1] = trial_fore[p:q + 1]
    back[p:q + 1] = trial_back[p:q + 1]
    order[:] = trial
    valid[0] = valid[1] = q + 1
    c = at
    pick[order[q]] = c
    for i in range(q, 1, -1):
        c = back[i, c]
        pick[order[i - 1]] = c
    if after < 0:
        return
    c = after
    pick[order[q + 1]] = c
    for i in range(q + 2, len(order)):
        u, v = order[i - 1], order[i]
        row = turn[cand[u, c]]
        best, c = np.inf, 0
        for d in range(count[v]):
            x = row[cand[v, d]] + rest[i, d]
            if x < best:
                best, c = x, d
        pick[v] = c
