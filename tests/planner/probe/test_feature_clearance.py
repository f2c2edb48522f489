"""Holes and slots as a programmer measures them: the rims and wall in the model, the stylus
tilt they allow, the reason when none does, and the verifier's own check of the same."""

from __future__ import annotations

import numpy as np
import pytest

from planner.config import PlanConfig
from planner.geometry.bvh import BodyBVH
from planner.geometry.opening import Opening
from planner.machine.model import head_frame
from planner.paths.assembly import Move, Plan, Summary
from planner.points import MeasuringPoint, MPSet
from planner.probe.feature_clearance import feature_clearance
from planner.probe.pose import choose_poses
from planner.probe.touches import measuring_path
from planner.verify import verify_plan
from planner.verify.openings import Sheet
from tests.scenes import bridge_config, combine, rectangle

# the worked case: a 16 mm tap hole, its stylus 41 deg off the axis, touching 2 mm deep
TAP_NORMAL = np.array([0.768, -0.074, 0.637]) / np.linalg.norm([0.768, -0.074, 0.637])
TAP_STYLUS = np.array([-0.991, -0.131, 0.0]) / np.linalg.norm([-0.991, -0.131, 0.0])
DEEP = bridge_config(touch_depth=2.0, sheet_thickness=4.0)  # the tip centre 2 mm down
STEM_RADIUS = 1.25


def _tap_hole(position: tuple[float, float, float] = (0.0, 0.0, 0.0)) -> MeasuringPoint:
    return MeasuringPoint(id="TAP", type="thread", x=position[0], y=position[1],
                          z=position[2], i=TAP_NORMAL[0], j=TAP_NORMAL[1], k=TAP_NORMAL[2],
                          diameter=16.0)


def _contact_stem_axes(mp: MeasuringPoint, stylus: np.ndarray, config: PlanConfig):
    """Each wall touch's stem axis (from the ball to the probe body) at contact."""
    radius, covered = 2.0, np.sqrt(2.0 ** 2 - STEM_RADIUS ** 2)
    for t in measuring_path(mp, config).touches:
        contact = t.point + radius * t.vector
        yield contact - covered * stylus, contact - 50.0 * stylus


def test_the_worked_tap_hole_puts_the_stem_a_millimetre_into_the_rim() -> None:
    """16 mm tap hole, stylus 41 deg off its axis, 2 mm deep: on the touch it leans towards,
    the stem's axis passes 0.23 mm from the rim's edge (1 mm into the sheet with its 1.25 mm
    radius), on the next 1.17 mm; the pose check refuses the orientation."""
    mp = _tap_hole()
    opening = Opening.of(mp, DEEP.sheet_thickness)
    axes = [opening.segment_distance(a, b) for a, b in _contact_stem_axes(mp, TAP_STYLUS, DEEP)]
    near = sorted(axes)[:2]
    assert near[0] == pytest.approx(0.23, abs=0.01)
    assert near[1] == pytest.approx(1.17, abs=0.01)
    found = feature_clearance(mp, TAP_STYLUS, DEEP)
    assert found.tilt == pytest.approx(41.3, abs=0.1)
    assert found.distance["stem"] == pytest.approx(0.23 - STEM_RADIUS, abs=0.01)
    assert not found.clear


def test_the_verifiers_own_sheet_finds_the_same_distances() -> None:
    """The verifier's branch and bound, not the planner's closed form, puts the stem's
    axis 0.23 and 1.17 mm from the rim on the worked case."""
    mp = _tap_hole()
    sheet = Sheet.around(mp, DEEP.sheet_thickness)
    axes = sorted(sheet.axis_distance(a, b) for a, b in _contact_stem_axes(mp, TAP_STYLUS, DEEP))
    assert axes[0] == pytest.approx(0.23, abs=0.01)
    assert axes[1] == pytest.approx(1.17, abs=0.01)


def test_along_the_axis_the_stem_keeps_the_touch_clearance_from_the_wall() -> None:
    """With the stylus on the axis the stem at contact stands R - tip radius from the axis:
    8 - 2 - 1.25 = 0.75 mm from the wall."""
    found = feature_clearance(_tap_hole(), -TAP_NORMAL, DEEP)
    assert found.tilt == pytest.approx(0.0, abs=1e-6)
    assert found.distance["stem"] == pytest.approx(0.75)
    assert found.clear


def _tilted(deg: float, across: bool) -> np.ndarray:
    t = np.radians(deg)
    return np.array([0.0, np.sin(t), -np.cos(t)]) if across else np.array(
        [np.sin(t), 0.0, -np.cos(t)])


def _slot() -> MeasuringPoint:
    return MeasuringPoint(id="S", type="circular_slot", x=0, y=0, z=0, i=0, j=0, k=1,
                          width=12.0, length=30.0, ax=1, ay=0, az=0)


def test_a_stylus_tilted_across_a_slot_strikes_a_side_along_it_an_end() -> None:
    """A 12 x 30 mm slot, the stylus 30 deg off its axis: tilted across it the stem meets
    the rim on the side touch it leans towards; tilted along it, on the end touch it leans
    towards (the end's half circle meets it as the side's straight rim does: both need the
    stylus within about 20 deg); at 15 deg both clear."""
    slot, config = _slot(), bridge_config()
    opening = Opening.of(slot, config.sheet_thickness)
    path = measuring_path(slot, config)
    for across, leaning in ((True, slice(0, 4)), (False, slice(4, 6))):
        stylus = _tilted(30.0, across)
        assert not feature_clearance(slot, stylus, config, path).clear
        per_touch = [opening.segment_distance(a, b) - STEM_RADIUS
                     for a, b in _contact_stem_axes(slot, stylus, config)]
        worst = int(np.argmin(per_touch))
        assert worst in range(6)[leaning]
        assert per_touch[worst] < config.machine.clearances.touch
        assert feature_clearance(slot, _tilted(15.0, across), config, path).clear


def _most_tilt(config: PlanConfig) -> float:
    mp = MeasuringPoint(id="H", type="hole", x=0, y=0, z=0, i=0, j=0, k=1, diameter=12.0)
    path = measuring_path(mp, config)
    clear = [deg for deg in np.arange(0.0, 45.1, 0.5)
             if feature_clearance(mp, _tilted(deg, True), config, path).clear]
    return float(max(clear))


def test_a_thicker_sheet_narrows_the_cone() -> None:
    """A 12 mm hole in a 1 mm sheet (touched 0.5 mm deep) takes a stylus leaning more than
    in a 4 mm sheet (2 mm deep): the deeper tip puts the stem lower past the rim."""
    thin = _most_tilt(bridge_config(sheet_thickness=1.0))
    thick = _most_tilt(bridge_config(sheet_thickness=4.0))
    assert thin > thick + 5
    assert 10.0 <= thin <= 25.0


def _far_block() -> BodyBVH:
    """A body far from the features: only their openings can be in the way."""
    return BodyBVH(combine(rectangle((900, 900, -500), (50, 0, 0), (0, 50, 0))), 4.0)


def test_the_planner_picks_an_orientation_near_the_axis_for_the_tap_hole() -> None:
    """The fixed rule, now checking the rim, measures the worked tap hole within a few
    degrees of its axis (the index grid's nearest), keeping the stem off the rim."""
    mp = _tap_hole((0.0, 0.0, 0.0))
    config = DEEP.model_copy(update={"home": (0.0, 0.0, 500.0)})
    q = mp.position + config.safety_distance * mp.normal
    (pose,) = choose_poses(q[None], mp.normal[None], config, _far_block(), mps=MPSet([mp]))
    assert pose.accessible
    assert pose.angle_to_normal < 6.0
    frame = head_frame(config.machine, mp.normal[None])
    assert feature_clearance(mp, frame.stylus(pose.angles), config).clear


def test_a_hole_no_indexed_orientation_enters_is_left_out_with_the_reason() -> None:
    """With a 60 deg index grid a hole whose axis lies 30 deg from its nearest orientations
    cannot be entered without the stem meeting the rim: inaccessible, the reason naming
    the rim, the hole and the cone."""
    t = np.radians(30.0)
    n = np.array([0.0, np.sin(t), np.cos(t)])
    mp = MeasuringPoint(id="H8", type="hole", x=0, y=0, z=0, i=n[0], j=n[1], k=n[2],
                        diameter=8.0)
    config = bridge_config(probe={"index_step": 60.0})
    q = mp.position + config.safety_distance * n
    (pose,) = choose_poses(q[None], n[None], config, _far_block(), mps=MPSet([mp]))
    assert not pose.accessible
    assert pose.reason == "no orientation clears the rim of the 8 mm hole within 45 deg"
    capped = config.model_copy(update={"feature_max_tilt": 10.0})
    (pose,) = choose_poses(q[None], n[None], capped, _far_block(), mps=MPSet([mp]))
    assert "within 10 deg" in pose.reason


def _one_feature_plan(mp: MeasuringPoint, config: PlanConfig) -> tuple[
        Plan, tuple[float, ...]]:
    """Home above the feature, the head already turned, down to the approach point, the
    measuring moves, and back."""
    path = measuring_path(mp, config)
    home = tuple(float(x) for x in path.points[0] + 150.0 * mp.normal)
    moves = [Move("transition", tuple(float(x) for x in path.points[0]), 0.0, 0.0)]
    moves += [Move(kind, tuple(float(x) for x in end), 0.0, 0.0, mp=mp.id)
              for end, kind in zip(path.points[1:], path.kinds, strict=True)]
    moves.append(Move("transition", home, 0.0, 0.0))
    summary = Summary(0.0, 0.0, 0.0, 0, 0, 0, 0, 0.0, 1)
    return Plan("optimised", [mp.id], moves, summary), home


def test_the_verifier_finds_the_stem_on_the_rim_of_the_worked_case() -> None:
    """Replayed with the stylus 41 deg off the tap hole's axis the verifier reports the stem
    against the opening on a touch; along the axis (A0 on a hole facing up) it finds no
    contact and puts the stem 0.75 mm from the wall."""
    frame = head_frame(DEEP.machine, TAP_NORMAL[None])
    # the bridge's A, B for the worked stylus: s = (sinA sinB, -sinA cosB, -cosA)
    b = float(np.degrees(np.arctan2(TAP_STYLUS[0], -TAP_STYLUS[1])))
    np.testing.assert_allclose(frame.stylus([90.0, b]), TAP_STYLUS, atol=1e-9)
    mp = _tap_hole((0.0, 0.0, 0.0))
    plan, home = _one_feature_plan(mp, DEEP)
    config = DEEP.model_copy(update={"home": home, "home_angles": (90.0, b)})
    body = combine(rectangle((900, 900, -500), (50, 0, 0), (0, 50, 0)))
    found = verify_plan(plan, MPSet([mp]), body, config)
    stems = [c for c in found.contacts if c.part == "stem" and c.against == "opening"]
    assert stems and stems[0].kind in ("touch", "retract", "position")

    up = MeasuringPoint(id="UP", type="thread", x=0, y=0, z=0, i=0, j=0, k=1, diameter=16.0)
    plan, home = _one_feature_plan(up, DEEP)
    config = DEEP.model_copy(update={"home": home, "home_angles": (0.0, 0.0)})
    clean = verify_plan(plan, MPSet([up]), body, config)
    assert clean.ok
    assert clean.rim_distance["UP"] == pytest.approx(0.75, abs=2e-3)


def test_the_verifier_ignores_the_openings_only_when_told() -> None:
    """With openings = "ignored" the same tilted replay has no contact (tip and stem were
    exempt inside features before the rims were modelled) and reports no rim distances."""
    frame = head_frame(DEEP.machine, TAP_NORMAL[None])
    b = float(np.degrees(np.arctan2(TAP_STYLUS[0], -TAP_STYLUS[1])))
    assert np.allclose(frame.stylus([90.0, b]), TAP_STYLUS)
    mp = _tap_hole()
    plan, home = _one_feature_plan(mp, DEEP)
    config = DEEP.model_copy(update={"home": home, "home_angles": (90.0, b),
                                     "openings": "ignored"})
    body = combine(rectangle((900, 900, -500), (50, 0, 0), (0, 50, 0)))
    found = verify_plan(plan, MPSet([mp]), body, config)
    assert found.ok and not found.rim_distance


def test_a_plan_reports_each_features_tilt_and_rim_distance_as_the_verifier_measured() -> None:
    """Through the planner on a pocketed plate: every measured hole and slot is in
    plan.json's features with its tilt and the stem's least rim distance, which the
    verifier's own model confirms to within its certificate; the summary and the report
    name the nearest; the DMIS program's header names the sheet."""
    from planner.io.dmis import write_dmis
    from planner.pipeline import PlanResult, Problem, plan
    from planner.report.html import report_html
    from planner.sequencing import MaxIterations
    from tests.scenes import mp as record
    from tests.scenes import wall_and_pocket

    mps = MPSet([{**record("H", (40, -30, 0), (0, 0, 1), "hole"), "diameter": 10},
                 {**record("M", (60, 30, 0), (0, 0, 1), "thread"), "diameter": 6.8},
                 {**record("C", (140, 30, 0), (0, 0, 1), "circular_slot"), "width": 8,
                  "length": 16, "ax": 0, "ay": 1, "az": 0},
                 record("A", (50, 0, 0), (0, 0, 1))])
    config = bridge_config(home=(100.0, 0.0, 300.0))
    result = plan(Problem(wall_and_pocket(), mps), config, stop=MaxIterations(20), workers=1)
    assert {f["mp"] for f in result.features} == {"H", "M", "C"}
    for f in result.features:
        assert 0.0 <= f["tilt"] <= 45.0 and f["thickness"] == 1.0
        assert f["rim_distance"] >= config.machine.clearances.touch - 1e-9
        assert f["verified_rim_distance"] == pytest.approx(f["rim_distance"], abs=2e-3)
    again = PlanResult.from_dict(result.to_dict())
    assert again.features == result.features
    nearest = min(result.features, key=lambda f: f["rim_distance"])["mp"]
    assert "holes and slots: 3 measured" in result.summary()
    assert nearest in result.summary().split("holes and slots:")[1]
    assert "Holes and slots" in report_html(result, wall_and_pocket(), mps)
    assert "$$ sheet 1 mm, touch depth 0.5 mm" in write_dmis(result.plan, mps, config)


def test_the_verifiers_sheet_is_within_its_certificate_where_a_stem_grazes_a_rim() -> None:
    """A long axis through the rim's edge (true distance 0): the branch and bound returns a
    distance reached no more than EPS above it, which is why the replay asks the clearance
    of the distance less EPS."""
    from planner.verify.openings import EPS

    sheet = Sheet(np.zeros(3), np.eye(3), 5.0, 0.0, False, 1.5)
    a = np.array([-35.838782253983275, 0, -40.838782253983275])
    b = np.array([31.62184304295729, 0, 26.62184304295729])
    assert Opening(np.zeros(3), np.eye(3), 5.0, 0.0, False, 1.5).segment_distance(a, b) == 0.0
    assert 0.0 <= sheet.axis_distance(a, b) <= EPS


def test_what_the_pose_check_finds_clear_replays_clear_at_the_edge_of_the_cone() -> None:
    """A 12 mm hole, the stylus leaning 19.9 to 20.5 deg in 0.02 deg steps (where its stem's
    margin runs out): every lean the planner accepts, the verifier replays without a contact,
    and at least one lean is accepted and one refused (the band is crossed)."""
    body = combine(rectangle((900, 900, -500), (50, 0, 0), (0, 50, 0)))
    hole = MeasuringPoint(id="H12", type="hole", x=0, y=0, z=0, i=0, j=0, k=1, diameter=12.0)
    config = bridge_config()
    frame = head_frame(config.machine, hole.normal[None])
    verdicts = []
    for lean in np.arange(19.9, 20.5, 0.02):
        angles = (float(lean), 0.0)
        accepted = feature_clearance(hole, frame.stylus(angles), config).clear
        if accepted:
            plan, home = _one_feature_plan(hole, config)
            replay = verify_plan(plan, MPSet([hole]), body, config.model_copy(
                update={"home": home, "home_angles": angles}))
            assert replay.ok, (lean, replay.contacts[:1])
        verdicts.append(accepted)
    assert any(verdicts) and not all(verdicts)
