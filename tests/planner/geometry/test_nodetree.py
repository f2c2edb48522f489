"""The box tree over points."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays

from planner.geometry.dsv import point_segment_distance
from planner.geometry.nodetree import PointTree, morton_order


def _brute(points, a, b, r):
    return np.array([point_segment_distance(points, p, q).min() > r
                     for p, q in zip(a, b, strict=True)])


@settings(max_examples=80, deadline=None)
@given(arrays(np.float64, st.tuples(st.integers(1, 300), st.just(3)),
              elements=st.floats(-50, 50)),
       arrays(np.float64, (20, 6), elements=st.floats(-60, 60)),
       st.sampled_from([1, 4, 32]), st.floats(0.1, 20))
def test_tree_answers_exactly_what_a_full_scan_does(points, segs, leaf, radius) -> None:
    """For any cloud, segments, leaf size and radius, the tree and a full scan agree."""
    tree = PointTree(points, leaf_size=leaf)
    a, b = segs[:, :3], segs[:, 3:]
    assert np.array_equal(tree.segments_clear(a, b, radius), _brute(points, a, b, radius))


def test_duplicate_points_and_a_flat_cloud_are_fine() -> None:
    """Repeated points and a cloud with zero extent along an axis build and answer."""
    pts = np.array([[0.0, 0, 0]] * 50 + [[10.0, 0, 0]] * 50)
    tree = PointTree(pts, leaf_size=8)
    a = np.array([[5.0, -3, 0], [5.0, 3.1, 0]])
    b = np.array([[5.0, 3, 0], [5.0, 10, 0]])
    assert tree.segments_clear(a, b, 4.0).tolist() == [True, True]
    assert tree.segments_clear(np.array([[0.0, 3.9, 0]]), np.array([[10.0, 3.9, 0]]),
                               4.0).tolist() == [False]


def test_morton_order_keeps_neighbours_close() -> None:
    """Consecutive points in Morton order are near each other on a grid."""
    g = np.stack(np.meshgrid(*[np.arange(16.0)] * 3, indexing="ij"), -1).reshape(-1, 3)
    o = morton_order(g)
    steps = np.linalg.norm(np.diff(g[o], axis=0), axis=1)
    assert np.median(steps) == 1.0 and sorted(o.tolist()) == list(range(len(g)))


def test_empty_cloud_is_refused() -> None:
    """A tree needs at least one point."""
    with pytest.raises(ValueError, match="non-empty"):
        PointTree(np.empty((0, 3)))
