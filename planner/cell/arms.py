"""Planning a split's two machines: at the same time, each in a process of its own with its
share of the cores, or one after the other when there is one core to share.

The two programs of a cell are independent once the plane is placed (each machine has its
own MPs, home and keep-out), so nothing one machine's plan finds changes the other's: the
only thing they share is the prepared body (its nodes and their tree, which each side maps
from one file: :func:`planner.parallel.run_side_by_side`). An :data:`ArmRunner` plans them elsewhere
instead (the service's Celery workers: ``app.jobs.arms``).
"""

from __future__ import annotations

import time
from collections.abc import Mapping, Sequence
from dataclasses import replace
from typing import Any

from planner.geometry.collision import CollisionChecker
from planner.geometry.scene import Scene
from planner.parallel import Report, run_side_by_side, worker_count
from planner.pipeline.arm import Arm, ArmPlan, ArmRunner, PlanHere
from planner.pipeline.clock import Progress
from planner.pipeline.machine import plan_machine
from planner.pipeline.problem import PlanOptions, Problem
from planner.sequencing import StoppingCriterion

__all__ = ["Arm", "ArmPlan", "ArmRunner", "PlanHere", "plan_arm", "plan_arms"]


def plan_arms(arms: Sequence[Arm], scene: Scene, checker: CollisionChecker,
              stop: StoppingCriterion, seed: int, options: PlanOptions) -> list[ArmPlan]:
    """Each arm's plan; side by side when there are two and at least two cores.

    Parameters
    ----------
    arms : sequence of Arm
        The machines with MPs.
    scene : Scene
    checker : CollisionChecker
        The body prepared once for the cell (each arm's keep-out is set on it:
        :meth:`~planner.geometry.collision.CollisionChecker.for_machine`).
    stop, seed : as :func:`planner.pipeline.plan`, for each arm.
    options : PlanOptions
        The cell's: ``workers`` (all cores by default) are shared between the arms that
        run at once (unless not ``side_by_side``); ``progress`` gets each stage as
        ``"<machine> <stage>"`` from both.

    Returns
    -------
    list of ArmPlan
        In the order of ``arms``.
    """
    workers = worker_count(options.workers)
    state = {"scene": scene, "checker": checker, "stop": stop, "seed": seed,
             "options": replace(options, progress=None, checker=None, chunk_runner=None,
                                compare_seconds=None, arm_runner=None, memo=None)}
    if options.arm_runner is not None and len(arms) > 1:
        here = {**state, "workers": workers}
        return options.arm_runner(arms, lambda arm, report: _plan_arm(here, arm, report))
    if len(arms) < 2 or workers < 2 or not options.side_by_side:
        report = options.progress or (lambda stage, f: None)
        return [_plan_arm({**state, "workers": workers}, arm, report) for arm in arms]
    share = {**state, "workers": max(1, workers // len(arms))}
    # the arm with the most MPs in this process: it starts at once, the other once its
    # process has loaded the prepared body (about 3 s for a car body)
    order = sorted(range(len(arms)), key=lambda k: -len(arms[k].mps))
    plans = run_side_by_side(_plan_arm, [arms[k] for k in order], share, options.progress,
                             here=True)
    return [plans[order.index(k)] for k in range(len(arms))]


def _plan_arm(state: Mapping[str, Any], arm: Arm, report: Report | Progress) -> ArmPlan:
    return plan_arm(arm, state["scene"], state["checker"], state["stop"], state["seed"],
                    replace(state["options"], workers=state["workers"]), report)


def plan_arm(arm: Arm, scene: Scene, checker: CollisionChecker, stop: StoppingCriterion,
             seed: int, options: PlanOptions, report: Report | Progress) -> ArmPlan:
    """One arm's plan on the cell's prepared body with the arm's keep-out, taking what it
    can from the arm's memo and recording its own there; its stages reported to ``report``
    as ``"<machine> <stage>"``."""
    started = time.time()
    checker = checker.for_machine(arm.config)
    options = replace(options, progress=_named(report, arm.name), checker=checker,
                      chunk_runner=None, compare_seconds=None, arm_runner=None, memo=arm.memo)
    result = plan_machine(Problem(scene, arm.mps), arm.config, stop, seed, options)
    return ArmPlan(result, started, time.time(), arm.memo)


def _named(report: Report | Progress, name: str) -> Progress:
    """``report`` with each stage named after the machine."""
    return lambda stage, f: report(f"{name} {stage}", f)
