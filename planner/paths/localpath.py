"""Local paths between two approach points with dummy points (SMPs), paper section 3.3.

When the straight move Q_a -> Q_b collides, dummy points are searched:

- scenario 1 (normals not opposite): along m = (n_a + n_b) / |n_a + n_b|, either
  one dummy point M + k h m from the midpoint M (rule 1) or two, Q_a + k h m and
  Q_b + k h m (rule 2);
- scenario 2 (opposite normals): the same two rules along each of the six axis
  directions +-X, +-Y, +-Z of the machine.

k runs from 1 to k0. All candidates are ordered by length and tried from the
shortest, so the first whose every leg is free is the cheapest feasible path.
Every test is symmetric in its end points, so the path from b to a is the
reverse of the path from a to b (the paper's path inversion).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from enum import StrEnum

import numba
import numpy as np
import numpy.typing as npt

from planner.arrays import FloatArray
from planner.config import CollisionMode, PlanConfig
from planner.geometry.collision import CollisionChecker
from planner.geometry.dsv import NodeClearance
from planner.geometry.nodetree import segment_clear
from planner.paths.exits import WaysOut
from planner.tolerances import tol

AXES = np.array([[1.0, 0, 0], [-1, 0, 0], [0, 1, 0], [0, -1, 0], [0, 0, 1], [0, 0, -1]])
"""The six axis directions of scenario 2."""


class PathRule(StrEnum):
    """How a local path was found."""

    DIRECT = "direct"
    RULE1 = "rule1"
    RULE2 = "rule2"
    VIA = "via"
    """Through other nodes' approach points (a chain of local paths; see
    :func:`planner.paths.matrix.with_via_points`)."""
    EXIT = "exit"
    """Out of the body back along the ram and in again (:mod:`planner.paths.exits`, with
    ``exit_routes`` on)."""


@dataclass(frozen=True)
class LocalPath:
    """A collision-free move between two approach points.

    Attributes
    ----------
    dummies : (k, 3) float
        Dummy points between the end points, in order (k = 0, 1 or 2; more for a chain
        through other approach points).
    length : float
        Length of the whole polyline in mm.
    rule : PathRule
    direction : int
        -1 for n_a + n_b (scenario 1), else the index into :data:`AXES`.
    steps : int
        Number of steps h taken (0 for a direct move).
    """

    dummies: FloatArray
    length: float
    rule: PathRule = PathRule.DIRECT
    direction: int = -1
    steps: int = 0

    def reversed(self) -> LocalPath:
        """The same path walked from the other end."""
        return LocalPath(self.dummies[::-1].copy(), self.length, self.rule, self.direction,
                         self.steps)


@dataclass
class _Ray:
    """What is known of the moves Q -> Q + k h dir: free up to k = ``free``, blocked from
    k = ``blocked`` on (a shorter move along the same ray is part of a longer one)."""

    free: int = 0
    blocked: int = 1 << 30


@dataclass
class LocalPathSearch:
    """Finds the cheapest collision-free local path between approach points.

    Parameters
    ----------
    checker : CollisionChecker
    config : PlanConfig

    Notes
    -----
    Moves from an approach point along an axis direction are shared by every
    pair that starts there; they are remembered per point id, which is what
    makes scenario 2 affordable for all pairs.
    """

    checker: CollisionChecker
    config: PlanConfig
    _rays: dict[tuple[int, int], _Ray] = field(default_factory=dict, repr=False)
    _stack: npt.NDArray[np.int64] = field(init=False, repr=False)
    _exits: WaysOut = field(init=False, repr=False)

    def __post_init__(self) -> None:
        self._exits = WaysOut(self.checker, self.config)
        dsv = self.checker.dsv
        self._stack = (dsv.tree.scratch() if isinstance(dsv, NodeClearance)
                       else np.empty(0, dtype=np.int64))

    def find(self, qa: FloatArray, na: FloatArray, qb: FloatArray, nb: FloatArray,
             ida: int = -1, idb: int = -1) -> LocalPath | None:
        """The cheapest feasible local path from ``qa`` to ``qb``, or None (A_inf).

        Parameters
        ----------
        qa, qb : (3,) float
            Approach points.
        na, nb : (3,) float
            Unit normals of their MPs.
        ida, idb : int
            Ids of the end points, used to remember axis moves (-1: do not remember).

        Returns
        -------
        LocalPath or None
        """
        cap = self.config.max_local_length
        direct = float(np.linalg.norm(qb - qa))
        if direct > cap:
            return None
        if self.checker.segment_is_free(qa, qb):
            return LocalPath(np.empty((0, 3)), direct)
        return self.search_dummies(qa, na, qb, nb, ida, idb)

    def search_dummies(self, qa: FloatArray, na: FloatArray, qb: FloatArray, nb: FloatArray,
                       ida: int = -1, idb: int = -1) -> LocalPath | None:
        """Dummy-point search alone, for a pair whose straight move is known to collide.

        Candidates are visited shortest first. The node test (when the mode has it)
        runs in a compiled loop that skips to the next candidate whose legs all pass
        it; the capsule test (when the mode has it) then decides that candidate. With
        ``exit_routes`` on, a pair no candidate joins goes out along the ram and in again.
        """
        found = self._dummies(qa, na, qb, nb, ida, idb)
        if found is not None or not self.config.exit_routes:
            return found
        dummies = self._exits.join((ida, qa, na), (idb, qb, nb))
        if dummies is None:
            return None
        route = np.vstack([qa, dummies, qb])
        length = float(np.linalg.norm(np.diff(route, axis=0), axis=1).sum())
        if length > self.config.max_local_length:
            return None
        return LocalPath(dummies, length, PathRule.EXIT)

    def _dummies(self, qa: FloatArray, na: FloatArray, qb: FloatArray, nb: FloatArray,
                 ida: int, idb: int) -> LocalPath | None:
        cap = self.config.max_local_length
        dirs, dir_ids = self._directions(na, nb)
        rule1, offsets, lengths, order = _candidates(qa, qb, dirs, self.config.dummy_step,
                                                     self.config.max_steps)
        stop = int(np.searchsorted(lengths[order], cap, side="right"))
        nd, nk = offsets.shape[:2]
        dsv = self.checker.dsv
        rays: dict[tuple[int, int], _Ray] = {}  # this pair's capsule-test rays
        pos = 0
        while pos < stop:
            if isinstance(dsv, NodeClearance):
                tree = dsv.tree
                pos = _first_clear_candidate(tree.lo, tree.hi, tree.points, tree.n_pad,
                                             tree.leaf_size, dsv.clearance, qa, qb, rule1,
                                             offsets, order, pos, stop, self._stack)
                if pos < 0:
                    return None
            rule, rest = divmod(int(order[pos]), nd * nk)
            di, ki = divmod(rest, nk)
            if dsv is not None and not isinstance(dsv, NodeClearance):
                # another node test (the benchmark's full scan): leg by leg
                legs = (np.array([qa, rule1[di, ki], qb]) if rule == 0 else
                        np.array([qa, qa + offsets[di, ki], qb + offsets[di, ki], qb]))
                if not dsv.path_is_free(legs):
                    pos += 1
                    continue
            if self.checker.mode == CollisionMode.DSV:
                # the node test knows neither the keep-out nor the table
                ends = (np.array([qa, rule1[di, ki], qb]) if rule == 0 else
                        np.array([qa, qa + offsets[di, ki], qb + offsets[di, ki], qb]))
                if not self.checker.short_of_solids(ends[:-1], ends[1:]).all():
                    pos += 1
                    continue
            if self.checker.mode == CollisionMode.DSV or self._capsule_free(
                    rule, qa, qb, rule1[di, ki], offsets[di], ki, dir_ids[di], ida, idb, rays):
                dummies = (rule1[di, ki][None, :] if rule == 0
                           else np.array([qa + offsets[di, ki], qb + offsets[di, ki]]))
                return LocalPath(dummies, float(lengths[order[pos]]),
                                 PathRule.RULE1 if rule == 0 else PathRule.RULE2,
                                 dir_ids[di], ki + 1)
            pos += 1
        return None

    def _capsule_free(self, rule: int, qa: FloatArray, qb: FloatArray, s1: FloatArray,
                      offsets: FloatArray, ki: int, d_id: int, ida: int, idb: int,
                      rays: dict[tuple[int, int], _Ray]) -> bool:
        bvh = self.checker.bvh
        if rule == 0:
            return bvh.segment_is_free(qa, s1) and bvh.segment_is_free(s1, qb)
        if not bvh.segment_is_free(qa + offsets[ki], qb + offsets[ki]):
            return False  # the middle leg fails most often
        shared = d_id >= 0 and ida >= 0 and idb >= 0
        ray_a = (self._rays.setdefault((ida, d_id), _Ray()) if shared
                 else rays.setdefault((0, d_id), _Ray()))
        ray_b = (self._rays.setdefault((idb, d_id), _Ray()) if shared
                 else rays.setdefault((1, d_id), _Ray()))
        return (self._ray_free(ray_a, qa, offsets[-1], ki + 1)
                and self._ray_free(ray_b, qb, offsets[-1], ki + 1))

    @staticmethod
    def _directions(na: FloatArray, nb: FloatArray) -> tuple[FloatArray, list[int]]:
        s = na + nb
        norm = float(np.linalg.norm(s))
        if float(na @ nb) < -tol.opposite_cos or norm <= tol.unit_norm:
            return AXES, list(range(len(AXES)))
        return (s / norm)[None, :], [-1]

    def _ray_free(self, ray: _Ray, q: FloatArray, longest: FloatArray, steps: int) -> bool:
        """Does the capsule test free the move from q over ``steps`` of the k0 steps to
        q + longest?

        The first question asks for the whole ray (usually free: all steps are then
        known at once); otherwise the boundary is found as needed.
        """
        k0 = self.config.max_steps
        while ray.free < steps < ray.blocked:
            probe = min(ray.blocked - 1, k0) if ray.free == 0 and ray.blocked > k0 else steps
            if self.checker.bvh.segment_is_free(q, q + longest * (probe / k0)):
                ray.free = probe
            else:
                ray.blocked = probe
        return steps <= ray.free


@numba.njit(cache=True, nogil=True)
def _candidates(qa: FloatArray, qb: FloatArray, dirs: FloatArray, h: float,
                k0: int) -> tuple[FloatArray, FloatArray, FloatArray,
                                  npt.NDArray[np.int64]]:  # pragma: no cover
    """Every candidate of both rules along every direction, and their order by length.

    Returns rule-1 dummy points (d, k, 3), step offsets (d, k, 3), lengths of the
    candidates flattened as (rule, d, k), and the stable order of those lengths.
    """
    nd = dirs.shape[0]
    offsets = np.empty((nd, k0, 3))
    rule1 = np.empty((nd, k0, 3))
    lengths = np.empty(2 * nd * k0)
    direct = np.sqrt(np.sum((qb - qa) ** 2))
    for d in range(nd):
        for k in range(k0):
            step = (k + 1) * h
            for c in range(3):
                offsets[d, k, c] = step * dirs[d, c]
                rule1[d, k, c] = 0.5 * (qa[c] + qb[c]) + offsets[d, k, c]
            la = np.sqrt(np.sum((rule1[d, k] - qa) ** 2))
            lb = np.sqrt(np.sum((qb - rule1[d, k]) ** 2))
            lengths[d * k0 + k] = la + lb
            lengths[nd * k0 + d * k0 + k] = direct + 2.0 * step
    order = np.argsort(lengths, kind="mergesort")
    return rule1, offsets, lengths, order


@numba.njit(cache=True, nogil=True)
def _clear(lo: FloatArray, hi: FloatArray, pts: FloatArray, n_pad: int, leaf: int, r: float,
           a: FloatArray, b: FloatArray, stack: npt.NDArray[np.int64]) -> bool:  # pragma: no cover
    return segment_clear(lo, hi, pts, n_pad, leaf, a[0], a[1], a[2], b[0], b[1], b[2], r, stack)


@numba.njit(cache=True, nogil=True)
def _first_clear_candidate(lo: FloatArray, hi: FloatArray, pts: FloatArray, n_pad: int,
                           leaf: int, r: float, qa: FloatArray, qb: FloatArray,
                           rule1: FloatArray, offsets: FloatArray, order: npt.NDArray[np.int64],
                           start: int, stop: int,
                           stack: npt.NDArray[np.int64]) -> int:  # pragma: no cover
    """Position in ``order`` of the first candidate from ``start`` whose every leg passes
    the node test, or -1. Rays from the end points are monotone in the step count."""
    nd, nk = offsets.shape[0], offsets.shape[1]
    ray_free = np.zeros((2, nd), dtype=np.int64)
    ray_blocked = np.full((2, nd), nk + 1, dtype=np.int64)
    for pos in range(start, stop):
        flat = order[pos]
        rule = flat // (nd * nk)
        di = (flat % (nd * nk)) // nk
        ki = flat % nk
        if rule == 0:
            s = rule1[di, ki]
            if (_clear(lo, hi, pts, n_pad, leaf, r, qa, s, stack)
                    and _clear(lo, hi, pts, n_pad, leaf, r, s, qb, stack)):
                return pos
            continue
        if not _clear(lo, hi, pts, n_pad, leaf, r, qa + offsets[di, ki], qb + offsets[di, ki],
                      stack):
            continue
        ok = True
        for side in range(2):
            q = qa if side == 0 else qb
            k = ki + 1
            while ray_free[side, di] < k < ray_blocked[side, di]:
                probe = nk if ray_free[side, di] == 0 and ray_blocked[side, di] > nk else k
                if _clear(lo, hi, pts, n_pad, leaf, r, q, q + offsets[di, probe - 1], stack):
                    ray_free[side, di] = probe
                else:
                    ray_blocked[side, di] = probe
            if k > ray_free[side, di]:
                ok = False
                break
        if ok:
            return pos
    return -1
