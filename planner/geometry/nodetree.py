"""A bounding-box tree over points, for "is any point within D0 of this segment?".

The points are sorted along a Morton (Z-order) curve and cut into leaves of a
few dozen; a complete binary tree of axis-aligned boxes sits on the leaves.
A query descends only into boxes that the segment passes within D0 of (the
box grown by D0 on every side, tested with the slab method), and measures the
exact point-to-segment distance in the leaves it reaches. The query loops are
compiled with numba.
"""

from __future__ import annotations

import numba
import numpy as np
import numpy.typing as npt

from planner.arrays import BoolArray, FloatArray
from planner.tolerances import tol

LEAF_SIZE = 32
"""Points per leaf."""


def _spread_bits(v: npt.NDArray[np.uint64]) -> npt.NDArray[np.uint64]:
    """Insert two zero bits between each of the low 21 bits (for 3-D Morton codes)."""
    v = v & np.uint64(0x1FFFFF)
    for shift, mask in ((32, 0x1F00000000FFFF), (16, 0x1F0000FF0000FF),
                        (8, 0x100F00F00F00F00F), (4, 0x10C30C30C30C30C3),
                        (2, 0x1249249249249249)):
        v = (v | (v << np.uint64(shift))) & np.uint64(mask)
    return v


def morton_order(points: FloatArray) -> npt.NDArray[np.int64]:
    """Indices that sort the points along a 3-D Morton curve.

    Parameters
    ----------
    points : (n, 3) float

    Returns
    -------
    (n,) int
    """
    lo = points.min(axis=0)
    span = np.maximum(points.max(axis=0) - lo, tol.zero_length)
    q = ((points - lo) / span * (2**21 - 1)).astype(np.uint64)
    code = (_spread_bits(q[:, 0]) | (_spread_bits(q[:, 1]) << np.uint64(1))
            | (_spread_bits(q[:, 2]) << np.uint64(2)))
    order: npt.NDArray[np.int64] = np.argsort(code, kind="stable").astype(np.int64)
    return order


class PointTree:
    """Points in a box tree, answering segment-clearance queries.

    Parameters
    ----------
    points : (n, 3) float
    leaf_size : int
    """

    def __init__(self, points: FloatArray, leaf_size: int = LEAF_SIZE) -> None:
        pts = np.asarray(points, dtype=np.float64)
        if pts.ndim != 2 or pts.shape[1] != 3 or len(pts) == 0:
            raise ValueError("points must be a non-empty (n, 3) array")
        self.points = np.ascontiguousarray(pts[morton_order(pts)])
        self.leaf_size = int(leaf_size)
        n_leaves = -(-len(pts) // self.leaf_size)
        self.depth = max(0, int(np.ceil(np.log2(n_leaves))))
        self.n_pad = 1 << self.depth
        lo = np.full((2 * self.n_pad - 1, 3), np.inf)
        hi = np.full((2 * self.n_pad - 1, 3), -np.inf)
        starts = np.arange(0, len(pts), self.leaf_size)
        first_leaf = self.n_pad - 1
        lo[first_leaf:first_leaf + n_leaves] = np.minimum.reduceat(self.points, starts)
        hi[first_leaf:first_leaf + n_leaves] = np.maximum.reduceat(self.points, starts)
        level = first_leaf
        while level > 0:  # parents of the nodes [level, 2 level] are [(level-1)/2, level-1]
            parents = np.arange((level - 1) // 2, level)
            lo[parents] = np.minimum(lo[2 * parents + 1], lo[2 * parents + 2])
            hi[parents] = np.maximum(hi[2 * parents + 1], hi[2 * parents + 2])
            level = (level - 1) // 2
        self.lo, self.hi = lo, hi

    def scratch(self) -> npt.NDArray[np.int64]:
        """A traversal stack deep enough for this tree (one per thread)."""
        return np.empty(2 * self.depth + 4, dtype=np.int64)

    def segments_clear(self, a: FloatArray, b: FloatArray, radius: float) -> BoolArray:
        """For each segment a[k] b[k], True when every point is farther than ``radius``.

        Parameters
        ----------
        a, b : (m, 3) float
        radius : float

        Returns
        -------
        (m,) bool
        """
        a = np.ascontiguousarray(a, dtype=np.float64).reshape(-1, 3)
        b = np.ascontiguousarray(b, dtype=np.float64).reshape(-1, 3)
        out = np.empty(len(a), dtype=np.bool_)
        _segments_clear(self.lo, self.hi, self.points, self.n_pad, self.leaf_size,
                        a, b, float(radius), out, self.scratch())
        return out


@numba.njit(cache=True, nogil=True)
def _slab_hit(ax: float, ay: float, az: float, dx: float, dy: float, dz: float,
              lo: FloatArray, hi: FloatArray, grow: float) -> bool:  # pragma: no cover
    t0, t1 = 0.0, 1.0
    for a, d, low, high in ((ax, dx, lo[0] - grow, hi[0] + grow),
                            (ay, dy, lo[1] - grow, hi[1] + grow),
                            (az, dz, lo[2] - grow, hi[2] + grow)):
        if abs(d) < 1e-300:
            if a < low or a > high:
                return False
        else:
            u, v = (low - a) / d, (high - a) / d
            if u > v:
                u, v = v, u
            t0 = max(t0, u)
            t1 = min(t1, v)
            if t0 > t1:
                return False
    return True


@numba.njit(cache=True, nogil=True)
def segment_clear(lo: FloatArray, hi: FloatArray, pts: FloatArray, n_pad: int, leaf: int,
                  ax: float, ay: float, az: float, bx: float, by: float, bz: float,
                  radius: float, stack: npt.NDArray[np.int64]) -> bool:  # pragma: no cover
    """True when every point is farther than ``radius`` from the segment a b (compiled).

    ``stack`` is scratch space of at least 2 * depth + 2 entries.
    """
    r2 = radius * radius
    n = pts.shape[0]
    first_leaf = n_pad - 1
    dx, dy, dz = bx - ax, by - ay, bz - az
    dd = dx * dx + dy * dy + dz * dz
    stack[0] = 0
    top = 1
    while top > 0:
        top -= 1
        k = stack[top]
        if lo[k, 0] > hi[k, 0] or not _slab_hit(ax, ay, az, dx, dy, dz, lo[k], hi[k], radius):
            continue
        if k < first_leaf:
            stack[top] = 2 * k + 2
            stack[top + 1] = 2 * k + 1
            top += 2
            continue
        start = (k - first_leaf) * leaf
        for p in range(start, min(start + leaf, n)):
            rx, ry, rz = pts[p, 0] - ax, pts[p, 1] - ay, pts[p, 2] - az
            t = 0.0
            if dd > 0.0:
                t = min(1.0, max(0.0, (rx * dx + ry * dy + rz * dz) / dd))
            ex, ey, ez = rx - t * dx, ry - t * dy, rz - t * dz
            if ex * ex + ey * ey + ez * ez <= r2:
                return False
    return True


@numba.njit(cache=True, nogil=True)
def _segments_clear(lo: FloatArray, hi: FloatArray, pts: FloatArray, n_pad: int, leaf: int,
                    a: FloatArray, b: FloatArray, radius: float,
                    out: BoolArray, stack: npt.NDArray[np.int64]) -> None:  # pragma: no cover
    for s in range(a.shape[0]):
        out[s] = segment_clear(lo, hi, pts, n_pad, leaf, a[s, 0], a[s, 1], a[s, 2],
                               b[s, 0], b[s, 1], b[s, 2], radius, stack)
