"""Where a cell's arms reach across the body: the boxes across the plane a far arm's poses
need (its openings), and what the other arm then keeps out of (its blocks).

The near arm cannot measure its own side's inner faces (its stylus would point back along
its ram); the far arm can, through its own side's openings. So each MP only the far arm
measures (screened with no keep-out: :func:`screen`) asks for claims: for every part of
its pose, the box it fills at the approach point, at the touch and lifted off the normal,
and the box it sweeps moving sideways under its pivot and back along the ram to its own
side (the way out: :mod:`planner.paths.exits`). The far arm may then enter the other side
of the plane inside those boxes (each part wholly inside one), and the near arm keeps out
of them grown by the gap (:func:`regions`).

Why the two machines stay apart: each may reach its own side short of half of
``plane_gap``, less the other's claims grown by ``arm_gap``, and its own claims less the
same. Its side and the other's are ``plane_gap`` apart (the plane); a point outside a box
grown by ``arm_gap`` is ``arm_gap`` away from it (the least distance the cell asks of the
two programs). The verifier's replay of each program against its own region (with
every part's clearance) proves it of the programs as planned; the cell measures the arms'
distance too.

Claims cost the near arm the MPs whose parts come within the gap of them (its own side's
outer face behind the same sheet, say): the claims kept gain the most MPs less what they
cost (:func:`choose_claims`); claims that meet the other arm's kept ones are left out, and
everything is assigned again under the final regions (:func:`assign`).

Written here, not taken from a library: the claims are boxes from this project's own part
model; the choice is a minimum cut by scipy's maximum flow.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import numpy.typing as npt
from scipy.sparse import csr_matrix
from scipy.sparse.csgraph import breadth_first_order, maximum_flow

from planner.arrays import FloatArray, IntArray
from planner.cell.layout import machine_config, part_extent
from planner.config import CellConfig, CellMachine, PlanConfig
from planner.geometry.bvh import BodyBVH, bvh_keep_out
from planner.machine import head_frame
from planner.machine.model import HeadFrame, Part, PartShape, place_parts
from planner.machine.sweep import SLENDER
from planner.paths.matrix import approach_points
from planner.points import MPSet
from planner.probe.pose import choose_poses
from planner.probe.touches import measuring_path
from planner.region import REGION_EXTENT, Region, RegionBox

SLACK = 1.0
"""mm every claim's box grows beyond its parts' own boxes (a part exactly at a face of
the box it must lie in is not safely inside it)."""

__all__ = ["SLACK", "Claim", "Reach", "assign", "cell_frame", "choose_claims", "regions", "screen"]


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
    parts : dict
        (s, i) to (k, 2, 3) float: each part's box in the cell frame (along, across, z),
        grown by its clearance, over the MP's measuring moves and lifted off the normal by
        one step.
    out : dict
        (s, i) to (k, 2, 3) float: each part's box moving from there sideways under its
        pivot, then back along the ram to its own side (unbounded that way).
    """

    can: npt.NDArray[np.bool_]
    parts: dict[tuple[int, int], FloatArray]
    out: dict[tuple[int, int], FloatArray]


def screen(bvh: BodyBVH, mps: MPSet, config: PlanConfig, cell: CellConfig,
           machines: tuple[CellMachine, CellMachine], region: tuple[Region | None, ...]
           = (None, None), which: tuple[IntArray, IntArray] | None = None) -> Reach:
    """Each machine's poses for the MPs (``which[s]``: only those for machine s, the rest
    not measured), each build in turn on what the ones before found no pose for, with
    ``region[s]`` kept out of by machine s (None: nothing).

    Returns
    -------
    Reach
    """
    n = len(mps)
    frame = cell_frame(cell)
    can = np.zeros((2, n), dtype=bool)
    parts: dict[tuple[int, int], FloatArray] = {}
    out: dict[tuple[int, int], FloatArray] = {}
    approach = approach_points(mps, config)
    lift = config.dummy_step * mps.normals
    for s, machine in enumerate(machines):
        asked = np.arange(n) if which is None else np.asarray(which[s], dtype=np.int64)
        cfg = machine_config(config, machine, region[s])
        head = head_frame(cfg.machine, mps.normals)
        sided = bvh.with_keep_out(bvh_keep_out(region[s]))
        own = -1.0 if s == 0 else 1.0  # towards the machine's own side along the normal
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
                lifted = approach[i] + lift[i]
                moves = measuring_path(mps[int(i)], cb).points  # touches, holes' walls too
                here = _boxes((*moves, approach[i], mps.positions[i], lifted), stylus, head,
                              cb, frame)
                moved = _boxes((lifted + lean,), stylus, head, cb, frame)
                way = np.stack([np.minimum(here[:, 0], moved[:, 0]),
                                np.maximum(here[:, 1], moved[:, 1])], axis=1)
                way[:, 1 if own > 0 else 0, 1] = own * REGION_EXTENT
                parts[s, int(i)], out[s, int(i)] = here, way
            can[s, left[found]] = True
            left = left[~found]
    return Reach(can, parts, out)


def _boxes(tips: tuple[FloatArray, ...], stylus: FloatArray, head: HeadFrame,
           config: PlanConfig, frame: FloatArray) -> FloatArray:
    """(k, 2, 3) float: each part's box in the cell frame over the tip at each of ``tips``,
    holding the planner's solid of it grown by its clearance
    (:func:`planner.machine.sweep.grown_solid`: a turned cylinder's or box's grown solid
    reaches further along an axis than the clearance)."""
    placed = [place_parts(tip, stylus, head, config) for tip in tips]
    out = []
    for k in range(len(placed[0])):
        extents = [part_extent(p[k], frame) for p in placed]
        grow = _growth(placed[0][k], frame)
        out.append([np.min([e[0] for e in extents], axis=0) - grow,
                    np.max([e[1] for e in extents], axis=0) + grow])
    return np.array(out)


def _growth(part: Part, frame: FloatArray) -> FloatArray:
    """(3,) float: how much further along each of the frame's axes the part's grown solid
    reaches than the part: its clearance times the grown dimensions' share of that axis."""
    c = part.clearance
    if part.shape == PartShape.SPHERE or (part.shape == PartShape.CYLINDER
                                          and part.name in SLENDER):
        full: FloatArray = np.full(3, c)  # a sphere, a capsule: the clearance all round
        return full
    axis = part.rotation[:, 2] @ frame
    if part.shape == PartShape.CYLINDER:
        out: FloatArray = c * (np.abs(axis) + np.sqrt(np.clip(1 - axis ** 2, 0.0, 1.0)))
        return out
    across = np.abs(part.rotation[:, 0] @ frame) + np.abs(part.rotation[:, 1] @ frame)
    boxed: FloatArray = c * (np.abs(axis) + across)
    return boxed


@dataclass(frozen=True)
class Claim:
    """The boxes (cell frame, (k, 2, 3)) machine ``side`` needs across the plane to measure
    MP ``mp`` from the other side."""

    side: int
    boxes: FloatArray
    mp: int

    def near(self, boxes: FloatArray, gap: float) -> bool:
        """True when any of ``boxes`` ((m, 2, 3)) comes within ``gap`` of any of its own."""
        return bool(_meet(self.boxes, boxes, gap).any())


def _meet(a: FloatArray, b: FloatArray, gap: float) -> npt.NDArray[np.bool_]:
    """(k, m) bool: which boxes of a ((k, 2, 3)) come within ``gap`` of which of b."""
    out: npt.NDArray[np.bool_] = np.all(
        (a[:, None, 0] < b[None, :, 1] + gap) & (a[:, None, 1] > b[None, :, 0] - gap), axis=2)
    return out


def choose_claims(reach: Reach, u: FloatArray, cell: CellConfig, margin: float
                  ) -> tuple[list[Claim], dict[int, str]]:
    """The claims worth their cost, and why each MP only the far arm measures was left out.

    Each MP only the far arm measures claims its parts' boxes (:class:`Reach`), grown by
    ``margin`` along the car and in z. The machine with more such MPs goes first; a claim
    of the other that comes within the gap of one of its kept claims is left out. Of each
    machine's claims the set kept gains the most MPs less those it costs the near arm (the
    near arm's MPs whose parts come within the gap of a kept claim): a maximum closure,
    found as a minimum cut (:func:`_most_gained`); where a claim gains no more than it
    costs, the near arm keeps its MPs.

    Parameters
    ----------
    reach : Reach
        With no keep-out.
    u : (n,) float
        Each MP's signed distance beyond the plane (negative: the first machine's side).
    cell : CellConfig
    margin : float
        mm each box grows along the car and in z (room for the moves in it).
    """
    gap = cell.arm_gap
    own = (u >= cell.plane_offset).astype(np.int64)
    grow = np.array([margin, 0.0, margin]) + SLACK
    claims: list[list[Claim]] = []
    for s in (0, 1):
        across = np.flatnonzero((own == 1 - s) & reach.can[s] & ~reach.can[1 - s])
        claims.append([Claim(s, np.concatenate([reach.parts[s, i], reach.out[s, i]])
                             + np.stack([-grow, grow]), i) for i in across.tolist()])
    kept: list[Claim] = []
    why: dict[int, str] = {}
    for s in sorted((0, 1), key=lambda k: -len(claims[k])):
        free = []
        for claim in claims[s]:
            if any(k.near(claim.boxes, gap) for k in kept):
                why[claim.mp] = "its reach across the body meets the other arm's"
            else:
                free.append(claim)
        cost = [_lost(c, reach, own, gap) for c in free]
        chosen = _most_gained(cost)
        for k, claim in enumerate(free):
            if k in chosen:
                kept.append(claim)
            else:
                why[claim.mp] = ("reaching across the body for it would cost the near arm "
                                 "as many MPs or more")
    return kept, why


def _most_gained(cost: list[set[int]]) -> set[int]:
    """The indices of the claims whose set gains the most (one MP each) less the MPs their
    costs add up to (one each, counted once), the smallest such set: the source side of a
    minimum cut (source to each claim 1, claim to each MP it costs unbounded, each MP to
    the sink 1; a project selection)."""
    free = {k for k, c in enumerate(cost) if not c}
    dear = [k for k, c in enumerate(cost) if c]
    if not dear:
        return free
    lost = sorted(set().union(*(cost[k] for k in dear)))
    where = {j: len(dear) + 1 + t for t, j in enumerate(lost)}
    sink = len(dear) + len(lost) + 1
    rows, cols, caps = [], [], []
    for t, k in enumerate(dear):
        rows.append(0)
        cols.append(t + 1)
        caps.append(1)
        for j in cost[k]:
            rows.append(t + 1)
            cols.append(where[j])
            caps.append(len(dear) + 1)
    for j in lost:
        rows.append(where[j])
        cols.append(sink)
        caps.append(1)
    capacity = csr_matrix((np.array(caps, dtype=np.int32), (rows, cols)),
                          shape=(sink + 1, sink + 1))
    flow = maximum_flow(capacity, 0, sink).flow
    residual = (capacity - flow).tocsr()
    residual.data = (residual.data > 0).astype(np.int32)
    residual.eliminate_zeros()
    reached = breadth_first_order(residual, 0, directed=True, return_predecessors=False)
    return free | {dear[t - 1] for t in reached.tolist() if 1 <= t <= len(dear)}


def _lost(claim: Claim, reach: Reach, own: npt.NDArray[np.int64], gap: float) -> set[int]:
    """The near arm's MPs whose parts come within the gap of the claim's boxes (the far
    arm may not take them: its own region lets it across only in its claims)."""
    near = 1 - claim.side
    return {i for i in np.flatnonzero((own == near) & reach.can[near]).tolist()
            if claim.near(reach.parts[near, i], gap)}


def regions(claims: list[Claim], cell: CellConfig, offset: float) -> tuple[Region, Region]:
    """What each machine keeps out of: the plane's other side from half the gap short of
    it but for its own claims (openings), and the other machine's claims grown by
    ``arm_gap`` (blocks), in each region's own frame (the second's normal and axis flipped)."""
    half, gap = cell.plane_gap / 2, cell.arm_gap
    n = cell.unit_normal
    mine = [np.concatenate([c.boxes for c in claims if c.side == s]) if any(
        c.side == s for c in claims) else np.empty((0, 2, 3)) for s in (0, 1)]
    flip = np.diag([-1.0, -1.0, 1.0])  # (along, across, z) in the second region's frame

    def boxes(corners: FloatArray, grow: float, flipped: bool) -> list[RegionBox]:
        out = []
        for lo, hi in corners:
            lo, hi = lo - grow, hi + grow
            if flipped:
                lo, hi = np.minimum(flip @ lo, flip @ hi), np.maximum(flip @ lo, flip @ hi)
            lo, hi = np.clip(lo, -REGION_EXTENT, REGION_EXTENT), np.clip(
                hi, -REGION_EXTENT, REGION_EXTENT)
            out.append(RegionBox(along=(lo[0], hi[0]), across=(lo[1], hi[1]),
                                 height=(lo[2], hi[2])))
        return out

    first = Region(normal=n, offset=offset - half, openings=boxes(mine[0], 0.0, False),
                   blocks=boxes(mine[1], gap, False))
    second = Region(normal=(-n[0], -n[1], -n[2]), offset=-(offset + half),
                    openings=boxes(mine[1], 0.0, True), blocks=boxes(mine[0], gap, True))
    return first, second


def assign(reach: Reach, u: FloatArray, offset: float) -> IntArray:
    """(n,) int: the machine each MP goes to under the final regions (``reach`` screened
    with them): the one that measures it, its own side's when both do or neither does."""
    own = (u >= offset).astype(np.int64)
    k = np.arange(len(u))
    only_other = ~reach.can[own, k] & reach.can[1 - own, k]
    out: IntArray = np.where(only_other, 1 - own, own)
    return out
