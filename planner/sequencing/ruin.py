"""Ruin and recreate over places and head orientations together.

The joint search's local moves (:mod:`planner.sequencing.joint_moves`) move one MP or one run
at a time, so they stop where the tour measures a region's features in alternating
orientations: taking out any one stretch gains nothing until the others have gone too. This
search takes out many MPs at once (a region's nearest MPs, a stretch of the tour, or a whole
orientation run), puts each back where, in whichever of its candidates, it adds least, and
then gives every MP its exact orientation for the new order (the dynamic programme of
:func:`planner.probe.orientations.assign_orientations`, here over the rotation table). A new
tour is kept when it is cheaper, or, as in simulated annealing, when it is dearer by little
while the temperature lasts: the temperature is ``temperature`` times the median of the
worsening steps seen so far, falling linearly to zero over the search.

Written here, not taken from a library: a packaged TSP or GTSP solver (OR-Tools, PyVRP)
prices a leg by one matrix, while a move here changes the orientations of the MPs beside
it through the exact assignment, and the candidates of every MP (tens each) would make their
node sets tens of times larger than the tour.
"""

from __future__ import annotations

import time
from collections.abc import Sequence

import numba
import numpy as np
import numpy.typing as npt

from planner.arrays import FloatArray, IntArray
from planner.config import PlanConfig
from planner.probe.orientations import Turns, touch_cost
from planner.probe.pose import Pose
from planner.sequencing.joint_moves import nearest_on_tour
from planner.sequencing.stop import passed

WAYS = 3
"""The ways a step chooses its MPs: a region, a stretch, a run."""

REMOVED = (3, 40)
"""Fewest and most MPs one step takes out (a region's nearest at most :data:`REMOVED`\\ [1])."""

BROKEN = 1e9
"""What a leg without a local path counts as when a step fills it (s): any finite place
beats it."""

STEPS_WITHOUT_DEADLINE = 2000
"""Steps of a search given no deadline (a plan stopped by iterations: repeatable)."""


@numba.njit(cache=True)
def _assign(order: IntArray, cand: IntArray, lean: FloatArray, count: IntArray,
            turn: FloatArray, home: int, pick: IntArray) -> float:  # pragma: no cover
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
        for c in range(count[v]):
            best, at = np.inf, 0
            for a in range(count[u]):
                x = cost[a] + turn[cand[u, a], cand[v, c]]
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


class _Tables:
    """Per node its candidates' indices in the rotation table and their touch costs, as
    (N, widest) arrays for the kernel, and each MP's nearest on the tour."""

    def __init__(self, tour: list[int], choices: Sequence[Sequence[Pose]],
                 translation: FloatArray, home_angles: tuple[float, float],
                 config: PlanConfig) -> None:
        self.turns = Turns(choices, [home_angles], config)
        self.home = self.turns.index[home_angles]
        size = len(translation)
        width = max(len(choices[v - 1]) for v in tour if v)
        self.cand = np.zeros((size, width), dtype=np.int64)
        self.lean = np.zeros((size, width))
        self.count = np.zeros(size, dtype=np.int64)
        for v in tour:
            if v:
                c = choices[v - 1]
                self.cand[v, :len(c)] = self.turns.of([p.angles for p in c
                                                       if p.angles is not None])
                self.lean[v, :len(c)] = [touch_cost(p, config) for p in c]
                self.count[v] = len(c)
        mps = np.array([v for v in tour if v], dtype=np.int64)
        self.near = dict(zip(mps.tolist(), nearest_on_tour(translation, mps, REMOVED[1]),
                             strict=True))
        self.translation = translation

    def price(self, order: IntArray, pick: IntArray) -> float:
        """``order``'s translation plus its exact rotation and touch costs (``pick`` set)."""
        t = self.translation[order, np.roll(order, -1)].sum()
        return float(t) + _assign(order, self.cand, self.lean, self.count,
                                  self.turns.time, self.home, pick)

    def insert(self, line: list[int], at: list[int], v: int, pick: IntArray) -> bool:
        """Put ``v`` into ``line`` (table indices ``at``) where, in whichever candidate,
        it adds least; False when no place is finite."""
        nodes, here = np.array(line), np.array(at)
        after, there = np.roll(nodes, -1), np.roll(here, -1)
        t, turn = self.translation, self.turns.time
        c = self.cand[v, :self.count[v]]
        # a gap the ruin left without a local path is worth filling first
        now = np.where(np.isfinite(t[nodes, after]), t[nodes, after], BROKEN)
        gap = t[nodes, v] + t[v, after] - now - turn[here, there]
        cost = (gap[:, None] + turn[here][:, c] + turn[c][:, there].T
                + self.lean[v, :len(c)][None])
        best = int(np.argmin(cost))
        if not np.isfinite(cost.flat[best]):
            return False
        g, k = divmod(best, len(c))
        line.insert(g + 1, v)
        at.insert(g + 1, int(c[k]))
        pick[v] = k
        return True


def _ruin(order: IntArray, pick: IntArray, tables: _Tables,
          rng: np.random.Generator) -> set[int]:
    """The MPs one step takes out: a region's nearest, a stretch of the tour, or the run
    (one orientation) that holds a random place."""
    size = int(rng.integers(REMOVED[0], REMOVED[1] + 1))
    way = rng.integers(WAYS)
    if way == 0:
        seed = int(order[rng.integers(1, len(order))])
        return set(tables.near[seed][:size].tolist()) | {seed}
    if way == 1:
        start = int(rng.integers(1, max(2, len(order) - size)))
        return set(order[start:start + size].tolist())
    angle = tables.cand[order, pick[order]]
    place = int(rng.integers(1, len(order)))
    lo = hi = place
    while lo > 1 and angle[lo - 1] == angle[place]:
        lo -= 1
    while hi + 1 < len(order) and angle[hi + 1] == angle[place]:
        hi += 1
    return set(order[lo:hi + 1].tolist())


def ruin_and_recreate(tour: Sequence[int], chosen: Sequence[Pose],
                      choices: Sequence[Sequence[Pose]], translation: FloatArray,
                      home_angles: tuple[float, float], config: PlanConfig,
                      deadline: float | None = None, seed: int = 0,
                      temperature: float = 0.3, steps: int | None = None
                      ) -> tuple[list[int], list[Pose]]:
    """The cheapest tour and orientations the search finds from ``tour`` (never dearer:
    its own exact orientations are the first kept).

    Parameters
    ----------
    tour : sequence of int
        Matrix nodes from home (0); every MP on it has candidates.
    chosen : sequence of Pose
        Per MP, its pose now (those off the tour are returned as they are).
    choices : sequence of sequences of Pose
        Per MP, its candidates.
    translation : (N, N) float
        Translation time between nodes (inf where no local path).
    home_angles : (A, B)
    config : PlanConfig
    deadline : float, optional
        ``time.monotonic()`` at which the search ends; without one it takes ``steps``.
    seed : int
    temperature : float
        The annealing temperature's start, as a multiple of the median worsening step.
    steps : int, optional
        Most steps (default :data:`STEPS_WITHOUT_DEADLINE` without a deadline, else
        unlimited).

    Returns
    -------
    tour : list of int
        From home.
    chosen : list of Pose
    """
    start = [int(v) for v in tour]
    if len(start) < 3:
        return start, list(chosen)
    tables = _Tables(start, choices, translation, home_angles, config)
    rng = np.random.default_rng(seed)
    limit = steps if steps is not None else (STEPS_WITHOUT_DEADLINE if deadline is None
                                             else np.iinfo(np.int64).max)
    order = np.array(start, dtype=np.int64)
    pick = np.zeros(len(translation), dtype=np.int64)
    cost = tables.price(order, pick)
    best, best_order, best_pick = cost, order.copy(), pick.copy()
    worse: list[float] = []
    began = time.monotonic()
    step = 0
    while step < limit and not passed(deadline) and np.isfinite(cost):
        step += 1
        trial, trial_pick = _recreate(order, pick, tables, rng)
        if trial is None:
            continue
        value = tables.price(trial, trial_pick)
        if value > cost:
            worse.append(value - cost)
        heat = temperature * float(np.median(worse[-200:])) if worse else 0.0
        heat *= _left(step, limit, began, deadline)
        if value < cost or (heat > 0 and rng.random() < np.exp(-(value - cost) / heat)):
            order, pick, cost = trial, trial_pick, value
            if cost < best:
                best, best_order, best_pick = cost, order.copy(), pick.copy()
    poses = list(chosen)
    for v in best_order[1:]:
        poses[v - 1] = choices[v - 1][int(best_pick[v])]
    return best_order.tolist(), poses


def _recreate(order: IntArray, pick: IntArray, tables: _Tables, rng: np.random.Generator
              ) -> tuple[IntArray | None, IntArray]:
    """One step's tour: :func:`_ruin`'s MPs out, each put back in a random order where it
    adds least (None when one has no finite place)."""
    out = _ruin(order, pick, tables, rng)
    line = [int(v) for v in order if int(v) not in out]
    at = [tables.home if v == 0 else int(tables.cand[v, pick[v]]) for v in line]
    trial_pick = pick.copy()
    for v in rng.permutation(sorted(out)):
        if not tables.insert(line, at, int(v), trial_pick):
            return None, trial_pick
    return np.array(line, dtype=np.int64), trial_pick


def _left(step: int, limit: int, began: float, deadline: float | None) -> float:
    """The share of the search still to come: of its time, else of its steps."""
    if deadline is not None:
        span = deadline - began
        return max(0.0, (deadline - time.monotonic()) / span) if span > 0 else 0.0
    return max(0.0, 1.0 - step / limit)


def assigned_cost(order: npt.ArrayLike, choices: Sequence[Sequence[Pose]],
                  translation: FloatArray, home_angles: tuple[float, float],
                  config: PlanConfig) -> float:
    """``order``'s translation plus the rotation and touch costs of its exact orientations
    (what :func:`ruin_and_recreate` minimises)."""
    tour = [int(v) for v in np.asarray(order)]
    tables = _Tables(tour, choices, translation, home_angles, config)
    return tables.price(np.array(tour, dtype=np.int64), np.zeros(len(translation), np.int64))
