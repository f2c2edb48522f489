"""Pictures and the HTML report."""

from __future__ import annotations

import io

import numpy as np
import pytest

from planner.config import PlanConfig
from planner.pipeline import Problem, plan
from planner.points import MPSet
from planner.report.html import report_html
from planner.report.pictures import VIEWS, render
from planner.sequencing import MaxIterations
from tests.scenes import mp, wall_and_pocket

CFG = PlanConfig(home=(100.0, 0.0, 300.0))


@pytest.fixture(scope="module")
def planned():
    body = wall_and_pocket()
    mps = MPSet([mp("A", (50, 0, 0), (0, 0, 1)), mp("B", (150, 0, 0), (0, 0, 1)),
                 mp("W", (95, 0, 15), (-1, 0, 0)), mp("P", (175, 32, 0), (0, 0, 1))])
    return body, mps, plan(Problem(body, mps), CFG, stop=MaxIterations(10), workers=1,
                           compare_seconds=0.2)


@pytest.mark.parametrize("view", VIEWS)
def test_each_view_is_a_png_of_the_asked_size_with_content(planned, view: str) -> None:
    """Every standard view renders a PNG of the asked size that is not blank."""
    from PIL import Image
    body, mps, result = planned
    data = render(body, mps, result.plan, view, (800, 500))  # type: ignore[arg-type]
    image = np.asarray(Image.open(io.BytesIO(data)).convert("L"))
    assert image.shape == (500, 800)
    assert (image < 250).mean() > 0.01 and image.std() > 5


def test_report_has_the_table_pictures_and_left_out_mps(planned) -> None:
    """The report carries Table 4, one embedded picture per view, the gap and the MP left
    out with its reason."""
    body, mps, result = planned
    page = report_html(result, body, mps, views=("side", "top"))
    assert page.count("data:image/png;base64,") == 2
    assert "total inspection time (s)" in page and "gap" in page
    assert "<td>P</td>" in page and "collides" in page
    assert "Table 3" in page and all(f"<td>{s}</td>" in page for s in ("sa", "aco", "ga"))


def test_display_decimation_keeps_the_shape_with_fewer_triangles() -> None:
    """Vertex clustering brings the example body under the face budget and keeps its box."""
    from planner.example import example_body
    from planner.report.scene import decimate
    body, _ = example_body()
    verts, faces = decimate(body, max_faces=8000)
    assert len(faces) <= 8800 and len(faces) > 1000
    np.testing.assert_allclose(verts.min(axis=0), body.bounds[0], atol=60)
    np.testing.assert_allclose(verts.max(axis=0), body.bounds[1], atol=60)
    assert faces.max() < len(verts)


def test_scene_lists_every_mp_and_one_leg_per_transition(planned) -> None:
    """The view's data has all MPs (inaccessible flagged) and a leg per move: transitions,
    dummy-point legs and the approach (measuring) legs."""
    from planner.report.scene import scene_data
    body, mps, result = planned
    data = scene_data(body, mps, result.plan)
    assert len(data["mps"]) == 4 and [m["inaccessible"] for m in data["mps"]].count(True) == 1
    moves = [m for m in result.plan.moves if m.kind != "rotate"]
    assert len(data["legs"]) == len(moves)
    assert {leg["kind"] for leg in data["legs"]} == {"transition", "dummy", "approach"}


def test_table4_counts_are_integers_and_times_tenths_in_summary_and_report(planned) -> None:
    """"number of rotations" reads like "3", never "3.0", in the text summary and the report;
    times keep one decimal."""
    import re
    body, mps, result = planned
    s = result.plan.summary
    text = result.summary()
    row = next(line for line in text.splitlines() if line.startswith("number of rotations"))
    assert row.split()[3:5] == [str(result.baseline.summary.rotations), str(s.rotations)]
    assert re.search(r"total inspection time \(s\)\s+[\d.]+\.\d\s", text)
    page = report_html(result, body, mps, views=())
    assert (f"<tr><td>number of dummy points</td><td>{result.baseline.summary.dummy_points}"
            f"</td><td>{s.dummy_points}</td>") in page


def test_every_solver_of_the_comparison_is_measured_against_one_bound(planned) -> None:
    """Table 3's gaps share one lower bound (computed once for the matrix), no more than
    the cheapest tour; each gap is its cost over that bound."""
    _, _, result = planned
    rows = result.solver_comparison
    assert [r["solver"] for r in rows] == ["sa", "aco", "ga", "default"]
    bounds = {r["bound"] for r in rows}
    assert len(bounds) == 1
    (bound,) = bounds
    assert 0 < bound <= min(r["cost"] for r in rows) + 1e-9
    for r in rows:
        assert r["gap"] == pytest.approx((r["cost"] - bound) / bound)
