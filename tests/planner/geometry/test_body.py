"""Loading and validating body meshes."""

from __future__ import annotations

import base64
import gzip
import io
import json
import pickle

import numpy as np
import pytest
import trimesh
from numpy.testing import assert_allclose

from planner.errors import InputError
from planner.geometry.body import Body, body_from_arrays, load_body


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


@pytest.mark.parametrize("kind", ["stl", "obj", "ply", "glb"])
def test_each_format_gives_a_box_eight_corners(kind: str) -> None:
    """STL repeats each corner for each of its six triangles; the body holds each once, so
    node refinement does not double the nodes along shared edges."""
    body = load_body(_box_bytes(kind), file_type=kind)
    assert len(body.vertices) == 8 and len(body.faces) == 12
    box = trimesh.creation.box(extents=(1.0, 2.0, 3.0))
    # the same triangles, corner by corner in the same order (so the same orientation)
    def triangles(v, f) -> list[tuple[float, ...]]:
        return sorted(tuple(row) for row in np.round(v[f].reshape(-1, 9), 6) + 0.0)
    assert triangles(body.vertices, body.faces) == triangles(box.vertices, box.faces)
    assert body.to_trimesh().volume == pytest.approx(6.0)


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
        load_body(b"x", file_type="iges")
    with pytest.raises(InputError, match="body: cannot read the STEP file: OpenCASCADE"):
        load_body(b"x", file_type="step")
    with pytest.raises(InputError, match="no such file"):
        load_body(tmp_path / "missing.stl")


TRIANGLE = [[1.0, 0.0, 0.0], [0.0, 2.0, 0.0], [0.0, 0.0, 3.0]]
"""One triangle touching each axis at a different distance."""


def _triangle_gltf(uri: str | None = None, texture: str | None = None) -> tuple[dict, bytes]:
    """A glTF of :data:`TRIANGLE` and its buffer; the buffer is embedded as a data URI
    unless ``uri`` names a file; ``texture`` adds a material with that image file."""
    blob = np.asarray(TRIANGLE, np.float32).tobytes() + np.array([0, 1, 2, 0], np.uint16).tobytes()
    data_uri = "data:application/octet-stream;base64," + base64.b64encode(blob).decode()
    primitive: dict = {"attributes": {"POSITION": 0}, "indices": 1}
    doc: dict = {
        "asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}],
        "nodes": [{"mesh": 0}], "meshes": [{"primitives": [primitive]}],
        "buffers": [{"byteLength": len(blob), "uri": uri or data_uri}],
        "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 36},
                        {"buffer": 0, "byteOffset": 36, "byteLength": 6}],
        "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3",
                       "min": [0, 0, 0], "max": [1, 2, 3]},
                      {"bufferView": 1, "componentType": 5123, "count": 3, "type": "SCALAR"}],
    }
    if texture:
        primitive["material"] = 0
        doc |= {"images": [{"uri": texture}], "textures": [{"source": 0}],
                "materials": [{"pbrMetallicRoughness": {"baseColorTexture": {"index": 0}}}]}
    return doc, blob


def _write_gltf(folder, texture: str | None = None):
    doc, blob = _triangle_gltf(uri="tri.bin", texture=texture)
    (folder / "tri.bin").write_bytes(blob)
    path = folder / "tri.gltf"
    path.write_text(json.dumps(doc))
    return path


def test_gltf_with_an_external_buffer_loads_by_path(tmp_path) -> None:
    """A .gltf whose buffer is a .bin beside it loads by path, even when its texture
    image is missing."""
    body = load_body(_write_gltf(tmp_path, texture="missing/texture.png"))
    assert_allclose(body.vertices, TRIANGLE, atol=1e-6)
    assert body.area == pytest.approx(0.5 * np.linalg.norm(np.cross([-1, 2, 0], [-1, 0, 3])))


def test_gltf_with_an_external_buffer_is_refused_as_bytes(tmp_path) -> None:
    """The same .gltf given as bytes is refused, naming the buffer file and what to upload."""
    data = _write_gltf(tmp_path).read_bytes()
    with pytest.raises(InputError, match="references external buffers \\('tri.bin'\\)") as err:
        load_body(data, file_type="gltf")
    assert err.value.field == "body"
    assert "upload a .glb or a .gltf with embedded buffers" in err.value.reason


def test_gltf_with_embedded_buffers_loads_as_bytes() -> None:
    """A .gltf whose buffer is a data URI loads from bytes, its image reference ignored."""
    doc, _ = _triangle_gltf(texture="elsewhere.png")
    body = load_body(json.dumps(doc).encode(), file_type="gltf")
    assert_allclose(body.vertices, TRIANGLE, atol=1e-6)


def test_gltf_whose_buffer_file_is_missing_names_it(tmp_path) -> None:
    """A .gltf read by path whose .bin is not beside it is refused, naming the file."""
    path = _write_gltf(tmp_path)
    (tmp_path / "tri.bin").unlink()
    with pytest.raises(InputError, match="buffers not found .*'tri.bin'"):
        load_body(path)


def test_y_up_maps_file_y_to_machine_z_and_file_z_to_minus_y(tmp_path) -> None:
    """With up="y" the file's +Y becomes +Z and its +Z becomes -Y (X unchanged)."""
    body = load_body(_write_gltf(tmp_path), units="m", up="y")
    assert_allclose(body.vertices, [[1000, 0, 0], [0, 0, 2000], [0, -3000, 0]], atol=1e-3)
    assert body.frame == "mm, Z up (as given: units m, up y, no transform)"


def test_frame_says_how_the_body_came_into_the_machine_frame(tmp_path) -> None:
    """The frame is "as given" for mm and Z up, and names units, up and transform otherwise;
    it survives pickling."""
    assert load_body(_box_bytes("stl"), file_type="stl").frame == "mm, Z up, as given"
    t = np.eye(4)
    t[:3, 3] = [0.5, 0, 0]
    moved = load_body(_box_bytes("stl"), file_type="stl", units="m", transform=t)
    assert moved.frame == ("mm, Z up (as given: units m, up z, transform "
                           "[[1.0, 0.0, 0.0, 0.5], [0.0, 1.0, 0.0, 0.0], [0.0, 0.0, 1.0, 0.0]])")
    copy = pickle.loads(pickle.dumps(moved))
    assert isinstance(copy, Body) and copy.frame == moved.frame
    assert_allclose(copy.vertices, moved.vertices)
