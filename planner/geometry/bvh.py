"""The body's triangles (and its fixture's) in an FCL bounding-volume hierarchy.

Two questions are asked of it: does a capsule of radius D0 swept along a
segment touch a triangle (the swept-capsule test, which catches a thin sheet
between two sparse nodes), and does the probe in a given pose touch the body.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import fcl
import numpy as np

from planner.arrays import FloatArray
from planner.config import KeepOut
from planner.geometry.body import Body
from planner.geometry.scene import Scene, Table, as_scene
from planner.region import REGION_EXTENT, Region, RegionTest
from planner.tolerances import tol

KeepOutSpec = tuple[tuple[float, float, float], float] | Region
"""A BVH's keep-out: a half-space's unit normal and offset, or a region of pieces."""


def quaternion_z_to(ux: float, uy: float, uz: float) -> FloatArray:
    """Unit quaternion (w, x, y, z), FCL's order, that turns +Z onto the unit vector u.

    Examples
    --------
    >>> quaternion_z_to(0.0, 0.0, -1.0).tolist()
    [0.0, 1.0, 0.0, 0.0]
    """
    w = 1.0 + uz
    if w < tol.cosine:
        return np.array([0.0, 1.0, 0.0, 0.0])
    s = math.sqrt(w * w + ux * ux + uy * uy)
    return np.array([w / s, -uy / s, ux / s, 0.0])


def bvh_keep_out(keep: KeepOut | Region | None) -> KeepOutSpec | None:
    """A machine's ``keep_out`` setting as a BVH takes it."""
    if keep is None or isinstance(keep, Region):
        return keep
    return (keep.unit, float(keep.offset))


class _RegionSolids:
    """A region as FCL solids: its half-space, its blocks in a broad-phase tree (most
    queries are far from all), and each opening's corners and outer half-spaces."""

    def __init__(self, region: Region) -> None:
        self.half = fcl.CollisionObject(fcl.Halfspace(-region.unit, -float(region.offset)),
                                        fcl.Transform())
        self.blocks = _tree(region.solids("blocks"))
        self.test = region.test()
        self.frame = region.frame
        self.corners = self.test.openings
        frame = region.frame
        self.outside: list[list[fcl.CollisionObject]] = []
        for lo, hi in self.corners:
            faces = []
            for k in range(3):  # beyond each face that is not at the region's extent
                # a contiguous copy: python-fcl reads a column view's memory as a row
                e = np.ascontiguousarray(frame[:, k])
                if lo[k] > -REGION_EXTENT:
                    faces.append(fcl.Halfspace(e, float(lo[k])))
                if hi[k] < REGION_EXTENT:
                    faces.append(fcl.Halfspace(-e, -float(hi[k])))
            self.outside.append([fcl.CollisionObject(f, fcl.Transform()) for f in faces])
        self._request = fcl.CollisionRequest()

    def collide(self, obj: fcl.CollisionObject) -> bool:
        """True when the solid enters a block, or the half-space other than wholly inside
        one opening (tried among those holding its centre, the deepest first)."""
        if self.blocks is not None:
            data = fcl.CollisionData()
            self.blocks[0].collide(obj, data, fcl.defaultCollisionCallback)
            if data.result.is_collision:
                return True
        if fcl.collide(obj, self.half, self._request, fcl.CollisionResult()) == 0:
            return False
        if not len(self.corners):
            return True
        c = obj.getTranslation() @ self.frame
        depth = np.minimum(c - self.corners[:, 0], self.corners[:, 1] - c).min(axis=1)
        for k in np.argsort(-depth).tolist():
            if depth[k] < 0:
                break
            if not any(fcl.collide(obj, f, self._request, fcl.CollisionResult()) > 0
                       for f in self.outside[k]):
                return False  # wholly inside this opening
        return True


def _tree(solids: list[tuple[FloatArray, FloatArray, FloatArray]]
          ) -> tuple[fcl.DynamicAABBTreeCollisionManager, list[fcl.CollisionObject]] | None:
    """Boxes in a broad-phase tree, with the list that keeps them alive (None: no boxes)."""
    if not solids:
        return None
    boxes = [fcl.CollisionObject(fcl.Box(*sides.tolist()), fcl.Transform(rotation, centre))
             for centre, rotation, sides in solids]
    tree = fcl.DynamicAABBTreeCollisionManager()
    tree.registerObjects(boxes)
    tree.setup()
    return tree, boxes


def _half_space(keep_out: KeepOutSpec | None
                ) -> fcl.CollisionObject | _RegionSolids | None:
    """The keep-out as FCL solids: n . x > c as a half-space (FCL's is n . x <= d: its flip);
    a region as :class:`_RegionSolids`."""
    if keep_out is None:
        return None
    if isinstance(keep_out, Region):
        return _RegionSolids(keep_out)
    return fcl.CollisionObject(fcl.Halfspace(-np.asarray(keep_out[0], dtype=np.float64),
                                             -float(keep_out[1])), fcl.Transform())


class BodyBVH:
    """An FCL BVH of the body's (and its fixture's) triangles with one reusable swept capsule.

    Parameters
    ----------
    body : Body or Scene
        A scene's fixture parts are held with the body's triangles, its table as a solid:
        every query answers for all of them. The fixture and the table alone answer
        :meth:`fixture_collides` (for the parts the body exempts at an MP).
    clearance : float
        Radius D0 of the swept capsule in mm.
    keep_out : ((3,) float, float) or Region, optional
        A unit normal n and offset c: the half-space n . x > c counts as solid (what a
        machine may not enter, such as the other machine's side of a cell), or a region's
        pieces do. Every query then answers for the body and the keep-out together.
    """

    def __init__(self, body: Body | Scene, clearance: float,
                 keep_out: KeepOutSpec | None = None) -> None:
        scene = as_scene(body)
        self.scene = scene
        self._source = body
        self._body = _mesh_object(scene.combined)
        self.clearance = float(clearance)
        self._capsule = fcl.Capsule(self.clearance, 1.0)
        self._sphere = fcl.Sphere(self.clearance)
        self._capsule_obj = fcl.CollisionObject(self._capsule, fcl.Transform())
        self._sphere_obj = fcl.CollisionObject(self._sphere, fcl.Transform())
        self._request = fcl.CollisionRequest()
        self.keep_out = keep_out
        self._beyond = _half_space(keep_out)
        self._table = None if scene.table is None else _table_object(scene.table)
        self._fixture = [(p.name, _mesh_object(p.mesh)) for p in scene.fixture]
        # every part in one BVH: most checks are far from all of them, one query answers
        self._all_fixture = (None if scene.fixture_mesh is None
                             else _mesh_object(scene.fixture_mesh))

    def with_keep_out(self, keep_out: KeepOutSpec | None) -> BodyBVH:
        """The same body (its BVH shared, not rebuilt) with another keep-out."""
        other = object.__new__(BodyBVH)  # not copy.copy: that pickles, and rebuilds the BVH
        other.__dict__.update(self.__dict__)
        other.keep_out = keep_out
        other._beyond = _half_space(keep_out)
        return other

    def __reduce__(self) -> tuple[type[BodyBVH], tuple[Body | Scene, float, object]]:
        """Pickled as the body (or scene), D0 and the keep-out (FCL objects cannot be):
        rebuilt on loading."""
        return BodyBVH, (self._source, self.clearance, self.keep_out)

    @property
    def region_test(self) -> RegionTest | None:
        """The keep-out region's arrays (None: no region), for the checks that are not
        FCL's (the node test's solids, the tip's sweep)."""
        return self._beyond.test if isinstance(self._beyond, _RegionSolids) else None

    @property
    def has_fixture(self) -> bool:
        """True when fixture parts or a table are in the scene."""
        return self.scene.has_fixture

    def segment_is_free(self, a: FloatArray, b: FloatArray) -> bool:
        """True when no triangle comes within D0 of the segment ab.

        Parameters
        ----------
        a, b : (3,) float

        Returns
        -------
        bool
        """
        ax, ay, az = a.tolist()
        bx, by, bz = b.tolist()
        dx, dy, dz = bx - ax, by - ay, bz - az
        length = math.sqrt(dx * dx + dy * dy + dz * dz)
        if length <= tol.zero_length:
            self._sphere_obj.setTranslation(a)
            return not self._collides(self._sphere_obj)
        self._capsule.lz = length
        self._capsule.computeLocalAABB()
        self._capsule_obj.setTransform(fcl.Transform(
            quaternion_z_to(dx / length, dy / length, dz / length),
            np.array([ax + bx, ay + by, az + bz]) * 0.5))
        return not self._collides(self._capsule_obj)

    def path_is_free(self, points: FloatArray) -> bool:
        """True when every leg of the polyline is free."""
        return all(self.segment_is_free(points[i], points[i + 1]) for i in range(len(points) - 1))

    def _collides(self, obj: fcl.CollisionObject) -> bool:
        if isinstance(self._beyond, _RegionSolids):
            if self._beyond.collide(obj):
                return True
        elif self._beyond is not None and fcl.collide(obj, self._beyond, self._request,
                                                      fcl.CollisionResult()) > 0:
            return True
        if self._table is not None and fcl.collide(obj, self._table, self._request,
                                                   fcl.CollisionResult()) > 0:
            return True
        return bool(fcl.collide(obj, self._body, self._request, fcl.CollisionResult()) > 0)

    def any_collides(self, objects: Sequence[fcl.CollisionObject]) -> bool:
        """True when any of the given placed collision objects touches the body."""
        return any(self._collides(o) for o in objects)

    def fixture_collides(self, objects: Sequence[fcl.CollisionObject]) -> str | None:
        """The name of the first fixture part (or ``"table"``) any of the placed objects
        touches, None when they touch neither: the check of the parts the body exempts."""
        for obj in objects:
            if self._table is not None and fcl.collide(obj, self._table, self._request,
                                                       fcl.CollisionResult()) > 0:
                return "table"
            if self._all_fixture is None or fcl.collide(obj, self._all_fixture, self._request,
                                                        fcl.CollisionResult()) == 0:
                continue
            for name, part in self._fixture:
                if fcl.collide(obj, part, self._request, fcl.CollisionResult()) > 0:
                    return name
        return None

    def nearest_fixture(self, point: FloatArray) -> tuple[str, float] | None:
        """The fixture part (or ``"table"``) nearest ``point`` and its distance, mm (None
        without either)."""
        probe = fcl.CollisionObject(fcl.Sphere(1e-6), fcl.Transform(np.asarray(point, float)))
        best: tuple[str, float] | None = None
        if self.scene.table is not None:
            best = ("table", max(float(point[2]) - self.scene.table.z, 0.0))
        for name, part in self._fixture:
            d = float(fcl.distance(probe, part, fcl.DistanceRequest(), fcl.DistanceResult()))
            if best is None or d < best[1]:
                best = (name, max(d, 0.0))
        return best


def _mesh_object(mesh: Body) -> fcl.CollisionObject:
    model = fcl.BVHModel()
    model.beginModel(len(mesh.vertices), len(mesh.faces))
    model.addSubModel(np.ascontiguousarray(mesh.vertices, dtype=np.float64),
                      np.ascontiguousarray(mesh.faces, dtype=np.int32))
    model.endModel()
    return fcl.CollisionObject(model, fcl.Transform())


def _table_object(table: Table) -> fcl.CollisionObject:
    """The table as an FCL solid: the half-space z <= top, or its slab."""
    if not table.bounded:
        return fcl.CollisionObject(fcl.Halfspace(np.array([0.0, 0.0, 1.0]), float(table.z)),
                                   fcl.Transform())
    centre, size = table.box()
    return fcl.CollisionObject(fcl.Box(*size.tolist()), fcl.Transform(centre))
