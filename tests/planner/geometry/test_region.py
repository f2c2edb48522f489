"""A keep-out region of pieces: one piece is the plane's half-space, a box keeps out only
across its own stretch, and the planner's tests and the verifier's agree on it."""

from __future__ import annotations

import pickle

import numpy as np
import pytest
from pydantic import ValidationError

from planner.config import KeepOut, MachineConfig, PlanConfig
from planner.geometry.bvh import BodyBVH, bvh_keep_out
from planner.geometry.collision import CollisionChecker
from planner.machine.model import Part, PartShape
from planner.region import Region, RegionPiece, plane_region
from planner.verify.obstacles import ObstacleScene
from tests.scenes import sheet

D0 = 4.0
# a step: beyond y > 0 for x < 0, beyond y > 200 for x >= 0 (the second arm crossing there)
STEP = Region(normal=(0.0, 1.0, 0.0), pieces=[
    RegionPiece(along=(-1e5, 0.0), offset=0.0),
    RegionPiece(along=(0.0, 1e5), offset=200.0)])


def _far_sheet() -> BodyBVH:
    """A sheet far below everything here: only the keep-out answers."""
    body = sheet(10.0)
    body = type(body)(body.vertices - np.array([0.0, 0.0, 5000.0]), body.faces)
    return BodyBVH(body, D0)


def test_a_one_piece_region_keeps_out_exactly_what_its_plane_does() -> None:
    """On random segments, the capsule test, the node test's solids check and the verifier
    say the same of a one-piece region as of the plane it stands for."""
    plane = KeepOut(normal=(0.0, 2.0, 0.0), offset=50.0)
    region = plane_region(plane.normal, 50.0)
    base = _far_sheet()
    by_plane, by_region = base.with_keep_out(bvh_keep_out(plane)), base.with_keep_out(region)
    rng = np.random.default_rng(3)
    a = rng.uniform([-300, -100, -300], [300, 120, 300], size=(300, 3))
    b = a + rng.uniform(-80, 80, size=(300, 3))
    capsule_plane = [by_plane.segment_is_free(p, q) for p, q in zip(a, b, strict=True)]
    capsule_region = [by_region.segment_is_free(p, q) for p, q in zip(a, b, strict=True)]
    assert capsule_plane == capsule_region
    assert 50 < sum(capsule_plane) < 250  # both kinds of segment are there
    exact = np.maximum(a[:, 1], b[:, 1]) <= 50.0 - D0
    np.testing.assert_array_equal(region.segments_clear(a, b, D0), exact)


def test_a_step_keeps_out_the_near_side_only_beyond_its_own_offset() -> None:
    """Across the step's second stretch the machine may go to y = 200 - D0, across the
    first only to -D0; a move from one to the other at y = 100 is refused."""
    bvh = _far_sheet().with_keep_out(STEP)
    assert bvh.segment_is_free(np.array([100.0, 150.0, 0.0]), np.array([300.0, 190.0, 0.0]))
    assert not bvh.segment_is_free(np.array([100.0, 150.0, 0.0]),
                                   np.array([100.0, 200.0, 0.0]))
    assert not bvh.segment_is_free(np.array([-100.0, 100.0, 0.0]),
                                   np.array([-50.0, 100.0, 0.0]))
    assert not bvh.segment_is_free(np.array([-100.0, -10.0, 0.0]),
                                   np.array([100.0, 100.0, 0.0]))
    assert bvh.segment_is_free(np.array([-100.0, -10.0, 0.0]), np.array([100.0, -10.0, 0.0]))
    a, b = np.array([[100.0, 150.0, 0.0], [-100.0, 100.0, 0.0]]), np.array(
        [[300.0, 190.0, 0.0], [-50.0, 100.0, 0.0]])
    assert STEP.segments_clear(a, b, D0).tolist() == [True, False]


def test_the_node_test_mode_refuses_a_move_into_a_piece() -> None:
    """With the DSV test alone (whose nodes know no keep-out) the solids check still
    refuses a move into the step's first piece and allows one across the second."""
    cfg = PlanConfig(collision_mode="dsv", machine=MachineConfig(keep_out=STEP))
    checker = CollisionChecker(sheet(10.0), cfg)
    assert not checker.segment_is_free(np.array([-100.0, -50.0, 300.0]),
                                       np.array([-100.0, 50.0, 300.0]))
    assert checker.segment_is_free(np.array([100.0, -50.0, 300.0]),
                                   np.array([100.0, 150.0, 300.0]))


def test_a_region_survives_pickling_with_its_bvh() -> None:
    """A BVH with a region is rebuilt on loading (the worker processes get it so) and
    keeps out the same."""
    bvh = pickle.loads(pickle.dumps(_far_sheet().with_keep_out(STEP)))
    assert isinstance(bvh.keep_out, Region)
    assert not bvh.segment_is_free(np.array([-100.0, 100.0, 0.0]),
                                   np.array([-50.0, 100.0, 0.0]))


def _ball(x: float, y: float, radius: float = 5.0) -> Part:
    return Part("tip", PartShape.SPHERE, np.array([x, y, 0.0]), np.eye(3), radius, 0.0, 0.0)


@pytest.mark.parametrize("x, y, distance", [
    (-100.0, -20.0, 15.0),   # short of the first piece's face
    (100.0, 150.0, 45.0),    # across the second stretch, short of its face
    (100.0, 10.0, 95.0),     # there too: the first piece is 95 mm off along x
    (-100.0, 10.0, -1e-9),   # inside the first piece
])
def test_the_verifier_measures_a_part_from_the_nearest_piece(x: float, y: float,
                                                             distance: float) -> None:
    """The verifier's distance of a ball from the step: from the face it faces, negative
    inside a piece."""
    scene = ObstacleScene(sheet(10.0), PlanConfig(machine=MachineConfig(keep_out=STEP)))
    d = scene.plane_distance(_ball(x, y))
    if distance < 0:
        assert d < 0
    else:
        assert d == pytest.approx(distance, abs=1e-6)


def test_the_verifier_measures_exactly_at_a_pieces_edge() -> None:
    """Near the step's corner the distance is the exact one (to the edge, not the faces'
    lower bound)."""
    box = Region(normal=(0.0, 1.0, 0.0), pieces=[RegionPiece(along=(0.0, 1e5), offset=200.0)])
    scene = ObstacleScene(sheet(10.0), PlanConfig(machine=MachineConfig(keep_out=box)))
    d = scene.plane_distance(_ball(-30.0, 160.0))  # 30 mm before the edge x = 0, 40 below it
    assert d == pytest.approx(50.0 - 5.0, abs=1e-3)


def test_a_region_refuses_a_sloping_normal_or_an_empty_range() -> None:
    """A region's normal is horizontal and its ranges run forwards: else the field is named."""
    with pytest.raises(ValidationError, match="horizontal"):
        Region(normal=(0.0, 1.0, 1.0), pieces=[RegionPiece(offset=0.0)])
    with pytest.raises(ValidationError, match="along"):
        RegionPiece(along=(5.0, 5.0), offset=0.0)
