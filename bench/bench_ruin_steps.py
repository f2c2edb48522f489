"""What one ruin-and-recreate step costs, and what pricing only its window saves.

For the example (543 MPs, the CLI's defaults) and, with ``--drivaer``, ``--mps`` MPs on the
DrivAer body's -Y side (a horizontal arm): the time matrix and every MP's candidate
orientations as a plan makes them, a start tour on the translation plus each pair's least
rotation (the joint search's first tour, ``--solve`` s), then ``--trials`` of the search's
own steps (:func:`planner.sequencing.ruin_steps._recreated` and ``_reshaped``, a quarter
of them) from that tour, each kept when cheaper. Every trial is priced twice in the same
process: by the whole dynamic programme (:func:`planner.sequencing.ruin_steps.price`, as
every step did before c4215dc) and from the tables over the places it changed
(:mod:`planner.sequencing.assign_tables`, as the steps do now). Prints the mean
milliseconds of each, their ratio, the largest difference between the two prices (0 up to
rounding), the mean share of the tour a trial changed, and then the compiled search's own
milliseconds per step over ``--trials`` steps (``ruin_and_recreate``, hot phase as the
plan's). Run:
``.venv/bin/python bench/bench_ruin_steps.py [--drivaer] [--mps 300] [--trials 3000]``.
"""

from __future__ import annotations

import argparse
import time

import numpy as np
from scenes import drivaer_side

from planner.config import PlanConfig
from planner.example import example
from planner.geometry.body import Body
from planner.machine import head_frame
from planner.paths.matrix import build_time_matrix, prepare
from planner.pipeline import SearchBudget
from planner.points import MPSet
from planner.probe.orientations import least_rotation, orientation_candidates
from planner.sequencing import MaxRuntime, TourProblem, ruin_steps, solve
from planner.sequencing.assign_tables import adopt, extend, price_window, window
from planner.sequencing.ruin import REMOVED, RESHAPE, _Tables, ruin_and_recreate


def _instance(body: Body, mps: MPSet, config: PlanConfig, seconds: float
              ) -> tuple[list[int], list, np.ndarray]:
    """A start tour, every MP's candidates and the translation matrix, as a plan has them."""
    checker = prepare(body, config, workers=2)
    tm = build_time_matrix(checker, mps, config, workers=2)
    frame = head_frame(config.machine, mps.normals)
    cands = orientation_candidates(tm.points[1:], mps, tm.poses, config, checker.bvh, frame,
                                   workers=2)
    least = least_rotation(cands.poses, config.home_angles, config)
    nodes = [0, *(v + 1 for v, c in enumerate(cands.poses) if c)]
    index = np.array(nodes)
    costs = (tm.translation + least)[np.ix_(index, index)]
    tour = solve(TourProblem(costs), stop=MaxRuntime(seconds)).tour
    return [nodes[int(k)] for k in tour], cands.poses, tm.translation


def _compare(name: str, tour: list[int], choices: list, translation: np.ndarray,
             config: PlanConfig, trials: int) -> None:
    t = _Tables(tour, choices, translation, config.home_angles, config)
    order = np.array(tour, dtype=np.int64)
    pick = np.zeros(len(translation), dtype=np.int64)
    cost = t.price(order, pick)
    n, width = len(order), t.cand.shape[1]
    fore, rest, trial_fore = np.empty((n, width)), np.empty((n, width)), np.empty((n, width))
    back, trial_back = np.zeros((n, width), np.int64), np.zeros((n, width), np.int64)
    valid = np.array([1, n])
    args = (t.cand, t.lean, t.count, t.turns.time, t.into, t.home)
    whole = part = 0.0
    diff, changed, priced = 0.0, 0.0, 0
    ruin_steps.seed_steps(0)
    rng = np.random.default_rng(0)
    for _ in range(trials):
        trial_pick = pick.copy()
        if rng.random() < RESHAPE:
            trial = ruin_steps._reshaped(order)
        else:
            trial = ruin_steps._recreated(order, pick, trial_pick, *args[:4], t.home,
                                          t.translation, t.near, REMOVED[0], REMOVED[1])
        if len(trial) == 0:
            continue
        p, q = window(order, trial)
        if p > q:
            continue
        s = time.perf_counter()
        full = ruin_steps.price(trial, trial_pick, *args, t.translation)
        m = time.perf_counter()
        extend(order, p, q, fore, back, rest, valid, *args)
        turning, at, after = price_window(trial, p, q, fore, rest, trial_fore, trial_back,
                                          *args)
        moves = float(t.translation[trial, np.roll(trial, -1)].sum())
        e = time.perf_counter()
        whole, part = whole + (m - s), part + (e - m)
        priced += 1
        changed += (q - p + 1) / (n - 1)
        if np.isfinite(full):
            diff = max(diff, abs(full - (turning + moves)))
        if full < cost:
            adopt(order, trial, p, q, at, after, fore, back, rest, trial_fore, trial_back,
                  valid, pick, t.cand, t.count, t.turns.time)
            cost = full
    print(f"{name}: {priced} trials priced, the whole programme {1e3 * whole / priced:.3f} "
          f"ms each, the window {1e3 * part / priced:.3f} ms ({part / whole:.3f}x); "
          f"largest price difference {diff:.2e} s; a trial changed {100 * changed / priced:.0f}% "
          f"of the tour on average; kept tour {cost:.1f} s", flush=True)
    budget = SearchBudget()
    chosen = [c[0] if c else None for c in choices]
    s = time.perf_counter()
    ruin_and_recreate(tour, chosen, choices, translation, config.home_angles, config,
                      steps=trials, seed=0,
                      hot=(budget.ruin_hot_share, budget.ruin_hot_temperature))
    spent = time.perf_counter() - s
    print(f"  the search: {1e3 * spent / trials:.3f} ms a step over {trials} steps", flush=True)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--drivaer", action="store_true")
    ap.add_argument("--mps", type=int, default=300)
    ap.add_argument("--trials", type=int, default=3000)
    ap.add_argument("--solve", type=float, default=3.0)
    args = ap.parse_args()
    body, mps = example()
    config = PlanConfig()
    _compare(f"example, {len(mps)} MPs, the CLI's defaults",
             *_instance(body, mps, config, args.solve), config, args.trials)
    if args.drivaer:
        car, side, config = drivaer_side(args.mps)
        _compare(f"DrivAer -Y side, {len(side)} MPs, horizontal_arm",
                 *_instance(car, side, config, args.solve), config, args.trials)


if __name__ == "__main__":
    main()
