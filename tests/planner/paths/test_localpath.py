"""Local paths with dummy points (paper section 3.3)."""

from __future__ import annotations

import itertools

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from numpy.testing import assert_allclose

from planner.config import PlanConfig
from planner.geometry.collision import CollisionChecker
from planner.geometry.dsv import NaiveNodeScan
from planner.geometry.nodes import refine_nodes
from planner.paths.localpath import LocalPathSearch, PathRule
from tests.scenes import plate_with_wall, segment_distance, sheet, surface_samples

UP = np.array([0.0, 0, 1])
DOWN = -UP


def _search(body, **cfg) -> LocalPathSearch:
    config = PlanConfig(**cfg)
    return LocalPathSearch(CollisionChecker(body, config), config)


def test_wall_between_two_mps_needs_one_dummy_point_above_it() -> None:
    """Two MPs either side of a 30 mm wall: rule 1 puts one dummy point 3 steps up from the
    midpoint, and the path clears the wall by more than D0."""
    body = plate_with_wall(30.0)
    search = _search(body)
    qa, qb = np.array([50.0, 0, 5]), np.array([150.0, 0, 5])
    path = search.find(qa, UP, qb, UP)
    assert path is not None
    assert path.rule is PathRule.RULE1 and path.steps == 3
    assert_allclose(path.dummies, [[100, 0, 35]])
    assert path.length == pytest.approx(2 * np.hypot(50, 30))
    surface = surface_samples(body, 0.25)
    poly = np.vstack([qa, path.dummies, qb])
    for p, q in itertools.pairwise(poly):
        assert segment_distance(surface, p, q) > 4.0


def test_tall_wall_is_out_of_reach_and_gives_a_inf() -> None:
    """A wall higher than k0 * h above the approach points leaves no local path."""
    search = _search(plate_with_wall(150.0))
    assert search.find(np.array([50.0, 0, 5]), UP, np.array([150.0, 0, 5]), UP) is None


def test_opposite_faces_of_a_sheet_go_round_its_edge_along_an_axis() -> None:
    """MPs on the two faces of one sheet (scenario 2): rule 2 along an axis direction steps
    past the nearest edge, 60 mm away, in 6 steps of 10 mm."""
    search = _search(sheet(100.0))
    qa, qb = np.array([60.0, 0, 5]), np.array([60.0, 0, -5])
    path = search.find(qa, UP, qb, DOWN)
    assert path is not None
    assert path.rule is PathRule.RULE2 and path.direction == 0 and path.steps == 5
    assert_allclose(path.dummies, [[110, 0, 5], [110, 0, -5]])
    assert path.length == pytest.approx(10 + 2 * 50)


def test_cheapest_feasible_candidate_wins_over_fewer_steps() -> None:
    """Candidates are tried by length: the found path is never longer than any other
    feasible candidate of either rule."""
    body = plate_with_wall(30.0)
    search = _search(body)
    qa, qb = np.array([90.0, 0, 5]), np.array([110.0, 0, 5])
    path = search.find(qa, UP, qb, UP)
    assert path is not None
    checker = search.checker
    for k in range(1, 11):
        s = 0.5 * (qa + qb) + 10 * k * UP
        if checker.path_is_free(np.array([qa, s, qb])):
            assert path.length <= np.linalg.norm(s - qa) + np.linalg.norm(qb - s) + 1e-9
        sa, sb = qa + 10 * k * UP, qb + 10 * k * UP
        if checker.path_is_free(np.array([qa, sa, sb, qb])):
            assert path.length <= 20 + 20 * k + 1e-9


def test_reversed_path_is_the_same_polyline_backwards() -> None:
    """Path inversion: the path from b to a is the path from a to b reversed."""
    search = _search(plate_with_wall(30.0))
    qa, qb = np.array([40.0, -10, 5]), np.array([170.0, 20, 5])
    ab = search.find(qa, UP, qb, UP)
    ba = search.find(qb, UP, qa, UP)
    assert ab is not None and ba is not None
    assert_allclose(ab.reversed().dummies, ba.dummies)
    assert ab.length == pytest.approx(ba.length)


_BODY = plate_with_wall(40.0)
_SEARCH = _search(_BODY)
_NODES = refine_nodes(_BODY, 4.0)
_SURFACE = surface_samples(_BODY, 0.25)
_side = st.tuples(st.floats(10, 90), st.floats(-40, 40))


@settings(max_examples=60, deadline=None)
@given(_side, _side, st.sampled_from([0.0, 1.0]))
@pytest.mark.slow
def test_every_leg_of_every_found_path_is_free_by_brute_force(a, b, far_side: float) -> None:
    """Whatever pair of MPs is asked, each leg of the path found clears every node (full
    scan) and every sampled surface point by more than D0."""
    qa = np.array([a[0], a[1], 5.0])
    qb = np.array([b[0] + 100 * far_side, b[1], 5.0])
    path = _SEARCH.find(qa, UP, qb, UP)
    if path is None:
        return
    poly = np.vstack([qa, path.dummies, qb])
    for p, q in itertools.pairwise(poly):
        assert NaiveNodeScan(_NODES, 4.0, 4.0).segment_is_free(p, q)
        assert segment_distance(_SURFACE, p, q) > 4.0 - 0.25
