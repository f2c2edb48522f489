"""The planner's whole-assembly checks of a move: every part of the probe, swept.

A part's sweep over an interval of the move lies inside the part placed at the interval's
middle and grown by its clearance plus the farthest any of its points moves in half the
interval; when that grown solid touches nothing, the whole interval is free for the part.
Otherwise the interval is halved, down to ``resolution`` of travel, where the move is
blocked. (The verifier in :mod:`planner.verify` certifies plans by another road: exact
distances and conservative advancement.)
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import replace

import fcl
import numpy as np

from planner.arrays import FloatArray
from planner.config import PlanConfig
from planner.geometry.bvh import BodyBVH
from planner.machine.model import (
    MOVING_IN_ROTATION,
    PART_NAMES,
    HeadFrame,
    Part,
    PartShape,
    pivot,
    place_parts,
    reach_from_pivot,
    without_tip_end,
)
from planner.region import Region

SLENDER = ("stem", "probe_body", "extension")
"""Parts grown as capsules: a capsule of radius r + c contains the cylinder grown by c, and
unlike a cylinder of length L + 2c it does not add corners where a tilted stylus nears a
surface."""


def grown_solid(part: Part, extra: float) -> fcl.CollisionGeometry:
    """An FCL solid containing every point within ``part.clearance + extra`` of the part
    (centred on the part, its axis along local z)."""
    c = part.clearance + extra
    if part.shape == PartShape.SPHERE:
        return fcl.Sphere(part.radius + c)
    if part.shape == PartShape.CYLINDER and part.name in SLENDER:
        return fcl.Capsule(part.radius + c, part.length)
    if part.shape == PartShape.CYLINDER:
        return fcl.Cylinder(part.radius + c, part.length + 2 * c)
    return fcl.Box(2 * (part.radius + c), 2 * (part.radius + c), part.length + 2 * c)


CHECK_ORDER = ("ram", "head", "extension", "probe_body", "stem", "tip")
"""The order a translation's parts are swept in: the biggest, most often in the way, first,
so a blocked move is found before the others are swept (the verdict is the same in any
order; on the example's bridge legs the ram blocks 85% of the blocked moves)."""

TRAVEL_PARTS = PART_NAMES[1:]
"""The parts a translation checks: the tip's own path is the node and capsule tests'."""


class AssemblySweep:
    """Whole-assembly checks of translations and head rotations against the body.

    Parameters
    ----------
    bvh : BodyBVH
    config : PlanConfig
    frame : HeadFrame
    resolution : float
        mm: the finest interval of travel a blocked part is narrowed down to.
    """

    def __init__(self, bvh: BodyBVH, config: PlanConfig, frame: HeadFrame,
                 resolution: float = 1.0) -> None:
        self.bvh = bvh
        self.config = config
        self.frame = frame
        self.resolution = resolution
        self.reach = config.probe.reach
        self._last: tuple[bytes, FloatArray, list[Part]] | None = None
        self._met: str | None = None  # what the last fixture check met

    def _placed(self, tip: FloatArray, stylus: FloatArray) -> dict[str, Part]:
        """The parts with the tip at ``tip``, by name. With the stylus of the call before
        they are that placement shifted (the assembly is rigid: an MP's measuring moves and
        a leg's pieces keep one stylus, and placing anew took a quarter of their checks)."""
        s = np.asarray(stylus, dtype=np.float64)
        key = s.tobytes()
        if self._last is None or self._last[0] != key:
            parts = place_parts(tip, s, self.frame, self.config)
            self._last = (key, np.array(tip, dtype=np.float64), parts)
            return {p.name: p for p in parts}
        _, at, parts = self._last
        shift = np.asarray(tip, dtype=np.float64) - at
        return {p.name: Part(p.name, p.shape, p.centre + shift, p.rotation, p.radius,
                             p.length, p.clearance) for p in parts}

    def _free(self, part: Part, grow: float) -> bool:
        obj = fcl.CollisionObject(grown_solid(part, grow),
                                  fcl.Transform(part.rotation, part.centre))
        return not self.bvh.any_collides([obj])

    def _fixture_free(self, part: Part, grow: float) -> bool:
        obj = fcl.CollisionObject(grown_solid(part, grow),
                                  fcl.Transform(part.rotation, part.centre))
        self._met = self.bvh.fixture_collides([obj])
        return self._met is None

    def _sweep(self, place: dict[str, object], names: tuple[str, ...],
               travel: dict[str, float], free: Callable[[Part, float], bool] | None = None
               ) -> bool:
        free = free or self._free
        for name in names:
            per_u = travel[name]
            stack = [(0.0, 1.0)]
            while stack:
                u0, u1 = stack.pop()
                half = 0.5 * (u1 - u0) * per_u
                part = place[name](0.5 * (u0 + u1))  # type: ignore[operator]
                if free(part, half):
                    continue
                if half <= 0.5 * self.resolution:
                    return False
                mid = 0.5 * (u0 + u1)
                stack += [(u0, mid), (mid, u1)]
        return True

    def _placer(self, name: str, tip_at: object, stylus_at: object) -> object:
        def place(u: float) -> Part:
            parts = place_parts(tip_at(u), stylus_at(u), self.frame, self.config)  # type: ignore[operator]
            return next(p for p in parts if p.name == name)
        return place

    def translation_is_free(self, a: FloatArray, b: FloatArray, stylus: FloatArray,
                            parts: tuple[str, ...] = TRAVEL_PARTS,
                            clearances: dict[str, float] | None = None,
                            trims: dict[str, float] | None = None) -> bool:
        """True when the parts keep their clearances while the tip moves from a to b.

        Parameters
        ----------
        a, b : (3,) float
        stylus : (3,) float
            Unit stylus direction during the move.
        parts : tuple of str
        clearances : dict, optional
            Part name to the clearance it keeps on this move instead of its own (the touch
            clearance of parts that enter a feature).
        trims : dict, optional
            Part name to the mm of it, from its end towards the tip, not swept (the stem's
            part inside a feature's opening, which the feature's own model checks).
        """
        # a translation moves every part rigidly: place once, then shift the centres
        start = self._placed(a, stylus)
        keep = self.bvh.keep_out
        tip = start["tip"]
        test = self.bvh.region_test
        if test is not None:  # the tip too keeps off the keep-out (as below)
            if not test.segments_clear(a[None], b[None], tip.radius + tip.clearance)[0]:
                return False
        elif keep is not None and not isinstance(keep, Region):  # the tip keeps off it too
            n, c = np.asarray(keep[0], dtype=np.float64), float(keep[1])
            if max(float(a @ n), float(b @ n)) + tip.radius + tip.clearance > c:
                return False
        table = self.bvh.scene.table
        if table is not None and "tip" not in parts:  # and above the table (as a half-space)
            if min(float(a[2]), float(b[2])) - tip.radius - tip.clearance < table.z:
                return False
        for name, c in (clearances or {}).items():
            if name in start:
                start[name] = replace(start[name], clearance=c)
        for name, cut in (trims or {}).items():
            if name in start:
                kept = without_tip_end(start[name], cut)
                if kept is None:
                    del start[name]
                else:
                    start[name] = kept
        names = tuple(n for n in CHECK_ORDER if n in parts and n in start)
        travel = b - a
        length = float(np.linalg.norm(travel))

        def shifted(part: Part) -> object:
            # a new Part directly: dataclasses.replace costs more than the shift itself
            return lambda u: Part(part.name, part.shape, part.centre + u * travel,
                                  part.rotation, part.radius, part.length, part.clearance)

        place = {n: shifted(start[n]) for n in names}
        return self._sweep(place, names, dict.fromkeys(names, length))

    def fixture_blocks(self, a: FloatArray, b: FloatArray, stylus: FloatArray,
                       parts: tuple[str, ...] = PART_NAMES) -> str | None:
        """The fixture part (or ``"table"``) that the parts meet, each keeping its own
        clearance, while the tip moves from a to b; None when they meet neither. This is
        what the body's exemptions at an MP leave to check: the tip on a touch, the stem
        with its touch clearance, the stem inside a hole or slot.

        Parameters
        ----------
        a, b : (3,) float
        stylus : (3,) float
        parts : tuple of str
        """
        if not self.bvh.has_fixture:
            return None
        start = self._placed(a, stylus)
        names = tuple(n for n in CHECK_ORDER if n in parts and n in start)
        travel = b - a
        length = float(np.linalg.norm(travel))

        def shifted(part: Part) -> object:
            return lambda u: Part(part.name, part.shape, part.centre + u * travel,
                                  part.rotation, part.radius, part.length, part.clearance)

        self._met = None
        free = self._sweep({n: shifted(start[n]) for n in names}, names,
                           dict.fromkeys(names, length), self._fixture_free)
        return None if free else (self._met or "fixture")

    def clear_along(self, points: FloatArray, stylus: FloatArray,
                    parts: tuple[str, ...]) -> tuple[str, ...]:
        """The parts of ``parts`` that keep their own clearance wherever the tip goes on the
        polyline ``points`` with this stylus, each found by one check: the part placed at
        the points' centre and grown by the farthest point's distance from it holds every
        place the part takes on the way (the polyline lies in that ball). Parts near the
        body fail it; their moves are swept one by one.

        Parameters
        ----------
        points : (m, 3) float
        stylus : (3,) float
        parts : tuple of str

        Returns
        -------
        tuple of str
        """
        centre = points.mean(axis=0)
        reach = float(np.sqrt(((points - centre) ** 2).sum(axis=1).max()))
        placed = self._placed(centre, stylus)
        return tuple(n for n in parts if n in placed and self._free(placed[n], reach))

    def path_is_free(self, points: FloatArray, stylus: FloatArray) -> bool:
        """True when every leg of the tip polyline ``points`` is free for the assembly."""
        return all(self.translation_is_free(points[k], points[k + 1], stylus)
                   for k in range(len(points) - 1))

    def rotation(self, tip: FloatArray, start: FloatArray,
                 end: FloatArray) -> tuple[bool, FloatArray]:
        """Turn the head about its pivot from ``start`` to ``end`` (A, B in degrees, B within
        its range unless it may wrap), the machine standing still.

        Returns
        -------
        free : bool
            True when every part keeps its clearance throughout.
        tip : (3,) float
            Where the tip centre is after the turn.
        """
        delta = np.asarray(end, dtype=np.float64) - np.asarray(start, dtype=np.float64)
        if self.config.machine.b_wraps:
            delta[1] = (delta[1] + 180.0) % 360.0 - 180.0
        p = pivot(tip, self.frame.stylus(start), self.config)
        turn = float(np.radians(np.abs(delta).sum()))

        def stylus_at(u: float) -> FloatArray:
            result: FloatArray = self.frame.stylus(np.asarray(start) + u * delta)
            return result

        def tip_at(u: float) -> FloatArray:
            result: FloatArray = p + self.reach * stylus_at(u)
            return result

        present = {q.name for q in place_parts(tip, stylus_at(0.0), self.frame, self.config)}
        moving = tuple(n for n in MOVING_IN_ROTATION if n in present)
        place = {n: self._placer(n, tip_at, stylus_at) for n in moving}
        travel = {n: reach_from_pivot(n, self.config) * turn for n in moving}
        free = self._sweep(place, moving, travel)
        return free, tip_at(1.0)
