"""The dynamic-searching-volume (DSV) node test of the paper (eqs. 1-2), with a spatial index.

A move between two points is free when every body node is farther than D0 from
the segment between them. :class:`NodeClearance` answers that with a box tree
over the nodes, so a check touches only nodes near the segment;
:class:`NaiveNodeScan` is the paper's procedure without an index (every node
in the segment's box grown by epsilon), kept as the reference the benchmark and
the brute-force tests compare against.
"""

from __future__ import annotations

import numpy as np
import numpy.typing as npt

from planner.arrays import FloatArray
from planner.geometry.nodetree import PointTree
from planner.tolerances import tol


def point_segment_distance(points: FloatArray, a: FloatArray, b: FloatArray) -> FloatArray:
    """Distance from each point to the segment ab (not the infinite line).

    Parameters
    ----------
    points : (n, 3) float
    a, b : (3,) float
        Segment end points.

    Returns
    -------
    (n,) float

    Examples
    --------
    >>> import numpy as np
    >>> point_segment_distance(np.array([[5., 3, 0], [-4, 0, 3]]),
    ...                        np.zeros(3), np.array([10., 0, 0])).tolist()
    [3.0, 5.0]
    """
    d = b - a
    dd = float(d @ d)
    rel = points - a
    if dd <= tol.zero_length**2:
        at_point: FloatArray = np.linalg.norm(rel, axis=1)
        return at_point
    t = np.clip(rel @ d / dd, 0.0, 1.0)
    along: FloatArray = np.linalg.norm(rel - t[:, None] * d, axis=1)
    return along


class NodeClearance:
    """Answers "is every node farther than D0 from this segment?" with a spatial index.

    The nodes sit in a :class:`~planner.geometry.nodetree.PointTree`: a query only opens
    the boxes the segment passes within D0 of, and measures exact
    point-to-segment distances in the few leaves it reaches, so a check never
    scans all nodes.

    Parameters
    ----------
    nodes : (n, 3) float
        Body nodes in mm.
    clearance : float
        D0 in mm.
    """

    def __init__(self, nodes: FloatArray, clearance: float) -> None:
        if clearance <= 0:
            raise ValueError("clearance must be positive")
        self.clearance = float(clearance)
        self.tree = PointTree(nodes)

    @property
    def nodes(self) -> FloatArray:
        """(n, 3) float: the nodes (in the index's order)."""
        return self.tree.points

    def segment_is_free(self, a: FloatArray, b: FloatArray) -> bool:
        """True when no node lies within D0 of the segment ab.

        Parameters
        ----------
        a, b : (3,) float

        Returns
        -------
        bool
        """
        return bool(self.tree.segments_clear(a, b, self.clearance)[0])

    def segments_free(self, a: FloatArray, b: FloatArray) -> npt.NDArray[np.bool_]:
        """For each segment a[k] b[k], True when no node lies within D0 of it.

        Parameters
        ----------
        a, b : (m, 3) float

        Returns
        -------
        (m,) bool
        """
        return self.tree.segments_clear(a, b, self.clearance)

    def path_is_free(self, points: FloatArray) -> bool:
        """True when every leg of the polyline is free.

        Parameters
        ----------
        points : (k, 3) float

        Returns
        -------
        bool
        """
        return bool(self.segments_free(points[:-1], points[1:]).all())


class NaiveNodeScan:
    """The node test without an index, with the interface of :class:`NodeClearance`.

    Every check scans all nodes (the paper's procedure); the benchmark builds the
    matrix with it on a sample of pairs to measure what the index saves.
    """

    def __init__(self, nodes: FloatArray, clearance: float, margin: float) -> None:
        self.nodes = np.ascontiguousarray(nodes, dtype=np.float64)
        self.columns = [np.ascontiguousarray(self.nodes[:, c]) for c in range(3)]
        self.clearance = float(clearance)
        self.margin = float(margin)

    def segment_is_free(self, a: FloatArray, b: FloatArray) -> bool:
        """True when no node in the grown box lies within D0 of the segment."""
        lo = np.minimum(a, b) - self.margin
        hi = np.maximum(a, b) + self.margin
        inside = (self.columns[0] >= lo[0]) & (self.columns[0] <= hi[0])
        for c in (1, 2):
            inside &= self.columns[c] >= lo[c]
            inside &= self.columns[c] <= hi[c]
        candidates = self.nodes[inside]
        if len(candidates) == 0:
            return True
        return bool(point_segment_distance(candidates, a, b).min() > self.clearance)

    def segments_free(self, a: FloatArray, b: FloatArray) -> npt.NDArray[np.bool_]:
        """One full scan per segment."""
        return np.array([self.segment_is_free(p, q) for p, q in zip(a, b, strict=True)],
                        dtype=bool)

    def path_is_free(self, points: FloatArray) -> bool:
        """True when every leg is free."""
        return all(self.segment_is_free(points[i], points[i + 1]) for i in range(len(points) - 1))

