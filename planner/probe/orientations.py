"""Head orientations chosen together with the sequence (issue 13, first step).

Each MP gets a few candidate orientations: its closest free one (the fixed rule's choice)
and every orientation of a small cover of all MPs' touch cones that is free for it. For a
given order, the orientation of every MP is then chosen exactly by dynamic programming over
the tour (layers of candidates, O(n k^2)), minimising the rotation time; the planner
alternates that assignment with re-sequencing on the matrix it gives.

Written here, not taken from a library: the assignment is a shortest path through layered
candidates with this project's rotation model, and the cover is a greedy set cover over the
index grid; neither is a packaged algorithm with this cost model.
"""

from __future__ import annotations

import itertools
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
import numpy.typing as npt

from planner.arrays import FloatArray, IntArray
from planner.config import PlanConfig
from planner.geometry.bvh import BodyBVH
from planner.machine import HeadFrame
from planner.machine.sweep import AssemblySweep
from planner.points import MPSet
from planner.probe.head import index_grid, rotation_time
from planner.probe.pose import Pose, ProbeShape, in_travel, measuring_moves_free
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


@dataclass(frozen=True)
class Candidates:
    """Per MP, the orientations it may be measured in, the fixed rule's first.

    Attributes
    ----------
    poses : list of list of Pose
        ``poses[i]`` for MP i (empty when it is inaccessible).
    cover : (c,) int
        The grid indices of the cover the candidates were drawn from.
    """

    poses: list[list[Pose]]
    cover: IntArray

    @property
    def counts(self) -> list[int]:
        """Candidates per MP."""
        return [len(p) for p in self.poses]


def orientation_candidates(approach: FloatArray, mps: MPSet, fixed: Sequence[Pose],
                           config: PlanConfig, bvh: BodyBVH, frame: HeadFrame) -> Candidates:
    """The fixed pose of every accessible MP, plus each cover orientation within its touch
    cone and the machine's travel whose whole probe is free at the approach point and on
    the MP's measuring moves.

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

    Returns
    -------
    Candidates
    """
    probe = config.probe
    grid = index_grid(probe)
    dirs = frame.stylus(grid)
    cover = cone_cover(mps.normals, dirs, probe.max_touch_angle)
    shape = ProbeShape(config, frame)
    sweep = AssemblySweep(bvh, config, frame)
    limit = np.cos(np.radians(probe.max_touch_angle)) - tol.cosine
    reach = probe.stylus_length + probe.body_length
    out: list[list[Pose]] = []
    for i, pose in enumerate(fixed):
        if not pose.accessible:
            out.append([])
            continue
        found = [pose]
        for g in cover:
            angles = (float(grid[g, 0]), float(grid[g, 1]))
            cosine = float(-mps.normals[i] @ dirs[g])
            if angles == pose.angles or cosine < limit:
                continue
            if not in_travel((approach[i] - reach * dirs[g])[None], config.machine)[0]:
                continue
            if bvh.any_collides(shape.place(approach[i], dirs[g])):
                continue
            if measuring_moves_free(mps[i], dirs[g], sweep, config):
                found.append(Pose(angles, float(np.degrees(np.arccos(min(cosine, 1.0))))))
        out.append(found)
    return Candidates(out, cover)


def assign_orientations(tour: Sequence[int], choices: Sequence[Sequence[Pose]],
                        home_angles: tuple[float, float], config: PlanConfig) -> list[int]:
    """The candidate index of every MP on ``tour`` that minimises the tour's rotation time
    (exact, by dynamic programming over the layers of candidates).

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
    cost = rotation_time(home[:, None, :], angles[0][None, :, :], config)[0]  # (k0,)
    back: list[npt.NDArray[np.int64]] = []
    for prev, cur in itertools.pairwise(angles):
        step = cost[:, None] + rotation_time(prev[:, None, :], cur[None, :, :], config)
        back.append(np.argmin(step, axis=0))
        cost = step.min(axis=0)
    cost = cost + rotation_time(angles[-1][:, None, :], home[None, :, :], config)[:, 0]
    pick = [int(np.argmin(cost))]
    for b in reversed(back):
        pick.append(int(b[pick[-1]]))
    return pick[::-1]
