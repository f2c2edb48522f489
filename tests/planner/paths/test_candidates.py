"""The lazy matrix: a candidate graph's local paths first, every other pair when a tour would
use it (planner.paths.candidates)."""

from __future__ import annotations

import itertools
import pickle

import numpy as np
import pytest
from scipy.spatial.distance import cdist

from planner.config import PlanConfig
from planner.errors import InputError
from planner.paths.candidates import DISTANCE_NEIGHBOURS, candidate_pairs
from planner.paths.matrix import build_time_matrix, prepare, with_poses
from planner.pipeline import Problem, plan, sequence
from planner.points import MPSet
from planner.sequencing import MaxRuntime, tour_cost
from tests.scenes import mp, plate_with_wall

CFG = PlanConfig(home=(100.0, 0.0, 300.0), matrix="lazy", candidate_neighbours=2,
                 orientations="fixed")


def _grid() -> MPSet:
    """MPs on both sides of a 60 mm wall: every move across it needs dummy points, which
    its straight-line bound does not know."""
    records = [mp(f"P{x}_{y}", (x, y, 0), (0, 0, 1))
               for x in (20, 45, 70, 130, 155, 180) for y in (-40, -15, 15, 40)]
    records += [mp(f"W{y}", (100, y, 30), (-1, 0, 0)) for y in (-30, 0, 30)]
    return MPSet(records)


@pytest.fixture(scope="module")
def scene():
    body = plate_with_wall(60.0)
    mps = _grid()
    checker = prepare(body, CFG)
    full = build_time_matrix(checker, mps, CFG, workers=1, lazy=False)
    return body, mps, checker, full


def _lazy(scene):
    _, mps, checker, _ = scene
    return build_time_matrix(checker, mps, CFG, workers=1)


def test_each_node_gets_its_nearest_in_time_plus_rotation() -> None:
    """Brute force over all pairs: every node's k cheapest by straight-line time plus
    rotation, and its nearest by distance, are candidates; nothing else is."""
    rng = np.random.default_rng(3)
    points = rng.uniform(0, 1000, (40, 3))
    rotation = rng.uniform(0, 30, (40, 40))
    rotation = (rotation + rotation.T) / 2
    usable = np.ones(40, dtype=bool)
    usable[7] = False
    cfg = PlanConfig(home=(0.0, 0.0, 0.0))
    k = 3
    got = {tuple(p) for p in candidate_pairs(points, rotation, usable, cfg, k).tolist()}
    dist = cdist(points, points)
    cost = dist / cfg.speed + rotation
    want = set()
    nodes = [v for v in range(40) if usable[v]]
    for v in nodes:
        others = [w for w in nodes if w != v]
        for w in sorted(others, key=lambda w: cost[v, w])[:k]:
            want.add((min(v, w), max(v, w)))
        for w in sorted(others, key=lambda w: dist[v, w])[:DISTANCE_NEIGHBOURS]:
            want.add((min(v, w), max(v, w)))
    assert got == want
    assert all(7 not in p for p in got)


def test_a_lazy_matrix_computes_a_candidate_graph_not_every_pair(scene) -> None:
    """The candidate graph is a small share of the pairs; the rest are A_inf (unknown) in
    the times every conservative reader sees."""
    lazy = _lazy(scene)
    full = scene[3]
    assert lazy.book is not None
    assert lazy.stats.candidates == lazy.stats.pairs < full.stats.pairs / 2
    assert lazy.stats.all_pairs == full.stats.pairs
    unknown = ~lazy.book.known
    assert np.all(np.isinf(lazy.times[unknown]))
    known = lazy.book.known
    np.testing.assert_allclose(lazy.times[known], full.times[known])


def test_bounds_never_exceed_the_exact_legs(scene) -> None:
    """What the solver sees for a pair not computed is at most what the full matrix says,
    and exactly it for the pairs computed (so a tour of computed legs costs what it says)."""
    lazy = _lazy(scene)
    full = scene[3]
    nodes = np.arange(len(full.points))
    seen = lazy.optimistic(nodes)
    assert np.all(seen <= full.times + 1e-9)
    known = lazy.book.known
    np.testing.assert_allclose(seen[known], full.times[known])
    # the wall makes some bounds strictly optimistic
    assert np.any(seen[~known] < full.times[~known] - 0.1)


def test_a_leg_asked_for_is_computed_and_every_matrix_sharing_it_is_patched(scene) -> None:
    """local_path of a pair not known computes it (the full matrix's path); the times of
    the matrix and of one derived from it with other poses are both patched."""
    lazy = _lazy(scene)
    full = scene[3]
    other = with_poses(lazy, list(lazy.poses), CFG)
    i, j = next((int(a), int(b)) for a, b in zip(*np.nonzero(~lazy.book.known), strict=True)
                if a < b and np.isfinite(full.times[a, b]))
    assert np.isinf(lazy.times[i, j]) and np.isinf(other.times[i, j])
    path = lazy.local_path(i, j)
    assert path is not None
    assert path.length == pytest.approx(full.local_path(i, j).length)
    assert lazy.book.known[i, j] and lazy.book.known[j, i]
    assert lazy.times[i, j] == pytest.approx(full.times[i, j])
    assert other.times[j, i] == pytest.approx(full.times[j, i])


def test_the_lazy_tour_uses_computed_legs_only_and_is_as_short_as_the_full_one(scene) -> None:
    """The solver's tour on the lazy matrix takes no leg that was only bounded; it costs
    on the full matrix what it says, and no more than the full matrix's own tour (on a
    problem this small both solves are optimal, and every bound is at most its leg)."""
    _, mps, _, full = scene
    lazy = _lazy(scene)
    got = sequence(lazy, mps, stop=MaxRuntime(1.0), bound=False)
    want = sequence(full, mps, stop=MaxRuntime(1.0), bound=False)
    legs = list(itertools.pairwise([*got.tour, 0]))
    assert all(lazy.book.known[a, b] for a, b in legs)
    assert got.result.cost == pytest.approx(tour_cost(got.tour, full.times))
    assert got.result.cost <= want.result.cost * (1 + 1e-6)
    assert lazy.stats.lazy_rounds >= 1  # the wall's bounds misled the first tour


def test_a_lazy_plan_is_verified_safe_and_measures_what_the_full_one_does(scene) -> None:
    """End to end on the lazy matrix: the verifier replays the whole probe without a
    contact, and the same MPs are measured as with the full matrix."""
    body, mps, checker, _ = scene
    lazy = plan(Problem(body, mps), CFG, stop=MaxRuntime(1.0), workers=1, checker=checker,
                bound_seconds=5.0)
    full = plan(Problem(body, mps), CFG.model_copy(update={"matrix": "full"}), stop=MaxRuntime(1.0),
                workers=1, checker=checker, bound_seconds=5.0)
    assert lazy.verification["contacts"] == []
    assert sorted(lazy.plan.sequence) == sorted(full.plan.sequence)
    assert lazy.matrix_stats["pairs"] < full.matrix_stats["pairs"]
    assert lazy.plan.summary.total_time <= full.plan.summary.total_time * 1.05


def test_the_book_sent_to_workers_carries_no_runner_and_computes_itself(scene) -> None:
    """Pickled for a worker process, the book keeps its search (a worker asking for an
    unknown pair computes it) but not the chunk runner or the tracked matrices."""
    lazy = _lazy(scene)
    lazy.book.chunk_runner = lambda *a: iter(())  # a closure: cannot be pickled
    copy = pickle.loads(pickle.dumps(lazy.book))
    assert copy.chunk_runner is None and copy.workers == 1
    i, j = next((int(a), int(b)) for a, b in zip(*np.nonzero(~copy.known), strict=True)
                if a < b)
    assert copy.compute([(i, j)]) == 1 and copy.known[i, j]


@pytest.mark.parametrize(("update", "field"), [({"matrix": "sparse"}, "config.matrix"),
                                               ({"candidate_neighbours": 0},
                                                "config.candidate_neighbours")])
def test_bad_matrix_settings_are_refused_naming_the_field(update, field) -> None:
    with pytest.raises(InputError) as err:
        PlanConfig.from_dict({"home": [0, 0, 100], **update})
    assert err.value.field == field


def test_the_papers_solvers_get_a_fresh_budget_for_every_lazy_round(scene) -> None:
    """SA keeps its own clock: each round's solve gets a new one (a spent one left every
    round after the first with the random start tour)."""
    _, mps, _, full = scene
    lazy = _lazy(scene)
    got = sequence(lazy, mps, "sa", MaxRuntime(0.5), bound=False)
    want = sequence(full, mps, stop=MaxRuntime(1.0), bound=False)
    assert got.result.cost == pytest.approx(tour_cost(got.tour, full.times))
    assert got.result.cost <= want.result.cost * 1.15
