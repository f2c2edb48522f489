"""The assignment's prefix and suffix tables: a step priced over its window costs what the
whole dynamic programme says, and a kept step's orientations achieve that cost."""

from __future__ import annotations

import itertools

import numpy as np

from planner.probe.head import index_grid
from planner.probe.orientations import assign_orientations, touch_cost
from planner.probe.pose import Pose
from planner.sequencing import ruin_steps
from planner.sequencing.assign_tables import adopt, extend, price_window, window
from planner.sequencing.ruin import _Tables
from tests.planner.sequencing.brute import CFG, HOME


def _instance(rng: np.random.Generator, n: int) -> tuple[np.ndarray, list[list[Pose]]]:
    """Home and ``n`` MPs at random places, each with one to eight random orientations of
    the index grid, leaning by up to 60 deg (so touches cost something too)."""
    grid = index_grid(CFG.probe)
    places = rng.uniform(0, 400, size=(n + 1, 3))
    translation = np.linalg.norm(places[:, None] - places[None], axis=2) / CFG.speed
    choices = [[Pose((float(a), float(b)), float(rng.uniform(0, 60)))
                for a, b in grid[rng.choice(len(grid), int(rng.integers(1, 9)), replace=False)]]
               for _ in range(n)]
    return translation, choices


def _reference(order: np.ndarray, choices: list[list[Pose]], tables: _Tables) -> float:
    """The rotation and touch cost of ``order`` by the numpy dynamic programme (its picks,
    priced leg by leg on the rotation table)."""
    tour = [int(v) for v in order]
    picks = assign_orientations(tour, choices, HOME, CFG)
    rows = [tables.home, *(tables.turns.index[choices[v - 1][k].angles]
                           for v, k in zip(tour[1:], picks, strict=True)), tables.home]
    turns = sum(float(tables.turns.time[a, b]) for a, b in itertools.pairwise(rows))
    return turns + sum(touch_cost(choices[v - 1][k], CFG)
                       for v, k in zip(tour[1:], picks, strict=True))


def _picked_cost(order: np.ndarray, pick: np.ndarray, tables: _Tables) -> float:
    """What ``pick`` costs along ``order`` in rotation and touches."""
    rows = [tables.home, *(tables.cand[v, pick[v]] for v in order[1:]), tables.home]
    turns = sum(float(tables.turns.time[a, b]) for a, b in itertools.pairwise(rows))
    return turns + sum(float(tables.lean[v, pick[v]]) for v in order[1:])


def _trial(rng: np.random.Generator, order: np.ndarray) -> np.ndarray:
    """A stretch moved elsewhere (the search's own move) or a random stretch shuffled."""
    if rng.random() < 0.5:
        return ruin_steps._reshaped(order)
    trial = order.copy()
    i, j = sorted(rng.integers(1, len(order), size=2).tolist())
    trial[i:j + 1] = rng.permutation(trial[i:j + 1])
    return trial


def test_a_window_priced_from_the_tables_costs_what_the_whole_programme_says() -> None:
    """400 trials on a tour of 25 MPs, half of them kept: each trial's price from the
    tables equals the numpy programme's over the whole trial, and every kept trial's
    orientations are candidates that cost exactly that price."""
    rng = np.random.default_rng(21)
    ruin_steps.seed_steps(21)
    translation, choices = _instance(rng, 25)
    order = np.array([0, *rng.permutation(np.arange(1, 26))], dtype=np.int64)
    t = _Tables(order.tolist(), choices, translation, HOME, CFG)
    n, width = len(order), t.cand.shape[1]
    fore, rest, trial_fore = np.empty((n, width)), np.empty((n, width)), np.empty((n, width))
    back, trial_back = np.zeros((n, width), np.int64), np.zeros((n, width), np.int64)
    valid, pick = np.array([1, n]), np.zeros(n, dtype=np.int64)
    kept = 0
    for _ in range(400):
        trial = _trial(rng, order)
        p, q = window(order, trial)
        if p > q:
            continue
        assert (trial[:p] == order[:p]).all() and (trial[q + 1:] == order[q + 1:]).all()
        extend(order, p, q, fore, back, rest, valid, t.cand, t.lean, t.count,
               t.turns.time, t.into, t.home)
        value, at, after = price_window(trial, p, q, fore, rest, trial_fore, trial_back,
                                        t.cand, t.lean, t.count, t.turns.time, t.into, t.home)
        np.testing.assert_allclose(value, _reference(trial, choices, t), atol=1e-9)
        if rng.random() < 0.5:
            adopt(order, trial, p, q, at, after, fore, back, rest, trial_fore, trial_back,
                  valid, pick, t.cand, t.count, t.turns.time)
            assert (order == trial).all()
            assert all(0 <= pick[v] < t.count[v] for v in order[1:])
            np.testing.assert_allclose(_picked_cost(order, pick, t), value, atol=1e-9)
            kept += 1
    assert kept > 150


def test_the_search_state_is_the_exact_price_of_its_tours() -> None:
    """3,000 compiled steps on 40 MPs: the current and best costs the steps carry equal the
    whole programme's price of the current and best tours, and the best tour's
    orientations achieve its cost."""
    rng = np.random.default_rng(8)
    translation, choices = _instance(rng, 40)
    start = [0, *rng.permutation(np.arange(1, 41)).tolist()]
    t = _Tables(start, choices, translation, HOME, CFG)
    order = np.array(start, dtype=np.int64)
    pick = np.zeros(len(translation), dtype=np.int64)
    cost = t.price(order, pick)
    best = (order.copy(), pick.copy())
    state, worse = np.array([cost, cost, 0.0]), np.zeros(ruin_steps.MEDIAN_OF)
    ruin_steps.seed_steps(8)
    t.run(order, pick, best, state, worse, 3000, np.array([1.0, 0.0]), 0.3, 0.25)
    assert state[1] < cost - 1.0  # the steps found something (so the check below is real)
    moves = sum(translation[u, w] for u, w in zip(best[0], np.roll(best[0], -1), strict=True))
    np.testing.assert_allclose(state[1], t.price(best[0].copy(), pick.copy()), atol=1e-9)
    np.testing.assert_allclose(state[1], moves + _picked_cost(best[0], best[1], t), atol=1e-9)
    np.testing.assert_allclose(state[0], t.price(order.copy(), pick.copy()), atol=1e-9)


def _synthetic(rng: np.random.Generator, mps: int, angles: int, width: int
               ) -> tuple[np.ndarray, ...]:
    """Tables without geometry: turns and touch costs of a few whole seconds (many exact
    ties), up to ``width`` candidates per MP; home is row 0."""
    turn = rng.integers(0, 4, size=(angles, angles)).astype(float)
    np.fill_diagonal(turn, 0.0)
    lean = rng.integers(0, 3, size=(mps + 1, width)).astype(float)
    count = rng.integers(1, width + 1, size=mps + 1)
    count[0] = 0
    cand = np.zeros((mps + 1, width), dtype=np.int64)
    for v in range(1, mps + 1):
        cand[v, :count[v]] = rng.choice(np.arange(1, angles), count[v], replace=False)
    return cand, lean, count, turn, np.ascontiguousarray(turn.T)


def _edge_trial(rng: np.random.Generator, order: np.ndarray) -> np.ndarray:
    """A trial at the tour's edges: the first two places swapped, the last two, the first
    with the last, the whole tour reversed, or no change at all."""
    trial = order.copy()
    kind = int(rng.integers(5))
    if kind == 0:
        trial[1], trial[2] = trial[2], trial[1]
    elif kind == 1:
        trial[-1], trial[-2] = trial[-2], trial[-1]
    elif kind == 2:
        trial[1], trial[-1] = trial[-1], trial[1]
    elif kind == 3:
        trial[1:] = trial[1:][::-1]
    return trial


def test_windows_at_the_tours_ends_and_tied_costs_price_as_the_whole_programme() -> None:
    """600 trials on 15 MPs whose turns tie often, half of them at the tour's ends or no
    change at all: every price equals the compiled whole programme's
    (:func:`planner.sequencing.ruin_steps.assign`), an unchanged trial costs what the tour
    costs, and every kept trial's orientations achieve its price."""
    rng = np.random.default_rng(5)
    cand, lean, count, turn, into = _synthetic(rng, 15, 9, 5)
    order = np.array([0, *rng.permutation(np.arange(1, 16))], dtype=np.int64)
    n, width = len(order), cand.shape[1]
    fore, rest, trial_fore = np.empty((n, width)), np.empty((n, width)), np.empty((n, width))
    back, trial_back = np.zeros((n, width), np.int64), np.zeros((n, width), np.int64)
    valid, pick, scratch = np.array([1, n]), np.zeros(n, np.int64), np.zeros(n, np.int64)
    seen = {"first": 0, "last": 0, "same": 0}
    for _ in range(600):
        trial = _edge_trial(rng, order) if rng.random() < 0.5 else _trial(rng, order)
        p, q = window(order, trial)
        seen["first"] += p == 1
        seen["last"] += p <= q == n - 1
        seen["same"] += p > q
        extend(order, p, q, fore, back, rest, valid, cand, lean, count, turn, into, 0)
        value, at, after = price_window(trial, p, q, fore, rest, trial_fore, trial_back,
                                        cand, lean, count, turn, into, 0)
        want = ruin_steps.assign(trial, cand, lean, count, turn, into, 0, scratch)
        np.testing.assert_allclose(value, want, atol=1e-9)
        if rng.random() < 0.5:
            adopt(order, trial, p, q, at, after, fore, back, rest, trial_fore, trial_back,
                  valid, pick, cand, count, turn)
            rows = [0, *(cand[v, pick[v]] for v in order[1:]), 0]
            got = sum(turn[a, b] for a, b in itertools.pairwise(rows))
            np.testing.assert_allclose(got + sum(lean[v, pick[v]] for v in order[1:]), value)
    assert min(seen.values()) >= 20
