"""A hole's or slot's opening in the sheet, exactly: the material around it as a solid.

The body's mesh need not model an opening (car-body meshes seldom cut their holes), so the
parts that enter one are checked against this model instead. In the feature's frame (origin
the MP on the surface, z along its normal n, out of the material; x along a slot's axis, y
across it) the material is the sheet ``-t <= z <= 0`` outside the opening's outline:

- a hole or thread: a circle of radius R;
- a round-ended slot: the points within R of the segment ``|x| <= h`` on the axis
  (two straight sides and two half circles);
- a square slot: the rectangle ``|x| <= h, |y| <= R``.

Its rims are the outline at ``z = 0`` and ``z = -t``, its wall the outline swept between
them. Inside the outline a point's *inner distance* delta is how far its projection lies
from the outline (negative outside); a point p at height z is then

    dist(p, material) = hypot(max(delta, 0), max(z, -t - z, 0)),

the nearest material being the wall (inside the sheet's thickness), a rim (above or below
it, inside the outline) or a face (outside it).

Distances from segments are exact (no sampling): written here because no library offers
a segment against a circle or a stadium in a sheet (FCL has no such primitive, and a
tessellated ring would only approximate the rim). Along a segment delta is concave (it is
R minus a convex distance, or a minimum of affine functions), so inside the sheet's
thickness the least distance is at an end of that stretch; above and below it, it is the
least of the stretch's ends and the segment's distance from the rim outline there: a
circle (the stationary points of the distance are roots of a quartic), half circles (the
same, on their half) and straight lines (a convex quadratic). A part swept along a straight
translation covers a parallelogram; every slice of it at one height is a segment whose ends
lie on the parallelogram's edges, and along a slice the distance is least at an end, so the
parallelogram's least distance is its four edges' least.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from planner.arrays import FloatArray, IntArray
from planner.points import MeasuringPoint

ROOT_IMAG = 1e-6
"""A quartic root whose imaginary part is below this (relative) counts as real: taking a
root too many only adds a candidate (its distance is a real one), missing one could not."""


@dataclass(frozen=True)
class Opening:
    """One hole's or slot's opening and the sheet it is cut in.

    Attributes
    ----------
    centre : (3,) float
        The MP: the opening's centre on the surface.
    frame : (3, 3) float
        Rows x (a slot's axis), y (across), z (the normal n, out of the material).
    half_width : float
        R: a hole's radius, half a slot's width, mm.
    half_straight : float
        h: half the straight part of a round slot's axis ((length - width) / 2), or half
        a square slot's length; 0 for a hole, mm.
    square : bool
        True for a square slot (a rectangle), False for round outlines.
    thickness : float
        t: the sheet's thickness, mm.
    """

    centre: FloatArray
    frame: FloatArray
    half_width: float
    half_straight: float
    square: bool
    thickness: float

    @classmethod
    def of(cls, mp: MeasuringPoint, thickness: float) -> Opening:
        """The opening of a hole, thread or slot MP in a sheet ``thickness`` thick."""
        n = mp.normal
        if mp.type.needs_diameter:
            assert mp.diameter is not None
            helper = np.eye(3)[int(np.argmin(np.abs(n)))]
            x = np.cross(n, helper)
            x /= np.linalg.norm(x)
            return cls(mp.position, np.array([x, np.cross(n, x), n]), 0.5 * mp.diameter, 0.0,
                       False, thickness)
        assert mp.type.is_slot and mp.width is not None and mp.length is not None
        x = np.array([mp.ax, mp.ay, mp.az], dtype=np.float64)
        square = mp.type.value == "square_slot"
        straight = 0.5 * mp.length if square else 0.5 * (mp.length - mp.width)
        return cls(mp.position, np.array([x, np.cross(n, x), n]), 0.5 * mp.width, straight,
                   square, thickness)

    def local(self, points: FloatArray) -> FloatArray:
        """(m, 3) float: ``points`` (m, 3) in the feature's frame."""
        result: FloatArray = (np.asarray(points, dtype=np.float64) - self.centre) @ self.frame.T
        return result

    def inner_distance(self, xy: FloatArray) -> FloatArray:
        """(m,) float: delta of local positions ``xy`` (m, 2): the distance from the outline
        inside it, negative outside (for a square slot, outside, only its sign is meant)."""
        x, y = np.abs(xy[:, 0]), np.abs(xy[:, 1])
        if self.square:
            result: FloatArray = np.minimum(self.half_straight - x, self.half_width - y)
            return result
        result = self.half_width - np.hypot(np.maximum(x - self.half_straight, 0.0), y)
        return result

    def distance(self, points: FloatArray) -> FloatArray:
        """(m,) float: each point's distance from the material, mm (0 inside it)."""
        return self._local_distance(self.local(points))

    def segment_distance(self, a: FloatArray, b: FloatArray) -> float:
        """The least distance of the segment from ``a`` to ``b`` (each (3,)) from the
        material, mm (0 when it reaches into it)."""
        return float(self.segment_distances(np.asarray(a)[None], np.asarray(b)[None])[0])

    def segment_distances(self, a: FloatArray, b: FloatArray,
                          exact_within: float = np.inf) -> FloatArray:
        """(m,) float: the least distance of each segment ``a[k]``-``b[k]`` ((m, 3) each)
        from the material, mm (0 where one reaches into it): exact where it is below
        ``exact_within``, else a value between that and the distance (a stretch above or
        below the sheet that far from its face is not measured against the rim)."""
        p0, p1 = self.local(a), self.local(b)
        d = p1 - p0
        z0, dz, t = p0[:, 2], d[:, 2], self.thickness
        moving = np.abs(dz) > 0
        with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
            top = np.where(moving, -z0 / dz, np.nan)
            bottom = np.where(moving, (-t - z0) / dz, np.nan)
        # the ends and where the segment crosses the faces' planes: inside the thickness
        # delta is concave, so these hold the least distance of the stretches there
        u = np.stack([np.zeros_like(z0), np.ones_like(z0), top, bottom], axis=1)
        valid = np.isfinite(u) & (u >= 0) & (u <= 1)
        u = np.where(valid, u, 0.0)
        points = p0[:, None, :] + u[:, :, None] * d[:, None, :]
        at = self._local_distance(points.reshape(-1, 3)).reshape(u.shape)
        best: FloatArray = np.where(valid, at, np.inf).min(axis=1)
        # the stretches above the top face and below the bottom one meet the rims
        pieces = [self._stretch(p0, d, 0.0, 1.0), self._stretch(p0, d, -t, -1.0)]
        for rows, q0, q1, level in pieces:
            # a point beyond a face is at least its height from it: far stretches are left
            floor = np.minimum(np.abs(q0[:, 2] - level), np.abs(q1[:, 2] - level))
            near = floor < np.minimum(best[rows], exact_within)
            np.minimum.at(best, rows[~near], floor[~near])
            if near.any():
                np.minimum.at(best, rows[near],
                              self._outline_distances(q0[near], q1[near], level))
        return best

    @staticmethod
    def _stretch(p0: FloatArray, d: FloatArray, level: float, sense: float) -> tuple[
            IntArray, FloatArray, FloatArray, float]:
        """The part of each segment p0 + u d (u in [0, 1]) beyond the plane z = level on the
        side ``sense`` (+1: above, -1: below), as (rows, starts, ends, level) of the
        segments that have one."""
        z0, dz = p0[:, 2], d[:, 2]
        flat = dz == 0
        with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
            cut = np.clip((level - z0) / np.where(flat, 1.0, dz), 0.0, 1.0)
        out_first = sense * (z0 - level) > 0
        rising = sense * dz > 0
        lo = np.where(flat, np.where(out_first, 0.0, 1.0), np.where(rising, cut, 0.0))
        hi = np.where(flat, np.where(out_first, 1.0, 0.0), np.where(rising, 1.0, cut))
        rows = np.flatnonzero(hi > lo)
        return (rows, p0[rows] + lo[rows, None] * d[rows], p0[rows] + hi[rows, None] * d[rows],
                level)

    def swept_distance(self, a: FloatArray, b: FloatArray, travel: FloatArray) -> float:
        """The least distance from the material of the segment ``a``-``b`` translated by
        ``t * travel`` for t in [0, 1] (the parallelogram's four edges), mm."""
        starts, ends = swept_edges(a, b, travel)
        return float(self.segment_distances(starts, ends).min())

    def _local_distance(self, p: FloatArray) -> FloatArray:
        excess = np.maximum(np.maximum(p[:, 2], -self.thickness - p[:, 2]), 0.0)
        result: FloatArray = np.hypot(np.maximum(self.inner_distance(p[:, :2]), 0.0), excess)
        return result

    def _outline_distances(self, p0: FloatArray, p1: FloatArray, level: float) -> FloatArray:
        """(k,) float: the least distance of each local segment p0[k]-p1[k] from the outline
        at height ``level``."""
        r, h = self.half_width, self.half_straight
        best = np.full(len(p0), np.inf)
        if self.square:
            corners = [(-h, -r), (h, -r), (h, r), (-h, r)]
            lines = [(corners[k], corners[(k + 1) % 4]) for k in range(4)]
        else:
            lines = [((-h, -r), (h, -r)), ((-h, r), (h, r))] if h > 0 else []
        for (x0, y0), (x1, y1) in lines:
            q0 = np.broadcast_to(np.array([x0, y0, level]), p0.shape)
            q1 = np.broadcast_to(np.array([x1, y1, level]), p0.shape)
            best = np.minimum(best, segment_segment_distances(p0, p1, q0, q1))
        if not self.square:
            arcs = [(0.0, 0)] if h == 0 else [(h, 1), (-h, -1)]
            for cx, side in arcs:
                best = np.minimum(best, _segment_circle_distances(p0, p1, cx, r, level, side))
        return best


def swept_edges(a: FloatArray, b: FloatArray, travel: FloatArray) -> tuple[FloatArray,
                                                                          FloatArray]:
    """The edges of the parallelogram the segment ``a``-``b`` sweeps when translated by
    ``travel`` (each (3,)): (4, 3) starts and ends (one edge, the segment, when it stays)."""
    a, b, v = (np.asarray(x, dtype=np.float64) for x in (a, b, travel))
    if float(v @ v) == 0.0:
        return a[None], b[None]
    return np.array([a, a + v, a, b]), np.array([b, b + v, a + v, b + v])


def _segment_circle_distances(p0: FloatArray, p1: FloatArray, cx: float, radius: float,
                              level: float, side: int) -> FloatArray:
    """(k,) float: the least distance of each local segment p0[k]-p1[k] from the circle of
    ``radius`` about (cx, 0, level) in the plane z = level; with ``side`` +1 (-1) only its
    half with x >= cx (x <= cx), 0 the whole circle. A half circle's ends are the straight
    sides' ends, measured by those."""
    d = p1 - p0
    o = p0 - np.array([cx, 0.0, level])
    # q(u): squared distance from the circle's axis; w(u): height above its plane
    qa = d[:, 0] ** 2 + d[:, 1] ** 2
    qb = 2 * (o[:, 0] * d[:, 0] + o[:, 1] * d[:, 1])
    qc = o[:, 0] ** 2 + o[:, 1] ** 2
    w0, w1 = o[:, 2], d[:, 2]
    # g(u) = (R - sqrt q)^2 + w^2 is stationary where R q' = sqrt(q) (q' + 2 w w');
    # squared: R^2 q'^2 - q s^2 = 0 with s = q' + 2 w w', a quartic in u
    s0, s1 = qb + 2 * w0 * w1, 2 * qa + 2 * w1 ** 2
    r2 = radius ** 2
    coeffs = np.stack([r2 * qb ** 2 - qc * s0 ** 2,
                       r2 * 4 * qa * qb - (2 * qc * s0 * s1 + qb * s0 ** 2),
                       r2 * 4 * qa ** 2 - (qc * s1 ** 2 + 2 * qb * s0 * s1 + qa * s0 ** 2),
                       -(qb * s1 ** 2 + 2 * qa * s0 * s1),
                       -(qa * s1 ** 2)], axis=1)
    u = [np.zeros(len(p0)), np.ones(len(p0))]
    # a segment along the circle's axis keeps its distance from it: its ends hold the least
    tilted = qa > np.maximum(1e-12 * (d ** 2).sum(axis=1), 1e-18)  # mm^2: not along the axis
    roots = np.full((len(p0), 4), np.nan)
    if tilted.any():
        monic = coeffs[tilted, :4] / coeffs[tilted, 4:5]
        companion = np.zeros((len(monic), 4, 4))
        companion[:, 1:, :3] = np.eye(3)
        companion[:, :, 3] = -monic
        z = np.linalg.eigvals(companion)
        real = np.abs(z.imag) <= ROOT_IMAG * (1.0 + np.abs(z.real))
        roots[tilted] = np.where(real, np.clip(z.real, 0.0, 1.0), np.nan)
    candidates = np.concatenate([np.stack(u, axis=1), roots], axis=1)
    ok = np.isfinite(candidates)
    candidates = np.where(ok, candidates, 0.0)
    x = o[:, None, 0] + candidates * d[:, None, 0]
    y = o[:, None, 1] + candidates * d[:, None, 1]
    w = w0[:, None] + candidates * w1[:, None]
    if side != 0:  # the nearest point of the circle on the other half: not this arc's
        ok &= side * x >= 0
    g = np.hypot(radius - np.hypot(x, y), w)
    result: FloatArray = np.where(ok, g, np.inf).min(axis=1)
    return result


def segment_segment_distance(p0: FloatArray, p1: FloatArray, q0: FloatArray,
                             q1: FloatArray) -> float:
    """The least distance between the segments p0-p1 and q0-q1 (each end (3,)), mm.

    Examples
    --------
    >>> import numpy as np
    >>> segment_segment_distance(np.zeros(3), np.array([2.0, 0, 0]),
    ...                          np.array([1.0, -1, 3]), np.array([1.0, 1, 3]))
    3.0
    """
    return float(segment_segment_distances(*(np.asarray(x, dtype=np.float64)[None]
                                             for x in (p0, p1, q0, q1)))[0])


def segment_segment_distances(p0: FloatArray, p1: FloatArray, q0: FloatArray,
                              q1: FloatArray) -> FloatArray:
    """(k,) float: the least distance between segments p0[k]-p1[k] and q0[k]-q1[k].

    The squared distance is a convex quadratic over the unit square of the two segments'
    parameters: its minimum is the unconstrained one when that lies inside, else on an edge
    (one parameter at 0 or 1, the other clamped to its own best). The unconstrained one is
    taken through cross products (|d1 x d2|^2 rather than a e - b^2, which cancels for
    nearly parallel segments, such as a stem along a slot's straight rim).
    """
    d1, d2, r = p1 - p0, q1 - q0, p0 - q0
    a, e, b = (d1 * d1).sum(axis=1), (d2 * d2).sum(axis=1), (d1 * d2).sum(axis=1)
    c, f = (d1 * r).sum(axis=1), (d2 * r).sum(axis=1)

    def at(s: FloatArray, t: FloatArray) -> FloatArray:
        result: FloatArray = np.linalg.norm(r + s[:, None] * d1 - t[:, None] * d2, axis=1)
        return result

    with np.errstate(divide="ignore", invalid="ignore"):
        normal = np.cross(d1, d2)
        det = (normal * normal).sum(axis=1)
        inside = det > 1e-30 * np.maximum(a * e, 1e-300)
        safe = np.where(inside, det, 1.0)
        s_in = np.where(inside, (np.cross(-r, d2) * normal).sum(axis=1) / safe, 0.0)
        t_in = np.where(inside, (np.cross(-r, d1) * normal).sum(axis=1) / safe, 0.0)
        inside &= (s_in >= 0) & (s_in <= 1) & (t_in >= 0) & (t_in <= 1)
        best = np.where(inside, at(s_in, t_in), np.inf)
        for s_end in (0.0, 1.0):
            s = np.full_like(a, s_end)
            t = np.where(e > 0, np.clip((f + s * b) / np.where(e > 0, e, 1.0), 0, 1), 0.0)
            best = np.minimum(best, at(s, t))
        for t_end in (0.0, 1.0):
            t = np.full_like(a, t_end)
            s = np.where(a > 0, np.clip((t * b - c) / np.where(a > 0, a, 1.0), 0, 1), 0.0)
            best = np.minimum(best, at(s, t))
    result: FloatArray = best
    return result
