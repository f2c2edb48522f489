"""Probe pose at each approach point: the head orientation that touches the MP best."""

from __future__ import annotations

from dataclasses import dataclass

import fcl
import numpy as np
import numpy.typing as npt

from planner.arrays import FloatArray
from planner.config import MachineConfig, PlanConfig
from planner.geometry.bvh import BodyBVH
from planner.machine.model import PART_NAMES, HeadFrame, Part, head_frame, place_parts
from planner.machine.sweep import AssemblySweep, grown_solid
from planner.points import MeasuringPoint, MPSet
from planner.probe.feature_clearance import feature_clearance, stem_zone
from planner.probe.head import index_grid
from planner.probe.touches import (
    MeasuringPath,
    feature_fit,
    feature_name,
    measuring_path,
    touch_cone,
)
from planner.tolerances import tol


@dataclass(frozen=True)
class Pose:
    """The head orientation chosen for one MP, or why there is none.

    Attributes
    ----------
    angles : (A, B) in degrees, or None when the MP is inaccessible.
    angle_to_normal : float
        Angle in degrees between the stylus and -normal (NaN when inaccessible).
    reason : str
        Empty when accessible, else why not.
    """

    angles: tuple[float, float] | None
    angle_to_normal: float
    reason: str = ""

    @property
    def accessible(self) -> bool:
        """True when a head orientation was found."""
        return self.angles is not None


class ProbeShape:
    """The whole probe assembly (tip, stem, probe body, head housing, ram) as FCL solids,
    each grown by its clearance, placed pose by pose.

    A cylinder grown by c is inside a cylinder of radius r + c and length L + 2c; a box
    likewise; so a pose whose grown solids touch nothing keeps every clearance. The solids
    are created once and moved by :meth:`place`.
    """

    def __init__(self, config: PlanConfig, frame: HeadFrame) -> None:
        self.config = config
        self.frame = frame
        self._objects: dict[str, fcl.CollisionObject] = {}

    def __getstate__(self) -> dict[str, object]:
        """Pickled without its FCL solids (they cannot be): made again when first used."""
        return {**self.__dict__, "_objects": {}}

    def _solid(self, part: Part) -> fcl.CollisionObject:
        obj = self._objects.get(part.name)
        if obj is None:
            obj = self._objects[part.name] = fcl.CollisionObject(grown_solid(part, 0.0),
                                                                 fcl.Transform())
        return obj

    def place(self, tip: FloatArray, direction: FloatArray,
              parts: tuple[str, ...] = PART_NAMES) -> list[fcl.CollisionObject]:
        """Put the assembly with its tip centre at ``tip`` and stylus along ``direction``.

        Parameters
        ----------
        tip : (3,) float
        direction : (3,) float
            Unit vector from the head towards the tip.
        parts : tuple of str
            Which parts to return.

        Returns
        -------
        list of fcl.CollisionObject
            The parts asked for, placed.
        """
        placed = []
        for part in place_parts(tip, direction, self.frame, self.config):
            if part.name in parts:
                obj = self._solid(part)
                obj.setTransform(fcl.Transform(part.rotation, part.centre))
                placed.append(obj)
        return placed


def in_travel(pivots: FloatArray, machine: MachineConfig) -> npt.NDArray[np.bool_]:
    """(n,) bool: which pivot positions (n, 3) lie within the machine's travel."""
    ok = np.ones(len(pivots), dtype=bool)
    for axis, limits in enumerate((machine.travel_x, machine.travel_y, machine.travel_z)):
        if limits is not None:
            ok &= (pivots[:, axis] >= limits.min) & (pivots[:, axis] <= limits.max)
    return ok


def measuring_moves_free(mp: MeasuringPoint, stylus: FloatArray, sweep: AssemblySweep,
                         config: PlanConfig, path: MeasuringPath | None = None,
                         opening_checked: bool = False) -> bool:
    """True when the assembly clears the body on every measuring move of ``mp``: touches
    stop where the ball meets the material; the stem keeps the touch clearance on touches
    and retracts.

    Inside a hole or slot the opening is modelled (:func:`feature_clearance`): tip, stem
    and probe body keep their clearance from its rims and wall, and the stem meets the
    body's mesh only beyond :func:`stem_zone` (the mesh need not cut the opening). With
    ``openings = "ignored"`` tip and stem are not checked inside a feature.

    Parameters
    ----------
    mp : MeasuringPoint
    stylus : (3,) float
    sweep : AssemblySweep
    config : PlanConfig
    path : MeasuringPath, optional
        The MP's :func:`~planner.probe.touches.measuring_path`, when the caller has it.
    opening_checked : bool
        The caller has found the opening clear already.
    """
    path = path or measuring_path(mp, config)
    points, kinds = path.points, path.kinds
    radius = config.probe.tip_diameter / 2
    feature = mp.type.is_feature
    modelled = feature and config.openings == "modelled"
    if modelled and not opening_checked and not feature_clearance(mp, stylus, config,
                                                                  path).clear:
        return False
    parts: tuple[str, ...] = (("probe_body", "extension", "head", "ram")
                              if feature and not modelled
                              else ("stem", "probe_body", "extension", "head", "ram"))
    touch = {"stem": config.machine.clearances.touch}
    covered = float(np.sqrt(max(radius ** 2 - (config.probe.stylus_diameter / 2) ** 2, 0.0)))
    trims = {"stem": stem_zone(mp, stylus, config) - covered} if modelled else None
    # the parts far from the body clear the whole path in one check (the stem's clearance
    # changes on the touches: it is swept move by move)
    far = sweep.clear_along(points, stylus, tuple(p for p in parts if p not in touch))
    parts = tuple(p for p in parts if p not in far)
    start = points[0]
    for end, kind in zip(points[1:], kinds, strict=True):
        if kind == "touch":
            travel = end - start
            end = end - radius * travel / max(float(np.linalg.norm(travel)), radius)
        lowered = touch if kind in ("touch", "retract") or modelled else None
        if not sweep.translation_is_free(start, end, stylus, parts, lowered, trims):
            return False
        start = end
    return fixture_on_measuring_moves(mp, stylus, sweep, config, path, EXEMPT_PARTS) is None


EXEMPT_PARTS = ("tip", "stem")
"""The parts the body's mesh exempts (in part) on an MP's measuring moves: the fixture and
the table never do."""


def fixture_on_measuring_moves(mp: MeasuringPoint, stylus: FloatArray, sweep: AssemblySweep,
                               config: PlanConfig, path: MeasuringPath | None = None,
                               parts: tuple[str, ...] = PART_NAMES) -> str | None:
    """The fixture part (or ``"table"``) that ``parts``, each keeping its own clearance,
    meet on the measuring moves of ``mp`` (touches stop where the ball meets the
    material); None when they meet neither or the scene has no fixture.

    Parameters
    ----------
    mp : MeasuringPoint
    stylus : (3,) float
    sweep : AssemblySweep
    config : PlanConfig
    path : MeasuringPath, optional
    parts : tuple of str

    Returns
    -------
    str or None
    """
    if not sweep.bvh.has_fixture:
        return None
    path = path or measuring_path(mp, config)
    radius = config.probe.tip_diameter / 2
    start = path.points[0]
    for end, kind in zip(path.points[1:], path.kinds, strict=True):
        if kind == "touch":
            travel = end - start
            end = end - radius * travel / max(float(np.linalg.norm(travel)), radius)
        met = sweep.fixture_blocks(start, end, stylus, parts)
        if met is not None:
            return met
        start = end
    return None


def choose_poses(approach: FloatArray, normals: FloatArray, config: PlanConfig,
                 bvh: BodyBVH, frame: HeadFrame | None = None,
                 mps: MPSet | None = None) -> list[Pose]:
    """Choose the head orientation of every MP.

    Candidates are the index-grid orientations within ``probe.max_touch_angle``
    of -normal whose pivot lies within the machine's travel, tried from the closest;
    the first whose whole assembly, with the tip at the approach point, keeps every part's
    clearance wins.

    Parameters
    ----------
    approach : (n, 3) float
        Approach points Q_i.
    normals : (n, 3) float
        Unit MP normals.
    config : PlanConfig
        The probe, the machine and the clearances.
    bvh : BodyBVH
    frame : HeadFrame, optional
        The head frame (default: the machine's, from ``normals``).
    mps : MPSet, optional
        The MPs: when given, a hole or slot must fit the tip (:func:`feature_fit`) and an
        orientation must also keep the assembly clear on the MP's measuring moves
        (:func:`measuring_moves_free`).

    Returns
    -------
    list of Pose
    """
    probe = config.probe
    frame = frame or head_frame(config.machine, normals)
    grid = index_grid(probe)
    dirs = frame.stylus(grid)
    shape = ProbeShape(config, frame)
    sweep = AssemblySweep(bvh, config, frame)
    reach = probe.reach
    cosines = -normals @ dirs.T
    poses = []
    for i in range(len(approach)):
        mp = mps[i] if mps is not None else None
        misfit = feature_fit(mp, config) if mp is not None else ""
        if misfit:
            poses.append(Pose(None, float("nan"), misfit))
            continue
        cone = touch_cone(mp, config) if mp is not None else probe.max_touch_angle
        order = np.argsort(-cosines[i], kind="stable")
        within = order[cosines[i, order] >= np.cos(np.radians(cone)) - tol.cosine]
        if len(within) == 0:
            best = float(np.degrees(np.arccos(np.clip(cosines[i, order[0]], -1, 1))))
            poses.append(Pose(None, float("nan"),
                              f"no head orientation within {cone:g} deg of the "
                              f"normal (closest {best:.1f} deg)"))
            continue
        reachable = within[in_travel(approach[i] - reach * dirs[within], config.machine)]
        if len(reachable) == 0:
            poses.append(Pose(None, float("nan"),
                              f"out of the machine's travel: the head's pivot would be outside "
                              f"it in all {len(within)} orientations within {cone:g} deg"))
            continue
        poses.append(_first_free(i, reachable, approach, dirs, grid, cosines, mp, config,
                                 bvh, shape, sweep, cone))
    return poses


def _first_free(i: int, reachable: npt.NDArray[np.intp], approach: FloatArray,
                dirs: FloatArray, grid: FloatArray, cosines: FloatArray,
                mp: MeasuringPoint | None, config: PlanConfig, bvh: BodyBVH,
                shape: ProbeShape, sweep: AssemblySweep, cone: float) -> Pose:
    """MP i's first orientation of ``reachable`` (closest first) that clears the body at
    the approach point, the feature's opening and the body on its measuring moves, or why
    none does."""
    modelled = mp is not None and mp.type.is_feature and config.openings == "modelled"
    path = measuring_path(mp, config) if mp is not None else None
    cleared: list[int] = []  # the orientations that clear the rim (all, outside features)
    for g in reachable:
        if modelled:
            assert mp is not None
            if not feature_clearance(mp, dirs[g], config, path).clear:
                continue
        cleared.append(int(g))
        if bvh.any_collides(shape.place(approach[i], dirs[g])):
            continue
        if mp is None or measuring_moves_free(mp, dirs[g], sweep, config, path,
                                              opening_checked=modelled):
            angle = float(np.degrees(np.arccos(np.clip(cosines[i, g], -1, 1))))
            return Pose((float(grid[g, 0]), float(grid[g, 1])), angle)
    met = _fixture_met(i, cleared, approach, dirs, mp, config, bvh, shape, sweep, path)
    blocked = sum(met.values())
    if cleared and blocked == len(cleared):  # the fixture blocks every one the rim allows
        return Pose(None, float("nan"), _crowded(met, len(cleared), mp, approach[i], bvh,
                                                 cone))
    also = ("" if not met else f"; the fixture blocks {blocked} of them "
            f"({_nearest(met, mp, approach[i], bvh)})")
    if modelled:
        assert mp is not None
        if not cleared:
            return Pose(None, float("nan"), f"no orientation clears the rim of the "
                                            f"{feature_name(mp)} within {cone:g} deg")
        return Pose(None, float("nan"), f"the probe collides with the body in all "
                                        f"{len(cleared)} head orientations that clear the rim "
                                        f"of the {feature_name(mp)} (of {len(reachable)} within "
                                        f"{cone:g} deg){also}")
    return Pose(None, float("nan"), f"the probe collides with the body in all {len(reachable)} "
                                    f"head orientations (at the approach point or on the "
                                    f"measuring moves) within {cone:g} deg{also}")


def _fixture_met(i: int, orientations: list[int], approach: FloatArray, dirs: FloatArray,
                 mp: MeasuringPoint | None, config: PlanConfig, bvh: BodyBVH,
                 shape: ProbeShape, sweep: AssemblySweep, path: MeasuringPath | None
                 ) -> dict[str, int]:
    """Fixture part (or "table") to how many of MP i's ``orientations`` it blocks, at the
    approach point or on the measuring moves (empty without a fixture)."""
    met: dict[str, int] = {}
    if not bvh.has_fixture:
        return met
    for g in orientations:
        name = bvh.fixture_collides(shape.place(approach[i], dirs[g]))
        if name is None and mp is not None:
            name = fixture_on_measuring_moves(mp, dirs[g], sweep, config, path)
        if name is not None:
            met[name] = met.get(name, 0) + 1
    return met


def _nearest(met: dict[str, int], mp: MeasuringPoint | None, q: FloatArray,
             bvh: BodyBVH) -> str:
    """The part that blocks the most, and how far the MP is from it."""
    name = max(met, key=lambda k: met[k])
    distance = _distance_to(bvh, name, mp.position if mp is not None else q)
    return f"most {name}, {distance:.0f} mm from the MP"


def _crowded(met: dict[str, int], total: int, mp: MeasuringPoint | None, q: FloatArray,
             bvh: BodyBVH, cone: float) -> str:
    """Why an MP whose every orientation the fixture (or the table) blocks is left out: the
    part that blocks the most of them and how near the MP it is."""
    name = max(met, key=lambda k: met[k])
    distance = _distance_to(bvh, name, mp.position if mp is not None else q)
    blocks = f"{met[name]} of the {total} head orientations within {cone:g} deg"
    others = ("" if sum(met.values()) == met[name] else
              f" (the fixture and table block the other {sum(met.values()) - met[name]})")
    if name == "table":
        return (f"the table crowds it: its top {distance:.0f} mm below the MP blocks "
                f"{blocks}{others}")
    return (f"the fixture crowds it: within {distance:.0f} mm of {name}, which blocks "
            f"{blocks}{others}")


def _distance_to(bvh: BodyBVH, name: str, point: FloatArray) -> float:
    """How far ``point`` is from the fixture part (or the table) called ``name``, mm."""
    if name == "table" and bvh.scene.table is not None:
        return float(point[2]) - bvh.scene.table.z
    part = next(p for p in bvh.scene.fixture if p.name == name)
    return max(_point_mesh_distance(part.mesh.vertices, part.mesh.faces, point), 0.0)


def _point_mesh_distance(vertices: FloatArray, faces: npt.NDArray[np.int64],
                         point: FloatArray) -> float:
    model = fcl.BVHModel()
    model.beginModel(len(vertices), len(faces))
    model.addSubModel(np.ascontiguousarray(vertices, dtype=np.float64),
                      np.ascontiguousarray(faces, dtype=np.int32))
    model.endModel()
    probe = fcl.CollisionObject(fcl.Sphere(1e-6), fcl.Transform(np.asarray(point, float)))
    return float(fcl.distance(probe, fcl.CollisionObject(model, fcl.Transform()),
                              fcl.DistanceRequest(), fcl.DistanceResult()))
