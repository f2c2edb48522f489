"""The DMIS program: it parses, passes the semantic checks and gives back the plan."""

from __future__ import annotations

import itertools

import numpy as np
import pytest

from planner.io.dmis import DmisOptions, labels_for, write_dmis
from planner.pipeline import Problem, plan
from planner.points import MPSet
from planner.sequencing import MaxIterations
from tests.dmis_reader import read
from tests.scenes import bridge_config, mp, wall_and_pocket

CFG = bridge_config(home=(100.0, 0.0, 300.0))


@pytest.fixture(scope="module")
def planned():
    mps = MPSet([mp("A", (50, 0, 0), (0, 0, 1)), {**mp("b-2", (150, 0, 0), (0, 0, 1)),
                                                 "tolerance": 0.5},
                 {**mp("H", (40, -30, 0), (0, 0, 1), "hole"), "diameter": 10,
                  "tolerance": 0.1},
                 {**mp("M", (60, 30, 0), (0, 0, 1), "thread"), "diameter": 6.8},
                 mp("W", (95, 0, 15), (-1, 0, 0)),
                 {**mp("Q", (140, -30, 0), (0, 0, 1), "square_slot"), "width": 8,
                  "length": 20, "ax": 1, "ay": 0, "az": 0},
                 {**mp("C", (140, 30, 0), (0, 0, 1), "circular_slot"), "width": 8,
                  "length": 16, "ax": 0, "ay": 1, "az": 0}])
    result = plan(Problem(wall_and_pocket(), mps), CFG, stop=MaxIterations(20), workers=1)
    return result.plan, mps


def _plan_tip_path(p) -> list[tuple[float, float, float]]:
    """The tip centre's targets along the plan, from home (a rotation moves the tip, but the
    program's next GOTO is where it goes next)."""
    out = [tuple(CFG.home)]
    for m in p.moves:
        if m.kind != "rotate" and np.linalg.norm(np.subtract(out[-1], m.end)) > 1e-6:
            out.append(tuple(m.end))
    return out


@pytest.mark.parametrize("options", [DmisOptions(), DmisOptions(precision=4, touches="goto",
                                                               feedrate="percent",
                                                               angle_convention="b_negated")])
def test_program_runs_the_plans_tip_path_and_sensors(planned, options) -> None:
    """The reader accepts every statement and finds no semantic error; running the program as
    a CMM does (GOTOs, and for each PTMEAS its pre-hit, nominal and retract points from APPRCH,
    RETRCT and the ball) moves the tip centre through exactly the plan's points, and the
    sensors are selected in the plan's order."""
    from planner.io.dmis import sensor_label
    p, mps = planned
    prog = read(write_dmis(p, mps, CFG, options))
    assert prog.warnings == []
    expected = _plan_tip_path(p)
    assert len(prog.tip) == len(expected)
    np.testing.assert_allclose(prog.tip, expected, atol=2 * 10.0 ** -options.precision)
    sensors = [e for k, e in prog.events if k == "S"]
    assert sensors == [sensor_label(CFG.home_angles)] + [
        sensor_label(m.angles) for m in p.moves if m.kind == "rotate"]


def test_approach_distance_changes_with_the_feature_and_fits_inside_it(planned) -> None:
    """SNSET/APPRCH is d - tip radius for surface points and shrinks to what fits in a small
    hole (the 6.8 mm thread: 3.4 - 2 - 0.5 = 0.9 mm), written only where it changes."""
    p, mps = planned
    lines = write_dmis(p, mps, CFG).splitlines()
    apprch = [float(x.split(",")[1]) for x in lines if x.startswith("SNSET/APPRCH")]
    assert apprch[0] == pytest.approx(CFG.safety_distance - CFG.probe.tip_diameter / 2)
    assert pytest.approx(0.9) in apprch
    assert all(a != b for a, b in itertools.pairwise(apprch))


def test_features_tolerances_and_thread_note(planned) -> None:
    """Holes are inner circles with the diameter, slots CPARLN, a thread leaves an operator
    note, and tolerances come with OUTPUT."""
    p, mps = planned
    text = write_dmis(p, mps, CFG)
    assert "F(H)=FEAT/CIRCLE,INNER,CART" in text and ",10.000" in text
    assert "TEXT/OPER,'M: thread" in text
    assert "FEAT/CPARLN,INNER,FLAT" in text and "FEAT/CPARLN,INNER,ROUND" in text
    assert "T(B_2)=TOL/PROFP,-0.500,0.500" in text and "OUTPUT/FA(B_2),TA(B_2)" in text
    assert "T(H)=TOL/DIAM,-0.100,0.100" in text
    assert "MEAS/CIRCLE,F(H),4" in text and "MEAS/CPARLN,F(Q),6" in text


def test_long_statements_continue_with_dollar_within_80_columns(planned) -> None:
    """No line is longer than 80 characters; long ones end with '$'."""
    p, mps = planned
    text = write_dmis(p, mps, CFG, DmisOptions(precision=6))
    lines = text.splitlines()
    assert max(map(len, lines)) <= 80 and any(line.endswith("$") for line in lines)
    read(text)


def test_labels_are_sanitised_and_unique() -> None:
    """Ids become upper-case DMIS labels, made unique by a suffix."""
    assert labels_for(["a b", "A_B", "1x"]) == {"a b": "A_B", "A_B": "A_B_2", "1x": "P1X"}


def test_reader_catches_an_unbalanced_block() -> None:
    """The semantic checks can fail: a MEAS without ENDMES is caught."""
    text = ("DMISMN/'X',05.2\nF(P)=FEAT/POINT,CART,0,0,0,0,0,1\nMEAS/POINT,F(P),1\n"
            "PTMEAS/CART,0,0,0,0,0,1\nENDFIL\n")
    with pytest.raises(AssertionError, match="not closed|ENDFIL"):
        read(text)
    assert np.isfinite(1.0)


def test_every_sensor_is_followed_by_its_stylus_direction_and_the_header_names_the_machine(
        planned) -> None:
    """Each SNSDEF line is followed by a $$ comment with the unit stylus direction of its A and
    B (for a bridge: sin A sin B, -sin A cos B, -cos A), and the header names the kind."""
    import numpy as np
    p, mps = planned
    lines = write_dmis(p, mps, CFG).splitlines()
    assert "$$ machine bridge, ram direction e3" in lines
    defs = [k for k, line in enumerate(lines) if "=SNSDEF/PROBE,INDEX,POL," in line]
    assert defs
    for k in defs:
        a, b = (float(x) for x in lines[k].split("POL,")[1].split(",")[:2])
        ra, rb = np.radians(a), np.radians(b)
        expected = [np.sin(ra) * np.sin(rb), -np.sin(ra) * np.cos(rb), -np.cos(ra)]
        assert lines[k + 1].startswith("$$ stylus direction ")
        got = [float(x) for x in lines[k + 1].removeprefix("$$ stylus direction ").split(",")]
        np.testing.assert_allclose(got, expected, atol=1e-6)


def test_the_header_documents_the_openings_and_each_features_sheet(planned) -> None:
    """The $$ header names the openings' model, the default sheet, the clearances inside a
    feature and the stem's zone; each hole's and slot's FEAT is preceded by its own sheet
    and touch depth (an MP's thickness where it has one, else the plan's, the depth at
    mid-wall); with openings ignored the header says so and names no zone."""
    import re

    p, mps = planned
    thick = MPSet([mp_.model_copy(update={"thickness": 1.6}) if mp_.id == "H" else mp_
                   for mp_ in mps])
    lines = write_dmis(p, thick, CFG).splitlines()
    assert "$$ openings modelled, sheet 1 mm below the surface along -n" in lines
    at = lines.index("$$ in a feature tip and stem keep 0.5 mm from rims and wall")
    assert lines[at + 1:at + 4] == [
        "$$   the probe body 3 mm",
        "$$ stem zone (depth + 1.25 + 0.5 + 1) / cos(tilt) mm from the tip",
        "$$   checked against the opening there, against the mesh beyond"]
    sheets = {}
    for k, line in enumerate(lines):
        got = re.match(r"F\(([^)]+)\)=FEAT/(CIRCLE|CPARLN)", line)
        if got:
            before = lines[k - 2] if lines[k - 1].startswith("TEXT/OPER") else lines[k - 1]
            sheet = re.fullmatch(r"\$\$ sheet ([\d.]+) mm, touch depth ([\d.]+) mm", before)
            assert sheet, before
            sheets[got.group(1)] = (float(sheet.group(1)), float(sheet.group(2)))
    labels = labels_for(thick.ids)
    assert sheets[labels["H"]] == (1.6, 0.8)
    assert {sheets[labels[k]] for k in ("M", "Q", "C")} == {(1.0, 0.5)}
    ignored = write_dmis(p, mps, CFG.model_copy(update={"openings": "ignored"})).splitlines()
    assert "$$ openings ignored, sheet 1 mm below the surface along -n" in ignored
    assert not any(line.startswith(("$$ stem zone", "$$ in a feature")) for line in ignored)
