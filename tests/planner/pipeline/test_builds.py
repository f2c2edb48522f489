"""Probe builds on a rack: a well only the extension build reaches, the change priced in the
program, the verifier replaying each build's own parts, and the DMIS header's build blocks."""

from __future__ import annotations

from dataclasses import replace

import pytest

from planner.config import PlanConfig
from planner.errors import InputError
from planner.io.dmis import DmisOptions
from planner.paths.assembly import MoveKind, Plan
from planner.pipeline import PlanResult, Problem, plan
from planner.points import MPSet
from planner.sequencing import MaxIterations
from planner.verify import verify_plan
from tests.dmis_reader import read
from tests.scenes import bridge_config, mp, plate_with_well

WELL = plate_with_well(depth=200.0)
"""Its floor at z = 0, its rim at z = 200, 80 mm wide around (140, 0): with the straight
build the ram (from 60 mm above the pivot, 90 mm above the tip) would stand inside it."""

MPS = MPSet([mp("open", (40, 0, 0), (0, 0, 1)), mp("deep", (140, 0, 0), (0, 0, 1)),
             mp("open2", (250, 50, 0), (0, 0, 1))])

CFG = bridge_config(home=(40.0, 0.0, 500.0))


@pytest.fixture(scope="module")
def result() -> PlanResult:
    return plan(Problem(WELL, MPS), CFG, stop=MaxIterations(30), workers=1)


def test_the_extension_build_measures_the_well_floor_after_a_change_and_changes_back(
        result) -> None:
    s = result.plan.summary
    assert s.inaccessible == {}
    assert s.builds == {"open": "straight", "open2": "straight", "deep": "ext200"}
    kinds = [m.kind for m in result.plan.moves]
    assert kinds.count(MoveKind.CHANGE) == s.changes == 2
    changes = [m for m in result.plan.moves if m.kind == MoveKind.CHANGE]
    assert [c.build for c in changes] == ["ext200", "straight"]
    # every move of the well's MP is made with the extension on
    assert {m.build for m in result.plan.moves if m.mp == "deep"} == {"ext200"}
    assert result.plan.moves[-1].build == "straight"
    assert result.plan.moves[-1].end == pytest.approx(CFG.home)
    # two changes of 20 s each, and the trips to the rack and back
    assert s.change_time > 40.0
    assert s.total_time == pytest.approx(sum(m.time for m in result.plan.moves))


def test_the_verifier_replays_the_extension_and_finds_the_straight_build_in_the_well(
        result) -> None:
    check = verify_plan(result.plan, MPS, WELL, CFG)
    assert check.ok
    assert "extension" in check.min_distance
    # the same tip path with the straight build on throughout: its ram meets the well's rim
    straight = [replace(m, build=None) for m in result.plan.moves if m.kind != MoveKind.CHANGE]
    wrong = verify_plan(Plan("wrong", result.plan.sequence, straight, result.plan.summary),
                        MPS, WELL, CFG)
    assert any(c.mp == "deep" and c.part in ("ram", "head") for c in wrong.contacts)


def test_one_build_leaves_the_well_out_and_two_name_both_when_neither_reaches() -> None:
    one = CFG.model_copy(update={"probes": CFG.probes[:1]})
    alone = plan(Problem(WELL, MPS), one, stop=MaxIterations(30), workers=1)
    assert list(alone.plan.summary.inaccessible) == ["deep"]
    assert alone.plan.summary.changes == 0
    assert not any(m.kind == MoveKind.CHANGE for m in alone.plan.moves)
    deeper = plate_with_well(depth=400.0)
    both = plan(Problem(deeper, MPS), CFG, stop=MaxIterations(30), workers=1)
    why = both.plan.summary.inaccessible["deep"]
    assert why.startswith("straight: ") and "; ext200: " in why
    assert both.plan.summary.changes == 0


def test_no_change_is_made_when_the_first_build_measures_every_mp() -> None:
    mps = MPSet([MPS[0], MPS[2]])
    done = plan(Problem(WELL, mps), CFG, stop=MaxIterations(30), workers=1)
    assert done.plan.summary.changes == 0
    assert set(done.plan.summary.builds.values()) == {"straight"}
    text = done.program(mps, CFG)
    assert "probe change" not in text
    assert "S(A0B0)=SNSDEF" in text  # one build used: the labels are today's


def test_a_rack_in_the_wall_leaves_the_well_out_saying_why() -> None:
    blocked = CFG.model_copy(update={"rack": CFG.rack.model_copy(
        update={"position": (100.0, 0.0, 200.0)})})
    done = plan(Problem(WELL, MPS), blocked, stop=MaxIterations(30), workers=1)
    why = done.plan.summary.inaccessible["deep"]
    assert "ext200: the way to the rack meets the body" in why


def test_the_header_has_a_block_per_build_and_each_sensor_names_its_build(result) -> None:
    text = result.program(MPS, CFG, options=DmisOptions(change_macro="chg"))
    read(text)  # parses and passes the reader's checks
    lines = text.splitlines()
    at = lines.index("$$ build ext200")
    assert lines[at + 1] == "$$ pivot 290 mm behind the tip centre along -s"
    assert "$$ part extension: cylinder, radius 6.75, length 200, clearance 3" in lines[at:at + 9]
    straight = lines.index("$$ build straight")
    assert lines[straight + 1] == "$$ pivot 90 mm behind the tip centre along -s"
    assert not any("extension" in line for line in lines[straight:at])
    for k, line in enumerate(lines):
        if "=SNSDEF/" in line:
            assert lines[k + 1].startswith("$$ stylus direction ")
            build = line[2:line.index("_")].lower()
            assert lines[k + 2] == f"$$ build {build}"
    go = lines.index("$$ probe change straight -> ext200")
    assert lines[go + 1] == "CALL/M(CHG),'straight','ext200'"
    assert lines[go + 2].startswith("SNSLCT/S(EXT200_A")
    back = lines.index("$$ probe change ext200 -> straight")
    assert lines[back + 2].startswith("SNSLCT/S(STRAIGHT_A")
    defs = [line for line in lines if "=SNSDEF/" in line and line.startswith("S(EXT200_")]
    assert defs and all(",250.000,4.000" in d for d in defs)  # stylus and extension


def test_plan_json_round_trips_the_builds_and_changes(result) -> None:
    again = PlanResult.from_dict(result.to_dict())
    assert again.plan.summary.builds == result.plan.summary.builds
    assert [m.build for m in again.plan.moves] == [m.build for m in result.plan.moves]
    names = [b["name"] for b in again.machine["builds"]]
    assert names == ["straight", "ext200"]
    assert [b["name"] for b in again.matrix_stats["builds"]] == ["straight", "ext200"]


def test_builds_are_validated_naming_the_field() -> None:
    with pytest.raises(InputError, match="config: the probe builds' names must differ"):
        PlanConfig.from_dict({"probes": [{"name": "a"}, {"name": "a"}]})
    with pytest.raises(InputError, match=r"probes.1 \(thin\).*stylus_diameter"):
        PlanConfig.from_dict({"probes": [{"name": "a"},
                                         {"name": "thin", "tip_diameter": 1.0}]})
    with pytest.raises(InputError, match=r"config.probes.0.name"):
        PlanConfig.from_dict({"probes": [{"name": "with space"}]})
    with pytest.raises(InputError, match=r"config.probes"):
        PlanConfig.from_dict({"probes": []})


def test_a_build_is_not_tried_where_no_head_orientation_can_touch() -> None:
    """An MP facing down cannot be touched from a bridge's head whatever the build: the
    extension's stretch is not planned for it, and its reason says so for each build."""
    below = MPSet([MPS[0], mp("under", (40, 60, 0), (0, 0, -1))])
    done = plan(Problem(WELL, below), CFG, stop=MaxIterations(30), workers=1)
    why = done.plan.summary.inaccessible["under"]
    assert why.startswith("straight: ")
    assert why.endswith("; ext200: not tried: no head orientation within 45 deg of the normal")
    assert done.plan.summary.changes == 0


def test_a_rack_outside_the_travel_leaves_the_well_out_saying_why() -> None:
    """The default rack stands 300 mm along +X from the pivot at home (x = 340 mm): a pivot
    travel ending at x = 300 mm puts it out of reach."""
    limited = bridge_config(home=(40.0, 0.0, 500.0),
                            machine={"travel_x": {"min": -500.0, "max": 300.0}})
    done = plan(Problem(WELL, MPS), limited, stop=MaxIterations(30), workers=1)
    why = done.plan.summary.inaccessible["deep"]
    assert "ext200: the rack's pivot (340, 0, 590) mm is outside the machine's travel" in why


def test_build_names_differ_in_more_than_case_and_a_cell_rack_is_per_machine() -> None:
    with pytest.raises(InputError, match="names must differ"):
        PlanConfig.from_dict({"probes": [{"name": "ext"}, {"name": "EXT"}]})
    with pytest.raises(InputError, match="rack_position"):
        PlanConfig.from_dict({"cell": "two-arms", "rack": {"position": [0, 0, 0]}})


def test_the_joined_tour_cost_is_the_stretches_and_the_changes_are_apart(result) -> None:
    s = result.plan.summary
    assert s.transition_time + s.rotation_time == pytest.approx(result.tour_cost)
    assert (s.transition_time + s.rotation_time + s.measuring_time + s.change_time
            == pytest.approx(s.total_time))
