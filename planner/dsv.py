"""The dynamic-searching-volume (DSV) node test of the paper (eqs. 1-2), with a spatial index.

A move between two points is free when every body node is farther than D0 from
the segment between them. :class:`NodeClearance` answers that with a k-d tree,
walking along the segment with nearest-node distances, so a check touches only
nodes near the segment; :func:`naive_segment_is_free` is the paper's procedure
without an index (every node in the segment's box grown by epsilon), kept as
the reference the benchmark compares against.
"""

from __future__ import annotations

import numpy as np
import numpy.typing as npt
from scipy.spatial import cKDTree

from planner.tolerances import tol

FloatArray = npt.NDArray[np.float64]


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
        result: FloatArray = np.linalg.norm(rel, axis=1)
        return result
    t = np.clip(rel @ d / dd, 0.0, 1.0)
    result = np.linalg.norm(rel - t[:, None] * d, axis=1)
    return result


class NodeClearance:
    """Answers "is every node farther than D0 from this segment?" with a k-d tree.

    The walk samples the segment with nearest-node queries, each clearing a
    stretch of the tube of radius D0 around it (see :meth:`segments_free`), so
    a check only ever looks at nodes near the segment. Where the clearance
    gets tight it checks a window of the segment at once, with every node in a
    ball that holds the window's capsule.

    Parameters
    ----------
    nodes : (n, 3) float
        Body nodes in mm.
    clearance : float
        D0 in mm.
    window : float, optional
        Length of the exactly checked window; defaults to 2 * D0.
    """

    def __init__(self, nodes: FloatArray, clearance: float, window: float | None = None) -> None:
        if clearance <= 0:
            raise ValueError("clearance must be positive")
        self.nodes = np.ascontiguousarray(nodes, dtype=np.float64)
        self.clearance = float(clearance)
        self.window = float(window if window is not None else 2.0 * clearance)
        self.window_neighbours = 48
        self.min_step = 0.25 * clearance
        self.tree = cKDTree(self.nodes, balanced_tree=False, compact_nodes=False)

    def segment_is_free(self, a: FloatArray, b: FloatArray) -> bool:
        """True when no node lies within D0 of the segment ab.

        Parameters
        ----------
        a, b : (3,) float

        Returns
        -------
        bool
        """
        return bool(self.segments_free(a[None, :], b[None, :])[0])

    def segments_free(self, a: FloatArray, b: FloatArray) -> npt.NDArray[np.bool_]:
        """For each segment a[k] b[k], True when no node lies within D0 of it.

        All segments walk together, one batched k-d tree query per step.

        Parameters
        ----------
        a, b : (m, 3) float

        Returns
        -------
        (m,) bool

        Notes
        -----
        A sample x of the segment whose nearest node lies at r > D0 clears the
        tube of radius D0 around the segment up to h = sqrt(r^2 - D0^2) on either
        side of x. Two consecutive samples at distance s clear the tube between
        them when h1 + h2 >= s, and the first and last samples (the end points)
        clear the end caps. The walk proposes s = 2 h, halves it when the next
        sample's h falls short, and checks a window exactly where h gets tiny.
        """
        d0, w = self.clearance, self.window
        a = np.asarray(a, dtype=np.float64).reshape(-1, 3)
        d = np.asarray(b, dtype=np.float64).reshape(-1, 3) - a
        length = np.sqrt(np.einsum("ij,ij->i", d, d))
        u = np.divide(d, length[:, None], out=np.zeros_like(d),
                      where=length[:, None] > tol.zero_length)
        n = len(a)
        free = np.ones(n, dtype=bool)
        t = np.zeros(n)  # last cleared position along the segment
        h_prev = np.zeros(n)  # half-width of the tube cleared around t
        step = np.zeros(n)  # proposed distance of the next sample
        started = np.zeros(n, dtype=bool)  # the first sample is the start point itself
        min_step = self.min_step
        live = np.arange(n)
        while len(live):
            window = (step[live] < min_step) & started[live]
            started[live] = True
            rows = live[window]
            if len(rows):
                end = np.minimum(t[rows] + w, length[rows])
                ok = self._windows_free(a[rows], u[rows], length[rows], t[rows], end)
                free[rows[~ok]] = False
                t[rows], h_prev[rows] = end, 0.0
                step[rows] = np.where(end >= length[rows], -1.0, 0.5 * w)
            rows = live[~window]
            if len(rows):
                pos = np.minimum(t[rows] + step[rows], length[rows])
                r = self.tree.query(a[rows] + pos[:, None] * u[rows])[0]
                hit = r <= d0
                free[rows[hit]] = False
                h = np.sqrt(np.maximum(r * r - d0 * d0, 0.0))
                covered = ~hit & (h_prev[rows] + h >= pos - t[rows])
                acc = rows[covered]
                t[acc], h_prev[acc] = pos[covered], h[covered]
                step[acc] = np.where(pos[covered] >= length[acc], -1.0, 2.0 * h[covered])
                rej = rows[~covered & ~hit]
                step[rej] = 0.5 * (pos[~covered & ~hit] - t[rej])
            live = live[free[live] & (step[live] >= 0.0)]
        return free

    def _windows_free(self, a: FloatArray, u: FloatArray, length: FloatArray,
                      t0: FloatArray, t1: FloatArray) -> npt.NDArray[np.bool_]:
        """Exact check of the windows [t0, t1] of the segments, with every node in a ball
        of radius half-window + D0 around the window's middle."""
        centre = a + (0.5 * (t0 + t1))[:, None] * u
        radius = 0.5 * (t1 - t0) + self.clearance
        k = self.window_neighbours
        dist, idx = self.tree.query(centre, k=k, distance_upper_bound=float(radius.max()))
        inside = dist <= radius[:, None]
        idx = np.where(inside, idx, 0)
        rel = self.nodes[idx] - a[:, None, :]
        s = np.clip(np.einsum("mkj,mj->mk", rel, u), 0.0, length[:, None])
        gap = np.linalg.norm(rel - s[..., None] * u[:, None, :], axis=2)
        ok: npt.NDArray[np.bool_] = ~np.any(inside & (gap <= self.clearance), axis=1)
        full = inside[:, -1]  # the ball may hold more nodes than were returned
        for m in np.flatnonzero(full & ok):
            ball = self.tree.query_ball_point(centre[m], radius[m])
            ok[m] = bool(point_segment_distance(self.nodes[ball], a[m],
                                                a[m] + length[m] * u[m]).min() > self.clearance)
        return ok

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


def naive_segment_is_free(nodes: FloatArray, a: FloatArray, b: FloatArray,
                          clearance: float, margin: float) -> bool:
    """The paper's DSV test without an index: scan all nodes.

    Nodes inside the segment's bounding box grown by ``margin`` (epsilon) are
    candidates; the move is free when all of them are farther than
    ``clearance`` (D0) from the segment.

    Parameters
    ----------
    nodes : (n, 3) float
    a, b : (3,) float
    clearance, margin : float

    Returns
    -------
    bool
    """
    lo = np.minimum(a, b) - margin
    hi = np.maximum(a, b) + margin
    inside = np.all((nodes >= lo) & (nodes <= hi), axis=1)
    candidates = nodes[inside]
    if len(candidates) == 0:
        return True
    return bool(point_segment_distance(candidates, a, b).min() > clearance)
