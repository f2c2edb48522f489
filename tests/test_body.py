"""Loading and validating body meshes."""

from __future__ import annotations

import gzip
import io

import numpy as np
import pytest
import trimesh
from numpy.testing import assert_allclose

from planner.body import body_from_arrays, load_body
from planner.errors import InputError


def _box_bytes(kind: str) -> bytes:
    buf = io.BytesIO()
    trimesh.creation.box(extents=(1.0, 2.0, 3.0)).export(buf, file_type=kind)
    return buf.getvalue()


@pytest.mark.parametrize("kind", ["stl", "obj", "ply", "glb"])
def test_each_format_loads_the_same_box(kind: str) -> None:
    """STL, OBJ, PLY and GLB files of one box give the same bounds and area."""
    body = load_body(_box_bytes(kind), file_type=kind)
    assert_allclose(body.bounds, [[-0.5, -1, -1.5], [0.5, 1, 1.5]], atol=1e-6)
    assert body.area == pytest.approx(2 * (2 + 3 + 6))


def test_gzipped_file_loads_by_path(tmp_path) -> None:
    """A .stl.gz file is decompressed and read by its inner suffix."""
    path = tmp_path / "box.stl.gz"
    path.write_bytes(gzip.compress(_box_bytes("stl")))
    assert len(load_body(path).faces) == 12


def test_gltf_scene_with_several_meshes_is_concatenated() -> None:
    """A glTF scene holding two meshes becomes one body with both."""
    scene = trimesh.Scene([trimesh.creation.box(), trimesh.creation.icosphere()])
    data = scene.export(file_type="glb")
    body = load_body(data, file_type="glb")
    assert len(body.faces) == 12 + len(trimesh.creation.icosphere().faces)


def test_units_scale_to_millimetres() -> None:
    """Coordinates in metres and inches are held in millimetres."""
    tri = ([[0, 0, 0], [1, 0, 0], [0, 1, 0]], [[0, 1, 2]])
    assert_allclose(body_from_arrays(*tri, units="m").vertices[1], [1000, 0, 0])
    assert_allclose(body_from_arrays(*tri, units="inch").vertices[1], [25.4, 0, 0])


def test_rigid_transform_applies_after_scaling() -> None:
    """The transform's translation is in the file's unit and applies after scaling."""
    t = np.eye(4)
    t[:3, :3] = [[0, -1, 0], [1, 0, 0], [0, 0, 1]]
    t[:3, 3] = [1, 0, 0]
    body = body_from_arrays([[0, 0, 0], [1, 0, 0], [0, 1, 0]], [[0, 1, 2]], units="m",
                            transform=t)
    assert_allclose(body.vertices, [[1000, 0, 0], [1000, 1000, 0], [0, 0, 0]], atol=1e-9)


@pytest.mark.parametrize("transform, reason", [
    (np.diag([2.0, 1, 1, 1]), "rotation"),
    (np.diag([-1.0, 1, 1, 1]), "rotation"),
    (np.full((3, 3), 0.0), "4x4"),
])
def test_non_rigid_transforms_are_refused(transform, reason: str) -> None:
    """Scaling, mirroring or malformed transforms are refused, naming the field."""
    with pytest.raises(InputError, match=reason) as err:
        body_from_arrays([[0, 0, 0], [1, 0, 0], [0, 1, 0]], [[0, 1, 2]], transform=transform)
    assert err.value.field == "transform"


def test_empty_nan_and_degenerate_meshes_are_refused() -> None:
    """Empty, non-finite and all-degenerate meshes are refused with a reason."""
    with pytest.raises(InputError, match="non-empty"):
        body_from_arrays(np.empty((0, 3)), np.empty((0, 3), dtype=int))
    with pytest.raises(InputError, match="NaN"):
        body_from_arrays([[0, 0, 0], [1, 0, np.nan], [0, 1, 0]], [[0, 1, 2]])
    with pytest.raises(InputError, match="degenerate"):
        body_from_arrays([[0, 0, 0], [1, 0, 0], [2, 0, 0]], [[0, 1, 2]])
    with pytest.raises(InputError, match="out of range"):
        body_from_arrays([[0, 0, 0], [1, 0, 0], [2, 0, 0]], [[0, 1, 3]])


def test_degenerate_faces_are_dropped_and_counted() -> None:
    """A zero-area triangle among good ones is dropped and counted."""
    body = body_from_arrays([[0, 0, 0], [1, 0, 0], [0, 1, 0], [2, 0, 0]],
                            [[0, 1, 2], [0, 1, 3]])
    assert len(body.faces) == 1
    assert body.dropped_faces == 1


def test_unreadable_files_name_the_problem(tmp_path) -> None:
    """Random bytes, a bad gzip and an unknown suffix give clear errors."""
    with pytest.raises(InputError, match="cannot read|no triangle"):
        load_body(b"\x00\x01garbage" * 10, file_type="stl")
    with pytest.raises(InputError, match="gzip"):
        load_body(b"not gzip", file_type="stl.gz")
    with pytest.raises(InputError, match="unsupported"):
        load_body(b"x", file_type="step")
    with pytest.raises(InputError, match="no such file"):
        load_body(tmp_path / "missing.stl")
