"""What one ruin-and-recreate step costs, and what pricing only its window saves.

For the example (543 MPs, the CLI's defaults) and, with ``--drivaer``, ``--mps`` MPs on the
DrivAer body's -Y side (a horizontal arm): the time matrix and every MP's candidate
orientations as a plan makes them, a start tour on the translation plus each pair's least
rotation (the joint search's first tour, ``--solve`` s), then ``--trials`` of the search's
own steps (:func:`planner.sequencing.ruin_steps._recreated` and ``_reshaped``, a quarter
of them) from that tour, kept as the search keeps them (annealed: hot for the first half,
a stretch move only when cheaper). Every trial is priced twice in the same process, each
function loaded before the timing: by the whole dynamic programme
(:func:`planner.sequencing.ruin_steps.price`, as every step was priced before c4215dc) and
from the tables over the places it changed (:mod:`planner.sequencing.assign_tables`, as
the steps are now), the tables' filling and a kept trial's adoption counted on the window's
side. Prints the mean milliseconds of each, their ratio, the largest difference between the
two prices (0 up to rounding; inf where only one is infinite), the mean share of the tour a
trial changed, and then the compiled search's own milliseconds per step over ``--trials``
steps (``ruin_and_recreate``, hot phase as the plan's, its set-up included). Run:
``.venv/bin/python bench/bench_ruin_steps.py [--drivaer] [--mps 300] [--trials 3000]``.
"""

from __future__ import annotations

import argparse
import time

import numba
import numpy as np
from scenes import search_instances

from planner.config import PlanConfig
from planner.pipeline import SearchBudget
from planner.sequencing import ruin_steps
from planner.sequencing.assign_tables import adopt, extend, price_window, window
from planner.sequencing.ruin import REMOVED, RESHAPE, _Tables, ruin_and_recreate


@numba.njit(cache=True)
def _moves(order: np.ndarray, translation: np.ndarray) -> float:
    """The translation round ``order`` (compiled, as the whole programme's price sums it)."""
    total = 0.0
    for i in range(len(order)):
        total += translation[order[i], order[(i + 1) % len(order)]]
    return total


class _Annealing:
    """The search's acceptance: a cheaper trial always; a dearer ruin now and then, at a
    temperature of ``hot`` times the median of the last worsenings for the first half,
    then ``cool`` times it, each falling linearly; a stretch move only when cheaper."""

    def __init__(self, trials: int, hot: float, cool: float, seed: int) -> None:
        self.trials, self.hot, self.cool = trials, hot, cool
        self.worse: list[float] = []
        self.rng = np.random.default_rng(seed)

    def keeps(self, k: int, value: float, cost: float, reshaping: bool) -> bool:
        """Whether trial ``k`` (cost ``value``, the current ``cost``) is kept."""
        if value < cost:
            return True
        if reshaping or not np.isfinite(value):
            return False
        self.worse.append(value - cost)
        half = self.trials / 2
        scale, share = ((self.hot, 1 - k / half) if k < half
                        else (self.cool, 1 - (k - half) / half))
        heat = scale * float(np.median(self.worse[-ruin_steps.MEDIAN_OF:])) * share
        return heat > 0 and bool(self.rng.random() < np.exp(-(value - cost) / heat))


def _compare(name: str, tour: list[int], choices: list, translation: np.ndarray,
             config: PlanConfig, trials: int) -> None:
    t = _Tables(tour, choices, translation, config.home_angles, config)
    order = np.array(tour, dtype=np.int64)
    pick = np.zeros(len(translation), dtype=np.int64)
    cost = t.price(order, pick)
    n, width = len(order), t.cand.shape[1]
    tables = (np.empty((n, width)), np.zeros((n, width), np.int64), np.empty((n, width)))
    trial_tables = (np.empty((n, width)), np.zeros((n, width), np.int64))
    valid = np.array([1, n])
    args = (t.cand, t.lean, t.count, t.turns.time, t.into, t.home)
    _warm(order, tables, trial_tables, args, t)
    budget = SearchBudget()
    accept = _Annealing(trials, budget.ruin_hot_temperature, budget.ruin_temperature, 0)
    whole = part = 0.0
    diff, changed, priced, kept = 0.0, 0.0, 0, 0
    ruin_steps.seed_steps(0)
    for k in range(trials):
        trial_pick = pick.copy()
        reshaping = accept.rng.random() < RESHAPE
        if reshaping:
            trial = ruin_steps._reshaped(order)
        else:
            trial = ruin_steps._recreated(order, pick, trial_pick, *args[:4], t.home,
                                          t.translation, t.near, REMOVED[0], REMOVED[1])
        p, q = window(order, trial) if len(trial) else (n, n - 1)
        if p > q:
            continue
        s = time.perf_counter()
        full = ruin_steps.price(trial, trial_pick, *args, t.translation)
        m = time.perf_counter()
        extend(order, p, q, *tables, valid, *args)
        turning, at, after = price_window(trial, p, q, tables[0], tables[2], *trial_tables,
                                          *args)
        value = turning + _moves(trial, t.translation)
        e = time.perf_counter()
        whole, part = whole + (m - s), part + (e - m)
        if accept.keeps(k, full, cost, reshaping):
            s = time.perf_counter()
            adopt(order, trial, p, q, at, after, *tables, *trial_tables, valid, pick,
                  t.cand, t.count, t.turns.time)
            part += time.perf_counter() - s
            cost, kept = full, kept + 1
        priced += 1
        changed += (q - p + 1) / (n - 1)
        diff = max(diff, 0.0 if full == value else abs(full - value))
    print(f"{name}: {priced} trials priced and {kept} kept; the whole programme "
          f"{1e3 * whole / priced:.3f} ms each, the window with its tables' upkeep "
          f"{1e3 * part / priced:.3f} ms ({part / whole:.3f}x); largest price difference "
          f"{diff:.2e} s; a trial changed {100 * changed / priced:.0f}% of the tour on "
          f"average; last tour {cost:.1f} s", flush=True)
    chosen = [c[0] if c else None for c in choices]
    s = time.perf_counter()
    ruin_and_recreate(tour, chosen, choices, translation, config.home_angles, config,
                      steps=trials, seed=0,
                      hot=(budget.ruin_hot_share, budget.ruin_hot_temperature))
    spent = time.perf_counter() - s
    print(f"  the search: {1e3 * spent / trials:.3f} ms a step over {trials} steps (its "
          f"tables' set-up included)", flush=True)


def _warm(order: np.ndarray, tables: tuple, trial_tables: tuple, args: tuple,
          t: _Tables) -> None:
    """Every priced function once on a trial that swaps two places (loaded from numba's
    cache before the timing starts), the tables left as they were."""
    trial = order.copy()
    trial[1], trial[2] = trial[2], trial[1]
    valid = np.array([1, len(order)])
    ruin_steps.price(trial, np.zeros(len(t.translation), np.int64), *args, t.translation)
    extend(order, 1, 2, *tables, valid, *args)
    price_window(trial, 1, 2, tables[0], tables[2], *trial_tables, *args)
    _moves(trial, t.translation)
    adopt(order.copy(), trial, 1, 2, 0, 0, *(a.copy() for a in tables),
          *trial_tables, valid, np.zeros(len(t.translation), np.int64), t.cand, t.count,
          t.turns.time)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--drivaer", action="store_true")
    ap.add_argument("--mps", type=int, default=300)
    ap.add_argument("--trials", type=int, default=3000)
    ap.add_argument("--solve", type=float, default=3.0)
    args = ap.parse_args()
    for name, tour, choices, translation, config in search_instances(args.drivaer, args.mps,
                                                                     args.solve):
        _compare(name, tour, choices, translation, config, args.trials)

if __name__ == "__main__":
    main()
