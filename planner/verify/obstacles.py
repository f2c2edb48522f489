"""The verifier's own model of what a plan must keep clear of: the body's triangles, the
fixture's, the table and the keep-out (a plane, or a region's pieces), measured by exact FCL
distances from each part (it shares no collision code with the planner)."""

from __future__ import annotations

import fcl
import numpy as np

from planner.arrays import FloatArray
from planner.config import PlanConfig
from planner.geometry.body import Body
from planner.geometry.scene import Scene, as_scene
from planner.machine.model import Part, PartShape, head_frame, place_parts
from planner.region import REGION_EXTENT, Region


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
        self.pieces: list[tuple[FloatArray, FloatArray, fcl.CollisionObject]] = []
        if isinstance(keep, Region):
            self.pieces = _pieces(keep)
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
        """How far the part's farthest point along the keep-out's normal stays short of its
        plane, mm (negative: the part reaches across); inf without a keep-out."""
        if self.pieces:
            return min(self._piece_distance(part, *piece) for piece in self.pieces)
        if self.plane is None:
            return float("inf")
        n, offset = self.plane
        return offset - _farthest(part, n)

    def _piece_distance(self, part: Part, frame: FloatArray, box: FloatArray,
                        solid: fcl.CollisionObject) -> float:
        """The part's distance from one piece of a region (negative inside it): the most
        any face of the box has the part beyond it, and where that is under
        :data:`EXACT_WITHIN`, FCL's exact distance (larger at the box's edges)."""
        beyond = max(max(float(box[0, k]) - _farthest(part, frame[:, k]),
                         -float(box[1, k]) - _farthest(part, -frame[:, k])) for k in range(3))
        if beyond >= EXACT_WITHIN:
            return beyond
        if fcl.collide(self._solid(part), solid, fcl.CollisionRequest(),
                       fcl.CollisionResult()) > 0:
            return min(beyond, -1e-9)
        d = float(fcl.distance(self._solid(part), solid, fcl.DistanceRequest(),
                               fcl.DistanceResult()))
        return max(beyond, d)


EXACT_WITHIN = 50.0
"""mm: nearer a region's piece than this (by its faces), a part's distance is FCL's."""


def _pieces(region: Region) -> list[tuple[FloatArray, FloatArray, fcl.CollisionObject]]:
    """Each piece of the region: its frame (columns along, across, z), its box there (low
    and high corners, (2, 3)) and the box as the verifier's own FCL solid."""
    n = np.asarray(region.normal, dtype=np.float64)
    n = n / np.linalg.norm(n)
    frame = np.column_stack([np.cross(n, [0.0, 0.0, 1.0]), n, [0.0, 0.0, 1.0]])
    out = []
    for p in region.pieces:
        box = np.array([[p.along[0], p.offset, p.height[0]],
                        [p.along[1], 2 * REGION_EXTENT, p.height[1]]])
        solid = fcl.CollisionObject(fcl.Box(*(box[1] - box[0]).tolist()),
                                    fcl.Transform(frame, frame @ box.mean(axis=0)))
        out.append((frame, box, solid))
    return out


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
