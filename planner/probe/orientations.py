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
from planner.sequencing.stop import passed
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
    reach = probe.stylus_length + probe.body_length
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
    turns = _Turns(choices, [home_angles], config)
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


def improve(tour: Sequence[int], chosen: Sequence[Pose], choices: Sequence[Sequence[Pose]],
            translation: FloatArray, home_angles: tuple[float, float],
            config: PlanConfig, deadline: float | None = None
            ) -> tuple[list[int], list[Pose]]:
    """:func:`move_runs`, then :func:`reinsert`: runs, then single MPs, moved to better
    places and orientations (parameters and returns as theirs)."""
    order, poses = move_runs(tour, chosen, choices, translation, home_angles, config,
                             deadline=deadline)
    return reinsert(order, poses, choices, translation, home_angles, config,
                    deadline=deadline)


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


class _Turns:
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


NEAR_PLACES = 40
"""Nodes an MP is tried next to in :func:`reinsert`: its nearest on the tour."""


NEAR_BLOCK = 256
"""Rows of the tour's translation :func:`nearest_on_tour` takes at a time (at 5,000 nodes the
whole (n, n) sum and its partition took 0.6 GB at once)."""


def nearest_on_tour(translation: FloatArray, nodes: IntArray, places: int) -> IntArray:
    """Each node's nearest other nodes of ``nodes`` by translation both ways (there and
    back summed), in blocks of :data:`NEAR_BLOCK` rows.

    Parameters
    ----------
    translation : (N, N) float
        Translation time between nodes (inf where no local path).
    nodes : (n,) int
        The nodes, distinct.
    places : int
        How many each (``n`` when larger).

    Returns
    -------
    (n, min(places, n)) int
        Row k: nodes nearest ``nodes[k]``, in no particular order (a partition, not a
        sort). A node counts itself at inf, as far as the nodes it has no local path to or
        from: it is among its own nearest only when fewer than ``places`` others are finite.
    """
    places = min(places, len(nodes))
    nearest = np.empty((len(nodes), places), dtype=np.int64)
    for lo in range(0, len(nodes), NEAR_BLOCK):
        rows = nodes[lo:lo + NEAR_BLOCK]
        both = translation[np.ix_(rows, nodes)] + translation[np.ix_(nodes, rows)].T
        both[np.arange(len(rows)), np.arange(lo, lo + len(rows))] = np.inf  # not itself
        nearest[lo:lo + len(rows)] = nodes[np.argpartition(both, places - 1,
                                                           axis=1)[:, :places]]
    return nearest


def reinsert(tour: Sequence[int], chosen: Sequence[Pose],
             choices: Sequence[Sequence[Pose]], translation: FloatArray,
             home_angles: tuple[float, float], config: PlanConfig,
             passes: int = 10, deadline: float | None = None
             ) -> tuple[list[int], list[Pose]]:
    """A local search that moves MPs and changes their orientation in one step: each MP in
    turn is taken out of the tour and put back where, in whichever of its candidates, the
    tour's time (translation plus rotation) plus its touch cost grows least; it moves when
    that is cheaper than where it was. Passes repeat until none moves an MP.

    The alternation of exact assignment and re-sequencing cannot make this move: an MP
    measured among the wrong neighbours costs two turns, and neither its orientation alone
    nor its place alone removes them.

    Parameters
    ----------
    tour : sequence of int
        Matrix nodes from home (0).
    chosen : sequence of Pose
        Per MP, the pose it has now (those off the tour are left as they are).
    choices : sequence of sequences of Pose
        Per MP, its candidates.
    translation : (n + 1, n + 1) float
        Translation time between nodes (inf where no local path).
    home_angles : (A, B)
    config : PlanConfig
    passes : int
        Most passes.
    deadline : float, optional
        ``time.monotonic()`` at which the search stops where it is (its moves so far kept).

    Returns
    -------
    tour : list of int
    chosen : list of Pose
    """
    order = [int(v) for v in tour]
    poses = list(chosen)
    turns = _Turns(choices, [home_angles, *(p.angles for p in poses if p.angles is not None)],
                   config)
    at = np.zeros(len(poses) + 1, dtype=np.int64)  # each node's orientation in the table
    at[0] = turns.index[home_angles]
    for i, p in enumerate(poses):
        if p.angles is not None:
            at[i + 1] = turns.index[p.angles]
    rot = turns.time
    weight = config.direction_weight
    used = Counter(direction_of(poses[v - 1].angles) for v in order if v)
    # per MP on the tour: its candidates' table indices (k,), touch costs (k,), directions
    cands = {v: turns.of([c.angles for c in choices[v - 1] if c.angles is not None])
             for v in order if v}
    touches = {v: np.array([touch_cost(c, config) for c in choices[v - 1]])
               for v in order if v}
    directions = {v: [direction_of(c.angles) for c in choices[v - 1]] for v in order if v}
    nodes = np.array(order)
    # per MP, its NEAR_PLACES nearest nodes on the tour: it is tried next to those only (a
    # place among far nodes costs more translation than any turn it saves)
    nearest = nearest_on_tour(translation, nodes, NEAR_PLACES)
    near = {int(v): nearest[k] for k, v in enumerate(nodes) if v}
    where = np.zeros(len(poses) + 1, dtype=np.int64)
    line = np.array(order, dtype=np.int64)  # the tour as an array: no list copies per MP
    for _ in range(passes):
        moved = False
        where[line] = np.arange(len(line))
        for v in [int(w) for w in line if w != 0]:
            if passed(deadline):
                break
            size = len(line)
            k = int(where[v])
            a, b = int(line[k - 1]), int(line[(k + 1) % size])
            pose = poses[v - 1]
            mine = direction_of(pose.angles)
            # the direction v alone uses goes with it; a direction no other MP uses comes
            here = (translation[a, v] + translation[v, b] - translation[a, b]
                    + rot[at[a], at[v]] + rot[at[v], at[b]] - rot[at[a], at[b]]
                    + touch_cost(pose, config) + weight * (used[mine] == 1))
            # the gaps beside each near node once v is out, by the place of the node
            # before the gap (the place after v's skips it)
            mid = where[near[v]]
            mid = mid[mid != k]
            before = (mid - 1) % size
            before = np.where(before == k, (before - 1) % size, before)
            p_at = np.unique(np.concatenate([mid, before]))
            q_at = (p_at + 1) % size
            q_at = np.where(q_at == k, (q_at + 1) % size, q_at)
            p_nodes, q_nodes = line[p_at], line[q_at]
            cand, lean = cands[v], touches[v]
            if weight:
                lean = lean + weight * np.array([used[d] - (d == mine) == 0
                                                 for d in directions[v]])
            ap, aq = at[p_nodes], at[q_nodes]
            cost = ((translation[p_nodes, v] + translation[v, q_nodes]
                     - translation[p_nodes, q_nodes] - rot[ap, aq])[:, None]
                    + rot[ap[:, None], cand[None, :]] + rot[cand[:, None], aq[None, :]].T
                    + lean[None])
            with np.errstate(invalid="ignore"):
                best = int(np.nanargmin(np.where(np.isfinite(cost), cost, np.inf)))
            row, pick = divmod(best, len(cand))
            if not cost[row, pick] < here - tol.time:
                continue
            gap = int(p_at[row]) - (int(p_at[row]) > k)  # the node before, in the tour without v
            rest = np.delete(line, k)
            line = np.concatenate([rest[:gap + 1], [v], rest[gap + 1:]])
            where[line] = np.arange(len(line))
            poses[v - 1] = choices[v - 1][pick]
            at[v] = cand[pick]
            used[mine] -= 1
            used[direction_of(poses[v - 1].angles)] += 1
            moved = True
        if not moved:
            break
    order = line.tolist()
    start = order.index(0)
    return order[start:] + order[:start], poses


def move_runs(tour: Sequence[int], chosen: Sequence[Pose],
              choices: Sequence[Sequence[Pose]], translation: FloatArray,
              home_angles: tuple[float, float], config: PlanConfig,
              passes: int = 10, deadline: float | None = None
              ) -> tuple[list[int], list[Pose]]:
    """A local search over runs (maximal stretches of the tour measured in one
    orientation): each run in turn is taken out and put back, forwards or reversed, in
    whichever orientation every MP of the run has among its candidates, where the tour's
    time plus touch cost grows least; it moves when that is cheaper than where it was.

    This is the move the single-MP search (:func:`reinsert`) cannot make: a stretch measured
    away from the other MPs that share its orientation costs two turns, and moving one of
    its MPs at a time gains nothing until the last has moved.

    Parameters and returns as :func:`reinsert`.
    """
    order = [int(v) for v in tour]
    poses = list(chosen)

    def angles_of(v: int) -> tuple[float, float]:
        if v == 0:
            return home_angles
        angles = poses[v - 1].angles
        assert angles is not None
        return angles

    turns = _Turns(choices, [home_angles, *(p.angles for p in poses if p.angles is not None)],
                   config)
    rot = turns.time
    at = np.zeros(len(poses) + 1, dtype=np.int64)  # each node's orientation in the table
    at[0] = turns.index[home_angles]
    for v in order:
        if v:
            at[v] = turns.index[angles_of(v)]
    weight = config.direction_weight
    used = Counter(direction_of(angles_of(v)) for v in order if v)
    # per MP on the tour: its candidates by angles, and their touch costs
    by_angles = {v: {c.angles: c for c in choices[v - 1]} for v in order if v}
    lean_at = {v: {c.angles: touch_cost(c, config) for c in choices[v - 1]}
               for v in order if v}
    for _ in range(passes):
        moved = False
        start = 1
        while start < len(order):
            if passed(deadline):
                break
            end = start
            while end + 1 < len(order) and at[order[end + 1]] == at[order[start]]:
                end += 1
            run = order[start:end + 1]
            rest = order[:start] + order[end + 1:]
            a, b = order[start - 1], order[(end + 1) % len(order)]
            held = angles_of(run[0])
            mine = direction_of(held)
            lean = (sum(touch_cost(poses[v - 1], config) for v in run)
                    + weight * (used[mine] == len(run)))
            inner = sum(translation[u, w] for u, w in itertools.pairwise(run))
            flipped = sum(translation[w, u] for u, w in itertools.pairwise(run)) - inner
            here = (translation[a, run[0]] + translation[run[-1], b] - translation[a, b]
                    + rot[at[a], at[run[0]]] + rot[at[run[0]], at[b]] - rot[at[a], at[b]]
                    + lean)
            shared = set.intersection(*(set(by_angles[v]) for v in run))
            best: tuple[float, int, tuple[float, float], bool] | None = None
            p_nodes = np.array(rest)
            q_nodes = np.roll(p_nodes, -1)
            ap = at[p_nodes]
            aq = np.roll(ap, -1)
            base = translation[p_nodes, q_nodes] + rot[ap, aq]
            for o in sorted(x for x in shared if x is not None):
                lean_o = (sum(lean_at[v][o] for v in run)
                          + weight * (used[direction_of(o)]
                                      - len(run) * (direction_of(o) == mine) == 0))
                oo = turns.index[o]
                for flip in (False, True):
                    first, last = (run[-1], run[0]) if flip else (run[0], run[-1])
                    with np.errstate(invalid="ignore"):  # inf - inf: no local path
                        cost = (translation[p_nodes, first] + translation[last, q_nodes]
                                + rot[ap, oo] + rot[oo, aq]
                                - base + lean_o + (flipped if flip else 0.0))
                    cost = np.where(np.isfinite(cost), cost, np.inf)
                    k = int(np.argmin(cost))
                    if best is None or cost[k] < best[0]:
                        best = (float(cost[k]), k, o, flip)
            if best is None or not best[0] < here - tol.time:
                start = end + 1
                continue
            _, k, o, flip = best
            piece = run[::-1] if flip else run
            order = [*rest[:k + 1], *piece, *rest[k + 1:]]
            for v in run:
                poses[v - 1] = by_angles[v][o]
                at[v] = turns.index[o]
            used[mine] -= len(run)
            used[direction_of(o)] += len(run)
            moved = True
            # the scan goes on where the run was (what came after it is there now, or
            # len(run) on when the run went in before it), from the start of the run
            # that holds that place; the next pass sees the runs before it again
            if k + 1 <= start:
                start += len(run)
            while 1 < start < len(order) and at[order[start - 1]] == at[order[start]]:
                start -= 1
        if not moved:
            break
    home = order.index(0)
    return order[home:] + order[:home], poses

