"""The built-in example: the left side of a car body in white with 543 MPs.

A seeded generator, not a file: a free-form outer skin with door and window
apertures and wheel arches, a half roof, closed box sections (sill, B-pillar,
roof rail) behind the skin, flanges around the apertures and two wheelhouses.
The 543 MPs follow the paper's mix (360 surface, 34 trim, 88 holes, 14 threads,
30 circular and 17 square slots) on outer and inner faces; a few sit on the
back of the skin inside the closed sill and B-pillar, where no probe can reach.

Coordinates are car-line millimetres: x rearward from the front, y to the
right (the left side lies at y < 0), z up from the ground.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import numpy.typing as npt
import trimesh

from planner.arrays import BoolArray, FloatArray
from planner.geometry.body import Body, body_from_arrays
from planner.io.mps import write_mps_csv
from planner.points import MPSet, MPType

Surface = Callable[[FloatArray, FloatArray], FloatArray]

MP_MIX = {MPType.SURFACE: 360, MPType.TRIM: 34, MPType.HOLE: 88, MPType.THREAD: 14,
          MPType.CIRCULAR_SLOT: 30, MPType.SQUARE_SLOT: 17}
"""Number of MPs of each type, as in the paper's example body."""

BELT = 1000.0
ROOF = 1450.0
RAIL = 1340.0
SILL_TOP = 330.0
SILL_BOTTOM = 200.0
FRONT_AP = (1450.0, 2420.0)
REAR_AP = (2520.0, 3350.0)
WHEELS = ((800.0, 330.0), (3750.0, 330.0))
ARCH_RADIUS = 390.0
BOX_DEPTH = {"sill": 110.0, "bpillar": 90.0, "rail": 80.0}
FLANGE_DEPTH = 25.0


def skin_y(x: FloatArray, z: FloatArray) -> FloatArray:
    """Lateral position of the outer skin: a bulge at mid height, tumblehome above the belt."""
    zb = np.minimum(z, BELT)
    y = -900.0 + 60.0 * ((zb - 700.0) / 400.0) ** 2
    y = y + 150.0 * (np.maximum(0.0, np.abs(x - 2300.0) - 1700.0) / 500.0) ** 2
    result: FloatArray = y + 0.45 * np.maximum(z - BELT, 0.0)
    return result


def a_pillar_x(z: FloatArray) -> FloatArray:
    """Front edge of the greenhouse at height z (the A-pillar leans back)."""
    result: FloatArray = 1300.0 + 1.2 * (z - BELT)
    return result


def c_pillar_x(z: FloatArray) -> FloatArray:
    """Rear edge of the greenhouse at height z."""
    result: FloatArray = 3700.0 - 1.0 * (z - BELT)
    return result


def _front_aperture(x: FloatArray, z: FloatArray) -> BoolArray:
    lo, hi = FRONT_AP
    result: BoolArray = ((x > lo) & (x < hi) & (z > SILL_TOP) & (z < RAIL)
                         & (x > a_pillar_x(z) + 70.0))
    return result


def _rear_aperture(x: FloatArray, z: FloatArray) -> BoolArray:
    lo, hi = REAR_AP
    result: BoolArray = ((x > lo) & (x < hi) & (z > SILL_TOP) & (z < RAIL - 20.0)
                         & (x < c_pillar_x(z) - 70.0))
    return result


def _skin_kept(x: FloatArray, z: FloatArray) -> BoolArray:
    greenhouse = (z <= BELT) | ((x >= a_pillar_x(z)) & (x <= c_pillar_x(z)))
    arches = np.zeros_like(x, dtype=bool)
    for cx, cz in WHEELS:
        arches |= (x - cx) ** 2 + (z - cz) ** 2 < ARCH_RADIUS**2
    result: BoolArray = greenhouse & ~arches & ~_front_aperture(x, z) & ~_rear_aperture(x, z)
    return result


@dataclass
class Panel:
    """One sheet of the body as a triangulated grid.

    Attributes
    ----------
    name : str
    vertices : (n, 3) float
    faces : (m, 3) int
        Wound so that face normals point to the side MPs are measured from.
    interior : (m,) bool
        Faces at least a few cells away from the panel's edges, where MPs go.
    """

    name: str
    vertices: FloatArray
    faces: npt.NDArray[np.int64]
    interior: BoolArray


def grid_panel(name: str, surface: Surface, u: tuple[float, float], v: tuple[float, float],
               step: float | tuple[float, float], outward: FloatArray,
               keep: Callable[[FloatArray, FloatArray], BoolArray] | None = None,
               margin: int = 3) -> Panel:
    """Triangulate ``surface(u, v)`` on a grid, keeping the cells ``keep`` accepts.

    Parameters
    ----------
    name : str
    surface : callable
        Maps parameter arrays (u, v) to points (..., 3).
    u, v : (float, float)
        Parameter ranges.
    step : float or (float, float)
        Grid step in parameter units, one for both or one per parameter.
    outward : (3,) float
        A direction the face normals should have a positive component along.
    keep : callable, optional
        Cell-centre test; cells it rejects are left out (openings).
    margin : int
        Cells a face must be from a removed cell or the border to count as interior.

    Returns
    -------
    Panel
    """
    su, sv = step if isinstance(step, tuple) else (step, step)
    nu = max(2, round((u[1] - u[0]) / su) + 1)
    nv = max(2, round((v[1] - v[0]) / sv) + 1)
    uu, vv = np.meshgrid(np.linspace(*u, nu), np.linspace(*v, nv), indexing="ij")
    pts = surface(uu, vv).reshape(-1, 3)
    cu = 0.5 * (uu[:-1, :-1] + uu[1:, 1:])
    cv = 0.5 * (vv[:-1, :-1] + vv[1:, 1:])
    kept = keep(cu, cv) if keep is not None else np.ones(cu.shape, dtype=bool)
    inner = _eroded(kept, margin)
    idx = np.arange(nu * nv).reshape(nu, nv)
    a, b = idx[:-1, :-1][kept], idx[1:, :-1][kept]
    c, d = idx[1:, 1:][kept], idx[:-1, 1:][kept]
    faces = np.concatenate([np.stack([a, b, c], 1), np.stack([a, c, d], 1)])
    interior = np.concatenate([inner[kept], inner[kept]])
    tri = pts[faces]
    normals = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
    flip = normals @ np.asarray(outward, dtype=np.float64) < 0
    faces[flip] = faces[flip][:, ::-1]
    return Panel(name, pts, faces.astype(np.int64), interior)


def _eroded(mask: BoolArray, margin: int) -> BoolArray:
    out = mask.copy()
    for _ in range(margin):
        shrunk = out.copy()
        shrunk[1:] &= out[:-1]
        shrunk[:-1] &= out[1:]
        shrunk[:, 1:] &= out[:, :-1]
        shrunk[:, :-1] &= out[:, 1:]
        shrunk[[0, -1], :] = False
        shrunk[:, [0, -1]] = False
        out = shrunk
    return out


def _offset_skin(depth: float) -> Surface:
    def surf(x: FloatArray, z: FloatArray) -> FloatArray:
        return np.stack([x, skin_y(x, z) + depth, z], axis=-1)
    return surf


def _x_wall(x0: float) -> Surface:
    def surf(depth: FloatArray, z: FloatArray) -> FloatArray:
        xs = np.full_like(z, x0)
        return np.stack([xs, skin_y(xs, z) + depth, z], axis=-1)
    return surf


def _z_wall(z0: float) -> Surface:
    def surf(x: FloatArray, depth: FloatArray) -> FloatArray:
        zs = np.full_like(x, z0)
        return np.stack([x, skin_y(x, zs) + depth, zs], axis=-1)
    return surf


def _roof(x: FloatArray, t: FloatArray) -> FloatArray:
    edge = skin_y(x, np.full_like(x, ROOF))
    y = edge * (1.0 - t)
    crown = 40.0 * (1.0 - (y / 900.0) ** 2) - 40.0 * (1.0 - (edge / 900.0) ** 2)
    return np.stack([x, y, ROOF + crown], axis=-1)


def _wheelhouse(cx: float, cz: float) -> Surface:
    def surf(theta: FloatArray, y: FloatArray) -> FloatArray:
        r = ARCH_RADIUS + 15.0
        return np.stack([cx + r * np.cos(theta), y, cz + r * np.sin(theta)], axis=-1)
    return surf


def body_panels(step: float = 13.0) -> list[Panel]:
    """All panels of the example side, meshed at ``step`` mm.

    Parameters
    ----------
    step : float
        Grid step; 13 mm gives about one million nodes at l = 4 mm.

    Returns
    -------
    list of Panel
    """
    out_y = np.array([0.0, -1.0, 0.0])
    in_y = -out_y
    x_ap = (a_pillar_x(np.array(RAIL)).item() + 70.0, c_pillar_x(np.array(RAIL)).item() - 70.0)
    panels = [
        grid_panel("skin", _offset_skin(0.0), (60.0, 4540.0), (SILL_BOTTOM, ROOF), step, out_y,
                   _skin_kept),
        grid_panel("roof", _roof,
                   (a_pillar_x(np.array(ROOF)).item(), c_pillar_x(np.array(ROOF)).item()),
                   (0.0, 1.0), (step, step / 900), np.array([0.0, 0.0, 1.0]), margin=2),
        # sill box: bottom, inner wall, end caps; its top is the apertures' bottom flange
        grid_panel("sill_bottom", _z_wall(SILL_BOTTOM), (1250.0, 3450.0),
                   (0.0, BOX_DEPTH["sill"]), step, np.array([0.0, 0.0, -1.0])),
        grid_panel("sill_top", _z_wall(SILL_TOP), (1250.0, 3450.0), (0.0, BOX_DEPTH["sill"]),
                   step, np.array([0.0, 0.0, 1.0])),
        grid_panel("sill_inner", _offset_skin(BOX_DEPTH["sill"]), (1250.0, 3450.0),
                   (SILL_BOTTOM, SILL_TOP), step, in_y, margin=2),
        grid_panel("sill_cap_front", _x_wall(1250.0), (0.0, BOX_DEPTH["sill"]),
                   (SILL_BOTTOM, SILL_TOP), step, np.array([-1.0, 0, 0]), margin=1),
        grid_panel("sill_cap_rear", _x_wall(3450.0), (0.0, BOX_DEPTH["sill"]),
                   (SILL_BOTTOM, SILL_TOP), step, np.array([1.0, 0, 0]), margin=1),
        # B-pillar box between the apertures
        grid_panel("bpillar_front", _x_wall(FRONT_AP[1]), (0.0, BOX_DEPTH["bpillar"]),
                   (SILL_TOP, RAIL), step, np.array([-1.0, 0, 0]), margin=2),
        grid_panel("bpillar_rear", _x_wall(REAR_AP[0]), (0.0, BOX_DEPTH["bpillar"]),
                   (SILL_TOP, RAIL), step, np.array([1.0, 0, 0]), margin=2),
        grid_panel("bpillar_inner", _offset_skin(BOX_DEPTH["bpillar"]), (FRONT_AP[1], REAR_AP[0]),
                   (SILL_TOP, RAIL), step, in_y, margin=2),
        # roof rail box above the apertures
        grid_panel("rail_bottom", _z_wall(RAIL), x_ap, (0.0, BOX_DEPTH["rail"]), step,
                   np.array([0.0, 0.0, -1.0]), margin=2),
        grid_panel("rail_inner", _offset_skin(BOX_DEPTH["rail"]), x_ap, (RAIL, ROOF - 15.0),
                   step, in_y, margin=2),
        # flanges at the front and rear edges of the door apertures
        grid_panel("flange_hinge", _x_wall(FRONT_AP[0]), (0.0, FLANGE_DEPTH),
                   (SILL_TOP, BELT + 150.0), step / 2, np.array([1.0, 0, 0]), margin=1),
        grid_panel("flange_lock", _x_wall(REAR_AP[1]), (0.0, FLANGE_DEPTH),
                   (SILL_TOP, BELT), step / 2, np.array([-1.0, 0, 0]), margin=1),
    ]
    for i, (cx, cz) in enumerate(WHEELS):
        y0 = float(skin_y(np.array(cx), np.array(cz)))
        house = grid_panel(f"wheelhouse_{i}", _wheelhouse(cx, cz), (0.05, np.pi - 0.05),
                           (y0 - 10.0, y0 + 260.0), (step / ARCH_RADIUS, step),
                           np.array([0.0, 0.0, -1.0]), margin=2)
        # MPs only on the flanks, whose normals a probe pointing sideways can reach
        centre_z = house.vertices[house.faces].mean(axis=1)[:, 2]
        house.interior &= centre_z < cz + 0.5 * ARCH_RADIUS
        panels.append(house)
    return panels


def _orient_wheelhouse(panel: Panel, cx: float, cz: float) -> None:
    """Face the wheelhouse normals towards the wheel axis."""
    tri = panel.vertices[panel.faces]
    n = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
    c = tri.mean(axis=1)
    to_axis = np.stack([cx - c[:, 0], np.zeros(len(c)), cz - c[:, 2]], 1)
    flip = np.einsum("ij,ij->i", n, to_axis) < 0
    panel.faces[flip] = panel.faces[flip][:, ::-1]


def example_body(step: float = 13.0) -> tuple[Body, list[Panel]]:
    """The example side as one :class:`Body`, with its panels.

    Parameters
    ----------
    step : float
        Grid step in mm.

    Returns
    -------
    body : Body
    panels : list of Panel
    """
    panels = body_panels(step)
    for p in panels:
        if p.name.startswith("wheelhouse_"):
            cx, cz = WHEELS[int(p.name[-1])]
            _orient_wheelhouse(p, cx, cz)
    verts, faces, offset = [], [], 0
    for p in panels:
        verts.append(p.vertices)
        faces.append(p.faces + offset)
        offset += len(p.vertices)
    return body_from_arrays(np.vstack(verts), np.vstack(faces)), panels


# --- measuring points ---------------------------------------------------------------------------

_SURFACE_SHARE = {"skin": 0.62, "roof": 0.1, "bpillar_inner": 0.06, "sill_inner": 0.05,
                  "rail_inner": 0.05, "bpillar_front": 0.02, "bpillar_rear": 0.02,
                  "wheelhouse_0": 0.04, "wheelhouse_1": 0.04}
_FEATURE_PANELS = ("skin", "roof", "bpillar_inner", "sill_inner", "rail_inner",
                   "bpillar_front", "bpillar_rear")
_TRIM_PANELS = ("flange_hinge", "flange_lock", "bpillar_front", "bpillar_rear", "sill_top")
CAVITY_MPS = 8
"""MPs placed on the back of the skin inside the closed sill and B-pillar."""


def example_mps(panels: list[Panel], seed: int = 0, spacing: float = 25.0) -> MPSet:
    """The paper's mix of 543 MPs on the example panels.

    Parameters
    ----------
    panels : list of Panel
    seed : int
    spacing : float
        Smallest distance between two MPs in mm.

    Returns
    -------
    MPSet
    """
    rng = np.random.default_rng(seed)
    by_name = {p.name: p for p in panels}
    taken: list[FloatArray] = []
    rows: list[dict[str, object]] = []
    counters = dict.fromkeys(MPType, 0)

    def add(mtype: MPType, panel: Panel, flip: bool = False) -> None:
        pos, normal, tangent = _sample_on(panel, rng, taken, spacing)
        if flip:
            normal = -normal
        counters[mtype] += 1
        row: dict[str, object] = {
            "id": f"{_PREFIX[mtype]}{counters[mtype]:03d}", "type": mtype.value,
            "x": pos[0], "y": pos[1], "z": pos[2], "i": normal[0], "j": normal[1], "k": normal[2]}
        row.update(_sizes(mtype, rng, tangent))
        rows.append(row)
        taken.append(pos)

    surface_panels = list(_SURFACE_SHARE)
    weights = np.array(list(_SURFACE_SHARE.values()))
    for name in rng.choice(surface_panels, MP_MIX[MPType.SURFACE] - CAVITY_MPS,
                           p=weights / weights.sum()):
        add(MPType.SURFACE, by_name[str(name)])
    for i in range(CAVITY_MPS):
        add(MPType.SURFACE, _cavity_panel(by_name["skin"], "sill" if i % 2 else "bpillar"),
            flip=True)
    for name in rng.choice(_TRIM_PANELS, MP_MIX[MPType.TRIM]):
        add(MPType.TRIM, by_name[str(name)])
    for mtype in (MPType.HOLE, MPType.THREAD, MPType.CIRCULAR_SLOT, MPType.SQUARE_SLOT):
        for name in rng.choice(_FEATURE_PANELS, MP_MIX[mtype]):
            add(mtype, by_name[str(name)])
    return MPSet(rows)


_PREFIX = {MPType.SURFACE: "S", MPType.TRIM: "T", MPType.HOLE: "H", MPType.THREAD: "M",
           MPType.CIRCULAR_SLOT: "C", MPType.SQUARE_SLOT: "Q"}


def _cavity_panel(skin: Panel, box: str) -> Panel:
    tri = skin.vertices[skin.faces]
    c = tri.mean(axis=1)
    if box == "sill":
        inside = (c[:, 0] > 1500) & (c[:, 0] < 3200) & (c[:, 2] > 230) & (c[:, 2] < 300)
    else:
        inside = (c[:, 0] > 2440) & (c[:, 0] < 2500) & (c[:, 2] > 500) & (c[:, 2] < 1100)
    return Panel(f"{box}_cavity", skin.vertices, skin.faces, inside)


def _sample_on(panel: Panel, rng: np.random.Generator, taken: list[FloatArray],
               spacing: float) -> tuple[FloatArray, FloatArray, FloatArray]:
    faces = panel.faces[panel.interior]
    tri = panel.vertices[faces]
    cross = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
    area = np.linalg.norm(cross, axis=1)
    prob = area / area.sum()
    near = np.array(taken) if taken else np.empty((0, 3))
    for _ in range(200):
        f = rng.choice(len(faces), p=prob)
        r1, r2 = rng.random(2)
        s = np.sqrt(r1)
        pos = (1 - s) * tri[f, 0] + s * (1 - r2) * tri[f, 1] + s * r2 * tri[f, 2]
        if len(near) == 0 or np.min(np.linalg.norm(near - pos, axis=1)) >= spacing:
            normal = cross[f] / area[f]
            edge = tri[f, 1] - tri[f, 0]
            return pos, normal, edge / np.linalg.norm(edge)
    raise RuntimeError(f"no room for another MP on panel {panel.name}")


def _sizes(mtype: MPType, rng: np.random.Generator, tangent: FloatArray) -> dict[str, object]:
    if mtype == MPType.HOLE:
        return {"diameter": float(rng.choice([6.0, 8.0, 10.0, 12.0, 16.0, 20.0, 25.0]))}
    if mtype == MPType.THREAD:
        return {"diameter": float(rng.choice([5.0, 6.8, 8.5]))}  # M6, M8, M10 tap holes
    if mtype.is_slot:
        width = float(rng.choice([8.0, 10.0, 12.0, 16.0]))
        return {"width": width, "length": width + float(rng.choice([6.0, 10.0, 16.0, 24.0])),
                "ax": tangent[0], "ay": tangent[1], "az": tangent[2]}
    return {}


def example(seed: int = 0, step: float = 13.0) -> tuple[Body, MPSet]:
    """The example body and its 543 MPs.

    Parameters
    ----------
    seed : int
        Seed of the MP placement.
    step : float
        Mesh grid step in mm (13 gives about one million nodes at l = 4 mm).

    Returns
    -------
    body : Body
    mps : MPSet
    """
    body, panels = example_body(step)
    return body, example_mps(panels, seed)


def write_example(outdir: str | Path, seed: int = 0, step: float = 13.0) -> tuple[Path, Path]:
    """Save the example body (binary STL, mm) and MPs (CSV) for upload.

    Parameters
    ----------
    outdir : str or Path
    seed : int
    step : float

    Returns
    -------
    mesh_path, csv_path : Path
    """
    out = Path(outdir)
    out.mkdir(parents=True, exist_ok=True)
    body, mps = example(seed, step)
    mesh_path, csv_path = out / "example_body.stl", out / "example_mps.csv"
    trimesh.Trimesh(body.vertices, body.faces, process=False).export(mesh_path)
    write_mps_csv(mps, csv_path)
    return mesh_path, csv_path
