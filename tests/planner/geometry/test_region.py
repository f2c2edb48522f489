"""A keep-out region: its half-space but for openings, and blocks. With neither it is the
plane's half-space; a machine may enter the half-space only wholly inside an opening and
never a block; the planner's tests and the verifier's agree on it."""

from __future__ import annotations

import pickle

import numpy as np
import pytest
from pydantic import ValidationError

from planner.config import KeepOut, MachineConfig, PlanConfig
from planner.geometry.bvh import BodyBVH, bvh_keep_out
from planner.geometry.collision import CollisionChecker
from planner.machine.model import Part, PartShape
from planner.region import Region, RegionBox, plane_region
from planner.verify.obstacles import ObstacleScene
from tests.scenes import sheet

D0 = 4.0
# beyond y > 0 but inside x in [0, 100], y from -300 on (where the machine reaches across),
# and a block x in [300, 400], y in [-200, -100] (where the other one does)
STEP = Region(normal=(0.0, 1.0, 0.0), offset=0.0,
              openings=[RegionBox(along=(0.0, 100.0), across=(-1e5, 300.0))],
              blocks=[RegionBox(along=(300.0, 400.0), across=(-200.0, -100.0))])


def _far_sheet() -> BodyBVH:
    """A sheet far below everything here: only the keep-out answers."""
    body = sheet(10.0)
    body = type(body)(body.vertices - np.array([0.0, 0.0, 5000.0]), body.faces)
    return BodyBVH(body, D0)


def test_a_region_without_openings_or_blocks_keeps_out_exactly_what_its_plane_does() -> None:
    """On random segments, the capsule test and the node test's solids check say the same
    of a bare region as of the plane it stands for."""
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


@pytest.mark.parametrize("a, b, free", [
    ((50.0, -100.0, 0.0), (50.0, 250.0, 0.0), True),     # across, inside the opening
    ((50.0, -100.0, 0.0), (50.0, 299.0, 0.0), False),    # to the opening's far face
    ((50.0, 100.0, 0.0), (150.0, 100.0, 0.0), False),    # out of its side
    ((-50.0, -10.0, 0.0), (-50.0, 10.0, 0.0), False),    # across beside it
    ((250.0, -150.0, 0.0), (450.0, -150.0, 0.0), False),  # through the block
    ((250.0, -250.0, 0.0), (450.0, -250.0, 0.0), True),  # past it
])
def test_a_machine_enters_the_half_space_only_inside_an_opening_and_never_a_block(
        a: tuple[float, ...], b: tuple[float, ...], free: bool) -> None:
    """The capsule test and the node test's solids check agree on moves across, beside and
    through the region's opening and block."""
    bvh = _far_sheet().with_keep_out(STEP)
    pa, pb = np.array(a), np.array(b)
    assert bvh.segment_is_free(pa, pb) is free
    assert bool(STEP.segments_clear(pa[None], pb[None], D0)[0]) is free


def test_the_node_test_mode_refuses_a_move_into_the_half_space_outside_an_opening() -> None:
    """With the DSV test alone (whose nodes know no keep-out) the solids check still
    refuses a move across beside the opening and allows one inside it."""
    cfg = PlanConfig(collision_mode="dsv", machine=MachineConfig(keep_out=STEP))
    checker = CollisionChecker(sheet(10.0), cfg)
    assert not checker.segment_is_free(np.array([-100.0, -50.0, 300.0]),
                                       np.array([-100.0, 50.0, 300.0]))
    assert checker.segment_is_free(np.array([50.0, -50.0, 300.0]),
                                   np.array([50.0, 150.0, 300.0]))


def test_a_region_survives_pickling_with_its_bvh() -> None:
    """A BVH with a region is rebuilt on loading (the worker processes get it so) and
    keeps out the same."""
    bvh = pickle.loads(pickle.dumps(_far_sheet().with_keep_out(STEP)))
    assert isinstance(bvh.keep_out, Region)
    assert not bvh.segment_is_free(np.array([-50.0, -10.0, 0.0]), np.array([-50.0, 10.0, 0.0]))
    assert bvh.segment_is_free(np.array([50.0, -100.0, 0.0]), np.array([50.0, 250.0, 0.0]))


def _ball(x: float, y: float, radius: float = 5.0) -> Part:
    return Part("tip", PartShape.SPHERE, np.array([x, y, 0.0]), np.eye(3), radius, 0.0, 0.0)


@pytest.mark.parametrize("x, y, distance", [
    (-100.0, -20.0, 15.0),   # short of the plane
    (50.0, 150.0, 45.0),     # across, inside the opening: 45 mm from its sides
    (50.0, 280.0, 15.0),     # deep in it: 15 mm from its far face
    (-100.0, 10.0, -15.0),   # across beside it: 15 mm into the half-space
    (350.0, -230.0, 25.0),   # short of the plane, 25 mm before the block
    (350.0, -150.0, -1e-9),  # in the block
])
def test_the_verifier_measures_a_part_from_the_region(x: float, y: float,
                                                      distance: float) -> None:
    """The verifier's distance of a ball from the region: from the plane, from inside an
    opening, from a block; negative where it enters."""
    scene = ObstacleScene(sheet(10.0), PlanConfig(machine=MachineConfig(keep_out=STEP)))
    d = scene.plane_distance(_ball(x, y))
    if distance < 0:
        assert d <= distance + 1e-6
    else:
        assert d == pytest.approx(distance, abs=1e-6)


def test_the_verifier_measures_exactly_at_a_blocks_edge() -> None:
    """Near a block's corner the distance is the exact one (to the edge, not the faces'
    lower bound)."""
    d = ObstacleScene(sheet(10.0), PlanConfig(machine=MachineConfig(keep_out=STEP))
                      ).plane_distance(_ball(270.0, -240.0))  # 30 and 40 mm off the corner
    assert d == pytest.approx(50.0 - 5.0, abs=1e-3)


def test_a_region_refuses_a_sloping_normal_or_an_empty_range() -> None:
    """A region's normal is horizontal and its ranges run forwards: else the field is named."""
    with pytest.raises(ValidationError, match="horizontal"):
        Region(normal=(0.0, 1.0, 1.0), offset=0.0)
    with pytest.raises(ValidationError, match="along"):
        RegionBox(along=(5.0, 5.0))


def test_a_region_whose_axis_runs_backwards_keeps_out_the_same() -> None:
    """A second machine's region (its normal and axis flipped) lets a ball across inside its
    opening and not beside it, at heights where a face read from the wrong memory would
    fail (python-fcl reads a column view as a row)."""
    region = Region(normal=(0.0, -1.0, 0.0), offset=0.0, openings=[RegionBox(
        along=(-50.0, 50.0), across=(-1e5, 300.0), height=(1200.0, 1400.0))])
    bvh = _far_sheet().with_keep_out(region)
    inside = region.frame @ np.array([0.0, 100.0, 1300.0])
    beside = region.frame @ np.array([80.0, 100.0, 1300.0])
    assert bvh.segment_is_free(inside, inside) and not bvh.segment_is_free(beside, beside)


def test_a_copied_region_checks_its_own_boxes_and_equal_regions_compare_equal() -> None:
    """A region used once and copied without its opening refuses what the opening allowed
    (no array of the first is carried over), and two equal regions, both used, compare
    equal (what the matrix memo asks of two configurations)."""
    point = np.array([[50.0, 10.0, 0.0]])
    assert STEP.segments_clear(point, point, 0.0).all()
    bare = STEP.model_copy(update={"openings": ()})
    assert not bare.segments_clear(point, point, 0.0).any()
    twin = Region.model_validate(STEP.model_dump())
    assert twin.segments_clear(point, point, 0.0).all()
    assert twin == STEP
