"""Body nodes for the DSV test: the mesh refined until no edge is longer than l."""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

import numpy as np
import trimesh

from planner.arrays import FloatArray, IntArray
from planner.geometry.body import Body
from planner.parallel import map_in_workers

FACE_CHUNK = 20000
"""Faces refined together (their intermediate arrays are what the refinement's memory
peaks at)."""


def refine_nodes(body: Body, spacing: float, max_iter: int = 16, workers: int = 1,
                 chunk: int = FACE_CHUNK) -> FloatArray:
    """Nodes of the body at spacing at most ``spacing``.

    Every edge longer than ``spacing`` is bisected (trimesh's
    ``subdivide_to_size``) until none is; the nodes are the unique vertices of
    the refined mesh that belong to a triangle.

    Parameters
    ----------
    body : Body
    spacing : float
        Largest edge length l in mm.
    max_iter : int
        Bisection rounds at most; each halves the longest edges.
    workers : int
        Processes refining chunks of ``chunk`` faces side by side.
    chunk : int

    Returns
    -------
    (n, 3) float
        Node positions in mm.

    Raises
    ------
    ValueError
        If ``max_iter`` rounds cannot bring every edge under ``spacing``.

    Examples
    --------
    >>> from planner.geometry.body import body_from_arrays
    >>> plate = body_from_arrays([[0, 0, 0], [8, 0, 0], [0, 8, 0]], [[0, 1, 2]])
    >>> len(refine_nodes(plate, 4.0))
    9
    """
    if spacing <= 0:
        raise ValueError("spacing must be positive")
    edges = body.vertices[body.faces[:, [1, 2, 0]]] - body.vertices[body.faces]
    longest = float(np.linalg.norm(edges, axis=2).max())
    rounds = int(np.ceil(np.log2(max(longest / spacing, 1.0)))) + 1
    if rounds > max_iter:
        raise ValueError(f"an edge of {longest:.1f} mm needs more than {max_iter} bisections "
                         f"to reach {spacing} mm")
    # a chunk of faces at a time: one call on a car body's 250,000 triangles held 3.7 GB
    # of intermediate arrays for 4.6 M nodes of 111 MB. Each edge's midpoints depend only on
    # its two end points (their mean, the same bits from either face), so the chunks' nodes
    # together are the whole mesh's: the repeats along the chunks' borders are merged.
    chunks = [c for c in np.array_split(np.arange(len(body.faces)),
                                        max(1, int(np.ceil(len(body.faces) / chunk))))
              if len(c)]
    state = {"vertices": body.vertices, "faces": body.faces, "spacing": spacing,
             "rounds": rounds}
    parts = list(map_in_workers(_refine_chunk, chunks, state, workers))
    nodes: FloatArray = np.ascontiguousarray(np.unique(np.vstack(parts), axis=0),
                                             dtype=np.float64)
    return nodes


def _refine_chunk(state: Mapping[str, Any], chunk: IntArray) -> FloatArray:
    """The nodes of one chunk of faces, refined (their vertices and the midpoints)."""
    vertices, faces = trimesh.remesh.subdivide_to_size(  # type: ignore[no-untyped-call]
        np.asarray(state["vertices"]), np.asarray(state["faces"])[chunk],
        max_edge=state["spacing"], max_iter=state["rounds"])
    found: FloatArray = vertices[np.unique(faces)]
    return found
