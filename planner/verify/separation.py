"""The least distance between two machines' programs, over every pair of their poses.

Two programs run at the same time with no statement that makes one wait for the other, so
either machine may be anywhere along its program while the other is anywhere along its own.
They are apart whatever their timing exactly when the space one machine's parts sweep over
its whole program and the space the other's sweep keep apart: this module builds each
program's swept space as convex solids and measures the least distance between the two sets.

- A translation moves every part rigidly along a straight line: the space a convex part
  sweeps is the convex hull of the part at the move's start and at its end (exact).
- A head turn swings the parts that turn with the stylus about the pivot. It is cut into
  pieces over which no point moves more than ``chord`` mm; each piece is the hull of the
  part at the piece's two ends, the part grown first by how far an arc of that piece can
  bulge beyond its chord (``rho (1 - cos(dtheta / 2))``), so the hull contains the sweep.
- A probe change is the new build's parts at the rack.

The parts are the verifier's own placement (:func:`planner.machine.place_parts`, the model
the DMIS header describes); a cylinder is taken as the prism of ``SIDES`` sides
circumscribing it, a sphere's sweep as a capsule, a box as its corners. FCL's broad phase
(a dynamic AABB tree per program) finds the least distance between the two sets. Written
here: no library sweeps a probe assembly's parts; FCL gives the convex distances.
"""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass

import fcl
import numpy as np
from scipy.spatial import ConvexHull

from planner.arrays import FloatArray
from planner.config import PlanConfig
from planner.machine.model import (
    MOVING_IN_ROTATION,
    HeadFrame,
    Part,
    PartShape,
    head_frame,
    pivot,
    place_parts,
    reach_from_pivot,
)
from planner.paths.assembly import MoveKind, Plan
from planner.points import MPSet
from planner.verify.replay import program_starts

SIDES = 16
"""Sides of the prism a cylinder is taken as (circumscribing it: the prism contains it)."""

CHORD = 20.0
"""mm: the most a point of a turning part moves within one piece of a turn."""


@dataclass(frozen=True)
class Program:
    """One machine's program as the separation check reads it.

    Attributes
    ----------
    name : str
    plan : Plan
    mps : MPSet
        Its MPs (their normals decide a horizontal arm's default ram direction).
    config : PlanConfig
        The machine's own configuration (its machine model, home, builds).
    """

    name: str
    plan: Plan
    mps: MPSet
    config: PlanConfig


@dataclass(frozen=True)
class Near:
    """Where one program comes nearest the other: the move and the part.

    Attributes
    ----------
    program : str
    move : int
        Index in its plan's moves (-1: resting at home before the first).
    kind : str
        The move's kind (``home`` at rest).
    mp : str or None
        The MP the move belongs to.
    part : str
    build : str
    """

    program: str
    move: int
    kind: str
    mp: str | None
    part: str
    build: str


@dataclass(frozen=True)
class Separation:
    """The least distance between two programs' swept spaces.

    Attributes
    ----------
    distance : float
        mm; 0 when they meet.
    solids : (int, int)
        Convex solids each program's swept space was built of.
    near : (Near, Near) or None
        Where each program comes nearest the other.
    """

    distance: float
    solids: tuple[int, int]
    near: tuple[Near, Near] | None = None

    def to_dict(self) -> dict[str, object]:
        """Plain data for JSON."""
        return {"distance": self.distance, "solids": list(self.solids),
                "near": None if self.near is None else [vars(n) for n in self.near]}


def separation(a: Program, b: Program, chord: float = CHORD) -> Separation:
    """The least distance between any pose of program ``a`` and any pose of ``b``, every
    part of each included.

    Parameters
    ----------
    a, b : Program
    chord : float
        mm: the most a point moves within one piece of a head turn.

    Returns
    -------
    Separation
    """
    swept = [_swept(a, chord), _swept(b, chord)]
    managers = []
    for objects, _ in swept:
        manager = fcl.DynamicAABBTreeCollisionManager()
        manager.registerObjects(objects)
        manager.setup()
        managers.append(manager)
    data = fcl.DistanceData(fcl.DistanceRequest())
    managers[0].distance(managers[1], data, fcl.defaultDistanceCallback)
    # the result names the two geometries (python-fcl hands back the objects it was given)
    tags = {**swept[0][1], **swept[1][1]}
    first, second = tags.get(id(data.result.o1)), tags.get(id(data.result.o2))
    if first is not None and second is not None and first.program != a.name:
        first, second = second, first
    near = (first, second) if first is not None and second is not None else None
    return Separation(max(float(data.result.min_distance), 0.0),
                      (len(swept[0][0]), len(swept[1][0])), near)


def _swept(program: Program, chord: float
           ) -> tuple[list[fcl.CollisionObject], dict[int, Near]]:
    """The program's swept space as convex solids, and by each solid's geometry's id where
    it lies."""
    objects: list[fcl.CollisionObject] = []
    tags: dict[int, Near] = {}
    moves = program.plan.moves
    first = program.config.probes[0].name
    for k, before, after, grow in _pieces(program, chord):
        move = moves[k] if k >= 0 else None
        for p, q in zip(before, after, strict=True):
            extra = grow.get(p.name, 0.0)
            geometry, obj = _hull(_grown(p, extra), _grown(q, extra))
            objects.append(obj)
            tags[id(geometry)] = Near(
                program.name, k, "home" if move is None else move.kind.value,
                None if move is None else move.mp, p.name,
                (move.build if move is not None else None) or first)
    return objects, tags


def _pieces(program: Program, chord: float
            ) -> Iterator[tuple[int, list[Part], list[Part], dict[str, float]]]:
    """(move index, parts at a piece's start, parts at its end, growth by part) of every
    piece of every move, from home (index -1: at rest there)."""
    config = program.config
    frame = head_frame(config.machine, program.mps.normals)
    builds = {b.name: config.for_build(b) for b in config.probes}
    first = config.probes[0].name
    moves = program.plan.moves
    starts = program_starts(program.plan, builds, first, config, frame)
    on = builds[first]
    at_home = place_parts(np.asarray(config.home, dtype=np.float64),
                          frame.stylus(config.home_angles), frame, on)
    yield -1, at_home, at_home, {}
    for k, move in enumerate(moves):
        tip, angles = starts[k]
        end = starts[k + 1][0] if k + 1 < len(moves) else np.asarray(move.end, np.float64)
        cfg = builds[move.build or first]
        if move.kind == MoveKind.ROTATE:
            assert move.angles is not None
            for piece in _turn(tip, angles, np.asarray(move.angles, np.float64), cfg, frame,
                               chord):
                yield (k, *piece)
        elif move.kind == MoveKind.CHANGE:
            s = frame.stylus(angles)
            new_tip = pivot(tip, s, on) + cfg.probe.reach * s
            parts = place_parts(new_tip, s, frame, cfg)
            yield k, parts, parts, {}
        else:
            s = frame.stylus(angles)
            yield k, place_parts(tip, s, frame, cfg), place_parts(end, s, frame, cfg), {}
        on = cfg


def _turn(tip: FloatArray, start: FloatArray, end: FloatArray, config: PlanConfig,
          frame: HeadFrame, chord: float
          ) -> Iterator[tuple[list[Part], list[Part], dict[str, float]]]:
    """The pieces of a head turn about the pivot (B the short way only when it wraps)."""
    p = pivot(tip, frame.stylus(start), config)
    delta = end - start
    if config.machine.b_wraps:
        delta[1] = (delta[1] + 180.0) % 360.0 - 180.0
    turn = float(np.radians(np.abs(delta).sum()))
    rho = max(reach_from_pivot(name, config) for name in MOVING_IN_ROTATION
              if name != "extension" or config.probe.extension_length > 0)
    pieces = max(1, int(np.ceil(rho * turn / chord)))
    step = turn / pieces
    bulge = {name: reach_from_pivot(name, config) * (1 - np.cos(step / 2))
             for name in MOVING_IN_ROTATION
             if name != "extension" or config.probe.extension_length > 0}
    reach = config.probe.reach

    def parts_at(u: float) -> list[Part]:
        s = frame.stylus(start + u * delta)
        return place_parts(p + reach * s, s, frame, config)

    for k in range(pieces):
        yield parts_at(k / pieces), parts_at((k + 1) / pieces), bulge


def _grown(part: Part, extra: float) -> Part:
    """The part grown by ``extra`` mm on every side (it contains every point that near)."""
    if extra <= 0:
        return part
    length = part.length + 2 * extra if part.shape != PartShape.SPHERE else 0.0
    return Part(part.name, part.shape, part.centre, part.rotation, part.radius + extra,
                length, part.clearance)


def _corners(part: Part) -> FloatArray:
    """(m, 3) float: points whose hull contains the part (a cylinder's circumscribed prism,
    a box's corners)."""
    r, half = part.radius, part.length / 2
    if part.shape == PartShape.BOX:
        local = np.array([[x, y, z] for x in (-r, r) for y in (-r, r) for z in (-half, half)])
    else:
        outer = r / np.cos(np.pi / SIDES)
        t = 2 * np.pi * np.arange(SIDES) / SIDES
        ring = np.stack([outer * np.cos(t), outer * np.sin(t)], axis=1)
        local = np.vstack([np.c_[ring, np.full(SIDES, z)] for z in (-half, half)])
    result: FloatArray = local @ part.rotation.T + part.centre
    return result


def _hull(p: Part, q: Part) -> tuple[fcl.CollisionGeometry, fcl.CollisionObject]:
    """An FCL solid containing the part's sweep from pose ``p`` to pose ``q`` (one part),
    and its geometry (what a distance result names)."""
    if p.shape == PartShape.SPHERE:
        a, b = np.asarray(p.centre, np.float64), np.asarray(q.centre, np.float64)
        length = float(np.linalg.norm(b - a))
        if length < 1e-9:
            ball = fcl.Sphere(p.radius)
            return ball, fcl.CollisionObject(ball, fcl.Transform(a))
        z = (b - a) / length
        x = np.cross(z, [1.0, 0.0, 0.0] if abs(z[0]) < 0.9 else [0.0, 1.0, 0.0])
        x /= np.linalg.norm(x)
        rotation = np.array([x, np.cross(z, x), z]).T
        capsule = fcl.Capsule(p.radius, length)
        return capsule, fcl.CollisionObject(capsule, fcl.Transform(rotation, (a + b) / 2))
    points = np.vstack([_corners(p), _corners(q)])
    centre = points.mean(axis=0)
    local = points - centre
    hull = ConvexHull(local, qhull_options="QJ")  # joggled: coplanar corners of a pose
    faces = np.hstack([np.full((len(hull.simplices), 1), 3), hull.simplices]).ravel()
    convex = fcl.Convex(local, len(hull.simplices), faces)
    return convex, fcl.CollisionObject(convex, fcl.Transform(centre))
