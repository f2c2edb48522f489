"""Where a cell's arms reach across the body: zones along the car in which the boundary
between the two machines moves to the far side, and the regions each machine keeps out of.

The near arm cannot measure its own side's inner faces (its stylus would point back along
its ram); the far arm can, through its own side's openings. So the MPs only the far arm
measures (screened with no keep-out: :func:`screen`) each ask for a box across the plane,
along the car and in height, where the boundary lies beyond what the far arm's parts reach
(:func:`choose_zones`). The boundary is then a height field over (along, z): a zone's offset
inside it, the plane's elsewhere. Each machine keeps out of every tile of it grown by half
the gap, beyond that tile's offset less (or plus) half the gap (:func:`regions`).

Why the two machines stay ``plane_gap`` apart: take p of the first machine and q of the
second less than the gap apart. Their midpoint's (along, z) lies in some tile, within half
the gap of both; both keep-outs hold that tile grown by half the gap, so p lies short of its
offset by half the gap and q beyond it by as much, and their distance along the normal alone
is the gap. The verifier's replay of each program against its own region (with every part's
clearance) proves it of the programs as planned; the cell measures the arms' distance too.

A zone costs the near arm what it would have measured across it beyond the zone's offset:
a zone is kept only when it gains more MPs than it loses, zones of the two arms that overlap
keep the larger, and everything is assigned again under the final regions (:func:`assign`).
Written here, not taken from a library: the zones are boxes from this project's own part
model, chosen by a few counts.
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass

import numpy as np
import numpy.typing as npt

from planner.arrays import FloatArray, IntArray
from planner.cell.layout import machine_config, part_extent
from planner.config import CellConfig, CellMachine, PlanConfig
from planner.geometry.bvh import BodyBVH, bvh_keep_out
from planner.machine import head_frame
from planner.machine.model import HeadFrame, place_parts
from planner.paths.matrix import approach_points
from planner.points import MPSet
from planner.probe.pose import choose_poses
from planner.region import REGION_EXTENT, Region, RegionPiece

__all__ = ["Reach", "Zone", "assign", "cell_frame", "choose_zones", "regions", "screen"]


def cell_frame(cell: CellConfig) -> FloatArray:
    """(3, 3) float: the cell's frame, columns along the car (normal x z), the plane's unit
    normal and z (a :class:`planner.region.Region`'s with the cell's normal)."""
    n = np.asarray(cell.unit_normal, dtype=np.float64)
    return np.column_stack([np.cross(n, [0.0, 0.0, 1.0]), n, [0.0, 0.0, 1.0]])


@dataclass(frozen=True)
class Reach:
    """What each machine can measure with nothing else in the cell, MP by MP.

    Attributes
    ----------
    can : (2, n) bool
        Machine s finds a free pose (of some build) for MP i.
    low, high : (2, n, 3) float
        The cell frame's box (along, across, z) of every part of that pose, at the approach
        point and at the touch, each grown by its clearance (NaN where ``can`` is False).
    out_low, out_high : (2, n, 3) float
        The same box with the tip moved under its pivot across the ram as well (the way
        out of a far arm's pose: :meth:`planner.paths.legs.LegPlanner._envelope_routes`).
    """

    can: npt.NDArray[np.bool_]
    low: FloatArray
    high: FloatArray
    out_low: FloatArray
    out_high: FloatArray


def screen(bvh: BodyBVH, mps: MPSet, config: PlanConfig, cell: CellConfig,
           machines: tuple[CellMachine, CellMachine], region: tuple[Region | None, ...]
           = (None, None), which: IntArray | None = None) -> Reach:
    """Each machine's poses for the MPs (``which``: only those, the rest not measured),
    each build in turn on what the ones before found no pose for, with ``region[s]`` kept
    out of by machine s (None: nothing).

    Returns
    -------
    Reach
    """
    n = len(mps)
    frame = cell_frame(cell)
    can = np.zeros((2, n), dtype=bool)
    low, high = np.full((2, n, 3), np.nan), np.full((2, n, 3), np.nan)
    out_low, out_high = np.full((2, n, 3), np.nan), np.full((2, n, 3), np.nan)
    approach = approach_points(mps, config)
    asked = np.arange(n) if which is None else np.asarray(which, dtype=np.int64)
    for s, machine in enumerate(machines):
        cfg = machine_config(config, machine, region[s])
        head = head_frame(cfg.machine, mps.normals)
        sided = bvh.with_keep_out(bvh_keep_out(region[s]))
        left = asked
        for build in config.probes:
            if not len(left):
                break
            cb = cfg.for_build(build)
            poses = choose_poses(approach[left], mps.normals[left], cb, sided, head,
                                 MPSet([mps[int(i)] for i in left]))
            found = np.array([p.accessible for p in poses], dtype=bool)
            for i, pose in zip(left[found], [p for p in poses if p.accessible], strict=True):
                stylus = head.stylus(np.asarray(pose.angles))
                back = -cb.probe.reach * stylus
                lean = back - float(back @ head.ram) * head.ram
                tips = (approach[i], mps.positions[i])
                low[s, i], high[s, i] = _box(tips, stylus, head, cb, frame)
                out = _box((approach[i] + lean,), stylus, head, cb, frame)
                out_low[s, i] = np.minimum(low[s, i], out[0])
                out_high[s, i] = np.maximum(high[s, i], out[1])
            can[s, left[found]] = True
            left = left[~found]
    return Reach(can, low, high, out_low, out_high)


def _box(tips: tuple[FloatArray, ...], stylus: FloatArray, head: HeadFrame, config: PlanConfig,
         frame: FloatArray) -> tuple[FloatArray, FloatArray]:
    """(3,) float each: the cell frame's box of every part, grown by its clearance, with
    the tip at each of ``tips``."""
    box = [(*part_extent(p, frame), p.clearance) for tip in tips
           for p in place_parts(tip, stylus, head, config)]
    return (np.min([lo - c for lo, _, c in box], axis=0),
            np.max([hi + c for _, hi, c in box], axis=0))


@dataclass(frozen=True)
class Zone:
    """A box across the plane where machine ``side`` reaches to the far side for one MP:
    along the car from ``low[0]`` to ``high[0]`` and in z from ``low[1]`` to ``high[1]``,
    the boundary beyond ``offset`` along the normal (below it for the second machine, above
    it for the first)."""

    side: int
    low: FloatArray
    high: FloatArray
    offset: float
    mp: int

    def overlaps(self, low: FloatArray, high: FloatArray, gap: float = 0.0) -> bool:
        """True when the (along, z) box ``low``..``high`` comes within ``gap`` of it."""
        return bool(np.all(low < self.high + gap) and np.all(high > self.low - gap))

    def allows(self, other: Zone) -> bool:
        """True when another machine's zone leaves room for this one where they meet."""
        first, second = (self, other) if self.side == 0 else (other, self)
        return first.offset <= second.offset


def choose_zones(reach: Reach, u: FloatArray, cell: CellConfig, margin: float
                 ) -> tuple[list[Zone], dict[int, str]]:
    """The zones worth their cost, and why each MP only the far arm measures was left out.

    Each MP only the far arm measures asks for a zone: its pose box grown by ``margin``.
    Overlapping zones of one machine form a group; a zone costing the near arm nothing is
    kept, the rest of a group only when it gains more MPs than it costs. The largest groups
    go first; a zone meeting a kept zone of the other machine it leaves no room is dropped.

    Parameters
    ----------
    reach : Reach
        With no keep-out.
    u : (n,) float
        Each MP's signed distance beyond the plane (negative: the first machine's side).
    cell : CellConfig
    margin : float
        mm each MP's box grows along the car and in z (room for the moves into it).
    """
    half = cell.plane_gap / 2
    own = (u >= cell.plane_offset).astype(np.int64)
    groups = []
    for s in (0, 1):
        across = np.flatnonzero((own == 1 - s) & reach.can[s] & ~reach.can[1 - s])
        groups += _groups([_zone(s, int(i), reach, margin, half) for i in across])
    groups.sort(key=lambda g: -len(g))
    kept: list[Zone] = []
    why: dict[int, str] = {}
    for group in groups:
        free = []
        for zone in group:
            if any(k.side != zone.side and k.overlaps(zone.low, zone.high, cell.plane_gap)
                   and not zone.allows(k) for k in kept):
                why[zone.mp] = "its reach across the body meets the other arm's"
            else:
                free.append(zone)
        cost = {z.mp: set(_lost(z, reach, own, half).tolist()) for z in free}
        dear = [z for z in free if cost[z.mp]]
        lost = set().union(*(cost[z.mp] for z in dear)) if dear else set()
        kept += [z for z in free if not cost[z.mp]]
        if len(lost) < len(dear):
            kept += dear
            continue
        for z in dear:
            why[z.mp] = (f"reaching across the body for it would cost the near arm "
                         f"{len(lost)} MPs")
    return kept, why


def _zone(side: int, i: int, reach: Reach, margin: float, half: float) -> Zone:
    """Machine ``side``'s zone for MP i: its pose box grown by ``margin`` along the car and
    in z, the boundary half the gap beyond the parts' reach across."""
    lo, hi = reach.out_low[side, i], reach.out_high[side, i]
    offset = lo[1] - half if side == 1 else hi[1] + half
    return Zone(side, lo[[0, 2]] - margin, hi[[0, 2]] + margin, float(offset), i)


def _groups(zones: list[Zone]) -> list[list[Zone]]:
    """The zones in groups that overlap, one after another."""
    groups: list[list[Zone]] = []
    for zone in zones:
        touching = [g for g in groups if any(z.overlaps(zone.low, zone.high) for z in g)]
        merged = [zone] + [z for g in touching for z in g]
        groups = [g for g in groups if all(g is not t for t in touching)] + [merged]
    return groups


def _lost(zone: Zone, reach: Reach, own: npt.NDArray[np.int64], half: float) -> IntArray:
    """The near arm's MPs that the zone takes from it: their box meets the zone's grown by
    half the gap and reaches past its offset (the far arm may not take them: its own
    region lets it across the plane only in its zones)."""
    near = 1 - zone.side
    mine = np.flatnonzero((own == near) & reach.can[near])
    lo, hi = reach.low[near][mine], reach.high[near][mine]
    meets = (np.all(lo[:, [0, 2]] < zone.high + half, axis=1)
             & np.all(hi[:, [0, 2]] > zone.low - half, axis=1))
    past = (hi[:, 1] > zone.offset - half) if near == 0 else (lo[:, 1] < zone.offset + half)
    out: IntArray = mine[meets & past]
    return out


def regions(zones: list[Zone], cell: CellConfig, offset: float) -> tuple[Region, Region]:
    """What each machine keeps out of: the height field of the zones' offsets (the plane's
    at ``offset`` elsewhere), each tile grown by half the gap, beyond its offset less half
    the gap for the first machine and short of it plus half the gap for the second."""
    half = cell.plane_gap / 2
    tiles = _tiles(zones, offset)
    n = cell.unit_normal
    first = [RegionPiece(along=_grown(a, half), height=_grown(z, half), offset=o - half)
             for a, z, o in tiles]
    # the second machine's region has the normal flipped: its axis along the car too
    second = [RegionPiece(along=_grown((-a[1], -a[0]), half), height=_grown(z, half),
                          offset=-(o + half)) for a, z, o in tiles]
    return (Region(normal=n, pieces=first),
            Region(normal=(-n[0], -n[1], -n[2]), pieces=second))


def _grown(span: tuple[float, float], by: float) -> tuple[float, float]:
    return (max(span[0] - by, -REGION_EXTENT), min(span[1] + by, REGION_EXTENT))


def _tiles(zones: list[Zone], offset: float
           ) -> list[tuple[tuple[float, float], tuple[float, float], float]]:
    """The height field as tiles ((along), (z), offset): a grid on every zone's edges, each
    cell's offset the zones' over it (the first machine's: the highest; the second's: the
    lowest; the plane's where none is), cells alike merged along the car, then rows alike
    merged in z."""
    e = REGION_EXTENT
    ca = sorted({e, -e, *(float(c) for z in zones for c in (z.low[0], z.high[0]))})
    cz = sorted({e, -e, *(float(c) for z in zones for c in (z.low[1], z.high[1]))})
    strips: list[tuple[float, float, list[tuple[float, float, float]]]] = []
    for z0, z1 in itertools.pairwise(cz):
        over = [z for z in zones if z.low[1] < z1 and z.high[1] > z0]
        row: list[tuple[float, float, float]] = []
        for a0, a1 in itertools.pairwise(ca):
            here = [z for z in over if z.low[0] < a1 and z.high[0] > a0]
            firsts = [z.offset for z in here if z.side == 0]
            seconds = [z.offset for z in here if z.side == 1]
            # where both meet, the first's need (the second's allows it: Zone.allows)
            o = max(firsts) if firsts else min(seconds) if seconds else offset
            if row and row[-1][2] == o:
                row[-1] = (row[-1][0], a1, o)
            else:
                row.append((a0, a1, o))
        if strips and strips[-1][2] == row:
            strips[-1] = (strips[-1][0], z1, row)
        else:
            strips.append((z0, z1, row))
    return [((a0, a1), (z0, z1), o) for z0, z1, row in strips for a0, a1, o in row]


def assign(reach: Reach, u: FloatArray, cell: CellConfig, offset: float) -> IntArray:
    """(n,) int: the machine each MP goes to under the final regions (``reach`` screened
    with them): the one that measures it, its own side's when both do or neither does."""
    own = (u >= offset).astype(np.int64)
    only_other = ~reach.can[own, np.arange(len(u))] & reach.can[1 - own, np.arange(len(u))]
    out: IntArray = np.where(only_other, 1 - own, own)
    return out
