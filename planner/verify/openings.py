"""The verifier's own model of holes and slots: the sheet around each opening, and how far a
part's axis keeps from it.

Written apart from the planner's :mod:`planner.geometry.opening` on purpose: the planner
finds a segment's least distance from the rims in closed form (quartic roots, a convex
quadratic per straight side); this module takes a point's distance from the sheet and
minimises it along the segment by branch and bound, a certificate that needs no formula for
the minimum: the distance is 1-Lipschitz in space, so along a segment of length L it
changes by at most L per unit of its parameter, and an interval whose middle is farther
than the best found plus half its span times L cannot hold a nearer point.

The sheet of one feature, in its frame (origin the MP, z along its normal out of the
material, x along a slot's axis): ``-t <= z <= 0`` outside the outline (a circle of radius
R; points within R of the segment ``|x| <= h``; the rectangle ``|x| <= h, |y| <= R``).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from planner.arrays import FloatArray
from planner.machine.model import Part, PartShape
from planner.points import MeasuringPoint
from planner.tolerances import tol

EPS = tol.opening_certificate
"""mm: a segment's least distance from a sheet is certified to within this."""


@dataclass(frozen=True)
class Sheet:
    """The material around one hole's or slot's opening.

    Attributes
    ----------
    origin : (3,) float
    axes : (3, 3) float
        Rows: x (a slot's axis), y, z (the normal).
    radius : float
        R, mm.
    straight : float
        h, mm (0 for a hole).
    rectangle : bool
        A square slot's outline.
    thickness : float
        t, mm.
    """

    origin: FloatArray
    axes: FloatArray
    radius: float
    straight: float
    rectangle: bool
    thickness: float

    @classmethod
    def around(cls, mp: MeasuringPoint, thickness: float) -> Sheet:
        """The sheet of ``mp``'s hole, thread or slot, ``thickness`` thick."""
        z = mp.normal
        if mp.diameter is not None and not mp.type.is_slot:
            # any x across the axis: a circle looks the same from every side
            seed = np.array([1.0, 0, 0]) if abs(z[0]) < 0.9 else np.array([0, 1.0, 0])
            x = seed - (seed @ z) * z
            x = x / np.linalg.norm(x)
            return cls(mp.position, np.array([x, np.cross(z, x), z]), mp.diameter / 2, 0.0,
                       False, thickness)
        assert mp.width is not None and mp.length is not None
        x = np.array([mp.ax, mp.ay, mp.az], dtype=np.float64)
        rectangle = mp.type.value == "square_slot"
        straight = mp.length / 2 if rectangle else (mp.length - mp.width) / 2
        return cls(mp.position, np.array([x, np.cross(z, x), z]), mp.width / 2, straight,
                   rectangle, thickness)

    def point_distance(self, points: FloatArray) -> FloatArray:
        """(k,) float: each point's (k, 3) distance from the sheet's material, mm."""
        local = (points - self.origin) @ self.axes.T
        x, y, z = np.abs(local[:, 0]), np.abs(local[:, 1]), local[:, 2]
        if self.rectangle:
            inside = np.minimum(self.straight - x, self.radius - y)
        else:
            inside = self.radius - np.sqrt(np.clip(x - self.straight, 0, None) ** 2 + y ** 2)
        above = np.clip(z, 0, None)
        below = np.clip(-self.thickness - z, 0, None)
        result: FloatArray = np.sqrt(np.clip(inside, 0, None) ** 2 + (above + below) ** 2)
        return result

    def axis_distance(self, a: FloatArray, b: FloatArray) -> float:
        """The least distance of the segment a-b from the material, certified to within
        :data:`EPS` (the value is a distance reached; the true least is at most EPS less)."""
        length = float(np.linalg.norm(b - a))
        if length == 0:
            return float(self.point_distance(a[None])[0])
        pieces = max(2, int(np.ceil(length)))  # 1 mm intervals to start
        lo = np.arange(pieces) / pieces
        width = np.full(pieces, 1.0 / pieces)
        best = float(self.point_distance(np.array([a, b])).min())
        while len(lo) and best > 0:
            mid = lo + width / 2
            d = self.point_distance(a + mid[:, None] * (b - a))
            best = min(best, float(d.min()))
            open_ = d - length * width / 2 < best - EPS
            lo, width = lo[open_], width[open_] / 2
            lo = np.concatenate([lo, lo + width])
            width = np.concatenate([width, width])
        return best

    def part_distance(self, part: Part) -> float:
        """How far the part's surface keeps from the material, mm (a cylinder taken as the
        capsule around it: never farther than the cylinder is; along an axis a distance
        reached, the least at most :data:`EPS` less)."""
        if part.shape == PartShape.SPHERE:
            return float(self.point_distance(part.centre[None])[0]) - part.radius
        axis = part.rotation[:, 2] * part.length / 2
        return self.axis_distance(part.centre - axis, part.centre + axis) - part.radius
