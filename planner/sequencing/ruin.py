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
worsening steps seen so far, falling linearly to zero over the search (after an optional
hotter phase). A share of the steps instead moves a whole stretch of the tour elsewhere,
reversed or not: where the head sweeps B the wrong way round the tour, one such move
changes the sweep, and taking MPs out a few dozen at a time seldom does (300 DrivAer side
MPs, six seeds of 7 s from a tour of 1,727 s, with a hot phase: 1,468-1,715 s with them,
five of six under 1,522 s; 1,536-1,716 s without them). The steps run compiled
(:mod:`planner.sequencing.ruin_steps`); :func:`ruin_side_by_side` runs a search per worker.

Written here, not taken from a library: a packaged TSP or GTSP solver (OR-Tools, PyVRP)
prices a leg by one matrix, while a move here changes the orientations of the MPs beside
it through the exact assignment, and the candidates of every MP (tens each) would make their
node sets tens of times larger than the tour.
"""

from __future__ import annotations

import time
from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np
import numpy.typing as npt

from planner.arrays import FloatArray, IntArray
from planner.config import PlanConfig
from planner.parallel import map_in_workers
from planner.probe.orientations import Turns, touch_cost
from planner.probe.pose import Pose
from planner.sequencing import ruin_steps
from planner.sequencing.joint_moves import nearest_on_tour
from planner.sequencing.stop import passed

REMOVED = (3, 40)
"""Fewest and most MPs one step takes out (a region's nearest at most :data:`REMOVED`\\ [1])."""

STEPS_WITHOUT_DEADLINE = 2000
"""Steps of a search given no deadline (a plan stopped by iterations: repeatable)."""

RESHAPE = 0.25
"""The share of steps that move a whole stretch of the tour elsewhere (reversed or not)
instead of ruining it (with a hot phase, the module's note's instance and seeds, while those
steps still set the temperature: 0.5 gave 1,677-1,727 s, 0.25 1,472-1,727 s)."""

CHUNK_SECONDS = 0.05
"""About how long the compiled steps run between two looks at the clock (s)."""


class _Tables:
    """Per node its candidates' indices in the rotation table and their touch costs, as
    (N, widest) arrays for the compiled steps, and each MP's nearest on the tour, nearest
    first."""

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
        self.near = np.full((size, min(REMOVED[1], len(mps))), -1, dtype=np.int64)
        rows = nearest_on_tour(translation, mps, REMOVED[1])
        both = translation[mps[:, None], rows] + translation[rows, mps[:, None]]
        self.near[mps] = np.take_along_axis(rows, np.argsort(both, axis=1), axis=1)
        self.translation = np.ascontiguousarray(translation, dtype=np.float64)
        self.into = np.ascontiguousarray(self.turns.time.T)

    def price(self, order: IntArray, pick: IntArray) -> float:
        """``order``'s translation plus its exact rotation and touch costs (``pick`` set)."""
        return float(ruin_steps.price(order, pick, self.cand, self.lean, self.count,
                                      self.turns.time, self.into, self.home,
                                      self.translation))

    def run(self, order: IntArray, pick: IntArray, best: tuple[IntArray, IntArray],
            state: FloatArray, worse: FloatArray, steps: int, left: FloatArray,
            temperature: float, reshape: float) -> None:
        """:func:`planner.sequencing.ruin_steps.run_steps` on these tables."""
        ruin_steps.run_steps(order, pick, best[0], best[1], state, worse, steps, left,
                             temperature, self.cand, self.lean, self.count,
                             self.turns.time, self.into, self.home, self.translation,
                             self.near, REMOVED[0], REMOVED[1], reshape)


def ruin_and_recreate(tour: Sequence[int], chosen: Sequence[Pose],
                      choices: Sequence[Sequence[Pose]], translation: FloatArray,
                      home_angles: tuple[float, float], config: PlanConfig,
                      deadline: float | None = None, seed: int = 0,
                      temperature: float = 0.3, steps: int | None = None,
                      hot: tuple[float, float] = (0.0, 0.0), reshape: float = RESHAPE
                      ) -> tuple[list[int], list[Pose]]:
    """The cheapest tour and orientations the search finds from ``tour`` (never dearer:
    its own exact orientations are the first kept).

    With ``hot`` = (share, temperature) the search first anneals that share of its time
    (or steps) at that temperature, then the rest at ``temperature`` from the best tour the
    hot phase found: a hot phase leaves a basin a cool one stays in.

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
    hot : (float, float)
        The hot phase's share of the search and its starting temperature (share 0: none).
    reshape : float
        The share of steps that move a stretch of the tour (:data:`RESHAPE`).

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
    limit = steps if steps is not None else (STEPS_WITHOUT_DEADLINE if deadline is None
                                             else np.iinfo(np.int64).max)
    order = np.array(start, dtype=np.int64)
    pick = np.zeros(len(translation), dtype=np.int64)
    tables.price(order, pick)
    ruin_steps.seed_steps(seed)
    share, heat = hot
    if share > 0:
        began = time.monotonic()
        hot_deadline = None if deadline is None else began + share * (deadline - began)
        hot_limit = limit if deadline is not None else int(share * limit)
        order, pick = _anneal(tables, order, pick, hot_deadline, hot_limit, heat, reshape)
        limit = limit if deadline is not None else limit - hot_limit
    order, pick = _anneal(tables, order, pick, deadline, limit, temperature, reshape)
    poses = list(chosen)
    for v in order[1:]:
        poses[v - 1] = choices[v - 1][int(pick[v])]
    return order.tolist(), poses


def ruin_side_by_side(tour: Sequence[int], chosen: Sequence[Pose],
                      choices: Sequence[Sequence[Pose]], translation: FloatArray,
                      home_angles: tuple[float, float], config: PlanConfig,
                      deadline: float, seeds: Sequence[int], workers: int,
                      temperature: float = 0.3, hot: tuple[float, float] = (0.0, 0.0)
                      ) -> tuple[list[int], list[Pose]]:
    """:func:`ruin_and_recreate` from the same tour once per seed, in up to ``workers``
    processes at once until ``deadline`` (``time.monotonic()``, the same clock in every
    process), and the cheapest of their tours.

    Which local optimum one search ends in varies from seed to seed (on 300 DrivAer side
    MPs, 7 s each, from 1,472 to 1,727 s), and the joint search leaves the other cores idle.

    Parameters
    ----------
    tour, chosen, choices, translation, home_angles, config
        As for :func:`ruin_and_recreate`.
    deadline : float
        Every search's end: give as many ``seeds`` as ``workers`` (a seed without a process
        of its own would start after another has used the time).
    seeds : sequence of int
    workers : int
    temperature : float
    hot : (float, float)

    Returns
    -------
    tour : list of int
        The cheapest search's, from home.
    chosen : list of Pose
    """
    state = {"tour": [int(v) for v in tour], "chosen": list(chosen), "choices": choices,
             "translation": translation, "home": home_angles, "config": config,
             "deadline": deadline, "temperature": temperature, "hot": hot}
    found = list(map_in_workers(_ruin_one, list(seeds), state, workers))
    best = min(found, key=lambda f: f[0])
    return best[1], best[2]


def _ruin_one(state: Mapping[str, Any], seed: int) -> tuple[float, list[int], list[Pose]]:
    """One seed's :func:`ruin_and_recreate` for :func:`ruin_side_by_side`, with its cost."""
    order, poses = ruin_and_recreate(state["tour"], state["chosen"], state["choices"],
                                     state["translation"], state["home"], state["config"],
                                     state["deadline"], seed, state["temperature"],
                                     hot=state["hot"])
    cost = assigned_cost(order, state["choices"], state["translation"], state["home"],
                         state["config"])
    return cost, order, poses


def _anneal(tables: _Tables, order: IntArray, pick: IntArray, deadline: float | None,
            limit: int, temperature: float, reshape: float) -> tuple[IntArray, IntArray]:
    """The best tour and orientations of one annealing from ``order`` (``pick`` its exact
    orientations), ``limit`` steps or until ``deadline``."""
    cost = tables.price(order, pick)
    best = (order.copy(), pick.copy())
    state = np.array([cost, cost, 0.0])  # the current cost, the best, worsening steps seen
    worse = np.zeros(ruin_steps.MEDIAN_OF)
    began, step, chunk = time.monotonic(), 0, 1
    while step < limit and not passed(deadline) and np.isfinite(state[0]):
        now = min(chunk, limit - step)
        t = time.monotonic()
        share = _left(step, limit, began, deadline)
        after = share if deadline is not None else _left(step + now, limit, began, None)
        tables.run(order, pick, best, state, worse, int(now), np.array([share, after]),
                   temperature, reshape)
        step += now
        spent = time.monotonic() - t
        # as many steps as fill the chunk's time, at most twice the last chunk's (steps
        # alone, without a deadline, give the same search whatever the chunks)
        chunk = max(1, min(2 * now, int(now * CHUNK_SECONDS / spent) if spent > 0 else 2 * now))
    return best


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
