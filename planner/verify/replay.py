"""The independent verifier: every move of a plan replayed with every part of the probe
assembly, against the body's triangles, by exact distances.

It shares no collision code with the planner (not the node test, not the swept capsules,
not the pose check): it builds its own triangle BVH and asks python-fcl for distances. A
move is certified by conservative advancement: a part whose surface is d from the body,
with clearance c, can move by d - c before it could come closer than c, so the next
distance is taken no farther on than that (translations move every point of the assembly
by the travel; a head rotation by dA, dB moves a point at distance rho from the pivot by at
most rho (|dA| + |dB|)). Each part is re-measured only when its own margin is used up, and
no step is shorter than :data:`MIN_STEP`, so the certificate holds to within that.

What the CMM does is replayed, not what the plan's moves assume: a rotation turns the head
about its pivot with the machine standing still, so the tip swings and the next move starts
where the tip then is.
"""

from __future__ import annotations

import itertools
import time
from collections.abc import Callable, Collection, Mapping
from dataclasses import dataclass, replace
from typing import Any

import numpy as np

from planner.arrays import FloatArray
from planner.config import PlanConfig
from planner.geometry.body import Body
from planner.geometry.scene import Scene
from planner.machine.model import (
    MOVING_IN_ROTATION,
    PART_NAMES,
    HeadFrame,
    Part,
    head_frame,
    pivot,
    place_parts,
    reach_from_pivot,
)
from planner.parallel import map_in_workers
from planner.paths.assembly import MEASURING, Move, MoveKind, Plan
from planner.points import MeasuringPoint, MPSet, MPType
from planner.probe.feature_clearance import ZONE_MARGIN
from planner.verify.findings import MIN_STEP, Contact, Verification
from planner.verify.obstacles import ObstacleScene
from planner.verify.openings import EPS, Sheet

RIM_TOLERANCE = 1e-6
"""mm: a part inside a feature that keeps its clearance from the opening to within this
keeps it (the smallest holes' pre-hit points keep exactly min_approach from the wall)."""

POOL_MIN_MOVES = 200
"""Plans of fewer moves than this are replayed in this process: a pool's start costs one to
three seconds, a move some 7 ms (563 moves of 136 example MPs in 4.0 s)."""


def verify_plan(plan: Plan, mps: MPSet, body: Body | Scene, config: PlanConfig,
                workers: int = 1,
                progress: Callable[[float], None] | None = None) -> Verification:
    """Replay every move of ``plan`` with the whole assembly and report each contact.

    Parameters
    ----------
    plan : Plan
        Starts at ``config.home`` in ``config.home_angles``.
    mps : MPSet
        The plan's MPs (their types decide the feature exemptions; their normals the
        horizontal arm's default ram direction).
    body : Body or Scene
        A scene's fixture parts and table are measured from every part on every move, each
        part keeping its own clearance (the body's exemptions at an MP are the body's only).
    config : PlanConfig
        The machine model and the clearances.
    workers : int
        Processes replaying stretches of moves side by side (each starts where the CMM is
        after the moves before it).
    progress : callable, optional
        Called with the share of the moves replayed as each stretch is done.

    Returns
    -------
    Verification
    """
    t0 = time.perf_counter()
    frame = head_frame(config.machine, mps.normals)
    builds = {b.name: config.for_build(b) for b in config.probes}
    modelled = config.openings == "modelled"
    sheets = {mp.id: _sheet(mp, config) for mp in mps if mp.type.is_feature} if modelled else {}
    scene = ObstacleScene(body, config)
    state = {"scene": scene, "frame": frame, "moves": plan.moves,
             "types": {mp.id: mp.type for mp in mps},
             "starts": program_starts(plan, builds, config.probes[0].name, config, frame),
             "sheets": sheets, "builds": builds, "first": config.probes[0].name}
    inside = (["tip and stem inside holes, threads and slots against the body's mesh (it need "
               "not cut the opening): the stem beyond its first (depth + stem radius + touch "
               f"clearance + {ZONE_MARGIN:g} mm) / cos(tilt) from the tip centre meets the "
               "mesh, and tip, stem and probe body keep their clearance from the opening's "
               "own model (its rims and wall in the sheet)"] if modelled else
              ["tip and stem on the measuring moves of holes, threads and slots (they enter "
               "the feature, which the mesh need not model; openings = ignored)"])
    report = Verification(exempt=[
        "the tip on touch and retract moves (it meets the material by design)", *inside])
    if scene.has_fixture:
        report.exempt.append("nothing from the fixture and the table: every part keeps its "
                             "own clearance from them on every move")
    n = len(plan.moves)
    if n < POOL_MIN_MOVES:
        workers = 1
    pieces = max(1, min(n, 4 * workers)) if workers > 1 else 1
    bounds = np.linspace(0, n, pieces + 1).round().astype(int)
    stretches = [(int(a), int(b)) for a, b in itertools.pairwise(bounds) if b > a]
    for part in map_in_workers(_replay, stretches, state, workers):
        report.moves += part.moves
        if progress is not None:
            progress(report.moves / max(n, 1))
        report.contacts += part.contacts
        for name, kinds in part.min_distance.items():
            for kind, d in kinds.items():
                _record(report, name, kind, d)
        for name, d in part.keep_out_distance.items():
            report.keep_out_distance[name] = min(report.keep_out_distance.get(name, np.inf), d)
        for name, d in part.fixture_distance.items():
            report.fixture_distance[name] = min(report.fixture_distance.get(name, np.inf), d)
        for mp_id, d in part.rim_distance.items():
            report.rim_distance[mp_id] = min(report.rim_distance.get(mp_id, np.inf), d)
    report.seconds = time.perf_counter() - t0
    return report


def program_starts(plan: Plan, builds: Mapping[str, PlanConfig], first: str, config: PlanConfig,
            frame: HeadFrame) -> list[tuple[FloatArray, FloatArray]]:
    """Where the tip is and how the head stands before each move, as the CMM runs the plan
    (a touch stops at contact; a turn swings the tip about the pivot; a build change holds
    the head still: the tip jumps from the old build's reach to the new one's)."""
    tip = np.asarray(config.home, dtype=np.float64)
    angles = np.asarray(config.home_angles, dtype=np.float64)
    on = builds[first]
    out = []
    for move in plan.moves:
        out.append((tip, angles))
        if move.kind == MoveKind.ROTATE:
            assert move.angles is not None
            target = np.asarray(move.angles, dtype=np.float64)
            tip = pivot(tip, frame.stylus(angles), on) + on.probe.reach * frame.stylus(target)
            angles = target
        elif move.kind == MoveKind.CHANGE:
            new = builds[move.build or first]
            tip = pivot(tip, frame.stylus(angles), on) + new.probe.reach * frame.stylus(angles)
            on = new
        elif move.kind == MoveKind.TOUCH:
            tip = _contact_point(tip, np.asarray(move.end, dtype=np.float64),
                                 on.probe.tip_diameter / 2)
        else:
            tip = np.asarray(move.end, dtype=np.float64)
    return out


def _replay(state: Mapping[str, Any], stretch: tuple[int, int]) -> Verification:
    """The moves ``stretch[0]`` up to ``stretch[1]`` of the plan in ``state``."""
    scene, frame, types = state["scene"], state["frame"], state["types"]
    report = Verification()
    for k in range(*stretch):
        move = state["moves"][k]
        config = state["builds"][move.build or state["first"]]
        tip, angles = state["starts"][k]
        report.moves += 1
        if move.kind == MoveKind.ROTATE:
            assert move.angles is not None
            _rotate(scene, report, k, move, tip, angles,
                    np.asarray(move.angles, dtype=np.float64), frame, config)
            continue
        if move.kind == MoveKind.CHANGE:  # the new build, standing at the rack
            old = state["builds"][_build_before(state["moves"], k) or state["first"]]
            stylus = frame.stylus(angles)
            at = pivot(tip, stylus, old) + config.probe.reach * stylus
            _translate(scene, report, k, move, at, at, frame.stylus(angles), frame,
                       PART_NAMES, set(), config.machine.clearances.touch, config)
            continue
        measuring = move.kind in MEASURING
        sheet = state["sheets"].get(move.mp or "") if measuring else None
        active = _active_parts(move, types.get(move.mp or ""), sheet is not None)
        touching = move.kind in (MoveKind.TOUCH, MoveKind.RETRACT)
        lowered = {"stem"} if touching or sheet is not None else set()
        end = (state["starts"][k + 1][0] if k + 1 < len(state["moves"])
               else np.asarray(move.end, dtype=np.float64))
        stylus = frame.stylus(angles)
        inside = None
        if sheet is not None:
            inside = _Inside(sheet, _zone(sheet, stylus, config),
                             ("stem", "probe_body") if move.kind != "position"
                             else ("tip", "stem", "probe_body"), config.probe.tip_diameter / 2)
        _translate(scene, report, k, move, tip, end, stylus, frame, active, lowered,
                   config.machine.clearances.touch, config, inside)
    return report


def _build_before(moves: list[Move], k: int) -> str | None:
    """The build on before move k (None: the first)."""
    for move in reversed(moves[:k]):
        if move.kind == MoveKind.CHANGE or move.build is not None:
            return move.build
    return None


@dataclass(frozen=True)
class _Inside:
    """A move inside a hole or slot: its sheet, the stem's first mm left to the sheet's
    model, and the parts measured against the sheet."""

    sheet: Sheet
    zone: float
    parts: tuple[str, ...]
    tip_radius: float


def _sheet(mp: MeasuringPoint, config: PlanConfig) -> Sheet:
    return Sheet.around(mp, mp.thickness if mp.thickness is not None else config.sheet_thickness)


def _zone(sheet: Sheet, stylus: FloatArray, config: PlanConfig) -> float:
    """The stem's first mm from the tip centre checked against the sheet, not the mesh: as
    the plan's ``$$`` header documents it, (depth + stem radius + touch clearance + margin)
    over the cosine of the stylus's lean from the feature's axis, the depth mid-wall at
    most."""
    depth = min(config.touch_depth, sheet.thickness / 2)
    cos = max(float(-stylus @ sheet.axes[2]), 1e-6)
    return (depth + config.probe.stylus_diameter / 2 + config.machine.clearances.touch
            + ZONE_MARGIN) / cos


def _contact_point(start: FloatArray, target: FloatArray, radius: float) -> FloatArray:
    """Where a touch from ``start`` towards the nominal point ``target`` (the tip centre on
    the material, as the plan writes it) stops: when the ball's surface reaches it."""
    travel = target - start
    length = float(np.linalg.norm(travel))
    if length <= radius:
        return start
    result: FloatArray = target - radius * travel / length
    return result


def _active_parts(move: Move, mp_type: MPType | None, modelled: bool) -> tuple[str, ...]:
    """The parts measured against the body's mesh on ``move``."""
    feature = mp_type is not None and mp_type.is_feature
    if move.kind in MEASURING and feature:
        # the mesh need not cut the opening: the tip never meets it there, the stem beyond
        # its zone when the opening is modelled
        skip = ("tip",) if modelled else ("tip", "stem")
        return tuple(p for p in PART_NAMES if p not in skip)
    if move.kind in (MoveKind.TOUCH, MoveKind.RETRACT):
        return tuple(p for p in PART_NAMES if p != "tip")
    return PART_NAMES


def _record(report: Verification, part: str, kind: str, d: float) -> None:
    kinds = report.min_distance.setdefault(part, {})
    kinds[kind] = min(kinds.get(kind, np.inf), d)


def _advance(scene: ObstacleScene, report: Verification, k: int, move: Move,
             place: Callable[[float], list[Part]], bound: Callable[[str], float],
             tip_at: Callable[[float], FloatArray],
             against_body: Collection[str] = PART_NAMES, inside: _Inside | None = None,
             touch: float = 0.0) -> None:
    """Walk u from 0 to 1, re-measuring each part when its margin runs out.

    ``bound(part)`` is how far (mm) a point of the part moves at most per unit of u;
    ``place(u)`` every part at u. The parts in ``against_body`` are measured from the body;
    every part from the keep-out's plane (no exemption: no part may reach across); inside
    a hole or slot, ``inside.parts`` from its sheet too (tip and stem keeping ``touch``).
    """
    due: dict[str, float] = {}
    u = 0.0
    while True:
        parts = place(u)
        for part in parts:
            if due.get(part.name, 0.0) > u and u < 1.0:  # the end pose is always measured
                continue
            margin = np.inf
            for against, d, keep, obstacle in _measures(scene, part, against_body, inside,
                                                        touch):
                if against == "body":
                    _record(report, part.name, move.kind, d)
                elif against == "fixture":
                    report.fixture_distance[part.name] = min(
                        report.fixture_distance.get(part.name, np.inf), d)
                elif against == "keep-out":
                    report.keep_out_distance[part.name] = min(
                        report.keep_out_distance.get(part.name, np.inf), d)
                elif part.name == "stem" and move.mp is not None:
                    report.rim_distance[move.mp] = min(report.rim_distance.get(move.mp, np.inf),
                                                       d)
                slack = RIM_TOLERANCE if against == "opening" else 0.0
                if d - keep < -slack:
                    t = tip_at(u)
                    report.contacts.append(Contact(
                        k, move.kind, move.mp, part.name, d, keep,
                        (float(t[0]), float(t[1]), float(t[2])), against, obstacle))
                    return
                margin = min(margin, d - keep)
            per_u = bound(part.name)
            due[part.name] = (u + max(margin, MIN_STEP) / per_u
                              if per_u > 0 and np.isfinite(margin) else np.inf)
        if u >= 1.0:
            return
        u = min(1.0, min((due[p.name] for p in parts), default=1.0))


def _measures(scene: ObstacleScene, part: Part, against_body: Collection[str],
              inside: _Inside | None, touch: float) -> list[tuple[str, float, float, str]]:
    """(against, distance, clearance kept, obstacle) of every finite distance the part is
    measured by in this pose."""
    out = []
    if part.name in against_body:
        body_part: Part | None = part
        if inside is not None and part.name == "stem":
            body_part = _beyond(part, inside.zone, inside.tip_radius)
        if body_part is not None:
            out.append(("body", scene.distance(body_part), part.clearance, ""))
    if scene.has_fixture:  # every part, its own clearance: the body's exemptions are its own
        d, name = scene.fixture_distance(part)
        out.append(("fixture", d, scene.own[part.name], name))
    plane = scene.plane_distance(part)
    if np.isfinite(plane):
        out.append(("keep-out", plane, part.clearance, ""))
    if inside is not None and part.name in inside.parts:
        # the sheet's distance along an axis is one reached, the least up to EPS less: the
        # clearance is asked of that lower bound
        keep = (touch if part.name in ("tip", "stem") else part.clearance) + (
            EPS if part.shape != "sphere" else 0.0)
        out.append(("opening", inside.sheet.part_distance(part), keep, ""))
    return out


def _beyond(stem: Part, zone: float, radius: float) -> Part | None:
    """The stem less what lies within ``zone`` of the tip centre (None when that is all of
    it; ``radius`` the tip's): the part the body's mesh measures inside a feature."""
    starts = float(np.sqrt(max(radius ** 2 - stem.radius ** 2, 0.0)))  # where it leaves the ball
    cut = zone - starts
    if cut <= 0:
        return stem
    if cut >= stem.length:
        return None
    toward_tip = stem.rotation[:, 2]
    return replace(stem, centre=stem.centre - toward_tip * cut / 2, length=stem.length - cut)


def _translate(scene: ObstacleScene, report: Verification, k: int, move: Move, a: FloatArray,
               b: FloatArray, stylus: FloatArray, frame: HeadFrame, active: tuple[str, ...],
               lowered: set[str], touch: float, config: PlanConfig,
               inside: _Inside | None = None) -> None:
    travel = float(np.linalg.norm(b - a))
    # a translation moves every part rigidly: place them once, then shift their centres
    wanted = set(active) | set(inside.parts if inside is not None else ())
    start = [p if p.name not in lowered else replace(p, clearance=touch)
             for p in place_parts(a, stylus, frame, config)
             if p.name in wanted or scene.plane is not None or scene.has_fixture]

    def place(u: float) -> list[Part]:
        shift = u * (b - a)
        return [replace(p, centre=p.centre + shift) for p in start]

    _advance(scene, report, k, move, place, lambda name: travel, lambda u: a + u * (b - a),
             active, inside, touch)


def _rotate(scene: ObstacleScene, report: Verification, k: int, move: Move, tip: FloatArray,
            start: FloatArray, end: FloatArray, frame: HeadFrame,
            config: PlanConfig) -> FloatArray:
    """Turn the head about its pivot from ``start`` to ``end`` (A and B together, B within
    its range unless it may wrap; ``config`` carries the build on); returns where the tip
    ends up."""
    p = pivot(tip, frame.stylus(start), config)
    delta = end - start
    if config.machine.b_wraps:
        delta[1] = (delta[1] + 180.0) % 360.0 - 180.0
    turn = float(np.radians(np.abs(delta).sum()))
    reach = config.probe.reach

    def angles_at(u: float) -> FloatArray:
        result: FloatArray = start + u * delta
        return result

    def tip_at(u: float) -> FloatArray:
        result: FloatArray = p + reach * frame.stylus(angles_at(u))
        return result

    def place(u: float) -> list[Part]:
        return place_parts(tip_at(u), frame.stylus(angles_at(u)), frame, config)

    def bound(name: str) -> float:
        return reach_from_pivot(name, config) * turn if name in MOVING_IN_ROTATION else 0.0

    _advance(scene, report, k, move, place, bound, tip_at)
    return tip_at(1.0)
