"""A keep-out made of pieces: the other machine's side of a cell whose boundary steps.

A cell's plane gives each machine one half-space to keep out of (:class:`KeepOut` in
:mod:`planner.config`). A machine that reaches across the body to the far side's inner faces
needs the boundary moved there, but only where it crosses: a :class:`Region` is a union of
pieces, each the points of a box across the plane (a range along the car, a range of
heights) beyond an offset along the normal. In the region's frame (``axis`` along the car,
``unit`` the normal, z up) every piece is an axis-aligned box, clipped at
:data:`REGION_EXTENT` where it is unbounded; one piece over the whole frame is the plane.

The checks here are conservative: a segment or part is clear of a piece when one of the
box's faces has it wholly beyond it by the margin (exact away from the box's edges, and on
the safe side at them). Written here, not taken from a library: FCL answers for the solids
(:meth:`Region.boxes`), but the node test and the home check need these few planes.
"""

from __future__ import annotations

from typing import Self

import numpy as np
from pydantic import Field, model_validator

from planner.arrays import FloatArray
from planner.probe_config import FrozenModel

REGION_EXTENT = 1e5
"""mm: how far a piece reaches where it is unbounded (beyond any body and machine)."""

__all__ = ["REGION_EXTENT", "Region", "RegionPiece"]


class RegionPiece(FrozenModel):
    """The points with ``along`` in its range along the region's axis, z in ``height`` and
    ``unit . x > offset``."""

    along: tuple[float, float] = Field((-REGION_EXTENT, REGION_EXTENT),
                                       description="mm along the region's axis (the car)")
    height: tuple[float, float] = Field((-REGION_EXTENT, REGION_EXTENT),
                                        description="mm in z")
    offset: float = Field(description="mm along the region's unit normal")

    @model_validator(mode="after")
    def _ordered(self) -> Self:
        for name, (lo, hi) in (("along", self.along), ("height", self.height)):
            if hi <= lo:
                raise ValueError(f"{name}: the end is not beyond the start")
            if max(abs(lo), abs(hi)) > REGION_EXTENT:
                raise ValueError(f"{name}: beyond {REGION_EXTENT:g} mm")
        if abs(self.offset) > REGION_EXTENT:
            raise ValueError(f"offset: beyond {REGION_EXTENT:g} mm")
        return self


class Region(FrozenModel):
    """A keep-out that is a union of pieces across a vertical plane's normal.

    Examples
    --------
    >>> r = Region(normal=(0.0, 1.0, 0.0), pieces=[RegionPiece(along=(0.0, 100.0),
    ...            offset=10.0)])
    >>> r.axis.tolist()
    [1.0, 0.0, 0.0]
    >>> r.segments_clear(np.array([[50.0, 0.0, 0.0]]), np.array([[150.0, 20.0, 0.0]]),
    ...                  1.0).tolist()
    [False]
    >>> r.segments_clear(np.array([[150.0, 20.0, 0.0]]), np.array([[250.0, 20.0, 0.0]]),
    ...                  1.0).tolist()
    [True]
    """

    normal: tuple[float, float, float] = Field(description="horizontal; need not be unit")
    pieces: list[RegionPiece] = Field(min_length=1)

    @model_validator(mode="after")
    def _horizontal(self) -> Self:
        n = np.asarray(self.normal, dtype=np.float64)
        size = float(np.linalg.norm(n))
        if size == 0:
            raise ValueError("normal is zero")
        if abs(n[2]) > 1e-9 * size:
            raise ValueError("normal: a region's normal is horizontal (z = 0)")
        return self

    @property
    def unit(self) -> FloatArray:
        """(3,) float: the unit normal."""
        n = np.asarray(self.normal, dtype=np.float64)
        out: FloatArray = n / np.linalg.norm(n)
        return out

    @property
    def axis(self) -> FloatArray:
        """(3,) float: the unit axis along the plane (``unit`` x z)."""
        out: FloatArray = np.cross(self.unit, [0.0, 0.0, 1.0])
        return out

    @property
    def frame(self) -> FloatArray:
        """(3, 3) float: columns ``axis``, ``unit`` and z (right-handed)."""
        return np.column_stack([self.axis, self.unit, [0.0, 0.0, 1.0]])

    def local(self, points: FloatArray) -> FloatArray:
        """(m, 3) float: points as (along, across, z) in the region's frame."""
        out: FloatArray = np.atleast_2d(np.asarray(points, dtype=np.float64)) @ self.frame
        return out

    def bounds(self) -> FloatArray:
        """(k, 2, 3) float: each piece's box in the region's frame, low and high corners."""
        return np.array([[[p.along[0], p.offset, p.height[0]],
                          [p.along[1], 2 * REGION_EXTENT, p.height[1]]]
                         for p in self.pieces])

    def boxes(self) -> list[tuple[FloatArray, FloatArray, FloatArray]]:
        """Each piece as a solid: (centre (3,), rotation (3, 3), sides (3,)) in the machine
        frame (the rotation's columns the box's axes)."""
        frame = self.frame
        return [(frame @ ((lo + hi) / 2), frame, hi - lo) for lo, hi in self.bounds()]

    def segments_clear(self, a: FloatArray, b: FloatArray, margin: float
                       ) -> np.ndarray:
        """(m,) bool: which segments a[k] b[k] keep ``margin`` from every piece (some face of
        each piece's box has both ends beyond it by the margin).

        Parameters
        ----------
        a, b : (m, 3) float
        margin : float
            mm.
        """
        la, lb = self.local(a), self.local(b)
        lo_end, hi_end = np.minimum(la, lb), np.maximum(la, lb)
        ok = np.ones(len(la), dtype=bool)
        for lo, hi in self.bounds():
            ok &= ((hi_end <= lo - margin) | (lo_end >= hi + margin)).any(axis=1)
        return ok

    def extent_clear(self, low: FloatArray, high: FloatArray, margin: float) -> bool:
        """True when the box ``low``..``high`` (region frame) keeps ``margin`` from every
        piece (some face separates them)."""
        return all(bool(((high <= lo - margin) | (low >= hi + margin)).any())
                   for lo, hi in self.bounds())


def plane_region(normal: tuple[float, float, float], offset: float) -> Region:
    """The half-space ``unit . x > offset`` as a one-piece region."""
    return Region(normal=normal, pieces=[RegionPiece(offset=offset)])
