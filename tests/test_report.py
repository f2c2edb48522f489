"""Pictures and the HTML report."""

from __future__ import annotations

import io

import numpy as np
import pytest

from planner.config import PlanConfig
from planner.pictures import VIEWS, render
from planner.planning import plan
from planner.points import MPSet
from planner.report import report_html
from planner.tsp import MaxIterations
from tests.scenes import mp, wall_and_pocket

CFG = PlanConfig(home=(100.0, 0.0, 300.0))


@pytest.fixture(scope="module")
def planned():
    body = wall_and_pocket()
    mps = MPSet([mp("A", (50, 0, 0), (0, 0, 1)), mp("B", (150, 0, 0), (0, 0, 1)),
                 mp("W", (95, 0, 15), (-1, 0, 0)), mp("P", (175, 32, 0), (0, 0, 1))])
    return body, mps, plan(body, mps, CFG, stop=MaxIterations(10), workers=1)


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
