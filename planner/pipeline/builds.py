"""A machine's program over the probe builds of its rack.

The first build (on at home) measures every MP it can. Each next build measures, after a
change at the rack, what the builds before it left out; the program then changes back, so
it ends as it starts, the first build on at home (the next body's run starts the same
way). Each build's stretch is planned by the one-build pipeline
(:func:`planner.pipeline.machine.plan_stretch`) from home and back; a change is a rack
visit: from home to the rack with the head at the home angles, the change, and back.

Why stretches and not a build per MP in the joint search: a change costs the rack's
``change_time`` (20 s by default) and two trips, more than any head turn, so a tour
that changes more than once per build it needs is never shorter; planning each build's
MPs in its own stretch gives that tour, with every stage of the one-build pipeline
unchanged. An MP the first build measures stays with it (the straight stylus is the
stiffer), so a build change is made only for MPs no build before it measures.
"""

from __future__ import annotations

import copy
import time
from collections.abc import Callable, Sequence
from dataclasses import replace
from typing import Any

import numpy as np

from planner.arrays import FloatArray
from planner.config import PlanConfig
from planner.errors import PlanningError
from planner.geometry.collision import CollisionChecker
from planner.machine import HeadFrame, describe_machine, head_frame, pivot
from planner.machine.sweep import AssemblySweep
from planner.parallel import worker_count
from planner.paths.assembly import Move, MoveKind, Plan, Summary
from planner.paths.matrix import prepare
from planner.pipeline.clock import Progress
from planner.pipeline.problem import PlanOptions, Problem
from planner.pipeline.result import PlanResult
from planner.points import MeasuringPoint, MPSet
from planner.probe.head import index_grid
from planner.probe.pose import in_travel
from planner.probe.touches import feature_fit, touch_cone
from planner.sequencing import MaxRuntime, StoppingCriterion


def rack_pivot(config: PlanConfig, frame: HeadFrame) -> FloatArray:
    """(3,) float: where the head's pivot stands at a change (``rack.position``, or beside
    home: ``rack.offset`` along e1 from the first build's pivot at home)."""
    if config.rack.position is not None:
        return np.asarray(config.rack.position, dtype=np.float64)
    first = config.for_build(config.probes[0])
    at_home = pivot(np.asarray(config.home, dtype=np.float64),
                    frame.stylus(config.home_angles), first)
    result: FloatArray = at_home + config.rack.offset * frame.axes[0]
    return result


def rack_visit(config: PlanConfig, frame: HeadFrame, old: str, new: str) -> list[Move]:
    """The moves of one change from build ``old`` to ``new``: home to the rack, the
    change, back home (the head at the home angles throughout).

    Returns
    -------
    list of Move
        A transition, the change, a transition.
    """
    s = frame.stylus(config.home_angles)
    p = rack_pivot(config, frame)
    home = np.asarray(config.home, dtype=np.float64)
    at_old = p + config.for_build(old).probe.reach * s
    at_new = p + config.for_build(new).probe.reach * s
    angles = (float(config.home_angles[0]), float(config.home_angles[1]))
    moves = []
    for a, b, build in ((home, at_old, old), (at_new, home, new)):
        length = float(np.linalg.norm(b - a))
        moves.append(Move(MoveKind.TRANSITION, _pt(b), length, length / config.speed, None,
                          angles, build=build))
    moves.insert(1, Move(MoveKind.CHANGE, _pt(at_new), 0.0, config.rack.change_time, None,
                         angles, build=new))
    return moves


def visit_blocked(checker: CollisionChecker, config: PlanConfig, frame: HeadFrame, old: str,
                  new: str) -> str | None:
    """Why the rack visit from ``old`` to ``new`` is not free (None when it is): every part
    of the build on keeps its clearance from body, fixture and table on the way there and
    back (the planner's own checks; the verifier replays the visit too)."""
    moves = rack_visit(config, frame, old, new)
    s = frame.stylus(config.home_angles)
    home = np.asarray(config.home, dtype=np.float64)
    legs = ((old, home, np.asarray(moves[0].end)), (new, np.asarray(moves[1].end), home))
    for build, a, b in legs:
        built = config.for_build(build)
        sweep = AssemblySweep(checker.bvh, built, frame)
        way = "to" if build == old else "from"
        at_rack = pivot(b if build == old else a, s, built)
        if not in_travel(at_rack[None, :], built.machine)[0]:
            return f"the rack's pivot {_mm3(at_rack)} is outside the machine's travel"
        if not checker.segment_is_free(a, b) or not sweep.translation_is_free(a, b, s):
            return f"the way {way} the rack meets the body with {build} on"
        met = sweep.fixture_blocks(a, b, s)
        if met is not None:
            return f"the way {way} the rack meets the {met} with {build} on"
    return None


StretchPlanner = Callable[[Problem, PlanConfig, StoppingCriterion, int, PlanOptions],
                          PlanResult]
"""Plans one build's stretch (:func:`planner.pipeline.machine.plan_stretch`)."""


def plan_builds(problem: Problem, config: PlanConfig, stop: StoppingCriterion | None,
                seed: int, options: PlanOptions, plan_stretch: StretchPlanner) -> PlanResult:
    """Plan ``problem`` on one machine with every build of ``config.probes`` (see the
    module's docstring); a later build's stretch gets the sequencing time in proportion to
    its MPs (a :class:`MaxRuntime`; another criterion is given afresh).

    Parameters
    ----------
    problem, config, stop, seed, options : as :func:`planner.pipeline.machine.plan_machine`
    plan_stretch : callable
        Plans one build's stretch.

    Returns
    -------
    PlanResult
        Its plan and baseline run every stretch and the changes between; ``matrix_stats``
        holds each build's MPs under ``builds``.
    """
    stop = stop or MaxRuntime(10.0)
    spare = copy.deepcopy(stop)  # asked nothing yet: a fresh criterion for later stretches
    report = options.progress or (lambda stage, f: None)
    config, frame, checker, prepared = _prepared(problem, config, options)
    options = replace(options, checker=checker)
    first = config.probes[0].name
    stretches: list[tuple[str, PlanResult]] = []
    reasons: dict[str, list[str]] = {}
    pending = list(problem.mps)  # not measured by any build so far
    visit_checks: list[dict[str, Any]] = []
    visit_check: dict[str, Any] = {}
    for k, build in enumerate(config.probes):
        if not pending:
            break
        why_not = None
        if k:
            why_not, visit_check = _why_not(checker, config, frame, problem, first,
                                            build.name, options.verify)
        built = config.for_build(build)
        # the first build's own stretch says why it leaves an MP out
        tried, untried = _worth_trying(pending, built, frame) if k else (pending, {})
        if why_not is not None:
            untried = {mp.id: why_not for mp in tried} | untried
            tried = []
        for mp_id, why in untried.items():
            reasons.setdefault(mp_id, []).append(f"{build.name}: {why}")
        if not tried:
            continue
        stretch_stop = (stop if k == 0 else
                        _share_of(spare, len(tried) / len(problem.mps)))
        stretch_options = replace(options, progress=_stretch_progress(report, k, build.name),
                                  memo=options.memo if k == 0 else None)
        try:
            mps = problem.mps if k == 0 else MPSet(tried)
            done = plan_stretch(Problem(problem.scene, mps), built, stretch_stop,
                                seed, stretch_options)
        except PlanningError as exc:  # this build measures none of them
            for mp in tried:
                reasons.setdefault(mp.id, []).append(f"{build.name}: {exc}")
            continue
        stretches.append((build.name, done))
        if k:
            visit_checks.append(visit_check)
        for mp_id, why in done.plan.summary.inaccessible.items():
            reasons.setdefault(mp_id, []).append(f"{build.name}: {why}")
        measured = set(done.plan.sequence)
        pending = [mp for mp in pending if mp.id not in measured]
    report("done", 1.0)
    if not stretches:
        raise PlanningError(f"no MP can be measured safely with any build "
                            f"({'; '.join(next(iter(reasons.values()), []))})")
    inaccessible = {mp.id: "; ".join(reasons[mp.id]) for mp in pending}
    done = joined(config, frame, problem, stretches, inaccessible, visit_checks)
    if prepared:
        done.stage_seconds["prepare"] = prepared
    return done


def _prepared(problem: Problem, config: PlanConfig, options: PlanOptions
              ) -> tuple[PlanConfig, HeadFrame, CollisionChecker, float]:
    """The configuration with the machine's ram direction fixed (where all its MPs put
    it: a stretch's own few would choose the default direction anew), its head frame, the
    prepared body (``options.checker``'s, else prepared here, once for every stretch) and
    the seconds preparing it took."""
    frame = head_frame(config.machine, problem.mps.normals)
    ram = tuple(float(x) for x in frame.ram)
    config = config.model_copy(update={"machine": config.machine.model_copy(
        update={"ram_direction": ram})})
    if options.checker is not None:
        return config, frame, options.checker, 0.0
    report = options.progress or (lambda stage, f: None)
    report("prepare", 0.0)
    t = time.perf_counter()
    checker = prepare(problem.scene, config, lambda f: report("prepare", f),
                      worker_count(options.workers))
    return config, frame, checker, time.perf_counter() - t


def _why_not(checker: CollisionChecker, config: PlanConfig, frame: HeadFrame,
             problem: Problem, first: str, build: str, verify: bool
             ) -> tuple[str | None, dict[str, Any]]:
    """Why no MP is tried with ``build`` for want of its change (None: the rack can be
    visited to put it on and again to take it off), and with ``verify`` the verifier's
    report on those two visits (it replays them with its own code; a contact it finds
    leaves the build unused)."""
    blocked = (visit_blocked(checker, config, frame, first, build)
               or visit_blocked(checker, config, frame, build, first))
    if blocked is not None or not verify:
        return blocked, {}
    from planner.verify import verify_plan  # the verifier's own replay

    moves = rack_visit(config, frame, first, build) + rack_visit(config, frame, build, first)
    check = verify_plan(Plan("rack visits", [], moves, _empty()), problem.mps, problem.scene,
                        config)
    if check.contacts:
        c = check.contacts[0]
        return (f"the verifier finds the {c.part} of {moves[c.move].build} within "
                f"{c.clearance:g} mm of the {c.against} on a visit to the rack"), {}
    return None, check.to_dict()


def _worth_trying(left: list[MeasuringPoint], config: PlanConfig, frame: HeadFrame
                  ) -> tuple[list[MeasuringPoint], dict[str, str]]:
    """The MPs of ``left`` a build might measure, and why each other is not tried: no
    orientation of the head (every build's) within its touch cone of the MP's -n, or a
    hole or slot this build's tip does not fit. Only a build's own parts change with it."""
    grid = frame.stylus(index_grid(config.probe))
    tried, untried = [], {}
    for mp in left:
        cone = touch_cone(mp, config)
        misfit = feature_fit(mp, config)
        if misfit:
            untried[mp.id] = f"not tried: {misfit}"
        elif not (grid @ -mp.normal >= np.cos(np.radians(cone)) - 1e-9).any():
            untried[mp.id] = f"not tried: no head orientation within {cone:g} deg of the normal"
        else:
            tried.append(mp)
    return tried, untried


def _share_of(stop: StoppingCriterion, share: float) -> StoppingCriterion:
    """A fresh copy of ``stop``; a :class:`MaxRuntime` cut to ``share`` of its seconds
    (at least one)."""
    if isinstance(stop, MaxRuntime):
        return MaxRuntime(max(1.0, stop.seconds * share))
    return copy.deepcopy(stop)


def _stretch_progress(report: Progress, k: int, build: str) -> Progress:
    """A stretch's progress: the first's stages as they are, a later one's named after its
    build; no stretch says "done" (the program is done after the last)."""
    def forward(stage: str, fraction: float) -> None:
        if stage != "done":
            report(stage if k == 0 else f"{build} {stage}", fraction)
    return forward


def joined(config: PlanConfig, frame: HeadFrame, problem: Problem,
           stretches: Sequence[tuple[str, PlanResult]], inaccessible: dict[str, str],
           visit_checks: Sequence[dict[str, Any]] = ()) -> PlanResult:
    """One program of the stretches: the first's, then for each other a change to its
    build, its stretch, and at the end a change back to the first build.

    Parameters
    ----------
    config : PlanConfig
    frame : HeadFrame
    problem : Problem
        Every MP of the machine, on its scene.
    stretches : sequence of (build name, PlanResult)
        In the order they run; each from home and back.
    inaccessible : dict
        MP id to why no build measures it.
    visit_checks : sequence of dict
        The verifier's reports on each later build's visits to the rack, there and back
        (with more than two builds a change between two later builds runs legs of two of
        them: each leg is in a report). Empty when not verified.

    Tour cost and lower bound are the stretches' sums: the changes' time is the same
    whatever their tours, and the summary gives it apart (``change_time``).
    """
    first = config.probes[0].name
    mps = problem.mps
    order = [name for name, _ in stretches]
    builds = {mp_id: name for name, r in stretches for mp_id in r.plan.sequence}
    visits: list[list[Move]] = []
    on = first
    for name in [*order, first]:
        if name != on:
            visits.append(rack_visit(config, frame, on, name))
            on = name
    plan = _joined_plans("optimised", [(n, r.plan) for n, r in stretches], visits, order,
                         first, inaccessible, builds)
    base = _joined_plans("baseline", [(n, r.baseline) for n, r in stretches], visits, order,
                         first, inaccessible, builds)
    head = stretches[0][1]
    stats: dict[str, Any] = dict(head.matrix_stats)
    later = [r.matrix_stats for _, r in stretches[1:]]
    stats["verifier_repairs"] = sum(s.get("verifier_repairs", 0) for s in [stats, *later])
    if "lower_bound_complete" in stats:
        stats["lower_bound_complete"] = all(s.get("lower_bound_complete", True)
                                            for s in [stats, *later])
    stats["builds"] = [{"name": n, "mps": len(r.plan.sequence),
                        "tour_cost": r.tour_cost, "lower_bound": r.lower_bound}
                       for n, r in stretches]
    seconds = dict(head.stage_seconds)
    for name, r in stretches[1:]:
        for stage, t in r.stage_seconds.items():
            seconds[f"{name} {stage}"] = t
    verification = _joined_checks([r.verification for _, r in stretches], visit_checks)
    return PlanResult(plan, base, head.solver, sum(r.tour_cost for _, r in stretches),
                      sum(r.lower_bound for _, r in stretches),
                      seconds, stats, head.solver_comparison, verification,
                      describe_machine(config, mps.normals),
                      [f for _, r in stretches for f in r.features], head.scene)


def _joined_plans(name: str, plans: Sequence[tuple[str, Plan]], visits: list[list[Move]],
                  order: list[str], first: str, inaccessible: dict[str, str],
                  builds: dict[str, str]) -> Plan:
    """The stretches' plans run one after the other with the visits between."""
    moves: list[Move] = []
    visit = iter(visits)
    on = first
    for build, p in plans:
        if build != on:
            moves += next(visit)
            on = build
        moves += [replace(m, build=build) for m in p.moves]
    if on != first:
        moves += next(visit)
    summaries = [p.summary for _, p in plans]
    measured = sum(s.measured for s in summaries)
    change_moves = [m for v in visits for m in v]

    def total(field: str) -> float:
        return float(sum(getattr(s, field) for s in summaries))

    bands: dict[str, int] = {}
    for s in summaries:
        for band, count in s.touch_angles.items():
            bands[band] = bands.get(band, 0) + count
    transition = total("transition_time")
    summary = Summary(
        transition_time=transition, measuring_time=total("measuring_time"),
        rotation_time=total("rotation_time"), rotations=int(total("rotations")),
        dummy_points=int(total("dummy_points")),
        probe_directions=int(total("probe_directions")),
        translation_segments=int(total("translation_segments")),
        total_time=float(sum(m.time for m in moves)), measured=measured,
        inaccessible=inaccessible,
        touch_angle_mean=(float(sum(s.touch_angle_mean * s.measured for s in summaries))
                          / measured if measured else 0.0),
        touch_angle_max=max((s.touch_angle_max for s in summaries), default=0.0),
        touch_angles={b: bands[b] for b in sorted(bands, key=lambda b: float(b.split("-")[0]))},
        changes=sum(m.kind == MoveKind.CHANGE for m in change_moves),
        change_time=float(sum(m.time for m in change_moves)),
        builds={mp_id: builds[mp_id] for _, p in plans for mp_id in p.sequence})
    return Plan(name, [mp_id for _, p in plans for mp_id in p.sequence], moves, summary)


def _joined_checks(checks: list[dict[str, Any]], visit_checks: Sequence[dict[str, Any]]
                   ) -> dict[str, Any]:
    """The verifier's reports on the stretches and on the rack visits as one (empty when
    the stretches were not verified)."""
    if not checks or not all(checks):
        return {}
    out: dict[str, Any] = copy.deepcopy(checks[0])
    for check in [*checks[1:], *(c for c in visit_checks if c)]:
        _merge(out, check)
    return out


def _empty() -> Summary:
    return Summary(0.0, 0.0, 0.0, 0, 0, 0, 0, 0.0, 0)


def _merge(into: dict[str, Any], other: dict[str, Any]) -> None:
    """Fold one verifier report into another (counts add, least distances take the least).
    The reports folded are free of contacts: a stretch is repaired until it is, a build
    whose rack visits are not is not used."""
    offset = into["moves"]
    into["moves"] += other["moves"]
    into["seconds"] += other["seconds"]
    into["repairs"] = into.get("repairs", 0) + other.get("repairs", 0)
    into["contacts"] += [{**c, "move": c["move"] + offset} for c in other["contacts"]]
    for part, kinds in other["min_distance"].items():
        mine = into["min_distance"].setdefault(part, {})
        for kind, d in kinds.items():
            mine[kind] = min(mine.get(kind, float("inf")), d)
    for key in ("keep_out_distance", "rim_distance", "fixture_distance"):
        for name, d in other[key].items():
            into[key][name] = min(into[key].get(name, float("inf")), d)
    for line in other["exempt"]:
        if line not in into["exempt"]:
            into["exempt"].append(line)


def _mm3(p: FloatArray) -> str:
    return "(" + ", ".join(f"{float(x):.0f}" for x in p) + ") mm"


def _pt(p: FloatArray) -> tuple[float, float, float]:
    return (float(p[0]), float(p[1]), float(p[2]))
