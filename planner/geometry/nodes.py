"""Body nodes for the DSV test: the mesh refined until no edge is longer than l."""

from __future__ import annotations

import numpy as np
import trimesh

from planner.arrays import FloatArray
from planner.geometry.body import Body


def refine_nodes(body: Body, spacing: float, max_iter: int = 16) -> FloatArray:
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
    vertices, faces = trimesh.remesh.subdivide_to_size(  # type: ignore[no-untyped-call]
        body.vertices, body.faces, max_edge=spacing, max_iter=rounds)
    used = np.unique(faces)
    nodes: FloatArray = np.ascontiguousarray(vertices[used], dtype=np.float64)
    return nodes
