"""How a mesh file is read: its units, its up axis, its formats (no mesh library needed).

The command line's parser offers these as choices; they live apart from
:mod:`planner.geometry.body` so that building the parser does not load trimesh.
"""

from __future__ import annotations

from typing import Literal

Units = Literal["mm", "m", "inch"]
Up = Literal["y", "z"]

UP_AXES: tuple[Up, ...] = ("z", "y")
"""Up axes a mesh file may use: ``z`` is the machine's frame; ``y`` (glTF's) is turned
into it by +90 deg about X (file +Y becomes machine +Z, file +Z becomes machine -Y)."""

UNIT_SCALE: dict[str, float] = {"mm": 1.0, "m": 1000.0, "inch": 25.4}
"""Factor that turns a length in each unit into millimetres."""

MESH_FORMATS = ("stl", "obj", "ply", "gltf", "glb", "step", "stp")
"""File types :func:`load_body` reads, each also as ``.gz`` (STEP needs the ``cad`` extra)."""

CAD_FORMATS = ("step", "stp")
"""CAD formats: tessellated on reading by OpenCASCADE (the ``cascadio`` package)."""

TESSELLATION = 0.05
"""mm: the default largest distance of a STEP file's triangles from its exact surfaces."""
