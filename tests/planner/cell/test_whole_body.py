"""The project's own whole body on the two-arm cell: both sides, a door opening each, MPs
on both faces of each side, a fixture under both sills (tests/cell_scenes.py)."""

from __future__ import annotations

from planner.cell.layout import machine_config
from planner.cell.strategy import _placed
from planner.config import PlanConfig
from planner.machine import head_frame
from planner.paths.matrix import approach_points, prepare
from planner.pipeline import Problem, plan
from planner.points import MPSet
from planner.probe.pose import choose_poses
from planner.sequencing import MaxRuntime
from tests.cell_scenes import whole_body_mps, whole_body_scene

SCENE = whole_body_scene()
MPS = whole_body_mps()
CONFIG = PlanConfig.from_dict({"cell": {"preset": "two-arms", "split": "plane",
                                        "standoff": 600.0}})


def test_only_the_far_arm_with_the_extension_reaches_each_sides_inner_faces() -> None:
    """An inner face's -n points back along the near arm's ram (75 deg beyond its reach).
    The far arm reaches it through its own side's opening, its stylus leaning into the
    60 mm or 50 mm beside it, but only with the extension: the straight build's head and ram
    would have to follow the stylus into the cabin's far side."""
    _, machines = _placed(CONFIG, CONFIG.cell, Problem(SCENE, MPS))  # type: ignore[arg-type]
    checker = prepare(SCENE, CONFIG, workers=1)
    inner = MPSet([m for m in MPS if m.id[1] == "I"])
    approach = approach_points(inner, CONFIG)
    reached = {}
    for machine in machines:
        for build in CONFIG.probes:
            cfg = machine_config(CONFIG, machine, None).for_build(build)
            poses = choose_poses(approach, inner.normals, cfg, checker.bvh,
                                 head_frame(cfg.machine, inner.normals), inner)
            reached[machine.name, build.name] = sorted(
                m.id for m, p in zip(inner, poses, strict=True) if p.accessible)
    assert reached["left", "straight"] == reached["right", "straight"] == []
    assert reached["left", "ext200"] == ["RI0", "RI1", "RI2"]
    assert reached["right", "ext200"] == ["LI0", "LI1", "LI2"]


def test_the_whole_body_on_the_plane_split_replays_clean_and_keeps_the_arms_apart() -> None:
    """Each arm measures its side's outer face and its half of the roof, 0 contacts, the two
    programs apart; each side's inner faces are its own arm's by the plane, which cannot
    measure them (the far arm's reach across the body is the rest of issue 42)."""
    result = plan(Problem(SCENE, MPS), CONFIG, stop=MaxRuntime(1.0), workers=1)
    assert result.arm_distance is not None and result.arm_distance["distance"] >= 10.0
    for machine in result.machines:
        assert machine.result is not None
        assert not machine.result.verification["contacts"]
        side = machine.name[0].upper()
        assert sorted(machine.result.plan.sequence) == sorted(
            m.id for m in MPS if m.id.startswith(f"{side}O")
            or (m.id.startswith("T") and m.id.endswith("0" if side == "L" else "1")))
        left_out = machine.inaccessible
        assert sorted(left_out) == [f"{side}I{k}" for k in range(3)]
        for why in left_out.values():
            assert why.startswith("straight: no head orientation within 45 deg")
            assert "ext200: not tried" in why


ASSIGNED = PlanConfig.from_dict({"cell": {"preset": "two-arms", "split": "assigned",
                                          "standoff": 600.0}})


def test_the_far_arm_gets_into_the_cabin_only_by_its_way_out_along_the_ram() -> None:
    """With nothing kept out, the right arm with the extension reaches the left side's
    inner faces only when a pair no dummy point joins may go out back along the ram
    (exit_routes): without, no chain of local paths joins them to home."""
    _, machines = _placed(ASSIGNED, ASSIGNED.cell, Problem(SCENE, MPS))  # type: ignore[arg-type]
    mine = MPSet([m for m in MPS if m.id.startswith(("RO", "LI"))])
    cfg = machine_config(ASSIGNED, machines[1], None)
    result = plan(Problem(SCENE, mine), cfg.model_copy(update={"exit_routes": True}),
                  stop=MaxRuntime(1.0), workers=1)
    assert sorted(result.plan.sequence) == sorted(m.id for m in mine)
    assert not result.verification["contacts"]
    without = plan(Problem(SCENE, mine), cfg, stop=MaxRuntime(1.0), workers=1)
    assert sorted(without.plan.sequence) == sorted(m.id for m in mine if m.id[1] == "O")
    assert "no chain of collision-free local paths" in without.plan.summary.inaccessible["LI0"]


def test_the_assigned_split_measures_one_sides_inner_faces_across_the_body() -> None:
    """The left arm reaches across the cabin to the right side's inner faces beside the
    opening (the one on the sill is 25 mm above the right arm's outer MP there, and would
    cost it); the right arm's reach to the left side's meets the left arm's at the same
    places along the car and is left out, naming why. Each program replays clean against
    its own region and the two keep cell.arm_gap apart."""
    result = plan(Problem(SCENE, MPS), ASSIGNED, stop=MaxRuntime(1.0), workers=1)
    assert result.arm_distance is not None and result.arm_distance["distance"] >= 10.0
    left, right = result.machines
    assert left.result is not None and right.result is not None
    assert {"RI0", "RI1"} <= set(left.result.plan.sequence)
    assert "RO2" in right.result.plan.sequence
    assert sum(m.measured for m in result.machines) >= 20  # 18 on the plane split
    for m in (left, right):
        assert not m.result.verification["contacts"]  # type: ignore[union-attr]
        assert m.config.machine.keep_out is not None
    assert any("meets the other arm's" in n for n in result.notes)
    assert left.inaccessible["LI0"].startswith(
        "the far arm: its reach across the body meets the other arm's; straight: no head")
