"""The scene a plan is made in: the body, the fixture that holds it, and the table under it.

Every check of the planner and the verifier treats the fixture like the body (its triangles
are added to the body's for the node test and the capsule and assembly tests), except that
what the body's own mesh forgives at an MP (the tip meeting the material on a touch, the
stem inside a hole or slot) the fixture never does: the parts exempt from the body there
are checked against the fixture and the table on their own, with their full clearances.

The table (or the cell's floor plate) is a solid below ``z``: a half-space when it has no
extent, a slab of :data:`TABLE_DEPTH` otherwise. It is not refined into nodes (a floor plate
at 4 mm would be millions): the capsule and assembly tests hold it as a solid, and the node
test alone keeps the tip :attr:`PlanConfig.clearance` above its top.
"""

from __future__ import annotations

import hashlib
from dataclasses import dataclass
from functools import cached_property
from pathlib import Path
from typing import Any

import numpy as np
import numpy.typing as npt
import trimesh

from planner.arrays import FloatArray, IntArray
from planner.errors import InputError
from planner.geometry.body import MAX_COORDINATE, Body, load_body
from planner.geometry.units import TESSELLATION, Units, Up

TABLE_DEPTH = 100.0
"""mm: how deep below its top a table with an extent is a solid (a part never gets there
without crossing the top)."""

FIXTURE_REACH = 1000.0
"""mm: the farthest a fixture part's box may lie from the body's box; farther is a unit
or transform mistake, not a fixture."""

MAX_OVERLAP = 2.0
"""mm: the deepest the body may reach into a closed fixture part (a locator's face on the
sheet, within the tessellation of both); deeper is a misplaced part."""

OVERLAP_SPACING = 2.0
"""mm: the body's surface is sampled at this spacing where it meets a fixture part's box,
to find how deep it reaches into the part."""


@dataclass(frozen=True)
class FixturePart:
    """One solid of the fixture: a locator pillar, a clamp, a pin, a base plate.

    Attributes
    ----------
    name : str
        What reasons and reports call it ("clamp-2").
    mesh : Body
        Its triangles in the machine frame, mm.
    digest : str
        SHA-256 of the file it was read from ("" when made from arrays).
    source : str
        The file's name, for reports.
    """

    name: str
    mesh: Body
    digest: str = ""
    source: str = ""

    @property
    def closed(self) -> bool:
        """True when the mesh is watertight (then the body's overlap with it is checked)."""
        return bool(self.mesh.to_trimesh().is_watertight)


@dataclass(frozen=True)
class Table:
    """The top of the CMM's table or the cell's floor plate.

    Attributes
    ----------
    z : float
        Height of the top in the machine frame, mm.
    x, y : (float, float), optional
        Its extent; ``None`` on both: it reaches everywhere (a floor plate).
    """

    z: float
    x: tuple[float, float] | None = None
    y: tuple[float, float] | None = None

    def __post_init__(self) -> None:
        if not (np.isfinite(self.z) and abs(self.z) <= MAX_COORDINATE):
            raise InputError("table.z", f"must be a finite height within "
                                        f"{MAX_COORDINATE:g} mm")
        for name in ("x", "y"):
            extent = getattr(self, name)
            if extent is not None and not (np.isfinite(extent).all() and extent[0] < extent[1]
                                           and np.abs(extent).max() <= MAX_COORDINATE):
                raise InputError(f"table.{name}", f"the extent {extent} is not min < max "
                                                  f"within {MAX_COORDINATE:g} mm")
        if (self.x is None) != (self.y is None):
            raise InputError("table", "give the extent in both x and y, or in neither")

    @property
    def bounded(self) -> bool:
        """True when the table has an extent (a slab), False for a floor plate."""
        return self.x is not None

    def box(self) -> tuple[FloatArray, FloatArray]:
        """Centre (3,) and full size (3,) of the slab (only when :attr:`bounded`)."""
        assert self.x is not None and self.y is not None
        lo = np.array([self.x[0], self.y[0], self.z - TABLE_DEPTH])
        hi = np.array([self.x[1], self.y[1], self.z])
        return (lo + hi) / 2, hi - lo

    def to_dict(self) -> dict[str, Any]:
        """Plain data for JSON."""
        return {"z": self.z, "x": None if self.x is None else list(self.x),
                "y": None if self.y is None else list(self.y)}


@dataclass(frozen=True)
class Scene:
    """The body with its fixture parts and table, all in the machine frame.

    Attributes
    ----------
    body : Body
    fixture : tuple of FixturePart
    table : Table, optional
    """

    body: Body
    fixture: tuple[FixturePart, ...] = ()
    table: Table | None = None

    @property
    def has_fixture(self) -> bool:
        """True when anything but the body is in the scene."""
        return bool(self.fixture) or self.table is not None

    @cached_property
    def fixture_mesh(self) -> Body | None:
        """Every fixture part's triangles in one mesh (None without parts); the part of
        each face is :attr:`face_part`."""
        if not self.fixture:
            return None
        return _concatenate([p.mesh for p in self.fixture])

    @cached_property
    def face_part(self) -> IntArray:
        """(m,) int: the index in :attr:`fixture` of each face of :attr:`fixture_mesh`."""
        return np.repeat(np.arange(len(self.fixture)),
                         [len(p.mesh.faces) for p in self.fixture]).astype(np.int64)

    @cached_property
    def combined(self) -> Body:
        """The body's and the fixture's triangles in one mesh (the body's first, in their
        order): what the planner's collision tests see."""
        if not self.fixture:
            return self.body
        merged = _concatenate([self.body, *(p.mesh for p in self.fixture)])
        return Body(merged.vertices, merged.faces, self.body.dropped_faces, self.body.frame)

    def part_name(self, index: int) -> str:
        """The name of fixture part ``index``."""
        return self.fixture[index].name

    def summary(self) -> dict[str, Any]:
        """What plan.json, the report and the DMIS header say of the scene."""
        return {"fixture": [{"name": p.name, "digest": p.digest, "source": p.source,
                             "triangles": len(p.mesh.faces), "closed": p.closed,
                             "bounds": np.round(p.mesh.bounds, 3).tolist()}
                            for p in self.fixture],
                "table": None if self.table is None else self.table.to_dict()}

    def __reduce__(self) -> tuple[type[Scene], tuple[Body, tuple[FixturePart, ...],
                                                     Table | None]]:
        """Pickled without its cached meshes (rebuilt where they are needed)."""
        return Scene, (self.body, self.fixture, self.table)


def as_scene(body: Body | Scene) -> Scene:
    """The scene of a bare body (no fixture, no table), or the scene itself."""
    return body if isinstance(body, Scene) else Scene(body)


def file_digest(data: bytes) -> str:
    """SHA-256 hex digest of a file's bytes (as the service stores them)."""
    return hashlib.sha256(data).hexdigest()


def load_fixture_part(source: str | Path | bytes, name: str | None = None,
                      units: Units = "mm", transform: npt.ArrayLike | None = None,
                      file_type: str | None = None, up: Up = "z",
                      tessellation: float = TESSELLATION) -> FixturePart:
    """Read one fixture part from a mesh or STEP file (as :func:`load_body` reads a body).

    Parameters
    ----------
    source : path or bytes
    name : str, optional
        Default: the file's name without its suffixes (required for bytes).
    units, transform, file_type, up, tessellation
        As for :func:`planner.geometry.body.load_body`, per file.

    Returns
    -------
    FixturePart

    Raises
    ------
    InputError
        Naming the part (``fixture clamp-2``) when the file cannot be read or holds no
        triangles.
    """
    if name is None:
        if isinstance(source, bytes):
            raise InputError("fixture", "a fixture part given as bytes needs a name")
        name = Path(source).name.split(".")[0]
    if not name.strip():
        raise InputError("fixture", "a fixture part needs a name")
    mesh = load_body(source, units=units, transform=transform, file_type=file_type, up=up,
                     tessellation=tessellation, field=f"fixture {name}")
    if isinstance(source, bytes):
        return FixturePart(name, mesh, file_digest(source))
    path = Path(source)
    return FixturePart(name, mesh, file_digest(path.read_bytes()), path.name)


def _concatenate(meshes: list[Body]) -> Body:
    offsets = np.cumsum([0, *(len(m.vertices) for m in meshes[:-1])])
    vertices = np.concatenate([m.vertices for m in meshes])
    faces = np.concatenate([m.faces + o for m, o in zip(meshes, offsets, strict=True)])
    return Body(vertices, faces)


def check_scene(scene: Scene) -> None:
    """Refuse a scene no real cell could hold.

    Parameters
    ----------
    scene : Scene

    Raises
    ------
    InputError
        When two fixture parts share a name, a part lies more than :data:`FIXTURE_REACH`
        from the body's box, the body reaches deeper than :data:`MAX_OVERLAP` into a closed
        part, or the body reaches below the table's top.
    """
    names = [p.name for p in scene.fixture]
    for name in names:
        if not name.strip():
            raise InputError("fixture", "a fixture part needs a name")
        if names.count(name) > 1:
            raise InputError(f"fixture {name}", "two fixture parts have this name")
    for part in scene.fixture:
        check_fixture_part(scene.body, part)
    if scene.table is not None:
        low = float(scene.body.bounds[0, 2])
        if low < scene.table.z:
            raise InputError("table.z", f"the body reaches {scene.table.z - low:.1f} mm below "
                                        f"the table's top at z = {scene.table.z:g} mm")


def check_fixture_part(body: Body, part: FixturePart) -> None:
    """Refuse a fixture part far from the body or reaching deep into it.

    Parameters
    ----------
    body : Body
    part : FixturePart

    Raises
    ------
    InputError
        Naming the part (``fixture clamp-2``) and the reason.
    """
    label = f"fixture {part.name}"
    lo, hi = body.bounds
    plo, phi = part.mesh.bounds
    gap = np.maximum(0.0, np.maximum(plo - hi, lo - phi))
    distance = float(np.linalg.norm(gap))
    if distance > FIXTURE_REACH:
        raise InputError(label, f"it lies {distance:.0f} mm from the body's box (more than "
                                f"{FIXTURE_REACH:g} mm): check its units, up axis and "
                                "transform")
    depth = overlap_depth(body, part)
    if depth > MAX_OVERLAP:
        raise InputError(label, f"the body reaches {depth:.1f} mm into it (more than "
                                f"{MAX_OVERLAP:g} mm): the part and the body intersect")


def overlap_depth(body: Body, part: FixturePart) -> float:
    """How deep the body's surface reaches into a closed fixture part, mm (0 when it stays
    outside or the part is not closed: an open mesh has no inside).

    The body's triangles that meet the part's box are refined to
    :data:`OVERLAP_SPACING`; the samples inside the part give the depth, their largest
    distance from its surface.

    Parameters
    ----------
    body : Body
    part : FixturePart

    Returns
    -------
    float
    """
    mesh = part.mesh.to_trimesh()
    if not mesh.is_watertight:
        return 0.0
    lo, hi = part.mesh.bounds
    tri = body.vertices[body.faces]
    near = ((tri.min(axis=1) <= hi) & (tri.max(axis=1) >= lo)).all(axis=1)
    if not near.any():
        return 0.0
    # trimesh's bisection, as for the DSV nodes: samples no farther apart than the spacing
    v, _ = trimesh.remesh.subdivide_to_size(  # type: ignore[no-untyped-call]
        body.vertices, body.faces[near], max_edge=OVERLAP_SPACING, max_iter=24)
    samples = v[((v >= lo) & (v <= hi)).all(axis=1)]
    if len(samples) == 0:
        return 0.0
    inside = samples[mesh.contains(samples)]
    if len(inside) == 0:
        return 0.0
    _, distance, _ = trimesh.proximity.closest_point(  # type: ignore[no-untyped-call]
        mesh, inside)
    return float(np.max(distance))
