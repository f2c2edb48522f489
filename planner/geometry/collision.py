"""Is a straight move free? The DSV node test, the FCL capsule test, or both."""

from __future__ import annotations

import copy
from collections.abc import Callable
from dataclasses import dataclass
from typing import Protocol

import numpy as np
import numpy.typing as npt

from planner.arrays import FloatArray
from planner.config import CollisionMode, PlanConfig
from planner.geometry.body import Body
from planner.geometry.bvh import BodyBVH, bvh_keep_out
from planner.geometry.dsv import NodeClearance
from planner.geometry.nodes import refine_nodes
from planner.geometry.scene import Scene, as_scene
from planner.region import Region


class NodeTest(Protocol):
    """What the collision checker asks of a node test."""

    def segment_is_free(self, a: FloatArray, b: FloatArray) -> bool: ...

    def segments_free(self, a: FloatArray, b: FloatArray) -> npt.NDArray[np.bool_]: ...

    def path_is_free(self, points: FloatArray) -> bool: ...


@dataclass
class SegmentVerdicts:
    """What each test said of a batch of segments (``None`` where a test did not run)."""

    dsv_free: npt.NDArray[np.bool_] | None
    fcl_free: npt.NDArray[np.bool_] | None

    @property
    def free(self) -> npt.NDArray[np.bool_]:
        """(m,) bool: free where every test that ran says so."""
        runs = [v for v in (self.dsv_free, self.fcl_free) if v is not None]
        free: npt.NDArray[np.bool_] = np.logical_and.reduce(runs)
        return free

    @property
    def dsv_only_blocked(self) -> int:
        """Segments the node test blocks and the capsule test lets through."""
        if self.dsv_free is None or self.fcl_free is None:
            return 0
        return int((~self.dsv_free & self.fcl_free).sum())

    @property
    def fcl_only_blocked(self) -> int:
        """Segments the capsule test blocks and the node test lets through."""
        if self.dsv_free is None or self.fcl_free is None:
            return 0
        return int((self.dsv_free & ~self.fcl_free).sum())


class CollisionChecker:
    """The body prepared for collision tests: refined nodes in a box tree and a triangle BVH.

    Parameters
    ----------
    body : Body or Scene
        A scene's fixture parts get nodes and triangles like the body's; its table is a
        solid of the capsule test (see :mod:`planner.geometry.scene`).
    config : PlanConfig
        Supplies node spacing l, clearance D0 and the collision mode.
    nodes : (n, 3) float, optional
        Precomputed nodes (skips the refinement).

    Notes
    -----
    In mode ``both`` a move is free only when both tests say so. The node test
    runs first on each move (it is the cheaper one, and rejects most colliding
    moves); the capsule test runs on what the node test lets through.
    """

    def __init__(self, body: Body | Scene, config: PlanConfig, nodes: FloatArray | None = None,
                 progress: Callable[[float], None] | None = None, workers: int = 1) -> None:
        self.mode = config.collision_mode
        self.clearance = config.clearance
        self.scene = as_scene(body)
        self.body = self.scene.combined  # the fixture's triangles are the body's for every test
        body = self.body
        report = progress or (lambda f: None)
        need_dsv = self.mode in (CollisionMode.DSV, CollisionMode.BOTH)
        if need_dsv and nodes is None:
            nodes = refine_nodes(body, config.node_spacing, workers=workers)
        report(1 / 3)  # its three steps: the nodes, their box tree, the triangles' BVH
        self.dsv: NodeTest | None = (None if nodes is None or not need_dsv
                                     else NodeClearance(nodes, config.clearance))
        report(2 / 3)
        self.bvh = BodyBVH(self.scene, config.clearance, bvh_keep_out(config.machine.keep_out))
        report(1.0)

    def for_machine(self, config: PlanConfig) -> CollisionChecker:
        """The same prepared body (its nodes, their tree and its BVH shared, not rebuilt)
        with ``config``'s keep-out: a cell's machines differ only in that.

        Raises
        ------
        ValueError
            When ``config`` asks for another clearance or collision mode.
        """
        if config.clearance != self.clearance or config.collision_mode != self.mode:
            raise ValueError("a machine's checker shares the cell's clearance and collision "
                             "mode")
        other = copy.copy(self)
        other.bvh = self.bvh.with_keep_out(bvh_keep_out(config.machine.keep_out))
        return other

    @property
    def node_count(self) -> int:
        """Number of DSV nodes (0 when the DSV test is off)."""
        return 0 if not isinstance(self.dsv, NodeClearance) else len(self.dsv.nodes)

    def verdicts(self, a: FloatArray, b: FloatArray) -> SegmentVerdicts:
        """Run every test the mode asks for on each segment a[k] b[k], without short-cuts.

        Parameters
        ----------
        a, b : (m, 3) float

        Returns
        -------
        SegmentVerdicts
        """
        dsv = self.dsv.segments_free(a, b) if self.dsv is not None else None
        if dsv is not None and self.mode == CollisionMode.DSV:  # the nodes know no half-space
            dsv = dsv & self.short_of_solids(a, b)
        fcl = None
        if self.mode != CollisionMode.DSV:
            fcl = np.array([self.bvh.segment_is_free(p, q) for p, q in zip(a, b, strict=True)],
                           dtype=bool)
        return SegmentVerdicts(dsv, fcl)

    def segment_is_free(self, a: FloatArray, b: FloatArray) -> bool:
        """True when the move ab is free; stops at the first test that says no.

        The node test runs first: it rejects a colliding move fastest.
        """
        if self.dsv is not None and not self.dsv.segment_is_free(a, b):
            return False
        if self.mode == CollisionMode.DSV:
            return self._short_of_keep_out(np.array([a, b]))
        return self.bvh.segment_is_free(a, b)

    def path_is_free(self, points: FloatArray) -> bool:
        """True when every leg of the polyline ``points`` is free.

        The node test checks all legs in one batch first; the capsule test then
        checks them one by one.
        """
        if self.dsv is not None and not self.dsv.path_is_free(points):
            return False
        if self.mode == CollisionMode.DSV:
            return self._short_of_keep_out(points)
        return self.bvh.path_is_free(points)

    def _short_of_keep_out(self, points: FloatArray) -> bool:
        """True when every leg of the polyline ``points`` keeps D0 from the keep-out's
        plane and above the table's top (:meth:`short_of_solids`)."""
        pts = np.asarray(points, dtype=np.float64)
        return bool(self.short_of_solids(pts[:-1], pts[1:]).all()) if len(pts) > 1 else \
            bool(self.short_of_solids(pts, pts).all())

    def short_of_solids(self, a: FloatArray, b: FloatArray) -> npt.NDArray[np.bool_]:
        """(m,) bool: which segments a[k] b[k] keep D0 from the keep-out's plane and above
        the table's top (a segment does where its ends do: the half-spaces are convex; a
        table with an extent is held as the half-space below its top, which is stricter).
        The capsule test includes both; the node test alone does not.

        Parameters
        ----------
        a, b : (m, 3) float
        """
        a, b = np.atleast_2d(a), np.atleast_2d(b)
        ok = np.ones(len(a), dtype=bool)
        table = self.scene.table
        if table is not None:
            ok &= np.minimum(a[:, 2], b[:, 2]) >= table.z + self.clearance
        keep = self.bvh.keep_out
        test = self.bvh.region_test
        if test is not None:
            ok &= test.segments_clear(a, b, self.clearance)
        elif keep is not None and not isinstance(keep, Region):
            n, c = np.asarray(keep[0], dtype=np.float64), float(keep[1])
            ok &= np.maximum(a @ n, b @ n) <= c - self.clearance
        return ok
