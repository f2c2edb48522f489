"""A cell of two horizontal arms: the MPs split by the separating plane, each arm planned on
its own side, the plane moved to balance the programs, and the verifier proving that no
part of either arm reaches into the gap between them."""

from __future__ import annotations

import numpy as np
import pytest
import trimesh

from planner.cell import keep_out, next_offset, place_machines
from planner.cell.result import CellTrial, MachinePlan
from planner.config import CellConfig, KeepOut, PlanConfig
from planner.errors import InputError, PlanningError
from planner.geometry.body import Body, body_from_arrays
from planner.geometry.bvh import BodyBVH
from planner.machine import head_frame, place_parts
from planner.pipeline import Problem, plan
from planner.pipeline.budget import SearchBudget
from planner.points import MPSet
from planner.sequencing import MaxRuntime
from planner.verify import verify_plan
from planner.verify.obstacles import ObstacleScene
from tests.scenes import mp


def _box() -> Body:
    """A 400 x 300 x 200 mm box on z = 0, symmetric about the XOZ plane (y from -150 to
    150)."""
    box = trimesh.creation.box(extents=(400.0, 300.0, 200.0))
    box.apply_translation((0.0, 0.0, 100.0))
    return body_from_arrays(np.asarray(box.vertices), np.asarray(box.faces))


BOX = _box()


def _sides() -> list[dict[str, object]]:
    """Eight MPs on each long face, each the mirror image of one on the other."""
    records = []
    for k, x in enumerate((-120, -40, 40, 120)):
        for z in (60, 140):
            records.append(mp(f"L{k}{z}", (x, -150, z), (0, -1, 0)))
            records.append(mp(f"R{k}{z}", (x, 150, z), (0, 1, 0)))
    return records


def _config(**cell: object) -> PlanConfig:
    """The box's cell, balanced unless ``cell`` says otherwise (these tests pin the plane's
    split and its balancing; the assigned split has tests of its own)."""
    return PlanConfig.from_dict({"cell": {"preset": "two-arms", "standoff": 300.0,
                                          "split": "balanced", **cell}})


def _plan(mps: MPSet, **cell: object):  # type: ignore[no-untyped-def]
    return plan(Problem(BOX, mps), _config(**cell), stop=MaxRuntime(0.5), workers=1)


def test_a_splits_arms_are_planned_at_the_same_time_and_plan_as_one_after_the_other() -> None:
    top = [mp(f"T{s}{k}", (x, sign * 60, 200), (0, 0, 1))
           for s, sign in (("L", -1), ("R", 1)) for k, x in enumerate((-100, 0, 100))]
    mps = MPSet(_sides() + top)
    together = plan(Problem(BOX, mps), _config(), stop=MaxRuntime(0.5), workers=2)
    in_turn = _plan(mps)  # one core: the arms one after the other, in this process
    (a0, a1), (b0, b1) = (m.planned for m in together.machines)
    assert max(a0, b0) < min(a1, b1), "the two arms' planning did not overlap"
    first, second = (m.planned for m in in_turn.machines)
    assert first[1] <= second[0]
    for a, b in zip(together.machines, in_turn.machines, strict=True):
        assert (a.name, a.mp_ids, a.measured) == (b.name, b.mp_ids, b.measured)
        assert a.total_time == pytest.approx(b.total_time, rel=1e-9)
        assert a.result is not None and not a.result.verification["contacts"]


def test_a_symmetric_body_gives_two_mirror_image_programs() -> None:
    top = [mp(f"T{s}{k}", (x, sign * 60, 200), (0, 0, 1))
           for s, sign in (("L", -1), ("R", 1)) for k, x in enumerate((-100, 0, 100))]
    result = _plan(MPSet(_sides() + top))
    left, right = result.machines
    assert (left.name, right.name) == ("left", "right")
    assert left.measured == right.measured == 11
    assert left.total_time == pytest.approx(right.total_time, rel=1e-9)

    def mirrored(name: str) -> str:
        return name.replace("TL", "TR") if name.startswith("T") else "R" + name[1:]

    seq_l = [mirrored(s) for s in left.result.plan.sequence]
    seq_r = right.result.plan.sequence
    assert seq_l in (seq_r, seq_r[::-1])
    if seq_l == seq_r:  # then move by move, the right's is the left's mirrored in y
        ends_l = np.array([m.end for m in left.result.plan.moves]) * (1, -1, 1)
        ends_r = np.array([m.end for m in right.result.plan.moves])
        assert np.allclose(ends_l, ends_r, atol=1e-6)
    assert result.cell.machines is not None
    home_l, home_r = (np.array(m.home) for m in result.cell.machines)
    assert np.allclose(home_l * (1, -1, 1), home_r)


def test_the_two_programs_are_measured_apart_and_a_plan_closer_than_arm_gap_is_refused(
        ) -> None:
    """Each arm keeps half the plane's 20 mm gap plus its parts' clearances from the plane:
    the programs are at least 20 mm apart at every pair of poses. Asking for more than the
    two arms on a 300 mm standoff from a 300 mm wide box can keep is refused."""
    top = [mp(f"T{s}{k}", (x, sign * 60, 200), (0, 0, 1))
           for s, sign in (("L", -1), ("R", 1)) for k, x in enumerate((-100, 0, 100))]
    mps = MPSet(_sides() + top)
    result = _plan(mps, split="plane")
    assert result.arm_distance is not None and result.arm_distance["distance"] >= 20.0
    assert "at every pair of poses (cell.arm_gap 10 mm)" in result.summary()
    assert "  nearest: left's " in result.summary()
    assert "at every pair of poses (cell.arm_gap 10 mm)." in result.report(BOX, mps)
    with pytest.raises(PlanningError, match=r"come within .* \(cell.arm_gap 5000 mm\): "
                       r"they could meet: left's \w+ on move"):
        _plan(mps, split="plane", arm_gap=5000.0)


def test_an_mp_only_the_left_arm_reaches_goes_to_the_left_program() -> None:
    """A left face MP: the right arm would have to reach across the plane (and the body)
    for it; it is the left's, and a set with nothing on the right leaves the right idle."""
    only_left = [r for r in _sides() if str(r["id"]).startswith("L")]
    result = _plan(MPSet(only_left))
    left, right = result.machines
    assert sorted(left.result.plan.sequence) == sorted(str(r["id"]) for r in only_left)
    assert right.result is None and right.measured == 0 and right.total_time == 0.0
    assert result.makespan == left.total_time


def test_balancing_moves_shared_mps_to_the_less_loaded_arm() -> None:
    """Nine MPs on the top, all on the left of the XOZ plane: the paper's split gives them
    all to the left arm. Moving the plane hands the ones nearest it to the right arm, and
    the makespan falls."""
    top = [mp(f"T{k}{j}", (x, y, 200), (0, 0, 1)) for k, x in enumerate((-100, 0, 100))
           for j, y in enumerate((-20, -60, -100))]
    mps = MPSet(_sides() + top)
    plane = _plan(mps, split="plane")
    balanced = _plan(mps)
    assert len(plane.trials) == 1 and plane.offset == 0.0
    assert balanced.trials[0].makespan == pytest.approx(plane.makespan, rel=0.05)
    assert balanced.makespan < plane.makespan
    assert balanced.offset < 0.0
    moved = [s for s in balanced.machine("right").result.plan.sequence if s.startswith("T")]
    assert moved and all(s.endswith("0") or s.endswith("1") for s in moved)  # nearest first
    measured = sum(m.measured for m in balanced.machines)
    left_out = sum(len(m.inaccessible) for m in balanced.machines)
    assert measured + left_out == len(mps) and measured >= 0.9 * len(mps)
    for m in balanced.machines:
        assert m.result.verification["contacts"] == []


def test_the_verifier_finds_a_part_that_reaches_across_the_plane() -> None:
    """The left program replayed with the plane moved 200 mm towards the left arm: its
    parts now cross it, and the verifier says which and where."""
    result = _plan(MPSet([r for r in _sides() if str(r["id"]).startswith("L")]))
    left = result.machine("left")
    assert left.result is not None
    assert left.result.verification["contacts"] == []
    moved = left.config.model_copy(update={"machine": left.config.machine.model_copy(
        update={"keep_out": KeepOut(normal=(0.0, 1.0, 0.0), offset=-200.0)})})
    report = verify_plan(left.result.plan, left.mps(MPSet(_sides())), BOX, moved)
    assert report.contacts and {c.against for c in report.contacts} == {"keep-out"}
    assert min(report.keep_out_distance.values()) < 0


def test_the_planners_keep_out_blocks_a_probe_beyond_the_plane() -> None:
    """BodyBVH with a keep-out: a sphere clear of the body but across the plane collides;
    the same sphere short of the plane does not."""
    import fcl
    bvh = BodyBVH(BOX, 4.0, ((0.0, 1.0, 0.0), -160.0))
    ball = fcl.CollisionObject(fcl.Sphere(5.0), fcl.Transform(np.array([0.0, -162.0, 100.0])))
    clear = fcl.CollisionObject(fcl.Sphere(5.0), fcl.Transform(np.array([0.0, -170.0, 100.0])))
    assert bvh.any_collides([ball]) and not bvh.any_collides([clear])
    plain = BodyBVH(BOX, 4.0)
    assert not plain.any_collides([ball])
    moved = plain.with_keep_out(((0.0, 1.0, 0.0), -160.0))  # the same BVH, a keep-out added
    assert moved.any_collides([ball]) and not plain.any_collides([ball])
    assert moved.segment_is_free(np.array([0.0, -180.0, 100.0]), np.array([50.0, -180.0, 100.0]))
    assert not moved.segment_is_free(np.array([0.0, -180.0, 100.0]),
                                     np.array([0.0, -158.0, 100.0]))


def test_the_verifiers_plane_distance_is_the_farthest_corner_of_each_part() -> None:
    """Each part's distance from the plane against brute force over points of its
    surface (the box's corners, the cylinders' rims, the sphere's pole)."""
    config = PlanConfig(machine={"kind": "horizontal_arm", "ram_direction": (0, -1, 0),
                                 "keep_out": {"normal": (0.3, 1.0, 0.2), "offset": 50.0}})
    frame = head_frame(config.machine)
    scene = ObstacleScene(BOX, config)
    n = np.array(config.machine.keep_out.unit)  # type: ignore[union-attr]
    stylus = frame.stylus([60.0, 30.0])
    for part in place_parts(np.array([10.0, -40.0, 80.0]), stylus, frame, config):
        t = np.linspace(0, 2 * np.pi, 3601)
        if part.shape == "sphere":
            points = part.centre + part.radius * n[None]
        elif part.shape == "cylinder":
            ring = np.stack([np.cos(t), np.sin(t), 0 * t], axis=1) * part.radius
            points = np.vstack([part.centre + (ring + np.array([0.0, 0.0, h])) @ part.rotation.T
                                for h in (-part.length / 2, part.length / 2)])
        else:
            corners = np.array([[x, y, z] for x in (-1, 1) for y in (-1, 1) for z in (-1, 1)])
            points = part.centre + (corners * (part.radius, part.radius, part.length / 2)
                                    ) @ part.rotation.T
        assert scene.plane_distance(part) == pytest.approx(50.0 - float((points @ n).max()),
                                                           abs=1e-3)


def test_the_preset_places_two_arms_facing_each_other_across_the_plane() -> None:
    left, right = place_machines(CellConfig(preset="two-arms", standoff=300.0,
                                            travel_margin=500.0), BOX.bounds)
    assert left.home[1] == pytest.approx(-450.0) and right.home[1] == pytest.approx(450.0)
    assert left.home[2] == right.home[2] == pytest.approx(500.0)
    assert left.machine.ram_direction == pytest.approx((0.0, -1.0, 0.0))
    assert right.machine.ram_direction == pytest.approx((0.0, 1.0, 0.0))
    assert left.machine.travel_x is not None and left.machine.travel_x.min == pytest.approx(-700)
    lim = keep_out(CellConfig(preset="two-arms", plane_gap=20.0), 0, 5.0)
    assert lim.normal == (0.0, 1.0, 0.0) and lim.offset == pytest.approx(-5.0)
    lim = keep_out(CellConfig(preset="two-arms", plane_gap=20.0), 1, 5.0)
    assert lim.normal == (-0.0, -1.0, -0.0) and lim.offset == pytest.approx(-15.0)


def test_next_offset_moves_mps_from_the_longer_program_towards_equal_times() -> None:
    config = PlanConfig()
    coordinate = np.arange(-95.0, 100.0, 10.0)  # 20 MPs, 10 each side of 0

    def trial(offset: float, first: float, second: float) -> CellTrial:
        def share(t: float, count: int) -> MachinePlan:
            return MachinePlan("m", config, ["x"] * count, None, t, count)
        k = int(np.searchsorted(coordinate, offset))
        return CellTrial(offset, (share(first, k), share(second, 20 - k)))

    # the first program 40 s longer at 10 s per MP: two of its MPs go over
    assert next_offset([trial(0.0, 120.0, 80.0)], coordinate, 5.0) == pytest.approx(-20.0)
    # interpolation between a split each side of equal
    tried = [trial(0.0, 120.0, 80.0), trial(-40.0, 60.0, 140.0)]
    assert next_offset(tried, coordinate, 5.0) == pytest.approx(-10.0)
    # nothing left to try next to the target
    near = [trial(x, 100.0 + x, 100.0 - x) for x in (-30.0, -20.0, -10.0, 0.0, 10.0, 20.0)]
    assert next_offset(near, coordinate, 5.0) is None


@pytest.mark.parametrize(("cell", "field", "reason"), [
    ({"machines": [{"name": "a", "home": [0, 0, 0]}, {"name": "a", "home": [0, 0, 0]}]},
     "config.cell", "names must differ"),
    ({"preset": "two-arms", "machines": [{"name": "a", "home": [0, 0, 0]},
                                         {"name": "b", "home": [0, 0, 0]}]},
     "config.cell", "not both"),
    ("three-arms", "config.cell", "unknown cell preset"),
    ({"preset": "two-arms", "plane_normal": [0, 0, 1]}, None, None),
])
def test_a_bad_cell_names_the_field(cell: object, field: str | None, reason: str | None) -> None:
    if field is None:
        with pytest.raises(InputError, match="plane_normal"):
            place_machines(PlanConfig.from_dict({"cell": cell}).cell, BOX.bounds)  # type: ignore[arg-type]
        return
    with pytest.raises(InputError) as err:
        PlanConfig.from_dict({"cell": cell})
    assert err.value.field == field and reason in str(err.value)


def test_a_plan_json_of_a_cell_reads_back() -> None:
    top = [mp(f"T{k}{j}", (x, y, 200), (0, 0, 1)) for k, x in enumerate((-100, 0, 100))
           for j, y in enumerate((-20, -60, -100))]
    result = _plan(MPSet(_sides() + top))
    assert len(result.trials) > 1  # the balancing tried more than the first split
    import json

    from planner.cell import CellResult
    back = CellResult.from_dict(json.loads(json.dumps(result.to_dict())))
    assert back.kept == result.kept and back.offset == result.offset
    assert back.movable == result.movable and back.notes == result.notes
    assert back.arm_distance == result.arm_distance is not None
    for a, b in zip(back.trials, result.trials, strict=True):
        assert a.offset == b.offset
        assert [(m.name, m.total_time, m.measured) for m in a.machines] == [
            (m.name, m.total_time, m.measured) for m in b.machines]
    for a, b in zip(back.machines, result.machines, strict=True):
        assert a.mp_ids == b.mp_ids and a.config == b.config
        assert a.config.machine.keep_out == b.config.machine.keep_out is not None
        assert a.result is not None and b.result is not None
        assert a.result.plan == b.result.plan
    with pytest.raises(KeyError, match="left, right"):
        back.machine("middle")
    assert back.summary() == result.summary()



def test_the_plane_moves_only_where_no_mp_near_it_is_lost() -> None:
    """Top MPs (facing up) can change arms; the faces' MPs (facing out) cannot: no place
    for the plane hands a face to the far arm, and none sits where an MP beside it would
    have no room on either side."""
    from planner.cell.reach import movable_offsets
    from planner.geometry.collision import CollisionChecker
    top = [mp(f"T{k}{j}", (x, y, 200), (0, 0, 1)) for k, x in enumerate((-100, 0, 100))
           for j, y in enumerate((-20, -60, -100))]
    mps = MPSet(_sides() + top)
    config = _config()
    assert config.cell is not None
    machines = place_machines(config.cell, BOX.bounds)
    allowed = movable_offsets(CollisionChecker(BOX, config).bvh, mps, config,
                              config.cell, machines, reach=400.0)
    assert -40.0 in allowed and -80.0 in allowed  # between the rows of top MPs
    assert all(-150.0 < a < 150.0 for a in allowed)
    coordinate = mps.positions[:, 1]
    for a in allowed:  # never within the gap of an MP
        assert np.min(np.abs(coordinate - a)) >= 10.0


def test_next_offset_keeps_to_the_allowed_places() -> None:
    config = PlanConfig()
    coordinate = np.arange(-95.0, 100.0, 10.0)

    def share(t: float, count: int) -> MachinePlan:
        return MachinePlan("m", config, ["x"] * count, None, t, count)

    first = CellTrial(0.0, (share(120.0, 10), share(80.0, 10)))
    # two MPs should move; the plane may only go to -10 or +30
    assert next_offset([first], coordinate, 5.0, [-10.0, 0.0, 30.0]) == -10.0
    assert next_offset([first], coordinate, 5.0, [0.0]) is None


def test_the_node_test_alone_keeps_the_tip_off_the_keep_out() -> None:
    """In collision mode dsv the capsule test (which holds the keep-out) does not run: the
    checker and the sweeps still refuse a tip move across the plane."""
    from planner.geometry.collision import CollisionChecker
    from planner.machine.sweep import AssemblySweep
    config = PlanConfig(collision_mode="dsv", machine={
        "kind": "horizontal_arm", "ram_direction": (0, -1, 0),
        "keep_out": {"normal": (0.0, 1.0, 0.0), "offset": -170.0}})
    checker = CollisionChecker(BOX, config)
    a, b = np.array([0.0, -250.0, 100.0]), np.array([0.0, -200.0, 100.0])
    across = np.array([0.0, -168.0, 100.0])
    assert checker.segment_is_free(a, b) and checker.path_is_free(np.array([a, b]))
    assert not checker.segment_is_free(a, across)
    assert not checker.path_is_free(np.array([a, b, across]))
    sweep = AssemblySweep(checker.bvh, config, head_frame(config.machine))
    stylus = np.array([0.0, 1.0, 0.0])  # along +Y, towards the plane
    assert sweep.translation_is_free(a - (0, 100, 0), b - (0, 100, 0), stylus)
    assert not sweep.translation_is_free(a, np.array([0.0, -171.0, 100.0]), stylus)


def test_a_home_across_the_plane_is_refused_naming_it() -> None:
    config = PlanConfig.from_dict({"cell": {"machines": [
        {"name": "a", "home": [0, 100, 300], "machine": {"kind": "horizontal_arm",
                                                         "ram_direction": [0, -1, 0]}},
        {"name": "b", "home": [0, 450, 500], "machine": {"kind": "horizontal_arm",
                                                         "ram_direction": [0, 1, 0]}}]}})
    with pytest.raises(InputError) as err:
        plan(Problem(BOX, MPSet(_sides())), config, stop=MaxRuntime(0.5), workers=1)
    assert err.value.field == "config.cell.machines.0.home" and "across" in str(err.value)


def test_a_split_that_cannot_be_planned_stops_the_balancing_and_keeps_the_first(
        monkeypatch: pytest.MonkeyPatch) -> None:
    import planner.cell.arms as cell_plan  # workers=1: the arms are planned in this process
    from planner.errors import PlanningError
    calls = []
    real = cell_plan.plan_machine

    def failing(*args, **kwargs):  # type: ignore[no-untyped-def]
        calls.append(1)
        if len(calls) > 2:  # both arms of the first split plan; the next split fails
            raise PlanningError("the verifier still finds 1 contact")
        return real(*args, **kwargs)

    monkeypatch.setattr(cell_plan, "plan_machine", failing)
    top = [mp(f"T{k}{j}", (x, y, 200), (0, 0, 1)) for k, x in enumerate((-100, 0, 100))
           for j, y in enumerate((-20, -60, -100))]
    result = _plan(MPSet(_sides() + top))
    assert len(result.trials) == 1 and result.kept == 0
    assert result.notes and "could not be planned" in result.notes[0]
    assert "balancing stopped" in result.summary()


def test_next_offset_stays_between_the_splits_either_side_of_equal() -> None:
    config = PlanConfig()
    coordinate = np.arange(-95.0, 100.0, 10.0)

    def share(t: float, count: int) -> MachinePlan:
        return MachinePlan("m", config, ["x"] * count, None, t, count)

    first = CellTrial(0.0, (share(120.0, 10), share(80.0, 10)))  # the first is longer
    # the only allowed place gives the first arm more MPs: not worth planning
    assert next_offset([first], coordinate, 5.0, [0.0, 30.0]) is None
    assert next_offset([first], coordinate, 5.0, [-30.0, 0.0, 30.0]) == -30.0


def test_later_splits_reuse_the_earlier_ones_legs_and_plan_the_same() -> None:
    """The balanced cell with each machine's poses and legs kept from split to split plans
    the same splits, programs and makespans as computing every split anew, and its later
    splits compute fewer legs than all their pairs."""
    top = [mp(f"T{k}{j}", (x, y, 200), (0, 0, 1)) for k, x in enumerate((-100, 0, 100))
           for j, y in enumerate((-20, -60, -100))]
    mps = MPSet(_sides() + top)
    cold = SearchBudget(warm_start=False)  # the joint search's starts as without a memo
    reused = plan(Problem(BOX, mps), _config(), stop=MaxRuntime(0.5), workers=1, budget=cold)
    anew = plan(Problem(BOX, mps), _config(), stop=MaxRuntime(0.5), workers=1,
                reuse_splits=False, budget=cold)
    assert len(reused.trials) == len(anew.trials) > 1
    for a, b in zip(reused.trials, anew.trials, strict=True):
        assert a.offset == b.offset
        for x, y in zip(a.machines, b.machines, strict=True):
            assert (x.mp_ids, x.measured) == (y.mp_ids, y.measured)
            assert x.total_time == pytest.approx(y.total_time, rel=1e-9)
            assert x.result is not None and y.result is not None
            assert x.result.plan.sequence == y.result.plan.sequence
            assert y.result.matrix_stats["reused_pairs"] == 0
    later = [m.result.matrix_stats for t in reused.trials[1:] for m in t.machines
             if m.result is not None]
    assert all(s["reused_pairs"] > 0 and s["pairs"] < s["all_pairs"] for s in later)
    assert reused.makespan == pytest.approx(anew.makespan, rel=1e-9)


def test_a_later_splits_joint_search_starts_from_the_machines_previous_tour(
        monkeypatch: pytest.MonkeyPatch) -> None:
    """Each later split's first start is the same machine's order in the split before (its
    MPs that left taken out, the new ones put in): a tour of exactly this split's MPs that
    keeps the earlier order."""
    import planner.pipeline.joint as joint
    real = joint.warm_tour
    starts: list[tuple[list[str], list[str]]] = []

    def recording(order, mps, nodes, costs):  # type: ignore[no-untyped-def]
        tour = real(order, mps, nodes, costs)
        starts.append((list(order), [mps[v - 1].id for v in tour if v]))
        assert sorted(tour) == sorted(nodes) and tour[0] == 0
        return tour

    monkeypatch.setattr(joint, "warm_tour", recording)
    top = [mp(f"T{k}{j}", (x, y, 200), (0, 0, 1)) for k, x in enumerate((-100, 0, 100))
           for j, y in enumerate((-20, -60, -100))]
    result = _plan(MPSet(_sides() + top))
    assert len(result.trials) > 1
    later = sum(1 for t in result.trials[1:] for m in t.machines if m.measured)
    assert len(starts) == later  # one warm start per machine of each later split
    for order, tour in starts:
        kept = [i for i in tour if i in order]
        assert kept == [i for i in order if i in tour]  # the earlier order, kept


def test_a_first_split_already_balanced_looks_for_no_other_place_for_the_plane() -> None:
    """Mirror-image sides give equal programs at the paper's split: the balancing has nothing
    to do, so neither the plane's reach nor another split is computed."""
    top = [mp(f"T{s}{k}", (x, sign * 60, 200), (0, 0, 1))
           for s, sign in (("L", -1), ("R", 1)) for k, x in enumerate((-100, 0, 100))]
    result = _plan(MPSet(_sides() + top))
    assert len(result.trials) == 1 and result.movable is None
    assert "reach" not in result.stage_seconds
