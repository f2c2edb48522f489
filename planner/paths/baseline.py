"""The hand-programming baseline: a program as a competent engineer writes it today in
PC-DMIS-style programming, measuring exactly the MPs the plan measures.

Each MP takes the tip closest to its normal that is free (the fixed rule, as the
programming software proposes it). The MPs are grouped by tip: the programmer measures one
tip's MPs before changing tip, takes next the tip the head turns to quickest from the one it
holds (the nearest group on a tie), and sweeps each group nearest-neighbour from where the
probe is (straight-line distance: what the programmer sees on the screen). Between two
features the probe moves straight
when that move is free; otherwise it retracts along both normals by the clearance
distance and moves between those points when that is free; otherwise it retracts along
the normal to a clearance cube (the body's box grown by the margin), travels on the
cube's surface, and comes down along the next normal. Where a normal is blocked the
retract takes the first free machine axis; where none is free, the programmer's
fallback is the optimised local path between the two approach points.
"""

from __future__ import annotations

import itertools
from collections.abc import Sequence

import numpy as np
import numpy.typing as npt
from scipy.sparse import csr_matrix
from scipy.sparse.csgraph import dijkstra

from planner.arrays import FloatArray
from planner.config import PlanConfig
from planner.geometry.collision import CollisionChecker
from planner.paths.assembly import PathBuilder, Plan, touch_angles
from planner.paths.localpath import AXES
from planner.paths.matrix import TimeMatrix
from planner.points import MPSet
from planner.probe.head import rotation_time
from planner.tolerances import tol


class ClearanceCube:
    """An axis-aligned box around the body, with shortest paths on its surface.

    Paths are found on a graph of points sampled along the box's edges; two points
    are joined when they lie on a common face, so a path crosses faces at sampled
    edge points (a close approximation of the surface geodesic).
    """

    def __init__(self, lo: FloatArray, hi: FloatArray, samples: int = 24) -> None:
        self.lo, self.hi = np.asarray(lo, dtype=np.float64), np.asarray(hi, dtype=np.float64)
        corners = np.array([[self.lo, self.hi][b][k] for b in (0, 1) for k in range(3)])
        pts = []
        t = np.linspace(0, 1, samples)
        for axis in range(3):
            others = [k for k in range(3) if k != axis]
            for a in (0, 1):
                for c in (0, 1):
                    base = np.empty((samples, 3))
                    base[:, axis] = self.lo[axis] + t * (self.hi[axis] - self.lo[axis])
                    base[:, others[0]] = corners[a * 3 + others[0]]
                    base[:, others[1]] = corners[c * 3 + others[1]]
                    pts.append(base)
        self.nodes = np.unique(np.vstack(pts).round(9), axis=0)
        self._node_faces = np.array([self.faces_of(p) for p in self.nodes])
        self._node_dist = np.linalg.norm(self.nodes[:, None] - self.nodes[None], axis=2)

    def faces_of(self, p: FloatArray) -> npt.NDArray[np.bool_]:
        """(6,) bool: which faces (-x, +x, -y, +y, -z, +z) the point lies on."""
        span = float(np.max(self.hi - self.lo))
        eps = tol.fraction * span
        return np.array([abs(p[k] - [self.lo, self.hi][s][k]) <= eps
                         for k in range(3) for s in (0, 1)])

    def exit_point(self, q: FloatArray, direction: FloatArray) -> FloatArray:
        """Where the ray from q (inside) along ``direction`` leaves the box."""
        with np.errstate(divide="ignore"):
            t_hi = np.where(direction > 0, (self.hi - q) / direction, np.inf)
            t_lo = np.where(direction < 0, (self.lo - q) / direction, np.inf)
        t = float(np.min(np.minimum(t_hi, t_lo)))
        p = q + t * direction
        return np.clip(p, self.lo, self.hi)

    def surface_path(self, a: FloatArray, b: FloatArray) -> FloatArray:
        """Points between a and b (both on the surface), excluding a and b."""
        if (self.faces_of(a) & self.faces_of(b)).any():
            return np.empty((0, 3))
        pts = np.vstack([a, b, self.nodes])
        faces = np.vstack([self.faces_of(a), self.faces_of(b), self._node_faces]).astype(int)
        share = (faces @ faces.T) > 0
        dist = np.zeros((len(pts), len(pts)))
        dist[2:, 2:] = self._node_dist
        dist[:2] = np.linalg.norm(pts[:2, None] - pts[None], axis=2)
        dist[:, :2] = dist[:2].T
        graph = csr_matrix(np.where(share, dist, 0.0))
        _, pred = dijkstra(graph, indices=0, return_predecessors=True)
        route = []
        k = pred[1]
        while k > 0:
            route.append(k)
            k = pred[k]
        route.reverse()
        return pts[route] if route else np.empty((0, 3))


def baseline_order(tm: TimeMatrix, nodes: Sequence[int], config: PlanConfig) -> list[int]:
    """The order a competent programmer measures ``nodes`` in, from home (0).

    Parameters
    ----------
    tm : TimeMatrix
        With the fixed rule's poses.
    nodes : sequence of int
        Matrix nodes (MP index + 1) to measure; each must have a pose.
    config : PlanConfig

    Returns
    -------
    list of int
        0, then ``nodes`` grouped by head angles: groups by least rotation from the angles
        the head holds (then by straight distance to the group's nearest MP), each swept
        nearest-neighbour.
    """
    groups: dict[tuple[float, float], list[int]] = {}
    for v in nodes:
        angles = tm.poses[v - 1].angles
        if angles is None:
            raise ValueError(f"node {v} has no pose; the baseline measures only posed MPs")
        groups.setdefault(angles, []).append(v)
    order = [0]
    angles, here = config.home_angles, tm.points[0]
    while groups:
        turn = {key: round(float(rotation_time(angles, key, config)), 6) for key in groups}
        gap = {key: float(np.linalg.norm(tm.points[v] - here, axis=1).min())
               for key, v in groups.items()}
        angles = min(groups, key=lambda key: (turn[key], gap[key]))
        left = groups.pop(angles)
        while left:
            k = int(np.argmin(np.linalg.norm(tm.points[left] - here, axis=1)))
            order.append(left.pop(k))
            here = tm.points[order[-1]]
    return order


def baseline_plan(tm: TimeMatrix, mps: MPSet, checker: CollisionChecker, config: PlanConfig,
                  body_bounds: FloatArray, inaccessible: dict[str, str],
                  measured: Sequence[int] | None = None) -> Plan:
    """The hand-programming baseline on the same body, MPs and time model.

    Parameters
    ----------
    tm : TimeMatrix
        With the fixed rule's poses (one per MP, the tip closest to its normal). Only its
        nodes, local paths and poses are read: the plan passes the present matrix with the
        fixed rule's poses put in, whose times, rotations and angles are the chosen poses'.
    mps : MPSet
    checker : CollisionChecker
    config : PlanConfig
    body_bounds : (2, 3) float
    inaccessible : dict
        MP id to the reason it is left out.
    measured : sequence of int, optional
        The matrix nodes the plan measures (default: every MP with a pose); the baseline
        measures exactly these.

    Returns
    -------
    Plan
    """
    m = config.clearance_margin
    lo = np.minimum(body_bounds[0] - m, np.min(tm.points, axis=0) - m)
    hi = np.maximum(body_bounds[1] + m, np.max(tm.points, axis=0) + m)
    cube = ClearanceCube(lo, hi)
    if measured is None:
        measured = [i + 1 for i, pose in enumerate(tm.poses) if pose.accessible]
    order = baseline_order(tm, [v for v in measured if v != 0], config)
    b = PathBuilder(config, tm.points[0], config.home_angles)
    nodes = [*order, 0]
    tm.ensure(itertools.pairwise(nodes))  # a lazy matrix's missing legs, all at once
    for i, j in itertools.pairwise(nodes):
        mp_id = mps[j - 1].id if j else None
        target = config.home_angles if j == 0 else tm.poses[j - 1].angles
        assert target is not None
        b.rotate_to(target, mp_id)
        legs = _hand_legs(tm, i, j, cube, checker, config)
        for p in legs:
            if np.linalg.norm(p - b.position) > tol.zero_length:
                b.go("dummy", p, mp_id)
        b.go("transition", tm.points[j], mp_id)
        if j:
            b.measure(mps, j - 1)
    sequence = [mps[j - 1].id for j in order if j]
    return Plan("baseline", sequence, b.moves,
                b.summary(len(sequence), inaccessible, touch_angles(tm, order)))


def _hand_legs(tm: TimeMatrix, i: int, j: int, cube: ClearanceCube,
               checker: CollisionChecker, config: PlanConfig) -> FloatArray:
    """The intermediate points a programmer would put between nodes i and j."""
    qi, qj = tm.points[i], tm.points[j]
    path = tm.local_path(i, j)
    if path is not None and len(path.dummies) == 0:  # the matrix found the straight move free
        return np.empty((0, 3))
    ri = qi + config.clearance_margin * tm.normals[i]
    rj = qj + config.clearance_margin * tm.normals[j]
    if checker.path_is_free(np.array([qi, ri, rj, qj])):
        return np.array([ri, rj])
    up = _retract(qi, tm.normals[i], cube, checker)
    down = _retract(qj, tm.normals[j], cube, checker)
    if up is None or down is None:
        return path.dummies if path is not None else np.empty((0, 3))
    legs = np.vstack([p for p in ([up], cube.surface_path(up, down), [down]) if len(p)])
    keep = np.r_[True, np.linalg.norm(np.diff(legs, axis=0), axis=1) > tol.zero_length]
    result: FloatArray = legs[keep]
    if not checker.path_is_free(np.vstack([qi, result, qj])):  # the cube's faces cross the
        return path.dummies if path is not None else result   # fixture or the table
    return result


def _retract(q: FloatArray, n: FloatArray, cube: ClearanceCube,
             checker: CollisionChecker) -> FloatArray | None:
    """Exit point on the cube along the normal, else along the first free axis."""
    for d in (n, *AXES):
        p = cube.exit_point(q, np.asarray(d, dtype=np.float64))
        if checker.segment_is_free(q, p):
            return p
    return None
