"""What the 3D view draws: the body decimated for display, MPs, path legs and rotations."""

from __future__ import annotations

from typing import Any

import numpy as np
import numpy.typing as npt

from planner.arrays import FloatArray
from planner.geometry.body import Body
from planner.paths.assembly import Plan
from planner.points import MPSet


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


def scene_data(body: Body, mps: MPSet, plan: Plan, max_faces: int = 60000) -> dict[str, Any]:
    """Plain data for the 3D view (JSON)."""
    verts, faces = decimate(body, max_faces)
    left = set(plan.summary.inaccessible)
    legs, rotations = [], []
    pos = plan.moves[-1].end if plan.moves else None  # the path starts where it ends: home
    for m in plan.moves:
        if m.kind == "rotate":
            rotations.append({"at": list(m.end), "from": m.from_angles, "to": m.angles})
        elif pos is not None:
            kind = m.kind if m.kind in ("transition", "dummy") else "approach"
            legs.append({"from": list(pos), "to": list(m.end), "kind": kind})
        pos = m.end
    lo, hi = body.bounds
    return {
        "body": {"vertices": np.round(verts, 2).tolist(), "faces": faces.tolist()},
        "mps": [{"id": p.id, "type": p.type.value, "position": p.position.tolist(),
                 "normal": p.normal.tolist(), "inaccessible": p.id in left} for p in mps],
        "legs": legs, "rotations": rotations,
        "centre": ((lo + hi) / 2).tolist(), "size": float(np.max(hi - lo)),
    }
