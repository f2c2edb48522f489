"""The body to inspect: a triangle mesh held in millimetres."""

from __future__ import annotations

import gzip
import io
import json
from dataclasses import dataclass, field, replace
from pathlib import Path
from urllib.parse import unquote

import numpy as np
import numpy.typing as npt
import trimesh

from planner.arrays import FloatArray, IntArray
from planner.errors import InputError
from planner.geometry.units import (
    CAD_FORMATS,
    MESH_FORMATS,
    TESSELLATION,
    UNIT_SCALE,
    UP_AXES,
    Units,
    Up,
)
from planner.tolerances import tol

Y_UP_TO_Z_UP = np.array([[1.0, 0.0, 0.0], [0.0, 0.0, -1.0], [0.0, 1.0, 0.0]])

MAX_COORDINATE = 1e6
"""Largest coordinate accepted, mm (a kilometre: anything beyond is a unit mistake)."""


@dataclass(frozen=True)
class Body:
    """A triangle mesh in millimetres.

    Attributes
    ----------
    vertices : (n, 3) float
        Vertex positions in mm.
    faces : (m, 3) int
        Vertex indices of each triangle.
    dropped_faces : int
        Degenerate (zero-area) triangles removed on input.
    frame : str
        The frame the body is held in and how the input was brought into it (units, up
        axis, transform), for reports.
    """

    vertices: FloatArray
    faces: IntArray
    dropped_faces: int = field(default=0)
    frame: str = field(default="mm, Z up, as given")

    @property
    def bounds(self) -> FloatArray:
        """(2, 3) float: lower and upper corner of the axis-aligned box."""
        used = self.vertices[np.unique(self.faces)]
        return np.array([used.min(axis=0), used.max(axis=0)])

    @property
    def area(self) -> float:
        """Total surface area in mm^2."""
        return float(triangle_areas(self.vertices, self.faces).sum())

    def to_trimesh(self) -> trimesh.Trimesh:
        """Return the body as a :class:`trimesh.Trimesh` (no processing)."""
        return trimesh.Trimesh(self.vertices, self.faces, process=False)


def triangle_areas(vertices: FloatArray, faces: IntArray) -> FloatArray:
    """Area of each triangle.

    Parameters
    ----------
    vertices : (n, 3) float
    faces : (m, 3) int

    Returns
    -------
    (m,) float
    """
    tri = vertices[faces]
    cross = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
    areas: FloatArray = 0.5 * np.linalg.norm(cross, axis=1)
    return areas


def body_from_arrays(
    vertices: npt.ArrayLike,
    faces: npt.ArrayLike,
    units: Units = "mm",
    transform: npt.ArrayLike | None = None,
) -> Body:
    """Validate a mesh given as arrays and hold it in millimetres.

    Parameters
    ----------
    vertices : (n, 3) float
        Vertex positions in ``units``.
    faces : (m, 3) int
        Triangles as vertex indices.
    units : {"mm", "m", "inch"}
        Unit of ``vertices`` and of the translation of ``transform``.
    transform : (4, 4) float, optional
        Rigid transform applied after scaling (its translation in ``units``).

    Returns
    -------
    Body

    Raises
    ------
    InputError
        On an empty, non-finite or fully degenerate mesh, a face index out of
        range, an unknown unit or a transform that is not rigid.

    Examples
    --------
    >>> b = body_from_arrays([[0, 0, 0], [1, 0, 0], [0, 1, 0]], [[0, 1, 2]], units="m")
    >>> float(b.area)
    500000.0
    """
    if units not in UNIT_SCALE:
        raise InputError("units", f"unknown unit {units!r}; use one of {sorted(UNIT_SCALE)}")
    v = np.asarray(vertices, dtype=np.float64)
    f = np.asarray(faces)
    if v.ndim != 2 or v.shape[1] != 3 or len(v) == 0:
        raise InputError("body.vertices", f"expected a non-empty (n, 3) array, got shape {v.shape}")
    if f.ndim != 2 or f.shape[1] != 3 or len(f) == 0:
        raise InputError("body.faces", f"expected a non-empty (m, 3) array, got shape {f.shape}")
    if not np.issubdtype(f.dtype, np.integer):
        raise InputError("body.faces", "face indices must be integers")
    f = f.astype(np.int64)
    if f.min() < 0 or f.max() >= len(v):
        raise InputError("body.faces", f"face index out of range 0..{len(v) - 1}")
    if not np.isfinite(v[np.unique(f)]).all():
        raise InputError("body.vertices", "the mesh has NaN or infinite coordinates")
    v = v * UNIT_SCALE[units]
    if np.abs(v[np.unique(f)]).max() > MAX_COORDINATE:
        raise InputError("body.vertices", f"coordinates beyond {MAX_COORDINATE:g} mm: check "
                                          "the units")
    if transform is not None:
        v = _apply_rigid(v, transform, UNIT_SCALE[units])
    areas = triangle_areas(v, f)
    keep = areas > tol.degenerate_area
    if not keep.any():
        raise InputError("body.faces", "every triangle is degenerate (zero area)")
    return Body(vertices=v, faces=f[keep], dropped_faces=int((~keep).sum()),
                frame=describe_frame(units, "z", transform))


def describe_frame(units: str, up: str, transform: npt.ArrayLike | None) -> str:
    """How a body came into the machine frame (mm, Z up), as one phrase for reports.

    Parameters
    ----------
    units : str
        The input's unit.
    up : str
        The input's up axis.
    transform : (4, 4) float, optional
        The rigid transform applied (its translation in ``units``).

    Returns
    -------
    str

    Examples
    --------
    >>> describe_frame("mm", "z", None)
    'mm, Z up, as given'
    >>> describe_frame("m", "y", None)
    'mm, Z up (as given: units m, up y, no transform)'
    """
    if units == "mm" and up == "z" and transform is None:
        return "mm, Z up, as given"
    if transform is None:
        moved = "no transform"
    else:
        rows = np.asarray(transform, dtype=np.float64)[:3].tolist()
        moved = "transform " + json.dumps([[float(f"{x:.6g}") for x in r] for r in rows])
    return f"mm, Z up (as given: units {units}, up {up}, {moved})"


def _apply_rigid(v: FloatArray, transform: npt.ArrayLike, scale: float) -> FloatArray:
    t = np.asarray(transform, dtype=np.float64)
    if t.shape != (4, 4) or not np.isfinite(t).all():
        raise InputError("transform", "expected a finite 4x4 matrix")
    rot = t[:3, :3]
    if not np.allclose(rot @ rot.T, np.eye(3), atol=tol.unit_norm) or np.linalg.det(rot) < 0:
        raise InputError("transform", "the rotation part is not a proper rotation (rigid only)")
    if not np.allclose(t[3], [0, 0, 0, 1]):
        raise InputError("transform", "the last row must be 0 0 0 1")
    result: FloatArray = v @ rot.T + t[:3, 3] * scale
    return result


def load_body(
    source: str | Path | bytes,
    units: Units = "mm",
    transform: npt.ArrayLike | None = None,
    file_type: str | None = None,
    up: Up = "z",
    tessellation: float = TESSELLATION,
    field: str = "body",
) -> Body:
    """Read a mesh file (STL, OBJ, PLY, glTF/GLB, STEP, each optionally gzipped).

    Parameters
    ----------
    source : path or bytes
        The file, or its content (then ``file_type`` is required). A glTF file read by
        path may keep its buffers in files beside it; given as bytes it must embed them.
    units : {"mm", "m", "inch"}
        Unit the file's coordinates are in.
    transform : (4, 4) float, optional
        Rigid transform applied after scaling.
    file_type : str, optional
        Format such as ``"stl"`` or ``"obj.gz"``; taken from the file name when omitted.
    up : {"z", "y"}
        The file's up axis; ``"y"`` turns it into the machine's Z-up frame before
        ``transform``.
    tessellation : float
        STEP only: the largest distance of a triangle from the exact surface, mm. A STEP
        file declares its own length unit: ``units`` must then stay ``"mm"``.
    field : str
        What errors name the file as (``"fixture clamp-2"``).

    Returns
    -------
    Body
        With :attr:`Body.frame` saying how the file was brought into the machine frame.

    Raises
    ------
    InputError
        When the format is unknown, the file cannot be parsed or holds no triangles, or
        a glTF file's external buffers cannot be read (always so when given as bytes).
    """
    data, kind, folder = _read_source(source, file_type, field)
    if up not in UP_AXES:
        raise InputError("up", f"unknown up axis {up!r}; use one of {UP_AXES}")
    if kind in CAD_FORMATS:
        if units != "mm":
            raise InputError("units", "a STEP file declares its own length unit: leave units "
                                      "at mm")
        mesh = _parse_step(data, tessellation, field)
    else:
        _check_external_buffers(data, kind, folder, field)
        mesh = _parse_mesh(data, kind, folder, field)
    vertices = np.asarray(mesh.vertices, dtype=np.float64)
    if up == "y":
        vertices = vertices @ Y_UP_TO_Z_UP.T
    vertices, faces = _merged(vertices, np.asarray(mesh.faces, dtype=np.int64))
    try:
        body = body_from_arrays(vertices, faces, units=units, transform=transform)
    except InputError as exc:
        if field == "body" or exc.field in ("units", "transform"):
            raise
        raise InputError(field, exc.reason) from exc
    return replace(body, frame=describe_frame(units, up, transform))


def _read_source(source: str | Path | bytes, file_type: str | None, field: str
                 ) -> tuple[bytes, str, Path | None]:
    """The file's bytes (gunzipped), its format, and the folder it lies in (None for
    bytes).

    Raises
    ------
    InputError
        When bytes come without ``file_type``, the file is missing, the gzip is broken or
        the format unknown.
    """
    folder: Path | None = None
    if isinstance(source, bytes):
        if file_type is None:
            raise InputError("file_type", "required when the mesh is given as bytes")
        data = source
    else:
        path = Path(source)
        if not path.is_file():
            raise InputError(field, f"no such file: {path}")
        data = path.read_bytes()
        folder = path.parent
        file_type = file_type or "".join(path.suffixes[-2:]).lstrip(".")
    kind = file_type.lower().lstrip(".")
    if kind.endswith(".gz") or kind == "gz":
        try:
            data = gzip.decompress(data)
        except (OSError, EOFError) as exc:
            raise InputError(field, f"not a valid gzip file: {exc}") from exc
        kind = kind.removesuffix(".gz").removesuffix("gz").rsplit(".", 1)[-1]
    kind = kind.rsplit(".", 1)[-1]
    if kind not in MESH_FORMATS:
        raise InputError("file_type", f"unsupported mesh format {kind!r}; use {MESH_FORMATS}")
    return data, kind, folder


def _merged(vertices: FloatArray, faces: IntArray) -> tuple[FloatArray, IntArray]:
    """Coincident vertices made one, kept in the order they first appear.

    STL (and some exporters' OBJ and glTF) repeat a vertex for every triangle that uses
    it; refined as they are, every shared edge would give its nodes twice (the example's
    STL: 1.55 M nodes for 1.0 M positions).
    """
    _, first, inverse = np.unique(vertices, axis=0, return_index=True, return_inverse=True)
    order = np.argsort(first)
    rank = np.empty_like(order)
    rank[order] = np.arange(len(order))
    return vertices[first[order]], rank[inverse.reshape(-1)][faces]


def _check_external_buffers(data: bytes, kind: str, folder: Path | None,
                            field: str = "body") -> None:
    """Refuse a glTF whose buffers live in other files that cannot be read: any such
    file when there is no folder (bytes), the missing ones when read from ``folder``.
    Images are not checked: textures are not needed and are skipped on parsing."""
    if kind not in ("gltf", "glb"):
        return
    try:
        if kind == "glb":  # 12-byte header, then the JSON chunk's length, type and text
            data = data[20:20 + int.from_bytes(data[12:16], "little")]
        buffers = json.loads(data).get("buffers", [])
        uris = [b.get("uri") for b in buffers]
    except (ValueError, AttributeError, TypeError):
        return  # not readable JSON: the parser names the problem
    external = [u for u in uris if isinstance(u, str) and not u.startswith("data:")]
    if folder is not None:
        external = [u for u in external if not (folder / unquote(u)).is_file()]
    if not external:
        return
    names = ", ".join(repr(u) for u in external)
    what = "glTF" if kind == "gltf" else "GLB"
    if folder is None:
        raise InputError(field, f"the {what} file references external buffers ({names}) that "
                                 "were not uploaded; upload a .glb or a .gltf with embedded "
                                 "buffers")
    raise InputError(field, f"the {what} file references buffers not found in {folder}: {names}")


def _parse_step(data: bytes, tessellation: float, field: str) -> trimesh.Trimesh:
    """A STEP file's solids as one mesh in mm, tessellated by OpenCASCADE through trimesh's
    loader (cascadio converts to GLB, which trimesh reads in metres)."""
    if not np.isfinite(tessellation) or tessellation <= 0:
        raise InputError("tessellation", "must be a positive distance in mm")
    try:
        import cascadio  # noqa: F401  (trimesh's STEP loader needs it)
    except ImportError as exc:
        raise InputError(field, "reading STEP needs the cad extra: pip install "
                                "'probepath[cad]' (it adds cascadio, OpenCASCADE's STEP "
                                "reader)") from exc
    try:
        loaded = trimesh.load(io.BytesIO(data), file_type="step", process=False,
                              tol_linear=tessellation)
    except FileNotFoundError as exc:  # cascadio writes no GLB for a file it cannot parse
        raise InputError(field, "cannot read the STEP file: OpenCASCADE found no valid STEP "
                                "data in it") from exc
    except Exception as exc:  # OpenCASCADE's and trimesh's many error types on bad files
        raise InputError(field, f"cannot read the STEP file: {exc}") from exc
    if isinstance(loaded, trimesh.Scene):
        if loaded.units not in (None, "meters", "m"):
            raise InputError(field, f"the STEP reader gave unit {loaded.units!r}")
        meshes = [g for g in loaded.dump() if isinstance(g, trimesh.Trimesh)]
        if not meshes:
            raise InputError(field, "the STEP file holds no solid or surface")
        loaded = trimesh.util.concatenate(meshes)
    if not isinstance(loaded, trimesh.Trimesh) or len(loaded.faces) == 0:
        raise InputError(field, "the STEP file holds no solid or surface")
    return trimesh.Trimesh(np.asarray(loaded.vertices) * 1000.0, loaded.faces, process=False)


def _parse_mesh(data: bytes, kind: str, folder: Path | None = None,
                field: str = "body") -> trimesh.Trimesh:
    resolver = None if folder is None else trimesh.resolvers.FilePathResolver(str(folder))
    try:  # geometry only: materials and textures are skipped (a missing image is no error)
        loaded = trimesh.load(io.BytesIO(data), file_type=kind, resolver=resolver,
                              process=False, skip_materials=True)
    except Exception as exc:  # trimesh raises many unrelated types on bad files
        raise InputError(field, f"cannot read the {kind} file: {exc}") from exc
    if isinstance(loaded, trimesh.Scene):
        meshes = [g for g in loaded.dump() if isinstance(g, trimesh.Trimesh)]
        if not meshes:
            raise InputError(field, f"the {kind} file holds no triangle mesh")
        loaded = trimesh.util.concatenate(meshes)
    if not isinstance(loaded, trimesh.Trimesh) or len(loaded.faces) == 0:
        raise InputError(field, f"the {kind} file holds no triangles")
    return loaded
