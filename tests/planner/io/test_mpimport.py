"""MP import from CSV, JSON and QIF, with per-row reports."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from planner.errors import InputError
from planner.io.mps import read_csv_text, read_json_points, read_mp_file, read_qif
from planner.points import MPType

QIF = (Path(__file__).resolve().parents[4]
       / "shared/data/cmm_qif_sheetmetal/sheetMetalPlan.QIF")
HEADER = "id,type,x,y,z,i,j,k,diameter\n"


@pytest.mark.skipif(not QIF.is_file(), reason="shared QIF sample not present")
def test_qif_sample_gives_21_features_13_surface_4_trim_4_holes_of_10_mm() -> None:
    """The sheet-metal plan imports into 13 surface, 4 trim and 4 hole MPs (10 mm), with
    unit normals and the feature names as ids."""
    result = read_qif(QIF.read_bytes())
    assert result.problems == []
    mps = result.mpset()
    assert len(mps) == 21
    counts = {t: sum(p.type == t for p in mps) for t in MPType}
    assert counts[MPType.SURFACE] == 13 and counts[MPType.TRIM] == 4
    assert counts[MPType.HOLE] == 4
    assert all(p.diameter == 10 for p in mps if p.type == MPType.HOLE)
    np.testing.assert_allclose(np.linalg.norm(mps.normals, axis=1), 1.0)
    assert "W1RFSMRA05" in mps.ids


def test_csv_semicolons_bom_and_crlf_are_read() -> None:
    """A semicolon-separated file with a byte-order mark and CRLF line ends reads."""
    text = "\ufeffid;type;x;y;z;i;j;k\r\nS1;surface;1;2;3;0;0;1\r\n"
    result = read_csv_text(text)
    assert result.problems == [] and result.mpset()[0].z == 3


def test_csv_reports_each_bad_row_with_its_line_and_field() -> None:
    """Non-numeric values, zero normals, duplicate ids and unknown types are reported per
    line; nothing is kept unless asked."""
    text = HEADER + ("S1,surface,0,0,0,0,0,1,\n"
                     "S2,surface,abc,0,0,0,0,1,\n"
                     "S3,surface,0,0,0,0,0,0,\n"
                     "S1,surface,1,0,0,0,0,1,\n"
                     "S4,blob,0,0,0,0,0,1,\n"
                     "H1,hole,0,0,0,0,0,1,\n")
    result = read_csv_text(text)
    where = {p.where: p for p in result.problems}
    assert set(where) == {"line 3", "line 4", "line 5", "line 6", "line 7"}
    assert where["line 3"].field == "x" and "zero" in where["line 4"].reason
    assert "duplicate" in where["line 5"].reason and where["line 6"].field == "type"
    assert "diameter" in where["line 7"].reason
    with pytest.raises(InputError, match="5 rejected: line 3"):
        result.mpset()
    assert result.mpset(keep_valid=True).ids == ["S1"]


def test_csv_missing_column_is_named() -> None:
    """A header without k is refused naming it."""
    with pytest.raises(InputError, match="missing column.*k"):
        read_csv_text("id,type,x,y,z,i,j\nS1,surface,0,0,0,0,0\n")


def test_des_labels_give_the_type_when_asked() -> None:
    """With type_from_label, S/T/X/V letters in the fifth character set the type."""
    text = ("id,x,y,z,i,j,k,diameter\nW1RFSMRA05,0,0,0,0,0,1,\nW1RFTMRA02,0,0,0,0,0,1,\n"
            "W1RXXMRA19,0,0,0,0,0,1,10\n")
    mps = read_csv_text(text, type_from_label=True).mpset()
    assert [p.type for p in mps] == [MPType.SURFACE, MPType.TRIM, MPType.HOLE]


def test_json_list_or_api_shape() -> None:
    """JSON as a list or as {points: [...]} reads; bad elements are reported by index."""
    ok = '[{"id":"A","type":"surface","x":0,"y":0,"z":0,"i":0,"j":0,"k":1}]'
    assert read_json_points(ok).mpset().ids == ["A"]
    bad = '{"points": [{"id":"A","type":"surface","x":0,"y":0,"z":0,"i":0,"j":0,"k":0}]}'
    assert read_json_points(bad).problems[0].where == "points[0]"
    with pytest.raises(InputError, match="JSON"):
        read_json_points("{nope")


def test_a_features_sheet_thickness_and_a_tolerance_survive_the_csv(tmp_path: Path) -> None:
    """The optional columns are written when some MP has them and read back; a thickness
    of zero is refused naming the field."""
    from planner.io.mps import read_mps_csv, write_mps_csv
    from planner.points import MPSet

    text = ("id,type,x,y,z,i,j,k,diameter,tolerance,thickness\n"
            "H1,hole,0,0,0,0,0,1,10,0.1,1.6\nS1,surface,5,0,0,0,0,1,,,\n")
    mps = read_csv_text(text).mpset()
    assert mps[0].thickness == 1.6 and mps[0].tolerance == 0.1 and mps[1].thickness is None
    write_mps_csv(mps, tmp_path / "back.csv")
    header = (tmp_path / "back.csv").read_text().splitlines()[0]
    assert header.endswith(",tolerance,thickness")
    back = read_mps_csv(tmp_path / "back.csv")
    assert [p.thickness for p in back] == [1.6, None]
    plain = tmp_path / "plain.csv"
    write_mps_csv(MPSet([mps[1]]), plain)
    assert "thickness" not in plain.read_text().splitlines()[0]
    bad = read_csv_text(text.replace(",1.6\n", ",0\n"))
    assert [(p.field, "greater than 0" in p.reason) for p in bad.problems] == [("thickness", True)]


def test_a_stray_carriage_return_or_an_oversized_field_is_an_input_error_naming_the_line(
        ) -> None:
    """The fuzzer's `w\\r*` (a lone CR where csv expects none) is read as two lines and
    refused for its header; a 200 kB quoted field is refused naming its line (both were a
    csv.Error escaping the reader: a 500 through the API)."""
    with pytest.raises(InputError, match="csv header: missing column"):
        read_mp_file("m.csv", b"w\r*")
    rows = (b"id,type,x,y,z,i,j,k\nA,surface,1,2,3,0,0,1\nB,\"" + b"x" * 200_000
            + b"\",1,2,3,0,0,1\n")
    with pytest.raises(InputError, match="line 3: not valid CSV: field larger than"):
        read_mp_file("m.csv", rows)
    old_mac = b"id,type,x,y,z,i,j,k\rA,surface,1,2,3,0,0,1\r"  # CR alone ends a line
    assert len(read_mp_file("m.csv", old_mac).mpset()) == 1
