"""A keep-out for a cell's machine whose other side of the plane has openings: where the
machine reaches across the body, and blocks: where the other machine reaches across.

A cell's plane gives each machine one half-space to keep out of (:class:`KeepOut` in
:mod:`planner.config`). A machine that reaches across the body to the far side's inner
faces may enter that half-space, but only inside the boxes its own poses need there (its
``openings``), and the other machine then keeps out of those boxes grown by the gap (its
``blocks``). In the region's frame (``axis`` along the car, ``unit`` the normal, z up) every
box is axis-aligned, clipped at :data:`REGION_EXTENT` where it is unbounded. The solid a
machine may not enter is

    blocks  U  (half-space \\ openings),

and a part entering the half-space must lie wholly inside one opening (a part partly in
two is refused: the test stays convex and cheap). Without openings and blocks this is the
plane's half-space.

The checks here are conservative: a segment or part is clear of a box when one of the box's
faces has it wholly beyond it by the margin, and inside an opening when it is inside the
box shrunk by the margin. Written here, not taken from a library: FCL answers for the
solids (:meth:`Region.boxes`), but the node test and the home check need these few planes.
"""

from __future__ import annotations

from typing import Self

import numpy as np
import numpy.typing as npt
from pydantic import Field, model_validator

from planner.arrays import FloatArray
from planner.probe_config import FrozenModel

REGION_EXTENT = 1e5
"""mm: how far a box reaches where it is unbounded (beyond any body and machine)."""

_FULL = (-REGION_EXTENT, REGION_EXTENT)

__all__ = ["REGION_EXTENT", "Region", "RegionBox", "RegionTest", "plane_region"]


class RegionBox(FrozenModel):
    """A box in a region's frame: ranges along the car, across (along the normal) and in z,
    mm."""

    along: tuple[float, float] = _FULL
    across: tuple[float, float] = _FULL
    height: tuple[float, float] = _FULL

    @model_validator(mode="after")
    def _ordered(self) -> Self:
        for name, (lo, hi) in (("along", self.along), ("across", self.across),
                               ("height", self.height)):
            if hi <= lo:
                raise ValueError(f"{name}: the end is not beyond the start")
            if max(abs(lo), abs(hi)) > REGION_EXTENT:
                raise ValueError(f"{name}: beyond {REGION_EXTENT:g} mm")
        return self

    @property
    def corners(self) -> FloatArray:
        """(2, 3) float: the low and high corners (along, across, z)."""
        return np.array([[self.along[0], self.across[0], self.height[0]],
                         [self.along[1], self.across[1], self.height[1]]])


class Region(FrozenModel):
    """What a cell's machine may not enter: its half-space beyond ``offset`` along the unit
    normal, but for its openings, and its blocks.

    Examples
    --------
    >>> r = Region(normal=(0.0, 1.0, 0.0), offset=0.0,
    ...            openings=[RegionBox(along=(0.0, 100.0), across=(-300.0, 1e5))])
    >>> r.axis.tolist()
    [1.0, 0.0, 0.0]
    >>> r.segments_clear(np.array([[50.0, -10.0, 0.0]]), np.array([[50.0, 200.0, 0.0]]),
    ...                  1.0).tolist()
    [True]
    >>> r.segments_clear(np.array([[50.0, -10.0, 0.0]]), np.array([[150.0, 200.0, 0.0]]),
    ...                  1.0).tolist()
    [False]
    """

    normal: tuple[float, float, float] = Field(description="horizontal; need not be unit")
    offset: float = Field(description="the half-space's plane along the unit normal, mm")
    openings: tuple[RegionBox, ...] = Field((), description="boxes inside which the "
                                            "half-space may be entered")
    blocks: tuple[RegionBox, ...] = Field((), description="boxes kept out of wherever "
                                          "they are")

    @model_validator(mode="after")
    def _horizontal(self) -> Self:
        n = np.asarray(self.normal, dtype=np.float64)
        size = float(np.linalg.norm(n))
        if size == 0:
            raise ValueError("normal is zero")
        if abs(n[2]) > 1e-9 * size:
            raise ValueError("normal: a region's normal is horizontal (z = 0)")
        if abs(self.offset) > REGION_EXTENT:
            raise ValueError(f"offset: beyond {REGION_EXTENT:g} mm")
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

    def corners(self, which: str) -> FloatArray:
        """(k, 2, 3) float: the ``"openings"``' or ``"blocks"``' low and high corners (made
        anew each call: a model holds no arrays, so copies and comparisons stay plain;
        :meth:`test` keeps them for repeated checks)."""
        return _corners(self.openings if which == "openings" else self.blocks)

    def test(self) -> RegionTest:
        """The region's arrays, made once, for many checks."""
        return RegionTest(self.frame, float(self.offset), self.corners("openings"),
                          self.corners("blocks"))

    def solids(self, which: str) -> list[tuple[FloatArray, FloatArray, FloatArray]]:
        """Each opening or block as a solid: (centre (3,), rotation (3, 3), sides (3,)) in
        the machine frame (the rotation's columns the box's axes)."""
        frame = self.frame
        return [(frame @ ((lo + hi) / 2), frame, hi - lo) for lo, hi in self.corners(which)]

    def segments_clear(self, a: FloatArray, b: FloatArray, margin: float
                       ) -> npt.NDArray[np.bool_]:
        """(m,) bool: :meth:`RegionTest.segments_clear` (for a few checks)."""
        return self.test().segments_clear(a, b, margin)

    def extents_clear(self, low: FloatArray, high: FloatArray, margin: float
                      ) -> npt.NDArray[np.bool_]:
        """(m,) bool: :meth:`RegionTest.extents_clear` (for a few checks)."""
        return self.test().extents_clear(low, high, margin)


class RegionTest:
    """A region's frame, offset and boxes as arrays, for many checks.

    Parameters
    ----------
    frame : (3, 3) float
    offset : float
    openings, blocks : (k, 2, 3) float
        Low and high corners in the frame.
    """

    def __init__(self, frame: FloatArray, offset: float, openings: FloatArray,
                 blocks: FloatArray) -> None:
        self.frame, self.offset = frame, offset
        self.openings, self.blocks = openings, blocks

    def segments_clear(self, a: FloatArray, b: FloatArray, margin: float
                       ) -> npt.NDArray[np.bool_]:
        """(m,) bool: which segments a[k] b[k] keep ``margin`` from what the machine may not
        enter: from every block (some face has both ends beyond it), and from the
        half-space or else inside one opening (both ends inside it shrunk by the margin).

        Parameters
        ----------
        a, b : (m, 3) float
        margin : float
            mm.
        """
        la = np.atleast_2d(np.asarray(a, dtype=np.float64)) @ self.frame
        lb = np.atleast_2d(np.asarray(b, dtype=np.float64)) @ self.frame
        return self.extents_clear(np.minimum(la, lb), np.maximum(la, lb), margin)

    def extents_clear(self, low: FloatArray, high: FloatArray, margin: float
                      ) -> npt.NDArray[np.bool_]:
        """(m,) bool: as :meth:`segments_clear` for boxes ``low[k]``..``high[k]`` (region
        frame, (m, 3) each)."""
        low, high = np.atleast_2d(low), np.atleast_2d(high)
        ok: npt.NDArray[np.bool_] = np.asarray(high[:, 1] <= self.offset - margin)
        inside = self.openings
        if len(inside) and not ok.all():
            within = (np.all(low[:, None, :] >= inside[None, :, 0] + margin, axis=2)
                      & np.all(high[:, None, :] <= inside[None, :, 1] - margin, axis=2))
            ok |= within.any(axis=1)
        blocks = self.blocks
        if len(blocks):
            apart: npt.NDArray[np.bool_] = np.any(
                (high[:, None, :] <= blocks[None, :, 0] - margin)
                | (low[:, None, :] >= blocks[None, :, 1] + margin), axis=2)
            ok &= np.all(apart, axis=1)
        return ok


def _corners(boxes: tuple[RegionBox, ...]) -> FloatArray:
    return np.array([b.corners for b in boxes]) if boxes else np.empty((0, 2, 3))


def plane_region(normal: tuple[float, float, float], offset: float) -> Region:
    """The half-space ``unit . x > offset`` as a region without openings or blocks."""
    return Region(normal=normal, offset=offset)
