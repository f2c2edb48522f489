"""A body-in-white fixture of our own design for any car body: the body stands over the
table on locator pillars under its sills and is held by clamps that come up from the table
outside the sills and reach over them.

For the example and the benches (a real cell's fixture comes from its CAD as STEP). The
body's length runs along X, its width along Y, Z up. At two stations along the length (a
third and two thirds of it) and on each side where the body has a sill:

- a locator pillar, ``PILLAR`` mm square, from the table up to 1 mm under the body's
  lowest point over its footprint, set ``PILLAR_INBOARD`` mm inboard of the outer skin;
- a clamp post ``POST`` mm square from the table up, ``POST_GAP`` mm outside the skin;
- the clamp's arm from the post inwards over the sill, ``ARM_HEIGHT`` mm above the
  sill's bottom, stopping ``ARM_GAP`` mm short of the body.

The table's top is ``drop`` mm under the body's lowest point (the paper's cell raises the
body so the arms reach under it). Every part is a closed box placed from samples of the
body's surface, so none reaches into it.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import trimesh

from planner.arrays import FloatArray
from planner.geometry.body import Body, body_from_arrays
from planner.geometry.scene import FixturePart, Table

PILLAR = 120.0
PILLAR_INBOARD = 150.0
POST = 80.0
POST_GAP = 60.0
ARM_HEIGHT = 100.0
ARM_THICKNESS = 40.0
ARM_GAP = 5.0
STATIONS = (1 / 3, 2 / 3)
SAMPLE = 10.0
"""mm: the body's surface is sampled at this spacing where a part is placed."""


def sill_fixture(body: Body, drop: float = 600.0) -> tuple[tuple[FixturePart, ...], Table]:
    """The fixture parts and table for ``body`` (see the module's description).

    Parameters
    ----------
    body : Body
    drop : float
        How far under the body's lowest point the table's top is, mm.

    Returns
    -------
    parts : tuple of FixturePart
        ``locator-k``, ``clamp-post-k`` and ``clamp-arm-k``, k = 1, 2, ... by station and side.
    table : Table
        A floor plate (no extent).
    """
    lo, hi = body.bounds
    table = Table(float(lo[2]) - drop)
    parts: list[FixturePart] = []
    k = 0
    for station in STATIONS:
        x = float(lo[0] + station * (hi[0] - lo[0]))
        for side in (-1.0, 1.0):
            if side * (hi[1] if side > 0 else lo[1]) < 0.25 * (hi[1] - lo[1]):
                continue  # the body has no sill on this side (a half body)
            k += 1
            parts += _station(body, x, side, table.z, k)
    return tuple(parts), table


def write_example_fixture(body: Body, outdir: str | Path, drop: float = 600.0
                          ) -> tuple[list[Path], Table]:
    """Save :func:`sill_fixture`'s parts as binary STL files (mm, named after the parts).

    Returns
    -------
    files : list of Path
    table : Table
    """
    out = Path(outdir)
    out.mkdir(parents=True, exist_ok=True)
    parts, table = sill_fixture(body, drop)
    files = []
    for part in parts:
        path = out / f"{part.name}.stl"
        trimesh.Trimesh(part.mesh.vertices, part.mesh.faces, process=False).export(path)
        files.append(path)
    return files, table


def _station(body: Body, x: float, side: float, floor: float, k: int) -> list[FixturePart]:
    """The pillar, post and arm at station x on one side."""
    band = _samples(body, x - PILLAR, x + PILLAR)
    band = band[side * band[:, 1] > 0]
    outer = float((side * band[:, 1]).max())  # the skin's farthest reach on this side
    sill = band[side * band[:, 1] > outer - 300.0]
    bottom = float(sill[:, 2].min())
    centre = side * (outer - PILLAR_INBOARD)
    y0, y1 = sorted((centre - PILLAR / 2, centre + PILLAR / 2))
    over = band[(np.abs(band[:, 0] - x) <= PILLAR / 2) & (band[:, 1] >= y0) & (band[:, 1] <= y1)]
    top = float(over[:, 2].min()) - 1.0 if len(over) else bottom - 1.0
    parts = [_box(f"locator-{k}", (x - PILLAR / 2, y0, floor), (x + PILLAR / 2, y1, top))]
    arm_z = bottom + ARM_HEIGHT
    post_in = outer + POST_GAP
    py0, py1 = sorted((side * post_in, side * (post_in + POST)))
    parts.append(_box(f"clamp-post-{k}", (x - POST / 2, py0, floor),
                      (x + POST / 2, py1, arm_z + ARM_THICKNESS)))
    level = band[(np.abs(band[:, 0] - x) <= POST / 2 + ARM_GAP)
                 & (band[:, 2] >= arm_z - ARM_GAP)
                 & (band[:, 2] <= arm_z + ARM_THICKNESS + ARM_GAP)]
    reach = float((side * level[:, 1]).max()) + ARM_GAP if len(level) else outer - 40.0
    if reach < post_in:
        ay0, ay1 = sorted((side * reach, side * post_in))
        parts.append(_box(f"clamp-arm-{k}", (x - POST / 2, ay0, arm_z),
                          (x + POST / 2, ay1, arm_z + ARM_THICKNESS)))
    return parts


def _samples(body: Body, x0: float, x1: float) -> FloatArray:
    """Points on the body's triangles that reach into x0 <= x <= x1, at most
    :data:`SAMPLE` apart."""
    tri = body.vertices[body.faces]
    near = (tri[:, :, 0].max(axis=1) >= x0) & (tri[:, :, 0].min(axis=1) <= x1)
    v, _ = trimesh.remesh.subdivide_to_size(  # type: ignore[no-untyped-call]
        body.vertices, body.faces[near], max_edge=SAMPLE, max_iter=16)
    points: FloatArray = v[(v[:, 0] >= x0) & (v[:, 0] <= x1)]
    return points


def _box(name: str, lo: tuple[float, float, float], hi: tuple[float, float, float]
         ) -> FixturePart:
    m = trimesh.creation.box(bounds=[lo, hi])
    return FixturePart(name, body_from_arrays(m.vertices, m.faces))
