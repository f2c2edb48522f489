"""Ruin and recreate over places and orientations: the optimum on small instances, never a
dearer tour, and tours the one-at-a-time moves cannot reach."""

from __future__ import annotations

import time

import numpy as np
import pytest

from planner.sequencing import ruin_steps
from planner.sequencing.joint_moves import improve
from planner.sequencing.ruin import assigned_cost, ruin_and_recreate, ruin_side_by_side
from tests.planner.sequencing.brute import CFG, HOME, best_tour, instance


def _start(rng: np.random.Generator, n: int) -> list[int]:
    return [0, *rng.permutation(np.arange(1, n + 1)).tolist()]


def test_ruin_and_recreate_reaches_the_brute_force_optimum_on_small_instances() -> None:
    """12 random instances of 6 MPs (one to three orientations each), from a random tour,
    300 steps: the tour's exact cost equals the best of all 720 orders on at least 11."""
    rng = np.random.default_rng(11)
    hits = 0
    for k in range(12):
        translation, choices = instance(rng, 6)
        chosen = [c[0] for c in choices]
        order, _ = ruin_and_recreate(_start(rng, 6), chosen, choices, translation, HOME,
                                     CFG, seed=k, steps=300)
        got = assigned_cost(order, choices, translation, HOME, CFG)
        best = best_tour(translation, choices)
        assert got >= best - 1e-6  # no tour beats the brute force's
        hits += abs(got - best) < 1e-6
    assert hits >= 11


@pytest.mark.parametrize("hot", [(0.0, 0.0), (0.5, 3.0), (1.0, 50.0)])
def test_ruin_and_recreate_keeps_every_mp_in_one_of_its_candidates_and_is_never_dearer(
        hot: tuple[float, float]) -> None:
    """From a random tour of 12 MPs, with and without a hot phase (the last all hot): the
    same MPs, each pose one of the MP's candidates, the exact cost at most the start's;
    with no steps the start comes back with its exact orientations."""
    rng = np.random.default_rng(4)
    translation, choices = instance(rng, 12)
    chosen = [c[-1] for c in choices]
    start = _start(rng, 12)
    order, poses = ruin_and_recreate(start, chosen, choices, translation, HOME, CFG,
                                     seed=1, steps=200, hot=hot)
    assert order[0] == 0 and sorted(order) == list(range(13))
    assert all(poses[v - 1] in choices[v - 1] for v in order[1:])
    assert (assigned_cost(order, choices, translation, HOME, CFG)
            <= assigned_cost(start, choices, translation, HOME, CFG) + 1e-9)
    same, _ = ruin_and_recreate(start, chosen, choices, translation, HOME, CFG, steps=0,
                                hot=hot)
    assert same == start


def test_ruin_and_recreate_beats_the_one_at_a_time_moves_where_they_are_stuck() -> None:
    """20 random instances of 9 MPs: from the local optimum of the run and single-MP moves
    (each with its exact orientations), ruin and recreate is never dearer and cheaper on
    some."""
    rng = np.random.default_rng(5)
    cheaper = 0
    for k in range(20):
        translation, choices = instance(rng, 9)
        chosen = [c[0] for c in choices]
        order, poses = improve(_start(rng, 9), chosen, choices, translation, HOME, CFG)
        stuck = assigned_cost(order, choices, translation, HOME, CFG)
        again, _ = ruin_and_recreate(order, poses, choices, translation, HOME, CFG, seed=k,
                                     steps=300)
        got = assigned_cost(again, choices, translation, HOME, CFG)
        assert got <= stuck + 1e-9
        cheaper += got < stuck - 1e-3
    assert cheaper >= 3


def test_a_reshaping_step_moves_one_stretch_and_keeps_home_first() -> None:
    """500 of :func:`ruin_steps._reshaped`'s steps on a tour of 40: each a permutation with
    home first that is the tour with one stretch cut out and put back elsewhere, forwards
    or reversed (so that the rest keeps its order), and both directions occur."""
    ruin_steps.seed_steps(3)
    order = np.arange(41)
    reversed_seen = forwards_seen = 0
    for _ in range(500):
        got = ruin_steps._reshaped(order)
        assert got[0] == 0 and sorted(got.tolist()) == list(range(41))
        moved = [k for k in range(1, 41) if got[k] != k]
        if not moved:
            continue
        lo, hi = min(moved), max(moved)
        window = got[lo:hi + 1].tolist()
        # the window holds a run of consecutive numbers (the stretch) and the rest in order
        found = False
        for cut in range(len(window) + 1):
            for end in range(cut + 1, len(window) + 1):
                stretch, rest = window[cut:end], window[:cut] + window[end:]
                step = np.diff(stretch)
                if rest == sorted(rest) and (len(stretch) == 1 or abs(step).max() == 1) and (
                        (step == 1).all() or (step == -1).all()):
                    found = True
                    reversed_seen += len(stretch) > 1 and step[0] == -1
                    forwards_seen += len(stretch) > 1 and step[0] == 1
                    break
            if found:
                break
        assert found, got
    assert reversed_seen and forwards_seen


def test_ruin_side_by_side_keeps_the_cheapest_of_its_processes_searches() -> None:
    """Two seeds in two worker processes until a deadline 1.5 s away, from a random tour of
    30 MPs: back within seconds, the same MPs, each pose one of its candidates, and never
    dearer than the start."""
    rng = np.random.default_rng(6)
    translation, choices = instance(rng, 30)
    chosen = [c[0] for c in choices]
    start = _start(rng, 30)
    began = time.monotonic()
    order, poses = ruin_side_by_side(start, chosen, choices, translation, HOME, CFG,
                                     began + 1.5, [3, 4], workers=2)
    assert time.monotonic() - began < 10
    assert order[0] == 0 and sorted(order) == list(range(31))
    assert all(poses[v - 1] in choices[v - 1] for v in order[1:])
    got = assigned_cost(order, choices, translation, HOME, CFG)
    assert got <= assigned_cost(start, choices, translation, HOME, CFG) + 1e-9
