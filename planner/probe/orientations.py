"""Head orientations chosen together with the sequence (issue 13, first step).

Each MP gets candidate orientations: its closest free one (the fixed rule's choice) and
every orientation of a palette (the fixed rule's orientations and a few touch-cone covers)
that is free for it. The planner first finds a tour on an optimistic matrix (each pair's
least rotation over their candidates, :func:`least_rotation`), which groups MPs that can
share an orientation; for a given order the orientation of every MP is then chosen exactly
by dynamic programming over the tour (layers of candidates, O(n k^2)), and the planner
alternates that assignment with re-sequencing on the matrix it gives.

Written here, not taken from a library: the assignment is a shortest path through layered
candidates with this project's rotation model, and the cover is a greedy set cover over the
index grid; neither is a packaged algorithm with this cost model.
"""

from __future__ import annotations

import itertools
from collections import Counter
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
import numpy.typing as npt

from planner.arrays import FloatArray, IntArray
from planner.config import PlanConfig
from planner.geometry.bvh import BodyBVH
from planner.machine import HeadFrame
from planner.machine.sweep import AssemblySweep
from planner.parallel import map_in_workers
from planner.points import MPSet
from planner.probe.head import direction_of, index_grid, rotation_time
from planner.probe.pose import Pose, ProbeShape, in_travel, measuring_moves_free
from planner.probe.touches import measuring_path, touch_cone
from planner.tolerances import tol


def cone_cover(normals: FloatArray, dirs: FloatArray, limit_deg: float) -> IntArray:
    """A small set of grid orientations such that every MP has one within ``limit_deg``
    (greedy set cover: each step takes the orientation that serves most MPs not yet
    served). MPs no orientation serves are left out of the cover.

    Parameters
    ----------
    normals : (n, 3) float
    dirs : (g, 3) float
        Stylus directions of the index grid.
    limit_deg : float

    Returns
    -------
    (c,) int
        Grid indices, in the order they were taken.
    """
    serves = (-normals @ dirs.T) >= np.cos(np.radians(limit_deg)) - tol.cosine  # (n, g)
    left = serves.any(axis=1)
    chosen: list[int] = []
    while left.any():
        gain = serves[left].sum(axis=0)
        g = int(np.argmax(gain))
        chosen.append(g)
        left &= ~serves[:, g]
    return np.array(chosen, dtype=np.int64)


COVER_LIMITS = (1.0, 2 / 3, 4 / 9)
"""Touch-cone covers drawn into the palette, as fractions of ``probe.max_touch_angle``: a
cover at the full limit gives the fewest orientations, the tighter ones orientations that
suit MPs the wide cover serves only at the cone's edge (where the pose is often blocked)."""


FEATURE_COVER = 16.0
"""deg: the cone of the holes' and slots' own cover in the palette, within what clears a rim
(about 20 deg with the defaults' 1 mm sheet, less in thicker ones)."""

POOL_MIN_MPS = 300
"""Fewer MPs than this have their candidate poses checked in this process: a pool's start
costs one to three seconds, an MP's candidates some 5 ms (136 of the example's MPs in 0.61 s)."""


@dataclass(frozen=True)
class Candidates:
    """Per MP, the orientations it may be measured in, the fixed rule's first.

    Attributes
    ----------
    poses : list of list of Pose
        ``poses[i]`` for MP i (empty when it is inaccessible).
    palette : (c, 2) float
        The (A, B) orientations the candidates were drawn from.
    """

    poses: list[list[Pose]]
    palette: FloatArray

    @property
    def counts(self) -> list[int]:
        """Candidates per MP."""
        return [len(p) for p in self.poses]


def orientation_palette(mps: MPSet, fixed: Sequence[Pose], config: PlanConfig,
                        frame: HeadFrame) -> FloatArray:
    """The orientations every MP's candidates are drawn from: those of greedy touch-cone
    covers at :data:`COVER_LIMITS` of the touch limit and of one over the holes and slots at
    :data:`FEATURE_COVER`, then those the fixed rule gives some
    MP (each is free somewhere), the ones it gives most MPs first, to at most
    ``config.orientation_palette_size`` in all.

    A whole body's fixed rule uses hundreds of orientations (447 at 4,996 DrivAer MPs against
    52 and 80 on the example), most for one MP or a few; checking every MP in all of them
    took most of the plan's time, and an orientation few MPs take groups few.

    Returns
    -------
    (c, 2) float
        (A, B) in degrees, sorted.
    """
    probe = config.probe
    grid = index_grid(probe)
    dirs = frame.stylus(grid)
    picked: dict[tuple[float, float], None] = {}  # insertion-ordered: covers first
    for g in COVER_LIMITS:
        for a, b in grid[cone_cover(mps.normals, dirs, g * probe.max_touch_angle)]:
            picked[(float(a), float(b))] = None
    # holes and slots take a stylus near their axis (what clears the rim): a cover of
    # their own, so groups of them share an orientation they can all use
    features = np.array([mp.type.is_feature for mp in mps], dtype=bool)
    if features.any() and config.openings == "modelled":
        cone = min(FEATURE_COVER, *(touch_cone(mp, config) for mp in mps if mp.type.is_feature))
        for a, b in grid[cone_cover(mps.normals[features], dirs, cone)]:
            picked[(float(a), float(b))] = None
    used = Counter(p.angles for p in fixed if p.angles is not None)
    for angles, _ in sorted(used.items(), key=lambda item: (-item[1], item[0])):
        picked[angles] = None
    kept = list(picked)[:config.orientation_palette_size]
    return np.array(sorted(kept), dtype=np.float64).reshape(-1, 2)


def orientation_candidates(approach: FloatArray, mps: MPSet, fixed: Sequence[Pose],
                           config: PlanConfig, bvh: BodyBVH, frame: HeadFrame,
                           workers: int = 1,
                           progress: Callable[[float], None] | None = None) -> Candidates:
    """The fixed pose of every accessible MP, plus each palette orientation
    (:func:`orientation_palette`) within its touch cone and the machine's travel whose
    whole probe is free at the approach point and on the MP's measuring moves.

    Parameters
    ----------
    approach : (n, 3) float
        Approach points Q_i.
    mps : MPSet
    fixed : sequence of Pose
        The fixed rule's poses (:func:`planner.probe.pose.choose_poses`).
    config : PlanConfig
    bvh : BodyBVH
    frame : HeadFrame
    workers : int
        Processes for the pose checks.
    progress : callable, optional
        Called with the share of the MPs checked, as their chunks come in.

    Returns
    -------
    Candidates
    """
    palette = orientation_palette(mps, fixed, config, frame)
    state = {"approach": approach, "mps": mps, "fixed": list(fixed), "config": config,
             "bvh": bvh, "frame": frame, "palette": palette}
    # chunks of about 50 MPs (at least four per worker): progress moves at scale
    if len(mps) < POOL_MIN_MPS:
        workers = 1
    pieces = max(min(len(mps), 4 * workers), len(mps) // 50) if workers > 1 else 1
    chunks = [c for c in np.array_split(np.arange(len(mps)), pieces) if len(c)]
    found: list[list[Pose]] = []
    for chunk in map_in_workers(_candidate_chunk, chunks, state, workers):
        found += chunk
        if progress is not None:
            progress(len(found) / len(mps))
    return Candidates(found, palette)


def _candidate_chunk(state: Mapping[str, Any], chunk: IntArray) -> list[list[Pose]]:
    config: PlanConfig = state["config"]
    mps: MPSet = state["mps"]
    bvh: BodyBVH = state["bvh"]
    frame: HeadFrame = state["frame"]
    palette: FloatArray = state["palette"]
    probe = config.probe
    dirs = frame.stylus(palette)
    shape = ProbeShape(config, frame)
    sweep = AssemblySweep(bvh, config, frame)
    reach = probe.reach
    b_values = sorted({float(b) for a, b in palette if abs(a) > tol.angle_deg})
    out: list[list[Pose]] = []
    for i in chunk.tolist():
        pose: Pose = state["fixed"][i]
        q = state["approach"][i]
        if not pose.accessible:
            out.append([])
            continue
        cosines = -dirs @ mps.normals[i]
        path = measuring_path(mps[i], config)  # the same moves in every orientation
        limit = np.cos(np.radians(touch_cone(mps[i], config))) - tol.cosine
        found = [pose]
        for g in np.flatnonzero(cosines >= limit).tolist():
            angles = (float(palette[g, 0]), float(palette[g, 1]))
            if angles == pose.angles:
                continue
            if not in_travel((q - reach * dirs[g])[None], config.machine)[0]:
                continue
            if bvh.any_collides(shape.place(q, dirs[g])):
                continue
            if measuring_moves_free(mps[i], dirs[g], sweep, config, path):
                touch = float(np.degrees(np.arccos(min(float(cosines[g]), 1.0))))
                found.append(Pose(angles, touch))
        out.append(with_held_b(found, b_values))
    return out


def with_held_b(poses: Sequence[Pose], b_values: Sequence[float]) -> list[Pose]:
    """``poses`` and, for one at A = 0, the same pose at every B of ``b_values``.

    At A = 0 the stylus lies on the B axis, so B does not change where it points (nor, in
    this model, the probe's shape): the head may keep the B it comes with. Offering every B
    the palette turns to lets the assignment price that exactly (the best B to hold lies
    between the B before and the B after, both palette values), where a single (0, 0) made
    a turn from (22.5, -165) through A = 0 and back cost B's 165 deg twice.

    Parameters
    ----------
    poses : sequence of Pose
    b_values : sequence of float
        B angles, deg.

    Returns
    -------
    list of Pose
        ``poses`` first, in their order.
    """
    out = list(poses)
    have = {p.angles for p in poses}
    for p in poses:
        if p.angles is None or abs(p.angles[0]) > tol.angle_deg:
            continue
        for b in b_values:
            if (p.angles[0], b) not in have:
                out.append(Pose((p.angles[0], b), p.angle_to_normal))
                have.add((p.angles[0], b))
    return out


class Turns:
    """Rotation times between the orientations of a set of candidates, tabled once: the
    local searches look them up for every place of every MP (computing |dA| + |dB| there
    took most of their time)."""

    def __init__(self, choices: Sequence[Sequence[Pose]], extra: Sequence[tuple[float, float]],
                 config: PlanConfig) -> None:
        keys = sorted({p.angles for c in choices for p in c if p.angles is not None}
                      | set(extra))
        self.index = {a: k for k, a in enumerate(keys)}
        table = np.array(keys, dtype=np.float64)
        self.time = rotation_time(table[:, None, :], table[None, :, :], config)  # (P, P)

    def of(self, angles: Sequence[tuple[float, float]]) -> IntArray:
        """Table indices of ``angles``."""
        return np.array([self.index[a] for a in angles], dtype=np.int64)


def least_rotation(choices: Sequence[Sequence[Pose]], home_angles: tuple[float, float],
                   config: PlanConfig) -> FloatArray:
    """The rotation time between every two MPs, each in whichever of its candidates makes
    it least (an optimistic matrix: a tour on it groups MPs that can share an orientation,
    and the exact assignment then prices it).

    Parameters
    ----------
    choices : sequence of sequences of Pose
        Per MP its candidates (empty: inaccessible).
    home_angles : (A, B)
    config : PlanConfig

    Returns
    -------
    (n + 1, n + 1) float
        Home first; inf to and from MPs without candidates; 0 on the diagonal.
    """
    turns = Turns(choices, [home_angles], config)
    between, index = turns.time, turns.index  # (P, P) over the distinct angles
    member = np.zeros((len(choices) + 1, len(index)), dtype=bool)
    member[0, index[home_angles]] = True
    for i, c in enumerate(choices):
        member[i + 1, [index[p.angles] for p in c if p.angles is not None]] = True
    # a pair's least rotation depends only on the two candidate sets, and MPs with like
    # normals share theirs: the table is over distinct sets (a few thousand at 5,000 MPs),
    # each step a set's rows only (one (n, P, P) array took 1.6 GB and a loop over every
    # MP's targets minutes)
    sets, which = np.unique(member, axis=0, return_inverse=True)
    start = np.array([between[row].min(axis=0) if row.any() else np.full(len(index), np.inf)
                      for row in sets])  # (S, P): from each set, the least to every angle
    table = np.full((len(sets), len(sets)), np.inf)
    for u, row in enumerate(sets):
        if row.any():
            table[:, u] = start[:, row].min(axis=1)
    which = np.ravel(which)
    out: FloatArray = table[which[:, None], which[None, :]]
    np.fill_diagonal(out, 0.0)
    return out


def rotation_bound(choices: Sequence[Sequence[Pose]], home_angles: tuple[float, float],
                   config: PlanConfig) -> float:
    """A lower bound on the rotation time of any tour from home and back through every MP
    with candidates, each in any of them.

    A starts and ends at home's, so it travels at least twice as far as the largest A some
    MP cannot be measured below (and below home's, likewise); so does B when it may not
    wrap, over the range from the largest of the MPs' least B to the smallest of their
    greatest (an MP with an A = 0 candidate leaves B free). Each turn also pauses: at least
    two when anything turns. (A pair-by-pair bound misses this: neighbours can always share
    an orientation, but the head still has to reach the MPs at the ends of the ranges.)

    Parameters
    ----------
    choices : sequence of sequences of Pose
        Per MP its candidates (empty: inaccessible, left out).
    home_angles : (A, B)
    config : PlanConfig

    Returns
    -------
    float
        Seconds.
    """
    a0, b0 = home_angles
    a_hi, a_lo, b_hi, b_lo = a0, a0, b0, b0
    for c in choices:
        angles = np.array([p.angles for p in c if p.angles is not None], dtype=np.float64)
        if not len(angles):
            continue
        a_hi, a_lo = max(a_hi, float(angles[:, 0].min())), min(a_lo, float(angles[:, 0].max()))
        if not (np.abs(angles[:, 0]) <= tol.angle_deg).any():
            b_hi, b_lo = max(b_hi, float(angles[:, 1].min())), min(b_lo, float(angles[:, 1].max()))
    travel = 2 * (a_hi - a_lo)
    if not config.machine.b_wraps:
        travel += 2 * (b_hi - b_lo)
    if travel <= tol.angle_deg:
        return 0.0
    return travel / config.angular_speed + 2 * config.rotation_pause


def pose_cost(poses: Sequence[Pose], config: PlanConfig) -> float:
    """What the poses of a tour's MPs add to the joint objective besides time, s: every
    touch's :func:`touch_cost` and the :func:`direction_cost` of their directions."""
    return sum(touch_cost(p, config) for p in poses) + direction_cost(poses, config)


def direction_cost(poses: Sequence[Pose], config: PlanConfig) -> float:
    """What the probe directions of ``poses`` cost in the joint objective, s:
    ``direction_weight`` per distinct direction."""
    if not config.direction_weight:
        return 0.0
    used = {direction_of(p.angles) for p in poses if p.angles is not None}
    return config.direction_weight * len(used)


def touch_cost(pose: Pose, config: PlanConfig) -> float:
    """What a touch's lean costs in the joint objective, s: ``touch_angle_weight`` per degree
    beyond ``preferred_touch_angle``."""
    lean = max(0.0, pose.angle_to_normal - config.preferred_touch_angle)
    return config.touch_angle_weight * lean


def assign_orientations(tour: Sequence[int], choices: Sequence[Sequence[Pose]],
                        home_angles: tuple[float, float], config: PlanConfig) -> list[int]:
    """The candidate index of every MP on ``tour`` that minimises the tour's rotation time
    plus every touch's :func:`touch_cost` (exact, by dynamic programming over the layers of
    candidates).

    Parameters
    ----------
    tour : sequence of int
        Matrix nodes from home (0), MPs as 1 + their index; the tour returns to home.
    choices : sequence of sequences of Pose
        ``choices[i]``: MP i's candidates (non-empty for every MP on the tour).
    home_angles : (A, B)
    config : PlanConfig

    Returns
    -------
    list of int
        Per MP on the tour, in tour order, the index into its candidates.
    """
    stops = [int(v) - 1 for v in tour if v != 0]
    if not stops:
        return []
    home = np.asarray(home_angles, dtype=np.float64)[None]
    angles = [np.array([p.angles for p in choices[i]], dtype=np.float64) for i in stops]
    lean = [np.array([touch_cost(p, config) for p in choices[i]]) for i in stops]
    cost = rotation_time(home[:, None, :], angles[0][None, :, :], config)[0] + lean[0]
    back: list[npt.NDArray[np.int64]] = []
    for k, (prev, cur) in enumerate(itertools.pairwise(angles), start=1):
        step = cost[:, None] + rotation_time(prev[:, None, :], cur[None, :, :], config)
        back.append(np.argmin(step, axis=0))
        cost = step.min(axis=0) + lean[k]
    cost = cost + rotation_time(angles[-1][:, None, :], home[None, :, :], config)[:, 0]
    pick = [int(np.argmin(cost))]
    for b in reversed(back):
        pick.append(int(b[pick[-1]]))
    return pick[::-1]
