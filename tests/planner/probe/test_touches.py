"""Touches that meet the material: along the wall normals, inside the feature, not too deep."""

from __future__ import annotations

import numpy as np
import pytest

from planner.config import PlanConfig
from planner.points import MeasuringPoint
from planner.probe.touches import feature_fit, measuring_path

CFG = PlanConfig()
RADIUS = CFG.probe.tip_diameter / 2


def _slot(kind: str = "square_slot", width: float = 8.0, length: float = 30.0) -> MeasuringPoint:
    return MeasuringPoint(id="S", type=kind, x=10, y=20, z=5, i=0, j=0, k=1, width=width,
                          length=length, ax=1, ay=1, az=0)


def _hole(diameter: float) -> MeasuringPoint:
    return MeasuringPoint(id="H", type="hole", x=0, y=0, z=0, i=0, j=-1, k=0,
                          diameter=diameter)


@pytest.mark.parametrize("kind", ["square_slot", "circular_slot"])
def test_slot_touch_vectors_are_perpendicular_to_the_walls(kind: str) -> None:
    """Side touches go straight across the slot (vector perpendicular to the slot axis and to
    the normal, pointing into the slot), end touches along the axis; each touch moves along
    its vector from its pre-hit point."""
    mp = _slot(kind)
    axis = np.array([1.0, 1.0, 0.0]) / np.sqrt(2)
    across = np.cross(mp.normal, axis)
    centre = mp.position - measuring_path(mp, CFG).depth * mp.normal
    path = measuring_path(mp, CFG)
    sides, ends = path.touches[:4], path.touches[4:]
    for t in sides:
        assert abs(t.vector @ axis) < 1e-12 and abs(t.vector @ mp.normal) < 1e-12
        offset = (t.point - centre) @ across  # the wall at +-w/2, the vector back inwards
        assert abs(offset) == pytest.approx(4.0) and np.sign(t.vector @ across) == -np.sign(offset)
    for t in ends:
        assert abs(t.vector @ axis) == pytest.approx(1.0)
        assert abs((t.point - centre) @ axis) == pytest.approx(15.0)
    for t in path.touches:
        travel = t.point - t.prehit
        np.testing.assert_allclose(travel / np.linalg.norm(travel), -t.vector, atol=1e-12)


def test_hole_pre_hit_points_fit_inside_the_hole_on_their_own_side() -> None:
    """In a 6.8 mm hole the pre-hit points sit feature_margin short of the axis (not past it,
    where the stem would reach the far wall), and the approach is what is left."""
    mp = _hole(6.8)
    path = measuring_path(mp, CFG)
    centre = mp.position - measuring_path(mp, CFG).depth * mp.normal
    assert path.approach == pytest.approx(3.4 - RADIUS - CFG.feature_margin)
    for t in path.touches:
        assert (t.prehit - centre) @ (t.point - centre) > 0  # on the touch's side
        assert np.linalg.norm(t.prehit - centre) == pytest.approx(CFG.feature_margin)
        np.testing.assert_allclose(t.vector, -(t.point - centre) / 3.4, atol=1e-12)


def test_a_hole_too_small_for_the_tip_says_so() -> None:
    """A 3 mm hole cannot take the 4 mm tip; 6 mm is the smallest with the defaults."""
    assert "too small for the 4 mm tip" in feature_fit(_hole(3.0), CFG)
    assert feature_fit(_hole(5.9), CFG) != ""
    assert feature_fit(_hole(6.0), CFG) == ""
    assert "width 5 is too small" in feature_fit(_slot(width=5.0), CFG)
    assert feature_fit(MeasuringPoint(id="P", type="surface", x=0, y=0, z=0, i=0, j=0, k=1),
                       CFG) == ""


def test_touches_go_no_deeper_than_the_middle_of_the_wall() -> None:
    """With a 1 mm sheet the tip centre measures 0.5 mm below the surface (the ball's
    equator meets the wall between its rims), not touch_depth; an MP's own thickness wins;
    a 6 mm sheet lets touch_depth (2 mm) stand."""
    thin = CFG.model_copy(update={"sheet_thickness": 1.0, "touch_depth": 3.0})
    mp = _hole(12.0)
    path = measuring_path(mp, thin)
    assert path.depth == 0.5
    depths = [(mp.position - p) @ mp.normal for p in path.points]
    assert max(depths) == pytest.approx(0.5)
    own = mp.model_copy(update={"thickness": 1.6})
    assert measuring_path(own, thin).depth == pytest.approx(0.8)
    assert measuring_path(mp, CFG.model_copy(update={"sheet_thickness": 6.0})).depth == 2.0


def test_the_approach_point_must_leave_the_ball_room_to_touch() -> None:
    """d minus the tip radius must be at least min_approach (0.5 mm): 1.5 and 2.3 mm are
    refused naming safety_distance, 2.5 mm is accepted."""
    for d in (1.5, 2.3):
        with pytest.raises(ValueError, match="safety_distance"):
            PlanConfig(safety_distance=d)
    assert PlanConfig(safety_distance=2.5).safety_distance == 2.5


def test_planning_leaves_a_3mm_hole_out_with_the_reason() -> None:
    """Through the planner: the 3 mm hole is inaccessible with the fit reason, the 12 mm hole
    next to it is measured."""
    from planner.pipeline import Problem, plan
    from planner.points import MPSet
    from planner.sequencing import MaxIterations
    from tests.scenes import sheet

    mps = MPSet([{**_hole(3.0).model_dump(), "id": "small", "x": 30, "y": 0, "j": 0, "k": 1},
                 {**_hole(12.0).model_dump(), "id": "large", "x": 70, "y": 0, "j": 0, "k": 1}])
    result = plan(Problem(sheet(), mps), CFG.model_copy(update={"home": (50.0, 0.0, 300.0)}),
                  stop=MaxIterations(5), workers=1)
    assert "too small for the 4 mm tip" in result.plan.summary.inaccessible["small"]
    assert result.plan.summary.measured == 1
