"""What the 3D view draws: the body decimated for display, MPs, path legs and rotations."""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np
import numpy.typing as npt

from planner.arrays import FloatArray
from planner.geometry.body import Body
from planner.geometry.scene import Scene, Table, as_scene
from planner.paths.assembly import TRAVEL, MoveKind, Plan
from planner.points import MPSet

FIXTURE_COLOUR = "#d9a441"
"""The fixture's colour in the pictures and the 3D view (the body is grey)."""

TABLE_COLOUR = "#7d8590"

TABLE_MARGIN = 0.15
"""A floor plate is drawn this share of the body's size beyond its footprint."""


def table_top(table: Table, body: Body) -> Body:
    """The table's top as two triangles to draw: its extent, or for a floor plate the
    body's footprint grown by :data:`TABLE_MARGIN` of its size."""
    if table.x is not None and table.y is not None:
        (x0, x1), (y0, y1) = table.x, table.y
    else:
        lo, hi = body.bounds
        grow = TABLE_MARGIN * float(np.max(hi - lo))
        x0, x1, y0, y1 = lo[0] - grow, hi[0] + grow, lo[1] - grow, hi[1] + grow
    z = table.z
    vertices = np.array([[x0, y0, z], [x1, y0, z], [x1, y1, z], [x0, y1, z]])
    return Body(vertices, np.array([[0, 1, 2], [0, 2, 3]], dtype=np.int64))


def drawn_meshes(body: Body | Scene) -> list[tuple[str, Body, str]]:
    """What the pictures draw besides the body: (name, mesh, colour) of each fixture part
    and of the table's top."""
    scene = as_scene(body)
    out = [(p.name, p.mesh, FIXTURE_COLOUR) for p in scene.fixture]
    if scene.table is not None:
        out.append(("table", table_top(scene.table, scene.body), TABLE_COLOUR))
    return out


def decimate(body: Body, max_faces: int = 60000) -> tuple[FloatArray,
                                                          npt.NDArray[np.int64]]:
    """Vertex clustering: snap vertices to a grid coarse enough to keep at most about
    ``max_faces`` triangles, merge them, and drop the triangles that collapse.

    Returns
    -------
    vertices : (n, 3) float
    faces : (m, 3) int
    """
    v, f = body.vertices, body.faces
    if len(f) <= max_faces:
        return v, f
    lo, hi = body.bounds
    cell = float(np.sqrt(body.area / max_faces)) * 1.2
    while True:
        keys = np.floor((v - lo) / cell).astype(np.int64)
        _, inverse = np.unique(keys, axis=0, return_inverse=True)
        inverse = inverse.ravel()
        g = inverse[f]
        keep = (g[:, 0] != g[:, 1]) & (g[:, 1] != g[:, 2]) & (g[:, 0] != g[:, 2])
        g = np.unique(np.sort(g[keep], axis=1), axis=0) if keep.any() else g[keep]
        if len(g) <= max_faces * 1.1 or cell > float(np.max(hi - lo)):
            break
        cell *= 1.3
    sums = np.zeros((inverse.max() + 1, 3))
    np.add.at(sums, inverse, v)
    counts = np.bincount(inverse)
    verts = sums / counts[:, None]
    return verts, g.astype(np.int64)


def scene_data(body: Body | Scene, mps: MPSet, plan: Plan | None, max_faces: int = 60000,
               paths: Sequence[tuple[str, Plan, str]] = ()) -> dict[str, Any]:
    """Plain data for the 3D view (JSON).

    With ``paths`` (a cell's machines: name, plan, colour), every leg and rotation also
    names its machine and colour, and ``machines`` lists them; the view draws each
    machine's path in its colour. A scene's fixture parts and table top are in
    ``fixture``, each with its name and colour.
    """
    extra = drawn_meshes(body)
    body = as_scene(body).body
    verts, faces = decimate(body, max_faces)
    fixture = []
    for name, mesh, colour in extra:
        v, f = decimate(mesh, max(1000, max_faces // 4))
        fixture.append({"name": name, "colour": colour, "vertices": np.round(v, 2).tolist(),
                        "faces": f.tolist()})
    drawn = [("", plan, "")] if plan is not None else []
    drawn += list(paths)
    left = {k for _, p, _ in drawn for k in p.summary.inaccessible}
    legs, rotations = [], []
    for name, p, colour in drawn:
        tag = {"machine": name, "colour": colour} if name else {}
        pos = p.moves[-1].end if p.moves else None  # the path starts where it ends: home
        for m in p.moves:
            if m.kind == MoveKind.ROTATE:
                rotations.append({"at": list(m.end), "from": m.from_angles, "to": m.angles,
                                  **tag})
            elif pos is not None:
                kind = str(m.kind) if m.kind in TRAVEL else "approach"
                legs.append({"from": list(pos), "to": list(m.end), "kind": kind, **tag})
            pos = m.end
    lo, hi = body.bounds
    return {
        "body": {"vertices": np.round(verts, 2).tolist(), "faces": faces.tolist()},
        "fixture": fixture,
        "mps": [{"id": p.id, "type": p.type.value, "position": p.position.tolist(),
                 "normal": p.normal.tolist(), "inaccessible": p.id in left} for p in mps],
        "legs": legs, "rotations": rotations,
        "machines": [{"name": name, "colour": colour, "measured": p.summary.measured,
                      "total_time": p.summary.total_time} for name, p, colour in paths],
        "centre": ((lo + hi) / 2).tolist(), "size": float(np.max(hi - lo)),
    }
