"""The body in its fixture, on its table: every check and the verifier treat the fixture like
the body, without the body's exemptions at an MP, and reasons name the fixture part."""

from __future__ import annotations

import builtins
from pathlib import Path

import numpy as np
import pytest
import trimesh

from planner.config import MachineConfig
from planner.errors import InputError
from planner.geometry.body import body_from_arrays, load_body
from planner.geometry.bvh import BodyBVH
from planner.geometry.collision import CollisionChecker
from planner.geometry.scene import (
    OVERLAP_SPACING,
    FixturePart,
    Scene,
    Table,
    check_scene,
    load_fixture_part,
    overlap_depth,
)
from planner.io.dmis import write_dmis
from planner.machine.model import head_frame
from planner.machine.sweep import AssemblySweep
from planner.paths.assembly import Move, Plan, Summary
from planner.paths.matrix import build_time_matrix, prepare
from planner.pipeline import Problem, plan
from planner.points import MPSet
from planner.sequencing import MaxIterations
from planner.verify import verify_plan
from tests.scenes import bridge_config, combine, mp, rectangle
from tests.step_files import plate_with_hole_step

PLATE = combine(rectangle((0, -50, 0), (200, 0, 0), (0, 100, 0)))  # z = 0, x 0..200, |y| <= 50
TWO = MPSet([mp("A", (40, 0, 0), (0, 0, 1)), mp("B", (160, 0, 0), (0, 0, 1))])
CFG = bridge_config(home=(100.0, 0.0, 300.0))


def box(name: str, lo: tuple[float, float, float], hi: tuple[float, float, float]
        ) -> FixturePart:
    """A closed box fixture part spanning lo..hi."""
    m = trimesh.creation.box(bounds=[lo, hi])
    return FixturePart(name, body_from_arrays(m.vertices, m.faces))


CLAMP = box("clamp-1", (90, -60, 0), (110, 60, 40))  # a 40 mm bar across the plate


def _plan(*moves: Move) -> Plan:
    return Plan("optimised", ["A"], list(moves), Summary(0, 0, 0, 0, 0, 0, 0, 0, 1))


def test_a_leg_the_body_allows_but_a_clamp_blocks_is_routed_over_the_clamp() -> None:
    """A to B is one straight leg 5 mm over the bare plate; with a 40 mm clamp across the
    plate between them the leg climbs over it (a dummy point above 40 mm + clearances) and
    the plan replays with no contact against body or fixture."""
    bare = plan(Problem(PLATE, TWO), CFG, stop=MaxIterations(10), workers=1)
    assert not [m for m in bare.plan.moves if m.kind == "dummy"]
    held = plan(Problem(Scene(PLATE, (CLAMP,)), TWO), CFG, stop=MaxIterations(10), workers=1)
    assert held.plan.summary.measured == 2
    over = [m.end[2] for m in held.plan.moves if m.kind == "dummy"]
    assert over and max(over) > 40.0 + CFG.clearance
    assert held.verification["contacts"] == []
    assert min(held.verification["fixture_distance"].values()) >= 0.0
    assert held.scene["fixture"][0]["name"] == "clamp-1"


def test_the_verifier_finds_a_fixture_contact_that_a_body_only_replay_misses() -> None:
    """The bare plate's plan, replayed among the clamp: its straight leg runs through the
    clamp, a contact named clamp-1; against the body alone it is clean."""
    bare = plan(Problem(PLATE, TWO), CFG, stop=MaxIterations(10), workers=1)
    assert verify_plan(bare.plan, TWO, PLATE, CFG).ok
    report = verify_plan(bare.plan, TWO, Scene(PLATE, (CLAMP,)), CFG)
    assert report.contacts
    first = report.contacts[0]
    assert (first.against, first.obstacle) == ("fixture", "clamp-1")
    assert "clamp-1" in report.summary()


def test_the_tip_on_a_touch_is_exempt_from_the_body_but_not_from_a_fixture_part() -> None:
    """A touch down onto the plate with a pin 1 mm beside the ball's path: the body alone
    forgives the tip (it meets the material by design); the pin does not."""
    pin = box("pin-1", (34.0, -3, 0), (37.0, 3, 8))  # the 4 mm ball's edge at x = 38
    config = bridge_config(home=(40.0, 0.0, 5.0), home_angles=(0.0, 0.0))
    touch = _plan(Move("touch", (40.0, 0.0, 0.0), 5.0, 0.1, "A", (0.0, 0.0)))
    assert verify_plan(touch, TWO, PLATE, config).ok
    report = verify_plan(touch, TWO, Scene(PLATE, (pin,)), config)
    assert [(c.part, c.against, c.obstacle) for c in report.contacts] == [
        ("tip", "fixture", "pin-1")]


def test_an_mp_next_to_a_locator_is_inaccessible_naming_it() -> None:
    """A locator 4 mm from MP A blocks every orientation: A's reason names the locator and
    the distance; B, far from it, keeps its pose."""
    locator = box("locator-3", (44, -20, 0), (80, 20, 60))
    tm = build_time_matrix(prepare(Scene(PLATE, (locator,)), CFG), TWO, CFG, workers=1)
    assert not tm.poses[0].accessible and tm.poses[1].accessible
    assert "within 4 mm of locator-3" in tm.poses[0].reason
    bare = build_time_matrix(prepare(PLATE, CFG), TWO, CFG, workers=1)
    assert bare.poses[0].accessible


def test_a_turn_that_would_sweep_the_probe_through_a_pillar_is_made_elsewhere() -> None:
    """With the fixed rule A is measured pointing down and B, on a wall at x = 0, pointing
    -X: on the bare body the head turns at A's approach point; a pillar between them is in
    the tip's swing there, so the turn is made after rising, and the plan replays clean."""
    body = combine(rectangle((0, -50, 0), (300, 0, 0), (0, 100, 0)),
                   rectangle((0, -50, 0), (0, 100, 0), (0, 0, 100)))
    mps = MPSet([mp("A", (150, 0, 0), (0, 0, 1)), mp("B", (0, 0, 50), (1, 0, 0))])
    config = bridge_config(home=(150.0, 0.0, 300.0), orientations="fixed")
    pillar = box("pillar-1", (90, -20, 0), (110, 20, 120))
    scene = Scene(body, (pillar,))
    qa = np.array([150.0, 0.0, 5.0])
    frame = head_frame(config.machine, mps.normals)
    down, across = np.array([0.0, 0.0]), np.array([90.0, -90.0])
    assert AssemblySweep(BodyBVH(body, 4.0), config, frame).rotation(qa, down, across)[0]
    assert not AssemblySweep(BodyBVH(scene, 4.0), config, frame).rotation(qa, down, across)[0]

    def turned_at(moves: list[Move]) -> list[tuple[float, ...]]:
        return [tuple(np.round(moves[k - 1].end, 1)) for k, m in enumerate(moves)
                if m.kind == "rotate" and m.mp == "B"]

    bare = plan(Problem(body, mps), config, stop=MaxIterations(10), workers=1)
    assert turned_at(bare.plan.moves) == [(150.0, 0.0, 5.0)]
    held = plan(Problem(scene, mps), config, stop=MaxIterations(10), workers=1)
    assert held.plan.summary.measured == 2 and held.verification["contacts"] == []
    assert turned_at(held.plan.moves) and (150.0, 0.0, 5.0) not in turned_at(held.plan.moves)


def test_a_table_just_under_the_body_stops_the_ram_passing_under_it() -> None:
    """A horizontal arm measures the underside of a plate 200 mm up by reaching under it;
    a floor plate at z = 0 leaves room, a table top 50 mm under the plate does not: that MP
    is inaccessible naming the table, the top MP is still measured, and no part comes
    nearer the table than its clearance."""
    body = combine(rectangle((0, -50, 200), (200, 0, 0), (0, 100, 0)))
    mps = MPSet([mp("U", (100, 0, 200), (0, 0, -1)), mp("T", (100, 20, 200), (0, 0, 1))])
    config = bridge_config(home=(100.0, -400.0, 300.0), machine=MachineConfig(
        kind="horizontal_arm", ram_direction=(0, 1, 0)))
    low = plan(Problem(Scene(body, (), Table(0.0)), mps), config, stop=MaxIterations(10),
               workers=1)
    assert low.plan.summary.measured == 2 and low.verification["contacts"] == []
    high = plan(Problem(Scene(body, (), Table(150.0)), mps), config, stop=MaxIterations(10),
                workers=1)
    assert high.plan.summary.measured == 1
    assert "the table crowds it" in high.plan.summary.inaccessible["U"]
    assert high.verification["contacts"] == []
    assert min(high.verification["fixture_distance"].values()) >= 0.0


def test_the_node_test_alone_keeps_the_tip_above_the_table() -> None:
    """In DSV-only mode (no capsule test) a segment dipping within D0 of the table's top is
    blocked, one D0 above it is free."""
    config = bridge_config(collision_mode="dsv")
    checker = CollisionChecker(Scene(PLATE, (), Table(-100.0)), config)
    along, up = np.array([20.0, 0.0, 0.0]), np.array([0.0, 0.0, 1.5])
    a = np.array([-50.0, 0.0, -97.0])
    assert not checker.segment_is_free(a, a + along)
    assert checker.segment_is_free(a + up, a + along + up)


def test_a_table_with_an_extent_is_a_slab_beside_which_parts_pass() -> None:
    """A table spanning x 0..200 blocks a capsule below its top inside its extent; beside
    it, below its top, the capsule is free."""
    bvh = BodyBVH(Scene(PLATE, (), Table(-50.0, (0.0, 200.0), (-50.0, 50.0))), 4.0)
    assert not bvh.segment_is_free(np.array([100.0, 0, -60]), np.array([120.0, 0, -60]))
    assert bvh.segment_is_free(np.array([300.0, 0, -60]), np.array([320.0, 0, -60]))


def test_the_dmis_header_names_each_fixture_part_its_digest_and_the_table(tmp_path: Path
                                                                          ) -> None:
    """plan.json's scene and the program's $$ header carry each part's name, triangles and
    file digest, and the table's top; the bare body's program says it has none."""
    path = tmp_path / "clamp-7.stl"
    trimesh.creation.box(bounds=[(90, -60, 0), (110, 60, 40)]).export(path)
    part = load_fixture_part(path)
    assert part.name == "clamp-7" and len(part.digest) == 64
    scene = Scene(PLATE, (part,), Table(-10.0))
    result = plan(Problem(scene, TWO), CFG, stop=MaxIterations(10), workers=1)
    text = write_dmis(result.plan, TWO, CFG, scene=result.scene)
    assert "$$ fixture part clamp-7, 12 triangles" in text
    assert f"$$   sha256 {part.digest}" in text
    assert "$$ table top z -10 mm, a floor plate (no extent)" in text
    assert all(len(line) <= 80 for line in text.splitlines())
    assert "$$ fixture none, table none" in write_dmis(result.plan, TWO, CFG)


def test_a_fixture_part_far_from_the_body_is_refused_naming_it() -> None:
    """A part 5 m away is a unit or transform mistake."""
    with pytest.raises(InputError, match="fixture far-1: it lies 4[0-9]{3} mm from the body"):
        check_scene(Scene(PLATE, (box("far-1", (5000, 0, 0), (5010, 10, 10)),)))


def test_a_fixture_part_the_body_reaches_deep_into_is_refused_naming_it() -> None:
    """The plate passes 10 mm deep into a block standing across it (sampled at the overlap
    spacing, not only at its vertices: found to within that); a block under it is accepted."""
    through = box("block-1", (50, -10, -10), (70, 10, 10))
    assert 10.0 - OVERLAP_SPACING <= overlap_depth(PLATE, through) <= 10.0
    with pytest.raises(InputError, match=r"fixture block-1: the body reaches [89]\.\d mm into"):
        check_scene(Scene(PLATE, (through,)))
    check_scene(Scene(PLATE, (box("under-1", (50, -10, -30), (70, 10, -0.5)),)))


def test_duplicate_part_names_and_a_table_above_the_body_are_refused() -> None:
    """Two parts of one name cannot be told apart in reasons; a table top above the body's
    lowest point would hold the body inside it."""
    a = box("c", (50, -10, -30), (70, 10, -1))
    with pytest.raises(InputError, match="two fixture parts have this name"):
        check_scene(Scene(PLATE, (a, a)))
    with pytest.raises(InputError, match="table.z: the body reaches 5.0 mm below"):
        check_scene(Scene(PLATE, (), Table(5.0)))
    with pytest.raises(InputError, match="table.x"):
        Table(0.0, (10.0, 0.0), (0.0, 1.0))


def test_a_step_fixture_part_reads_as_a_closed_solid_with_its_hole(tmp_path: Path) -> None:
    """A 100 x 60 x 10 mm plate with a 15 mm radius hole, written as STEP AP214, reads in
    mm as one closed solid of the plate's volume less the hole's (to the tessellation)."""
    path = tmp_path / "base-plate.step"
    path.write_text(plate_with_hole_step(100, 60, 10, 15))
    part = load_fixture_part(path, tessellation=0.01)
    mesh = part.mesh.to_trimesh()
    assert part.name == "base-plate" and part.closed
    np.testing.assert_allclose(part.mesh.bounds, [[0, 0, 0], [100, 60, 10]], atol=1e-3)
    assert mesh.volume == pytest.approx(100 * 60 * 10 - np.pi * 15 ** 2 * 10, rel=1e-3)
    coarse = load_fixture_part(path, tessellation=1.0)
    assert len(coarse.mesh.faces) < len(part.mesh.faces)


def test_a_step_file_without_the_cad_extra_names_the_extra(monkeypatch: pytest.MonkeyPatch
                                                          ) -> None:
    """Without cascadio the error says which extra to install."""
    real = builtins.__import__

    def no_cascadio(name: str, *args: object, **kwargs: object) -> object:
        if name == "cascadio":
            raise ImportError("No module named 'cascadio'")
        return real(name, *args, **kwargs)  # type: ignore[arg-type]

    monkeypatch.setattr(builtins, "__import__", no_cascadio)
    with pytest.raises(InputError, match=r"body: reading STEP needs the cad extra: pip install "
                                         r"'probepath\[cad\]'"):
        load_body(plate_with_hole_step(10, 10, 2, 2).encode(), file_type="step")


def test_a_step_file_in_other_units_than_mm_is_refused() -> None:
    """A STEP file declares its unit: a units option would scale it twice."""
    with pytest.raises(InputError, match="units: a STEP file declares its own length unit"):
        load_body(plate_with_hole_step(10, 10, 2, 2).encode(), file_type="step", units="m")


def test_a_fixture_file_that_does_not_parse_is_refused_naming_it() -> None:
    """Garbage as STL, and an empty STEP, each name the part."""
    with pytest.raises(InputError, match="fixture bad-1: the stl file holds no triangle"):
        load_fixture_part(b"solid x\nnot a facet\n", "bad-1", file_type="stl")
    with pytest.raises(InputError, match="fixture bad-2"):
        load_fixture_part(b"ISO-10303-21;\nEND-ISO-10303-21;\n", "bad-2", file_type="step")


def test_the_pictures_and_the_view_data_draw_the_fixture_in_its_own_colour() -> None:
    """The top view of the plate with a clamp has amber pixels (the fixture's colour), the
    bare plate's none; the 3D view's data lists the clamp and the table with their colours."""
    from io import BytesIO

    from PIL import Image

    from planner.report.pictures import render
    from planner.report.scene import FIXTURE_COLOUR, TABLE_COLOUR, scene_data

    def amber(png: bytes) -> int:  # warm pixels: the body, table and MPs are grey or cool
        rgb = np.asarray(Image.open(BytesIO(png)).convert("RGB")).astype(int)
        r, g, b = rgb[..., 0], rgb[..., 1], rgb[..., 2]
        return int(((r - b > 80) & (g - b > 50) & (r > g)).sum())

    scene = Scene(PLATE, (CLAMP,), Table(-20.0))
    assert amber(render(scene, TWO, None, "top", (400, 300))) > 500
    assert amber(render(PLATE, TWO, None, "top", (400, 300))) == 0
    data = scene_data(scene, TWO, None)
    assert [(f["name"], f["colour"]) for f in data["fixture"]] == [
        ("clamp-1", FIXTURE_COLOUR), ("table", TABLE_COLOUR)]
    assert len(data["fixture"][0]["faces"]) == 12


def test_the_verifier_names_the_part_it_comes_near_among_several() -> None:
    """Two pins apart, the touch beside the first: the contact names the first, not the
    part whose triangles come last."""
    first = box("pin-first", (34.0, -3, 0), (37.0, 3, 8))
    second = box("pin-second", (150.0, -3, 0), (153.0, 3, 8))
    config = bridge_config(home=(40.0, 0.0, 5.0), home_angles=(0.0, 0.0))
    touch = _plan(Move("touch", (40.0, 0.0, 0.0), 5.0, 0.1, "A", (0.0, 0.0)))
    report = verify_plan(touch, TWO, Scene(PLATE, (first, second)), config)
    assert [c.obstacle for c in report.contacts] == ["pin-first"]
    report = verify_plan(touch, TWO, Scene(PLATE, (second, first)), config)
    assert [c.obstacle for c in report.contacts] == ["pin-first"]


def test_in_dsv_only_mode_no_batch_or_dummy_route_dips_to_the_table() -> None:
    """The node test knows no table: the batch verdicts, a local path's dummy points and
    the assembly's sweep each keep the tip D0 above it themselves."""
    from planner.paths.localpath import LocalPathSearch

    config = bridge_config(collision_mode="dsv")
    checker = CollisionChecker(Scene(PLATE, (), Table(-8.0)), config)
    a, b = np.array([[300.0, 0.0, -5.0]]), np.array([[340.0, 0.0, -5.0]])
    lift = np.array([0.0, 0.0, 10.0])
    assert not checker.verdicts(a, b).free[0]
    assert checker.verdicts(a + lift, b + lift).free[0]
    qa, qb = np.array([300.0, 0.0, -2.0]), np.array([340.0, 0.0, -2.0])
    down = np.array([0.0, 0.0, -1.0])  # the normals send the first dummy points down
    bare = LocalPathSearch(CollisionChecker(PLATE, config), config).search_dummies(
        qa, down, qb, down)
    assert bare is not None and bare.dummies[:, 2].min() < -8.0  # through where the table is
    route = LocalPathSearch(checker, config).search_dummies(qa, down, qb, down)
    assert route is None or (route.dummies[:, 2] >= -8.0 + config.clearance).all()
    sweep = AssemblySweep(checker.bvh, config, head_frame(config.machine, TWO.normals))
    stylus = np.array([0.0, 0.0, -1.0])
    dip = np.array([0.0, 0.0, -3.0])
    assert not sweep.translation_is_free(qa + dip, qb + dip, stylus)
