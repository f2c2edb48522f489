"""What a machine's earlier matrices found, kept for its next one: the work a cell's next
split does not do again.

Moving a cell's separating plane moves its machines' keep-outs and hands the MPs near the
plane from one machine to the other; every other MP keeps its side, its approach point and,
mostly, its pose and its local paths. A :class:`MatrixMemo` holds, per machine, each MP's
fixed-rule pose and each pair's local path (or A_inf) by MP id, with the keep-out each was
found under. The next matrix of the same machine takes from it what the new keep-out cannot
have changed, and computes the rest:

- a pair's local path, when the keep-out is the same; when it moved towards the machine
  (tighter), when the path found before keeps D0 from the new plane (or there was none): the
  search visits its candidates in one order, every candidate it turned down before is turned
  down again and the one it took is still free, so it finds the same path; when it moved
  away (looser), when the path is a straight move (it is tried first and is still free), or
  when both ends lie farther from the old plane than any candidate reaches (``max_steps``
  steps of ``dummy_step`` and D0: the keep-out turned nothing down then, nor will it now);
- an MP's pose, when both planes lie farther from the MP than any part reaches
  (:func:`part_reach`) and the ram runs away from the plane (a bridge's vertical ram, an
  arm's ram back towards its column on its own side): the keep-out turned no orientation
  down, nor will it.

So a matrix built with the memo is the matrix built without it, entry for entry (the
tests build both). The verifier still replays every program in full.

Written here, not taken from a library: the rules follow this planner's own search.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from planner.arrays import FloatArray
from planner.config import KeepOut, PlanConfig
from planner.paths.localpath import LocalPath, PathRule
from planner.probe.pose import Pose
from planner.region import Region

HOME_ID = ""
"""The home position's key among the MP ids (no MP id is empty)."""

MARGIN = 1e-3
"""mm a kept path's points stay inside the new plane's D0 beyond the test's own (the capsule
test's rounding)."""


def part_reach(config: PlanConfig) -> float:
    """mm: the farthest any part below the head's pivot, or the head and the ram across their
    axis, can be from an MP it measures (the approach distance and the touch depth, the
    pivot's distance from the tip, the widest of the head and the ram's diagonal, the largest
    clearance): a plane farther than this, with the ram running away from it, keeps out
    nothing the machine's poses for the MP place."""
    probe, machine = config.probe, config.machine
    widest = max(probe.head_diameter / 2, machine.ram_width / 2 * 2 ** .5,
                 probe.body_diameter / 2, probe.extension_diameter / 2)
    clearance = float(max(vars(machine.clearances).values()))
    return float(config.safety_distance + config.touch_depth + probe.reach + widest + clearance)


def _plane(keep: KeepOut | Region | None) -> tuple[tuple[float, float, float] | None, float]:
    """The keep-out's normal and offset (a region: none and 0, as it is served only by
    entries found under the very same region: regions have no order to reason with)."""
    if isinstance(keep, Region):
        return None, 0.0
    return (None, np.inf) if keep is None else (keep.unit, float(keep.offset))


@dataclass
class MatrixMemo:
    """One machine's poses and local paths by MP id, each with the keep-out's offset it was
    found under (see the module).

    Attributes
    ----------
    config : PlanConfig, optional
        The configuration the entries were found with, its keep-out's offset aside: entries
        serve only a matrix with the same settings (the same machine).
    ram : (3,) float
        The head frame's ram direction they were found with.
    poses : dict
        MP id to (approach point, keep-out offset, pose).
    legs : dict
        (id, id) to (keep-out offset, local path from the first to the second or None).
    tour : list of str
        The MP ids in the order of the machine's last plan (its joint search's warm start
        in the next: :func:`planner.pipeline.joint.warm_tour`).
    """

    config: PlanConfig | None = None
    ram: FloatArray | None = None
    poses: dict[str, tuple[FloatArray, float, Pose]] = field(default_factory=dict)
    legs: dict[tuple[str, str], tuple[float, LocalPath | None]] = field(default_factory=dict)
    tour: list[str] = field(default_factory=list)

    def serves(self, config: PlanConfig, ram: FloatArray | None = None) -> bool:
        """True when the entries were found with ``config``'s settings (the keep-out's normal
        included, its offset aside) and, when given, the same ram direction."""
        if self.config is None or _without_offset(self.config) != _without_offset(config):
            return False
        return ram is None or (self.ram is not None and bool(np.array_equal(self.ram, ram)))

    def pose(self, mp_id: str, q: FloatArray, position: FloatArray, config: PlanConfig
             ) -> Pose | None:
        """The MP's pose found before, when the plane now (``config``'s keep-out) cannot
        have changed it; else None.

        Parameters
        ----------
        mp_id : str
        q, position : (3,) float
            The MP's approach point now (the pose is kept only for the same one) and the MP.
        config : PlanConfig
            The matrix's configuration (it :meth:`serves`).
        """
        found = self.poses.get(mp_id)
        if found is None or not np.array_equal(found[0], q):
            return None
        unit, now = _plane(config.machine.keep_out)
        if now == found[1]:
            return found[2]
        assert unit is not None and self.ram is not None  # serves(): the same normal
        n = np.asarray(unit)
        if float(self.ram @ n) > 0.0:  # the head and ram run towards the plane
            return None
        return found[2] if min(now, found[1]) - float(position @ n) > part_reach(config) else None

    def same_points(self, ids: list[str], points: FloatArray) -> np.ndarray:
        """(N,) bool: the nodes (:data:`HOME_ID`, then MP ids) whose point is the one the
        memo's entries were found with (home: by :meth:`serves`); only pairs of these are
        asked for by :meth:`leg`."""
        same = np.zeros(len(ids), dtype=bool)
        same[0] = True
        for k in range(1, len(ids)):
            found = self.poses.get(ids[k])
            same[k] = found is not None and bool(np.array_equal(found[0], points[k]))
        return same

    def leg(self, a: str, b: str, qa: FloatArray, qb: FloatArray, config: PlanConfig
            ) -> tuple[bool, LocalPath | None]:
        """Whether the local path from ``a`` to ``b`` (approach points ``qa``, ``qb``, the
        ones found with: :meth:`same_points`) found before is the one a search would find
        now under ``config``'s keep-out, and that path (None: A_inf) walked from ``a``."""
        key, flip = ((a, b), False) if (a, b) in self.legs else ((b, a), True)
        found = self.legs.get(key)
        if found is None:
            return False, None
        was, path = found
        if path is not None and flip:
            path = path.reversed()
        unit, now = _plane(config.machine.keep_out)
        if now == was:
            return True, path
        assert unit is not None
        n = np.asarray(unit)
        d0 = config.clearance
        if now < was:  # tighter: the same path if it keeps D0 from the new plane
            if path is None:
                return True, None
            points = np.vstack([qa, path.dummies, qb])
            return bool((points @ n).max() <= now - d0 - MARGIN), path
        if path is not None and not len(path.dummies):  # looser: a straight move stays free
            return True, path
        reach = config.max_steps * config.dummy_step
        return bool(max(float(qa @ n), float(qb @ n)) + reach <= was - d0 - MARGIN), path

    def take(self, pairs: list[tuple[int, int]], ids: list[str], points: FloatArray,
             same: np.ndarray, config: PlanConfig
             ) -> tuple[list[tuple[int, int]], list[LocalPath | None], list[tuple[int, int]]]:
        """Split a matrix's pairs (node indices, ``i < j``) into those the memo answers and
        the rest.

        Returns
        -------
        kept : list of (int, int)
        paths : list of LocalPath or None
            The kept pairs' local paths, from i to j.
        rest : list of (int, int)
            The pairs to compute.
        """
        kept, paths, rest = [], [], []
        for i, j in pairs:
            ok, path = (self.leg(ids[i], ids[j], points[i], points[j], config)
                        if same[i] and same[j] else (False, None))
            if ok:
                kept.append((i, j))
                paths.append(path)
            else:
                rest.append((i, j))
        return kept, paths, rest

    def record(self, config: PlanConfig, ram: FloatArray, ids: list[str], points: FloatArray,
               poses: list[Pose], paths: dict[tuple[int, int], LocalPath],
               known: np.ndarray, tour: list[str] | None = None) -> None:
        """Keep a matrix's poses and local paths (its via chains aside: they are not found
        by the search), replacing what this memo held for the same MPs and pairs; a memo
        for other settings is emptied first.

        Parameters
        ----------
        config : PlanConfig
        ram : (3,) float
        ids : list of str
            The matrix's nodes: :data:`HOME_ID`, then the MP ids.
        points : (N, 3) float
            Home and the approach points.
        poses : list of Pose
            The fixed rule's, per MP.
        paths : dict
            ``(i, j)``, ``i < j``, to the local path from node i to node j.
        known : (N, N) bool
            The pairs computed (the others were not: a lazy matrix's).
        tour : list of str, optional
            The plan's order of MP ids.
        """
        if not self.serves(config, ram):
            self.poses, self.legs = {}, {}
        self.config, self.ram = config, np.asarray(ram, dtype=np.float64).copy()
        self.tour = list(tour or [])
        _, now = _plane(config.machine.keep_out)
        for k, pose in enumerate(poses):
            self.poses[ids[k + 1]] = (points[k + 1].copy(), now, pose)
        usable = np.concatenate([[True], [p.accessible for p in poses]])
        known = np.triu(known & usable[:, None] & usable[None, :], k=1)
        for i, j in zip(*np.nonzero(known), strict=True):
            path = paths.get((int(i), int(j)))
            found = None if path is None or path.rule == PathRule.VIA else path
            self.legs[(ids[i], ids[j])] = (now, found)


def _without_offset(config: PlanConfig) -> PlanConfig:
    keep = config.machine.keep_out
    if keep is None or isinstance(keep, Region):
        return config
    return config.model_copy(update={"machine": config.machine.model_copy(
        update={"keep_out": keep.model_copy(update={"offset": 0.0})})})
