"""Analytic test bodies: plates and walls at known places, and independent brute-force checks."""

from __future__ import annotations

import numpy as np
import numpy.typing as npt

from planner.arrays import FloatArray
from planner.config import MachineConfig, PlanConfig
from planner.geometry.body import Body, body_from_arrays
from planner.points import MPSet


def bridge_config(**settings: object) -> PlanConfig:
    """A configuration for a bridge (a vertical ram from above), the machine the plate and
    wall scenes face up to; the default machine is a horizontal arm. A ``machine`` given
    keeps what it sets (its own kind included)."""
    machine = settings.pop("machine", {})
    if isinstance(machine, MachineConfig):
        machine = machine.model_dump(exclude_unset=True)
    assert isinstance(machine, dict)
    return PlanConfig(machine={"kind": "bridge", **machine}, **settings)  # type: ignore[arg-type]


def rectangle(corner: tuple[float, float, float], edge_u: tuple[float, float, float],
              edge_v: tuple[float, float, float]) -> tuple[FloatArray, npt.NDArray[np.int64]]:
    """Two triangles spanning corner + s*edge_u + t*edge_v, s, t in [0, 1]."""
    c, u, v = (np.asarray(x, dtype=np.float64) for x in (corner, edge_u, edge_v))
    verts = np.array([c, c + u, c + u + v, c + v])
    return verts, np.array([[0, 1, 2], [0, 2, 3]], dtype=np.int64)


def combine(*parts: tuple[FloatArray, npt.NDArray[np.int64]]) -> Body:
    """One body from several (vertices, faces) parts."""
    verts, faces, off = [], [], 0
    for v, f in parts:
        verts.append(v)
        faces.append(f + off)
        off += len(v)
    return body_from_arrays(np.vstack(verts), np.vstack(faces))


def plate_with_wall(wall_height: float = 30.0) -> Body:
    """Plate z = 0 over x in [0, 200], y in [-50, 50], with a wall at x = 100 up to wall_height."""
    return combine(rectangle((0, -50, 0), (200, 0, 0), (0, 100, 0)),
                   rectangle((100, -50, 0), (0, 100, 0), (0, 0, wall_height)))


def sheet(size: float = 100.0) -> Body:
    """A square sheet z = 0 over x in [0, size], y in [-size/2, size/2]."""
    return combine(rectangle((0, -size / 2, 0), (size, 0, 0), (0, size, 0)))


def mp(id_: str, pos: tuple[float, float, float], normal: tuple[float, float, float],
       type_: str = "surface") -> dict[str, object]:
    """An MP record."""
    return {"id": id_, "type": type_, "x": pos[0], "y": pos[1], "z": pos[2],
            "i": normal[0], "j": normal[1], "k": normal[2]}


def mpset(*records: dict[str, object]) -> MPSet:
    """An MPSet from records."""
    return MPSet(records)


def surface_samples(body: Body, spacing: float) -> FloatArray:
    """Points on every triangle at about ``spacing`` (an independent stand-in for the surface)."""
    out = []
    for tri in body.vertices[body.faces]:
        e1, e2 = tri[1] - tri[0], tri[2] - tri[0]
        n = max(2, int(np.ceil(max(np.linalg.norm(e1), np.linalg.norm(e2)) / spacing)) + 1)
        s, t = np.meshgrid(np.linspace(0, 1, n), np.linspace(0, 1, n), indexing="ij")
        keep = s + t <= 1 + 1e-12
        out.append(tri[0] + s[keep][:, None] * e1 + t[keep][:, None] * e2)
    return np.vstack(out)


def segment_distance(points: FloatArray, a: FloatArray, b: FloatArray) -> float:
    """Smallest distance from the points to segment ab, by brute force."""
    d = b - a
    dd = float(d @ d)
    t = np.clip((points - a) @ d / dd, 0, 1) if dd > 0 else np.zeros(len(points))
    return float(np.linalg.norm(points - a - t[:, None] * d, axis=1).min())


def point_triangle_distance(points: FloatArray, tris: FloatArray) -> FloatArray:
    """Exact distance from each point to the nearest of the triangles (Ericson's regions).

    Parameters
    ----------
    points : (p, 3) float
    tris : (t, 3, 3) float

    Returns
    -------
    (p,) float
    """
    p = points[:, None, :]
    a, b, c = (tris[None, :, k, :] for k in range(3))
    ab, ac, ap = b - a, c - a, p - a

    def dot(x: FloatArray, y: FloatArray) -> FloatArray:
        return np.einsum("ijk,ijk->ij", x, y)

    d1, d2 = dot(ab, ap), dot(ac, ap)
    bp, cp = p - b, p - c
    d3, d4 = dot(ab, bp), dot(ac, bp)
    d5, d6 = dot(ab, cp), dot(ac, cp)
    va = d3 * d6 - d5 * d4
    vb = d5 * d2 - d1 * d6
    vc = d1 * d4 - d3 * d2
    denom = va + vb + vc
    with np.errstate(divide="ignore", invalid="ignore"):
        v = vb / denom
        w = vc / denom
        closest = a + ab * v[..., None] + ac * w[..., None]  # inside the face
        # edges
        t_ab = np.clip(d1 / (d1 - d3), 0, 1)
        t_ac = np.clip(d2 / (d2 - d6), 0, 1)
        t_bc = np.clip((d4 - d3) / ((d4 - d3) + (d5 - d6)), 0, 1)
    cand = [a, b, c, a + ab * t_ab[..., None], a + ac * t_ac[..., None],
            b + (c - b) * t_bc[..., None]]
    inside = (va >= 0) & (vb >= 0) & (vc >= 0) & (denom > 0)
    dists = [np.linalg.norm(p - q, axis=2) for q in cand]
    face = np.where(inside, np.linalg.norm(p - np.nan_to_num(closest), axis=2), np.inf)
    best: FloatArray = np.minimum(np.min(np.stack(dists), axis=0), face).min(axis=1)
    return best


def wall_and_pocket() -> Body:
    """The plate with a 30 mm wall, plus a closed 30 x 25 x 20 mm pocket at (160..190,
    20..45) that holds an MP no probe can reach."""
    return combine(rectangle((0, -50, 0), (200, 0, 0), (0, 100, 0)),
                   rectangle((100, -50, 0), (0, 100, 0), (0, 0, 30)),
                   rectangle((160, 20, 0), (30, 0, 0), (0, 0, 20)),
                   rectangle((160, 45, 0), (30, 0, 0), (0, 0, 20)),
                   rectangle((160, 20, 0), (0, 25, 0), (0, 0, 20)),
                   rectangle((190, 20, 0), (0, 25, 0), (0, 0, 20)),
                   rectangle((160, 20, 20), (30, 0, 0), (0, 25, 0)))



def plate_with_well(depth: float = 150.0, width: float = 80.0) -> Body:
    """A plate z = 0 over x in [0, 300], y in [-100, 100] with a square well's four walls
    standing on it: ``width`` mm inside, around (140, 0), ``depth`` mm high. Its floor is
    too deep for the head and ram to follow a straight stylus down (the pivot is 90 mm
    behind the tip); an extension bar puts them above its rim."""
    lo, hi = 140.0 - width / 2, 140.0 + width / 2
    h = width / 2
    return combine(rectangle((0, -100, 0), (300, 0, 0), (0, 200, 0)),
                   rectangle((lo, -h, 0), (width, 0, 0), (0, 0, depth)),
                   rectangle((lo, h, 0), (width, 0, 0), (0, 0, depth)),
                   rectangle((lo, -h, 0), (0, width, 0), (0, 0, depth)),
                   rectangle((hi, -h, 0), (0, width, 0), (0, 0, depth)))
