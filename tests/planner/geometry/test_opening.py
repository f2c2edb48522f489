"""The opening of a hole or slot: exact distances of segments and swept segments from the
sheet, against brute force over a dense sampling of the material's surface."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.spatial import cKDTree

from planner.geometry.opening import Opening, segment_segment_distance

THICKNESS = 1.5
FRAME = np.eye(3)  # x along the slot, z the normal


def _opening(kind: str) -> Opening:
    if kind == "hole":
        return Opening(np.zeros(3), FRAME, 5.0, 0.0, False, THICKNESS)
    if kind == "round":
        return Opening(np.zeros(3), FRAME, 4.0, 6.0, False, THICKNESS)  # 8 x 20 slot
    return Opening(np.zeros(3), FRAME, 4.0, 10.0, True, THICKNESS)      # 8 x 20 square slot


def _outside(kind: str, x: np.ndarray, y: np.ndarray) -> np.ndarray:
    """Whether local (x, y) lies in the sheet, from the outline's definition."""
    if kind == "hole":
        return x ** 2 + y ** 2 >= 25.0
    if kind == "round":
        straight = (np.abs(x) <= 6.0) & (np.abs(y) >= 4.0)
        ends = (np.abs(x) > 6.0) & ((np.abs(x) - 6.0) ** 2 + y ** 2 >= 16.0)
        return straight | ends
    return (np.abs(x) >= 10.0) | (np.abs(y) >= 4.0)


def _surface_samples(kind: str, step: float = 0.04) -> cKDTree:
    """Points of the material's surface: both faces (outside the outline) and the wall."""
    g = np.arange(-16.0, 16.0 + step, step)
    x, y = (a.ravel() for a in np.meshgrid(g, g))
    keep = _outside(kind, x, y)
    # the wall: face points next to a point of the opening
    inner = ~keep
    grid = inner.reshape(len(g), len(g))
    edge = np.zeros_like(grid)
    edge[1:, :] |= grid[1:, :] != grid[:-1, :]
    edge[:, 1:] |= grid[:, 1:] != grid[:, :-1]
    rim = edge.ravel() & keep
    faces = [np.column_stack([x[keep], y[keep], np.full(keep.sum(), z)])
             for z in (0.0, -THICKNESS)]
    heights = np.arange(-THICKNESS, 0.0 + 1e-9, step)
    wall = [np.column_stack([x[rim], y[rim], np.full(rim.sum(), z)]) for z in heights]
    return cKDTree(np.concatenate(faces + wall))


TREES: dict[str, cKDTree] = {}


def _brute(kind: str, a: np.ndarray, b: np.ndarray) -> float:
    if kind not in TREES:  # built once per kind (0.6 s each; a query takes 0.04 s)
        TREES[kind] = _surface_samples(kind)
    tree = TREES[kind]
    u = np.linspace(0.0, 1.0, 601)[:, None]
    points = a + u * (b - a)
    inside = (points[:, 2] <= 0) & (points[:, 2] >= -THICKNESS) & _outside(
        kind, points[:, 0], points[:, 1])
    if inside.any():
        return 0.0
    # beyond 3 mm the sampling is not searched: inf means at least that far
    return float(tree.query(points, workers=2, distance_upper_bound=3.0)[0].min())


coordinate = st.floats(-14.0, 14.0)
height = st.floats(-6.0, 12.0)


@settings(max_examples=30, deadline=None)
@given(st.sampled_from(["hole", "round", "square"]), coordinate, coordinate, height,
       coordinate, coordinate, height)
@pytest.mark.slow(seconds=3)
def test_a_segments_distance_from_the_sheet_is_what_brute_force_finds(
        kind: str, x0: float, y0: float, z0: float, x1: float, y1: float, z1: float) -> None:
    """For holes, round and square slots the exact distance of any segment from the sheet
    matches the least distance over 601 of its points to a 0.04 mm sampling of the
    material's faces and wall (never more than it; less by at most the sampling's reach;
    searched up to 3 mm)."""
    a, b = np.array([x0, y0, z0]), np.array([x1, y1, z1])
    exact = _opening(kind).segment_distance(a, b)
    brute = _brute(kind, a, b)
    assert exact <= brute + 1e-6
    assert exact >= min(brute, 3.0) - 0.1


def test_a_stem_over_the_rim_of_a_hole_is_its_distance_from_the_rim_circle() -> None:
    """A horizontal segment 2 mm above the top face, crossing the whole 10 mm hole through
    its axis, is 2 mm from the sheet (where it passes over the rim); one 2 mm above and
    inside the opening, 1 mm from the axis, is hypot(4, 2) from the rim."""
    hole = _opening("hole")
    assert hole.segment_distance(np.array([-8.0, 0, 2]), np.array([8.0, 0, 2])) == (
        pytest.approx(2.0))
    assert hole.segment_distance(np.array([1.0, 0, 2]), np.array([1.0, 0, 2])) == (
        pytest.approx(np.hypot(4.0, 2.0)))
    assert hole.segment_distance(np.array([0.0, 0, 5]), np.array([0.0, 0, -9])) == (
        pytest.approx(5.0))
    assert hole.segment_distance(np.array([4.0, 0, -0.5]), np.array([6.0, 0, -0.5])) == 0.0


@settings(max_examples=25, deadline=None)
@given(st.sampled_from(["hole", "round", "square"]), coordinate, coordinate, height,
       st.floats(-1, 1), st.floats(-1, 1), st.floats(0.2, 1), st.floats(-6, 6),
       st.floats(-6, 6), st.floats(-3, 3))
def test_a_swept_segment_is_as_near_as_its_parallelogram(
        kind: str, x0: float, y0: float, z0: float, sx: float, sy: float, sz: float,
        vx: float, vy: float, vz: float) -> None:
    """A 30 mm stem translated by a travel: the least distance over its four edges is the
    least over 41 positions on the way (never more; less by no more than the stem moves
    between two of them)."""
    hole = _opening(kind)
    a = np.array([x0, y0, z0])
    s = np.array([sx, sy, sz]) / np.linalg.norm([sx, sy, sz])
    b, v = a + 30.0 * s, np.array([vx, vy, vz])
    swept = hole.swept_distance(a, b, v)
    steps = np.linspace(0, 1, 41)
    sampled = min(hole.segment_distance(a + t * v, b + t * v) for t in steps)
    assert swept <= sampled + 1e-9
    assert swept >= sampled - float(np.linalg.norm(v)) / 40


def test_segment_segment_distance_of_parallel_and_crossing_segments() -> None:
    """Parallel segments side by side are their gap apart; crossing ones touch; ones
    end to end are the gap between their ends."""
    z = np.zeros(3)
    assert segment_segment_distance(z, np.array([4.0, 0, 0]), np.array([1.0, 2, 0]),
                                    np.array([3.0, 2, 0])) == pytest.approx(2.0)
    assert segment_segment_distance(np.array([-1.0, 0, 0]), np.array([1.0, 0, 0]),
                                    np.array([0.0, -1, 0]), np.array([0.0, 1, 0])) == 0.0
    assert segment_segment_distance(z, np.array([1.0, 0, 0]), np.array([3.0, 0, 0]),
                                    np.array([5.0, 0, 0])) == pytest.approx(2.0)


def test_a_segment_nearly_along_a_slots_straight_rim_is_not_farther_than_its_middle() -> None:
    """A 40 mm segment microns above a square slot's side and all but parallel to it (the
    case where a e - b^2 cancels): its distance is no more than its middle point's."""
    slot = Opening(np.zeros(3), FRAME, 4.0, 25.0, True, THICKNESS)
    a = np.array([-20.0, 3.9998611088532066, 4.08857362245366e-06])
    b = np.array([20.0, 3.9999959114263772, 0.00013889114679333067])
    middle = float(slot.distance(((a + b) / 2)[None])[0])
    assert slot.segment_distance(a, b) <= middle + 1e-12
