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

import numpy as np
import numpy.typing as npt

from planner.collision import CollisionChecker
from planner.config import PlanConfig
from planner.tolerances import tol

FloatArray = npt.NDArray[np.float64]

AXES = np.array([[1.0, 0, 0], [-1, 0, 0], [0, 1, 0], [0, -1, 0], [0, 0, 1], [0, 0, -1]])
"""The six axis directions of scenario 2."""


class PathRule(StrEnum):
    """How a local path was found."""

    DIRECT = "direct"
    RULE1 = "rule1"
    RULE2 = "rule2"


@dataclass(frozen=True)
class LocalPath:
    """A collision-free move between two approach points.

    Attributes
    ----------
    dummies : (k, 3) float
        Dummy points between the end points, in order (k = 0, 1 or 2).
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
        cap = self.config.max_local_time * self.config.speed
        direct = float(np.linalg.norm(qb - qa))
        if direct > cap:
            return None
        if self.checker.segment_is_free(qa, qb):
            return LocalPath(np.empty((0, 3)), direct)
        return self.search_dummies(qa, na, qb, nb, ida, idb)

    def search_dummies(self, qa: FloatArray, na: FloatArray, qb: FloatArray, nb: FloatArray,
                       ida: int = -1, idb: int = -1) -> LocalPath | None:
        """Dummy-point search alone, for a pair whose straight move is known to collide."""
        cap = self.config.max_local_time * self.config.speed
        dirs, dir_ids = self._directions(na, nb)
        h = self.config.dummy_step
        steps = np.arange(1, self.config.max_steps + 1, dtype=np.float64)
        offsets = (steps * h)[None, :, None] * dirs[:, None, :]  # (d, k, 3)
        mid = 0.5 * (qa + qb)
        rule1 = mid + offsets
        len1 = (np.linalg.norm(rule1 - qa, axis=2) + np.linalg.norm(qb - rule1, axis=2))
        len2 = np.broadcast_to(float(np.linalg.norm(qb - qa)) + 2.0 * h * steps, len1.shape)
        lengths = np.stack([len1, len2]).ravel()  # (rule, d, k) flattened
        order = np.argsort(lengths, kind="stable")
        nd, nk = len(dirs), len(steps)
        for flat in order[: int(np.searchsorted(lengths[order], cap, side="right"))]:
            rule, rest = divmod(int(flat), nd * nk)
            di, ki = divmod(rest, nk)
            if rule == 0:
                dummies = rule1[di, ki][None, :]
                ok = self.checker.path_is_free(np.array([qa, dummies[0], qb]))
            else:
                sa, sb = qa + offsets[di, ki], qb + offsets[di, ki]
                dummies = np.array([sa, sb])
                ok = (self._ray_free(qa, sa, ida, dir_ids[di], ki + 1)
                      and self._ray_free(qb, sb, idb, dir_ids[di], ki + 1)
                      and self.checker.segment_is_free(sa, sb))
            if ok:
                return LocalPath(dummies, float(lengths[flat]),
                                 PathRule.RULE1 if rule == 0 else PathRule.RULE2,
                                 dir_ids[di], ki + 1)
        return None

    @staticmethod
    def _directions(na: FloatArray, nb: FloatArray) -> tuple[FloatArray, list[int]]:
        s = na + nb
        norm = float(np.linalg.norm(s))
        if float(na @ nb) < -tol.opposite_cos or norm <= tol.unit_norm:
            return AXES, list(range(len(AXES)))
        return (s / norm)[None, :], [-1]

    def _ray_free(self, q: FloatArray, end: FloatArray, pid: int, direction: int,
                  steps: int) -> bool:
        if pid < 0 or direction < 0:
            return self.checker.segment_is_free(q, end)
        ray = self._rays.setdefault((pid, direction), _Ray())
        if steps <= ray.free:
            return True
        if steps >= ray.blocked:
            return False
        ok = self.checker.segment_is_free(q, end)
        if ok:
            ray.free = steps
        else:
            ray.blocked = steps
        return ok
