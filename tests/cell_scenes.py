"""A whole body-in-white of the project's own for the two-arm cell: both sides with a door
opening each, roof, floor and ends, MPs on both faces of each side, a fixture under both
sills. Each side's inner faces (normals towards the car's centre) face away from the near
arm: only the far arm, reaching across the body through its own side's opening, could
measure them."""

from __future__ import annotations

from planner.example_fixture import sill_fixture
from planner.geometry.body import Body
from planner.geometry.scene import Scene
from planner.points import MPSet
from tests.scenes import combine, mp, rectangle

LENGTH, HALF_WIDTH, HEIGHT = 1600.0, 400.0, 600.0
"""mm: the body's box, x in [0, LENGTH], y in [-HALF_WIDTH, HALF_WIDTH], z in [0, HEIGHT]."""

OPENING = (500.0, 1100.0, 150.0, 500.0)
"""mm: each side's door opening, x from, x to, z from, z to."""


def _side(y: float) -> list[tuple[object, object]]:
    """One side's sheet at ``y`` around its door opening: four rectangles."""
    x0, x1, z0, z1 = OPENING
    return [rectangle((0, y, 0), (x0, 0, 0), (0, 0, HEIGHT)),
            rectangle((x1, y, 0), (LENGTH - x1, 0, 0), (0, 0, HEIGHT)),
            rectangle((x0, y, 0), (x1 - x0, 0, 0), (0, 0, z0)),
            rectangle((x0, y, z1), (x1 - x0, 0, 0), (0, 0, HEIGHT - z1))]


def whole_body() -> Body:
    """The body's sheets: both sides, roof, floor and the two ends."""
    w = HALF_WIDTH
    parts = [*_side(-w), *_side(w),
             rectangle((0, -w, HEIGHT), (LENGTH, 0, 0), (0, 2 * w, 0)),
             rectangle((0, -w, 0), (LENGTH, 0, 0), (0, 2 * w, 0)),
             rectangle((0, -w, 0), (0, 2 * w, 0), (0, 0, HEIGHT)),
             rectangle((LENGTH, -w, 0), (0, 2 * w, 0), (0, 0, HEIGHT))]
    return combine(*parts)  # type: ignore[arg-type]


def whole_body_mps() -> MPSet:
    """MPs on both faces of both sides and on the roof: ``LO``/``RO`` outer faces, ``LI``/
    ``RI`` inner faces (around the opening, where the far arm's ram could pass through its
    own side's), ``T`` the roof."""
    records = []
    w = HALF_WIDTH
    x0, x1, z0, _ = OPENING
    for k, (x, z) in enumerate(((250, 300), (1350, 300), (800, 75), (800, 550),
                                (250, 500), (1350, 100))):
        records.append(mp(f"LO{k}", (x, -w, z), (0, -1, 0)))
        records.append(mp(f"RO{k}", (x, w, z), (0, 1, 0)))
    for k, (x, z) in enumerate(((x0 - 60, 300), (x1 + 60, 300), (800, z0 - 50))):
        records.append(mp(f"LI{k}", (x, -w, z), (0, 1, 0)))
        records.append(mp(f"RI{k}", (x, w, z), (0, -1, 0)))
    for k, x in enumerate((300, 800, 1300)):
        for j, y in enumerate((-200, 200)):
            records.append(mp(f"T{k}{j}", (x, y, HEIGHT), (0, 0, 1)))
    return MPSet(records)


def whole_body_scene() -> Scene:
    """The body on a fixture under both sills, on its table."""
    body = whole_body()
    parts, table = sill_fixture(body, drop=300.0)
    return Scene(body, parts, table)
