"""MPs placed on any body by ray casting: on one side of it, or over the whole of it.

The benchmarks and the real-body tests place their MPs on the DrivAer body with these (the
built-in example's own MPs come from :mod:`planner.example`).
"""

from __future__ import annotations

import numpy as np

from planner.geometry.body import Body
from planner.points import MeasuringPoint, MPSet, MPType
from planner.probe.touches import surface_basis

SIDE_MIX = {MPType.SURFACE: 199, MPType.TRIM: 19, MPType.HOLE: 49, MPType.THREAD: 8,
            MPType.CIRCULAR_SLOT: 16, MPType.SQUARE_SLOT: 9}
"""The paper's type mix scaled to 300 MPs."""


def side_mps(body: Body, count: int, seed: int = 0, side: str = "-y",
             prefix: str = "") -> MPSet:
    """``count`` MPs on one side of a body (default its -Y side), in the paper's mix
    (:data:`SIDE_MIX`): a set for a real body that comes without one (benches, demos).

    Rays cast from the side (from -Y in +Y direction; ``"+y"``: from +Y in -Y direction;
    ``"+z"``: from above, downwards) at random points of the body's box across them; each
    first hit that does not graze becomes an MP with the face normal turned towards the
    ray (the free side). Hole, thread and slot sizes as in the example. MP ids are
    ``prefix`` + type + number.
    """
    mesh = body.to_trimesh()
    lo, hi = body.bounds
    rng = np.random.default_rng(seed)
    n = 6 * count
    if side == "+z":
        origins = np.column_stack([rng.uniform(lo[0] + 50, hi[0] - 50, n),
                                   rng.uniform(lo[1] + 30, hi[1] - 30, n),
                                   np.full(n, hi[2] + 500.0)])
        ray = np.array([0.0, 0.0, -1.0])
    elif side in ("-y", "+y"):
        origins = np.column_stack([rng.uniform(lo[0] + 50, hi[0] - 50, n),
                                   np.full(n, lo[1] - 500.0 if side == "-y" else hi[1] + 500.0),
                                   rng.uniform(lo[2] + 30, hi[2] - 30, n)])
        ray = np.array([0.0, 1.0 if side == "-y" else -1.0, 0.0])
    else:
        raise ValueError(f"side must be -y, +y or +z, not {side!r}")
    locs, index, tri = mesh.ray.intersects_location(origins, np.tile(ray, (n, 1)),
                                                    multiple_hits=False)
    order = np.argsort(index)
    locs, tri = locs[order], tri[order]
    normals = mesh.face_normals[tri]
    normals[normals @ ray > 0] *= -1
    keep = np.abs(normals @ ray) > 0.05  # not grazing
    locs, normals = locs[keep][:count], normals[keep][:count]
    if len(locs) < count:
        raise RuntimeError(f"only {len(locs)} hits for {count} MPs")
    types = [t for t, k in SIDE_MIX.items() for _ in range(round(k * count / 300))][:count]
    types += [MPType.SURFACE] * (count - len(types))
    rng.shuffle(types)
    rows = []
    for k, (p, nrm, t) in enumerate(zip(locs, normals, types, strict=True)):
        row: dict[str, object] = {"id": f"{prefix}{t.value[:2].upper()}{k:03d}",
                                  "type": t.value,
                                  "x": p[0], "y": p[1], "z": p[2],
                                  "i": nrm[0], "j": nrm[1], "k": nrm[2]}
        if t.needs_diameter:
            sizes = [6.0, 8.0, 10.0, 12.0, 16.0, 20.0] if t == MPType.HOLE else [5.0, 6.8, 8.5]
            row["diameter"] = float(rng.choice(sizes))
        elif t.is_slot:
            axis = surface_basis(nrm)[0]
            width = float(rng.choice([8.0, 10.0, 12.0, 16.0]))
            row.update(width=width, length=width + float(rng.choice([6.0, 10.0, 16.0])),
                       ax=axis[0], ay=axis[1], az=axis[2])
        rows.append(row)
    return MPSet(rows)


def whole_body_mps(body: Body, count: int, seed: int = 0, top_share: float = 0.2) -> MPSet:
    """``count`` MPs over a whole body for a two-arm cell: ``top_share`` of them from above
    (roof, bonnet, boot; ids ``T...``), the rest half on each side (``L...`` on -Y, ``R...``
    on +Y), each part drawn by :func:`side_mps` in the paper's mix. Rays from above can hit
    what a side set already holds: such repeats (within 1 mm) are dropped."""
    top = round(top_share * count)
    left = (count - top) // 2
    parts = [side_mps(body, left, seed, "-y", "L"),
             side_mps(body, count - top - left, seed + 1, "+y", "R")]
    if top:
        parts.append(side_mps(body, top, seed + 2, "+z", "T"))
    kept: list[MeasuringPoint] = []
    seen = np.empty((0, 3))
    for part in parts:
        for m in part:
            if len(seen) and np.min(np.linalg.norm(seen - m.position, axis=1)) < 1.0:
                continue
            kept.append(m)
            seen = np.vstack([seen, m.position])
    return MPSet(kept)
