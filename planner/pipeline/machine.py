"""One machine's plan as a list of stages: prepare, matrix, sequence, orientations, legs,
bound, compare, assemble and verify, baseline.

Each stage is a function of the :class:`~planner.pipeline.problem.Run` and what the
stages before it made; :class:`~planner.pipeline.clock.StageClock` times them all and
forwards their progress.
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from typing import Any

import numpy as np

from planner.config import PlanConfig
from planner.errors import PlanningError
from planner.geometry.collision import CollisionChecker
from planner.machine import HeadFrame, describe_machine, head_frame
from planner.parallel import worker_count
from planner.paths.assembly import Plan
from planner.paths.baseline import baseline_plan
from planner.paths.legs import LegPlanner
from planner.paths.matrix import TimeMatrix, build_time_matrix, prepare
from planner.paths.memo import HOME_ID, MatrixMemo
from planner.pipeline.bounds import Bounds, joint_lower_bound
from planner.pipeline.builds import plan_builds
from planner.pipeline.clock import StageClock, StageReport, time_progress
from planner.pipeline.compare import compare_solvers
from planner.pipeline.joint import JointOrientations, choose_orientations
from planner.pipeline.polish import polish_realised
from planner.pipeline.problem import PlanOptions, Problem, Run
from planner.pipeline.repair import run_direction, safe_sequence
from planner.pipeline.result import PlanResult
from planner.pipeline.tours import Sequencing, first_tour
from planner.pipeline.verification import Verified, assemble_verified
from planner.probe.feature_clearance import feature_report
from planner.probe.pose import Pose
from planner.sequencing import MaxRuntime, StoppingCriterion, tour_cost


def plan_machine(problem: Problem, config: PlanConfig | None = None,
                 stop: StoppingCriterion | None = None, seed: int = 0,
                 options: PlanOptions | None = None) -> PlanResult:
    """Plan the inspection of ``problem`` on one machine with the builds of its rack: each
    build's stretch by :func:`plan_stretch`, joined by the changes
    (:func:`planner.pipeline.builds.plan_builds`); one build is one stretch.

    Parameters
    ----------
    problem : Problem
        A scene's fixture and table are obstacles of every check and of the verifier.
    config : PlanConfig, optional
    stop : StoppingCriterion, optional
        For the sequencing stage (default 10 s).
    seed : int
    options : PlanOptions, optional

    Returns
    -------
    PlanResult
    """
    config = config or PlanConfig()
    options = options or PlanOptions()
    if len(config.probes) == 1:
        return plan_stretch(problem, config.for_build(config.probes[0]), stop, seed, options)
    return plan_builds(problem, config, stop, seed, options, plan_stretch)


def plan_stretch(problem: Problem, config: PlanConfig | None = None,
                 stop: StoppingCriterion | None = None, seed: int = 0,
                 options: PlanOptions | None = None) -> PlanResult:
    """Plan the inspection of ``problem`` on one machine with one probe build (the first of
    ``config.probes``): matrix, sequence, path, baseline. Parameters and result as
    :func:`plan_machine`'s.
    """
    options = options or PlanOptions()
    config = config or PlanConfig()
    run = Run(problem, config.for_build(config.probes[0]), stop or MaxRuntime(10.0), seed,
              options, worker_count(options.workers))
    clock = StageClock(options.progress)
    with clock.stage("prepare") as report:
        checker = options.checker or prepare(run.scene, run.config, report, run.workers)
    with clock.stage("matrix", announce=False) as report:
        tm = build_time_matrix(checker, run.mps, run.config, workers=run.workers,
                               progress=report, chunk_runner=options.chunk_runner,
                               memo=options.memo)
    frame = head_frame(run.config.machine, run.mps.normals)
    with clock.stage("sequence") as report:
        tm, seq, run = first_tour(run, tm, report)
        fixed_poses = tm.poses  # the fixed rule's (the baseline's tips), not its matrix
    joint = None
    if run.config.orientations == "joint":
        with clock.stage("orientations", timed_as="sequence") as report:
            joint = choose_orientations(run, tm, seq, checker, frame, report)
        tm, seq = joint.tm, joint.seq
    # the fixed rule's poses to fall back on where a chosen orientation finds no safe place
    fallback = fixed_poses if tm.poses is not fixed_poses else None
    with clock.stage("legs") as report:
        legs, seq, moved = realise_legs(run, tm, seq, checker, frame, fallback, joint, report)
    bound_seconds = options.bound_seconds
    if joint is not None and bound_seconds is not None:
        bound_seconds /= 2  # the other half for the joint bound
    with clock.stage("bound") as report:
        bounds = Bounds(legs.tm, bound_seconds, report)
        seq = bounds.bounded(seq)
    comparison = compare_solvers(run, legs.tm, bounds, clock) if options.compare_seconds else []
    verified = assemble_verified(run, legs, seq, fallback, clock)
    seq, bounds = rebound(verified, bounds, bound_seconds, clock)
    extra: dict[str, Any] = {"mps_moved_off_unsafe_legs": moved + verified.moved}
    if joint is not None:
        with clock.stage("bound", announce=False) as report:
            extra |= joint.stats | joint_lower_bound(legs.tm, seq.tour, joint.candidates,
                                                     run.config, bound_seconds, report)
    with clock.stage("assemble", announce=False):
        base = baseline(run, legs.tm, checker, fixed_poses, seq)
    if options.memo is not None:
        remember(options.memo, run, legs.tm, fixed_poses, frame, seq.tour)
    clock.done()
    return result(run, legs.tm, seq, verified, base, bounds, clock, comparison, frame, extra)


def realise_legs(run: Run, tm: TimeMatrix, seq: Sequencing, checker: CollisionChecker,
                 frame: HeadFrame, fallback: list[Pose] | None,
                 joint: JointOrientations | None, report: StageReport
                 ) -> tuple[LegPlanner, Sequencing, int]:
    """The legs stage: the tour run the safer way round, every leg realised with the whole
    assembly and MPs moved off unsafe ones (an MP about to be left out tries its
    ``fallback`` pose first), then (with joint orientations) the realised polish.

    Returns
    -------
    legs : LegPlanner
        Holding the matrix of the kept poses (``legs.tm``) and every leg realised.
    seq : Sequencing
    moved : int
        MPs moved off unsafe legs or left out.

    Raises
    ------
    PlanningError
        When every MP is left out.
    """
    legs = LegPlanner(tm, checker, run.config, frame)
    seq = run_direction(seq, legs, run.workers)
    seq, moved = safe_sequence(tm, run.mps, legs, seq, run.workers, fallback,
                               progress=lambda f: report(0.9 * f), budget=run.budget)
    if not any(seq.tour):  # every MP left out: no program to polish, bound or verify
        why = next(iter(seq.inaccessible.items()), ("", "no MPs"))
        raise PlanningError(f"no MP can be measured safely ({len(seq.inaccessible)} left out; "
                            f"{why[0]}: {why[1]})")
    if joint is not None:
        polish = run.share(run.budget.polish_budget_share)
        # its rounds report nothing of their own: the share of its budget spent, meanwhile
        with time_progress(lambda f: report(0.9 + 0.1 * f),
                           None if polish is None else MaxRuntime(polish)):
            seq, polished = polish_realised(run.mps, legs, seq, joint.candidates, run.config,
                                            run.workers, fallback, polish, run.budget)
        moved += polished
    return legs, seq, moved


def remember(memo: MatrixMemo, run: Run, tm: TimeMatrix, poses: list[Pose],
             frame: HeadFrame, tour: list[int]) -> None:
    """Record the matrix's fixed-rule poses, every local path it computed (a lazy matrix's
    book holds the latest) and the plan's ``tour`` (nodes) in ``memo``, for this machine's
    next plan."""
    book = tm.book
    paths = tm.paths if book is None else book.paths
    known = (np.ones(tm.times.shape, dtype=bool) if book is None else book.known)
    memo.record(run.config, frame.ram, [HOME_ID, *(mp.id for mp in run.mps)], tm.points,
                poses, paths, known, [run.mps[v - 1].id for v in tour if v])


def rebound(verified: Verified, bounds: Bounds, seconds: float | None,
            clock: StageClock) -> tuple[Sequencing, Bounds]:
    """The tour's bound again when the verifier's repairs changed the tour (over the MPs it
    visits now, on the present matrix: an MP that fell back to its fixed pose turns
    otherwise); the bounds it came from."""
    if not verified.repairs:
        return verified.seq, bounds
    with clock.stage("bound", announce=False) as report:
        if bounds.tm is not verified.tm:
            bounds = Bounds(verified.tm, seconds, report)
        return bounds.bounded(verified.seq), bounds


def baseline(run: Run, tm: TimeMatrix, checker: CollisionChecker, fixed_poses: list[Pose],
             seq: Sequencing) -> Plan:
    """The hand-programming baseline of the MPs the plan measures.

    It reads the nodes, the local paths and the poses alone: the present matrix's (the
    same book and translation) with the fixed rule's poses. The programmer's clearance
    cube holds the fixture too, and stays above the table.
    """
    around = checker.body.bounds.copy()
    if run.scene.table is not None:
        around[0, 2] = max(around[0, 2], run.scene.table.z + run.config.clearance_margin)
    return baseline_plan(replace(tm, poses=list(fixed_poses)), run.mps, checker, run.config,
                         around, seq.inaccessible, seq.tour)


@dataclass(frozen=True)
class _Figures:
    """The statistics plan.json keeps beside the plans."""

    stats: dict[str, Any]
    features: list[dict[str, Any]]


def figures(run: Run, tm: TimeMatrix, seq: Sequencing, verified: Verified, bounds: Bounds,
            frame: HeadFrame, extra: dict[str, Any]) -> _Figures:
    """The matrix's statistics with the stages' own, and the feature report."""
    stats: dict[str, Any] = dict(vars(tm.stats))
    stats["mps_moved_off_unsafe_legs"] = extra.pop("mps_moved_off_unsafe_legs")
    stats.update(extra)
    stats["verifier_repairs"] = verified.repairs
    if bounds.last is not None:
        stats["lower_bound_complete"] = bounds.last.complete
        stats["lower_bound_seconds"] = bounds.last.seconds
    # what the tip-only matrix says the final tour costs, beside what its realised legs cost
    stats["tour_cost_on_matrix"] = tour_cost(seq.tour, tm.times)
    mps, plan = run.mps, verified.plan
    index = {mp.id: i for i, mp in enumerate(mps)}
    styli = {k: frame.stylus(np.asarray(tm.poses[index[k]].angles)) for k in plan.sequence
             if mps[index[k]].type.is_feature}
    check = verified.verification
    features = feature_report(mps, plan.sequence, styli, run.config,
                              check.get("rim_distance") if check else None)
    return _Figures(stats, features)


def result(run: Run, tm: TimeMatrix, seq: Sequencing, verified: Verified, base: Plan,
           bounds: Bounds, clock: StageClock, comparison: list[dict[str, Any]],
           frame: HeadFrame, extra: dict[str, Any]) -> PlanResult:
    """The plan's result from what its stages made."""
    f = figures(run, tm, seq, verified, bounds, frame, extra)
    scene = run.scene
    return PlanResult(verified.plan, base, run.options.solver, seq.result.cost, seq.bound,
                      clock.seconds, f.stats, comparison, verified.verification,
                      describe_machine(run.config, run.mps.normals), f.features,
                      scene.summary() if scene.has_fixture else {})
