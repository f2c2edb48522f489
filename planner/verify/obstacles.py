"""The verifier's own model of what a plan must keep clear of: the body's triangles, the
fixture's, the table and the keep-out (a plane, or a region's pieces), measured by exact FCL
distances from each part (it shares no collision code with the planner)."""

from __future__ import annotations

from collections.abc import Callable

import fcl
import numpy as np

from planner.arrays import FloatArray
from planner.config import PlanConfig
from planner.geometry.body import Body
from planner.geometry.scene import Scene, as_scene
from planner.machine.model import Part, PartShape, head_frame, place_parts
from planner.region import Region


class ObstacleScene:
    """The body's triangles, the fixture's and the table, and one FCL solid per part,
    moved pose by pose."""

    def __init__(self, body: Body | Scene, config: PlanConfig) -> None:
        # Our own BVHs, not the planner's BodyBVH: the verifier shares no collision code.
        scene = as_scene(body)
        self.body = _triangles(scene.body)
        fixture = scene.fixture_mesh
        self.fixture = None if fixture is None else _triangles(fixture)
        self.fixture_names = [p.name for p in scene.fixture]
        self.face_part = scene.face_part
        self.table = scene.table
        self.table_box = None
        if scene.table is not None and scene.table.bounded:
            centre, size = scene.table.box()
            self.table_box = fcl.CollisionObject(fcl.Box(*size.tolist()),
                                                 fcl.Transform(centre))
        self.solids: dict[tuple[str, str, float, float], fcl.CollisionObject] = {}
        self.config = config
        self._source = body
        keep = config.machine.keep_out
        self.plane = None
        self.region: _RegionModel | None = None
        if isinstance(keep, Region):
            self.region = _RegionModel(keep)
            self.plane = (self.region.frame[:, 1], float(keep.offset))
        elif keep is not None:
            self.plane = (np.asarray(keep.unit), float(keep.offset))
        # every build's parts' own clearances (the builds differ in their parts, not these)
        self.own = {p.name: p.clearance for build in config.probes for p in place_parts(
            np.zeros(3), np.array([0.0, 0.0, -1.0]), head_frame(config.machine),
            config.for_build(build))}

    @property
    def has_fixture(self) -> bool:
        """True when a fixture part or the table is in the scene."""
        return self.fixture is not None or self.table is not None

    def __reduce__(self) -> tuple[type[ObstacleScene], tuple[Body | Scene, PlanConfig]]:
        """Pickled as the body (or scene) and configuration (FCL objects cannot be):
        rebuilt on loading."""
        return ObstacleScene, (self._source, self.config)

    def _solid(self, part: Part) -> fcl.CollisionObject:
        # keyed by the solid's size too: builds differ in their parts, and inside a feature
        # the stem is measured shortened (a solid cached by name alone kept its first size)
        key = (part.name, part.shape, part.radius, part.length)
        obj = self.solids.get(key)
        if obj is None:
            if part.shape == PartShape.SPHERE:
                geom = fcl.Sphere(part.radius)
            elif part.shape == PartShape.CYLINDER:
                geom = fcl.Cylinder(part.radius, part.length)
            else:
                geom = fcl.Box(2 * part.radius, 2 * part.radius, part.length)
            obj = self.solids[key] = fcl.CollisionObject(geom, fcl.Transform())
        obj.setTransform(fcl.Transform(part.rotation, part.centre))
        return obj

    def distance(self, part: Part) -> float:
        """The part's distance from the body (0 when they touch or overlap), mm."""
        d = fcl.distance(self._solid(part), self.body, fcl.DistanceRequest(),
                         fcl.DistanceResult())
        return max(float(d), 0.0)

    def fixture_distance(self, part: Part) -> tuple[float, str]:
        """The part's distance from the nearest fixture part or the table, mm, and that
        obstacle's name (inf and "" without either)."""
        best, name = float("inf"), ""
        if self.fixture is not None:
            result = fcl.DistanceResult()
            d = max(float(fcl.distance(self._solid(part), self.fixture, fcl.DistanceRequest(),
                                       result)), 0.0)
            # the triangle's index: python-fcl gives it in b1 for a shape against a BVH in
            # either order (the shape's own is -1); max() takes it whichever it fills
            triangle = max(int(result.b1), int(result.b2))
            best, name = d, self.fixture_names[int(self.face_part[triangle])]
        if self.table is not None:
            if self.table_box is not None:
                d = max(float(fcl.distance(self._solid(part), self.table_box,
                                           fcl.DistanceRequest(), fcl.DistanceResult())), 0.0)
            else:  # the floor plate: the part's lowest point above its top
                d = -self.table.z - _farthest(part, np.array([0.0, 0.0, -1.0]))
            if d < best:
                best, name = d, "table"
        return best, name

    def plane_distance(self, part: Part) -> float:
        """How far the part stays from what its machine may not enter, mm (negative: it
        reaches in); inf without a keep-out. For the plane: its farthest point along the
        normal short of the plane. For a region: the least of its distance from each block
        and its distance from the half-space or, beyond it, how deep inside an opening it
        lies (the deepest of them)."""
        if self.plane is None:
            return float("inf")
        n, offset = self.plane
        short = offset - _farthest(part, n)
        if self.region is None:
            return short
        low, high = self._extent(part)
        return min(self.region.block_distance(part, low, high, self._solid),
                   max(short, self.region.depth_inside(low, high)))

    def _extent(self, part: Part) -> tuple[FloatArray, FloatArray]:
        frame = self.region.frame if self.region is not None else np.eye(3)
        high = np.array([_farthest(part, frame[:, k]) for k in range(3)])
        low = -np.array([_farthest(part, -frame[:, k]) for k in range(3)])
        return low, high


EXACT_WITHIN = 50.0
"""mm: nearer a region's block than this (by its faces), a part's distance is FCL's."""


class _RegionModel:
    """The verifier's own model of a region: its frame, its openings' and blocks' corners
    and the blocks as FCL solids."""

    def __init__(self, region: Region) -> None:
        n = np.asarray(region.normal, dtype=np.float64)
        n = n / np.linalg.norm(n)
        self.frame = np.column_stack([np.cross(n, [0.0, 0.0, 1.0]), n, [0.0, 0.0, 1.0]])
        self.openings = np.array([[[b.along[0], b.across[0], b.height[0]],
                                   [b.along[1], b.across[1], b.height[1]]]
                                  for b in region.openings]).reshape(-1, 2, 3)
        self.blocks = np.array([[[b.along[0], b.across[0], b.height[0]],
                                 [b.along[1], b.across[1], b.height[1]]]
                                for b in region.blocks]).reshape(-1, 2, 3)
        self.solids = [fcl.CollisionObject(fcl.Box(*(hi - lo).tolist()),
                                           fcl.Transform(self.frame, self.frame @ ((lo + hi) / 2)))
                       for lo, hi in self.blocks]

    def depth_inside(self, low: FloatArray, high: FloatArray) -> float:
        """How far inside its deepest opening the box low..high lies (-inf without one)."""
        if not len(self.openings):
            return float("-inf")
        depth = np.minimum((low - self.openings[:, 0]).min(axis=1),
                           (self.openings[:, 1] - high).min(axis=1))
        return float(depth.max())

    def block_distance(self, part: Part, low: FloatArray, high: FloatArray,
                       solid_of: Callable[[Part], fcl.CollisionObject]) -> float:
        """The part's distance from the nearest block (negative inside one; inf without):
        the faces' bound, FCL's exact distance where that is under :data:`EXACT_WITHIN`."""
        if not len(self.blocks):
            return float("inf")
        bound = np.maximum(self.blocks[:, 0] - high, low - self.blocks[:, 1]).max(axis=1)
        distance = bound.copy()
        for k in np.flatnonzero(bound < EXACT_WITHIN).tolist():
            solid = solid_of(part)
            if fcl.collide(solid, self.solids[k], fcl.CollisionRequest(),
                           fcl.CollisionResult()) > 0:
                distance[k] = min(float(bound[k]), -1e-9)
            else:
                distance[k] = max(float(bound[k]), float(fcl.distance(
                    solid, self.solids[k], fcl.DistanceRequest(), fcl.DistanceResult())))
        return float(distance.min())


def _farthest(part: Part, n: FloatArray) -> float:
    """The farthest any point of the part reaches along the unit vector n (n . x).

    Written out per shape here on purpose (not the planner's FCL half-space, nor its
    ``farthest_along``: the verifier shares no check with the planner): the centre plus
    half the length along the axis's share of n, plus the section's reach across it.
    """
    axis = part.rotation[:, 2]
    along = abs(float(n @ axis))
    if part.shape == PartShape.SPHERE:
        reach = part.radius
    elif part.shape == PartShape.CYLINDER:
        reach = part.length / 2 * along + part.radius * float(np.sqrt(max(0.0, 1 - along ** 2)))
    else:
        across = abs(float(n @ part.rotation[:, 0])) + abs(float(n @ part.rotation[:, 1]))
        reach = part.length / 2 * along + part.radius * across
    return float(n @ part.centre) + reach


def _triangles(mesh: Body) -> fcl.CollisionObject:
    model = fcl.BVHModel()
    model.beginModel(len(mesh.vertices), len(mesh.faces))
    model.addSubModel(np.ascontiguousarray(mesh.vertices, dtype=np.float64),
                      np.ascontiguousarray(mesh.faces, dtype=np.int32))
    model.endModel()
    return fcl.CollisionObject(model, fcl.Transform())
