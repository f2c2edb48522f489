"""The realised polish: runs and single MPs moved again once the legs are realised."""

from __future__ import annotations

import time
from collections.abc import Sequence
from dataclasses import replace

import numpy as np

from planner.arrays import FloatArray
from planner.config import PlanConfig
from planner.paths.legs import LegPlanner
from planner.paths.matrix import TimeMatrix, with_poses
from planner.pipeline.budget import DEFAULT_BUDGET, SearchBudget
from planner.pipeline.repair import safe_sequence
from planner.pipeline.tours import Sequencing
from planner.points import MPSet
from planner.probe.orientations import Candidates, pose_cost
from planner.probe.pose import Pose
from planner.sequencing import passed
from planner.sequencing.joint_moves import improve
from planner.tolerances import tol


def _realised_translation(legs: LegPlanner) -> FloatArray:
    """The tip-only translation with every leg realised so far in the present poses in its
    place: its own time less the turn, A_inf when unsafe."""
    here = legs.tm
    translation = here.translation.copy()
    for i, j, leg in legs.realised():
        translation[i, j] = np.inf if leg is None else leg.time - here.rotation[i, j]
    return translation



def polish_realised(mps: MPSet, legs: LegPlanner, seq: Sequencing, candidates: Candidates,
                    config: PlanConfig, workers: int = 1,
                    fallback: Sequence[Pose] | None = None,
                    budget: float | None = None,
                    search: SearchBudget = DEFAULT_BUDGET) -> tuple[Sequencing, int]:
    """Move runs and single MPs again once the legs are realised, and keep what is quicker.

    The repair (:func:`safe_sequence`) puts an MP moved off an unsafe leg in the first safe
    place it finds, often among MPs in other orientations (two turns where there were
    none). Each round searches (:func:`planner.sequencing.joint_moves.move_runs`, then
    :func:`~planner.sequencing.joint_moves.reinsert`) on the tip-only translation with every
    leg realised so far in its place (its own time, A_inf when unsafe), realises and
    repairs the tour it finds, and keeps it when it measures no fewer MPs in less time
    (plus touch cost); else the tour stays as it was and the rounds stop.

    Parameters
    ----------
    mps : MPSet
    legs : LegPlanner
        Holds the matrix of ``seq``'s poses (``legs.tm``) and the legs realised so far; on
        return it holds the kept tour's.
    seq : Sequencing
        A safe tour (:func:`safe_sequence`); its cost is the realised time.
    candidates : Candidates
    config : PlanConfig
    workers : int
    fallback : sequence of Pose, optional
        As for :func:`safe_sequence`.
    budget : float, optional
        Seconds the rounds may take: none starts after it, and its search stops where it
        is then (None: no limit).
    search : SearchBudget
        Its ``polish_rounds``, and the repair's tries.

    Returns
    -------
    seq : Sequencing
    moved : int
        MPs the kept rounds' repairs moved.
    """
    def objective(m: TimeMatrix, s: Sequencing) -> float:
        return s.result.cost + pose_cost([m.poses[v - 1] for v in s.tour if v], config)

    moved_total = 0
    deadline = None if budget is None else time.monotonic() + budget
    for _ in range(search.polish_rounds):
        if passed(deadline) or not any(seq.tour):  # nothing left to measure: nothing to polish
            break
        here = legs.tm
        translation = _realised_translation(legs)
        order, poses = improve(seq.tour, list(here.poses), candidates.poses, translation,
                               config.home_angles, config, deadline)
        trial_tm = with_poses(here, poses, config)
        legs_at = np.array(order), np.roll(order, -1)  # leg by leg, without an (N, N) sum
        estimate = (float((translation[legs_at] + trial_tm.rotation[legs_at]).sum())
                    + pose_cost([poses[v - 1] for v in order if v], config))
        if not estimate < objective(here, seq) - tol.time:
            break
        legs.repose(trial_tm)
        trial, moved = safe_sequence(trial_tm, mps, legs, replace(seq, tour=order),
                                     workers, fallback, budget=search)
        if (len(trial.inaccessible) > len(seq.inaccessible)
                or not objective(legs.tm, trial) < objective(here, seq) - tol.time):
            legs.repose(here)
            break
        seq, moved_total = trial, moved_total + moved
    return seq, moved_total

