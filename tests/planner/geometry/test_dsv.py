"""The DSV node test over its box tree, and its agreement with the naive full scan."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from planner.geometry.dsv import (
    NaiveNodeScan,
    NodeClearance,
    point_segment_distance,
)
from planner.geometry.nodes import refine_nodes
from tests.scenes import plate_with_wall

D0 = 4.0


@pytest.mark.parametrize("offset, free", [(D0 - 0.1, False), (D0 + 0.1, True)])
def test_segment_passing_a_node_at_d0_plus_minus_0_1(offset: float, free: bool) -> None:
    """A segment at D0 - 0.1 mm from a node is blocked, at D0 + 0.1 mm free."""
    nodes = np.array([[0.0, 0.0, 0.0], [500.0, 500.0, 500.0]])
    test = NodeClearance(nodes, D0)
    a, b = np.array([-100.0, offset, 0]), np.array([100.0, offset, 0])
    assert test.segment_is_free(a, b) is free
    assert NaiveNodeScan(nodes, D0, D0).segment_is_free(a, b) is free


def test_distance_is_to_the_segment_not_the_line() -> None:
    """A node beyond the end of a segment but on its line counts by its distance to the end."""
    test = NodeClearance(np.array([[0.0, 0, 0]]), D0)
    assert test.segment_is_free(np.array([5.0, 0, 0]), np.array([100.0, 0, 0]))
    assert not test.segment_is_free(np.array([3.9, 0, 0]), np.array([100.0, 0, 0]))


def test_long_segment_close_to_a_dense_plate_stays_exact() -> None:
    """A segment running 4.5 mm above a dense plate is free; at 3.5 mm blocked."""
    xs, ys = np.meshgrid(np.arange(0, 1000, 2.0), np.arange(-20, 20, 2.0))
    nodes = np.stack([xs.ravel(), ys.ravel(), np.zeros(xs.size)], axis=1)
    test = NodeClearance(nodes, D0)
    assert test.segment_is_free(np.array([10.0, 1, 4.5]), np.array([990.0, 1, 4.5]))
    assert not test.segment_is_free(np.array([10.0, 1, 3.5]), np.array([990.0, 1, 3.5]))


def test_zero_length_segment_is_a_point_test() -> None:
    """A segment of zero length is free when its point is farther than D0 from every node."""
    test = NodeClearance(np.array([[0.0, 0, 0]]), D0)
    assert test.segment_is_free(np.array([0, 0, 4.1]), np.array([0, 0, 4.1]))
    assert not test.segment_is_free(np.array([0, 0, 3.9]), np.array([0, 0, 3.9]))


_NODES = refine_nodes(plate_with_wall(), 4.0)
_TEST = NodeClearance(_NODES, D0)
_SCAN = NaiveNodeScan(_NODES, D0, D0)
coord = st.floats(-20, 220, allow_nan=False)
height = st.floats(-10, 45, allow_nan=False)


@settings(max_examples=300, deadline=None)
@given(st.tuples(coord, st.floats(-60, 60), height), st.tuples(coord, st.floats(-60, 60), height))
def test_index_agrees_with_the_naive_scan(a, b) -> None:
    """On the plate with a wall, the indexed test and the full scan agree on every segment."""
    pa, pb = np.array(a), np.array(b)
    assert _TEST.segment_is_free(pa, pb) == _SCAN.segment_is_free(pa, pb)


def test_the_naive_scan_is_every_nodes_distance_to_the_segment() -> None:
    """The reference scan (searching only the box grown by epsilon = D0) agrees with the
    distance from every node to the segment, computed here from its definition: the closest
    point of the segment is a + t (b - a) with t the node's projection clipped to [0, 1]."""
    rng = np.random.default_rng(11)
    a = rng.uniform([-20, -60, -10], [220, 60, 45], size=(300, 3))
    b = a + rng.normal(0.0, 40.0, size=(300, 3))
    blocked = 0
    for p, q in zip(a, b, strict=True):
        d = q - p
        t = np.clip((_NODES - p) @ d / (d @ d), 0.0, 1.0)
        nearest = np.linalg.norm(_NODES - (p + t[:, None] * d), axis=1).min()
        assert _SCAN.segment_is_free(p, q) == (nearest > D0)
        blocked += nearest <= D0
    assert 30 < blocked < 270  # both verdicts are exercised


def test_batched_segments_match_one_by_one() -> None:
    """Testing many segments at once gives the same answers as one at a time."""
    rng = np.random.default_rng(3)
    a = rng.uniform([-20, -60, -10], [220, 60, 45], size=(200, 3))
    b = rng.uniform([-20, -60, -10], [220, 60, 45], size=(200, 3))
    batch = _TEST.segments_free(a, b)
    single = [_TEST.segment_is_free(p, q) for p, q in zip(a, b, strict=True)]
    assert batch.tolist() == single
    assert 0 < batch.sum() < len(batch)


def test_point_segment_distance_handles_a_degenerate_segment() -> None:
    """A zero-length segment measures distance to its point."""
    d = point_segment_distance(np.array([[3.0, 4, 0]]), np.zeros(3), np.zeros(3))
    assert d.tolist() == [5.0]



def test_refining_in_chunks_of_faces_gives_the_whole_meshs_nodes() -> None:
    """Each face refined on its own (chunks of one face, in two workers) gives exactly the
    nodes of the whole mesh refined at once: shared edges' midpoints agree to the bit."""
    body = plate_with_wall()
    whole = np.unique(refine_nodes(body, 4.0, chunk=10**9), axis=0)
    apart = refine_nodes(body, 4.0, chunk=1, workers=2)
    assert len(apart) == len(whole)
    assert np.array_equal(np.unique(apart, axis=0), whole)
