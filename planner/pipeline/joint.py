"""The orientations stage: each MP's head orientation chosen together with the order."""

from __future__ import annotations

import contextlib
import copy
import functools
import time
from collections.abc import Callable, Mapping
from contextlib import AbstractContextManager
from dataclasses import dataclass, replace
from typing import TYPE_CHECKING

import numpy as np

from planner.arrays import FloatArray
from planner.config import PlanConfig
from planner.geometry.collision import CollisionChecker
from planner.machine import HeadFrame
from planner.paths.matrix import TimeMatrix, with_poses
from planner.pipeline.budget import DEFAULT_BUDGET, SearchBudget
from planner.pipeline.clock import StageReport, time_progress
from planner.pipeline.tours import NoFiniteTourError, Sequencing, sequence
from planner.points import MPSet
from planner.probe.orientations import (
    Candidates,
    assign_orientations,
    least_rotation,
    orientation_candidates,
    pose_cost,
)
from planner.probe.pose import Pose
from planner.sequencing import (
    MaxRuntime,
    SolverParams,
    StoppingCriterion,
    passed,
    tour_cost,
)
from planner.sequencing.joint_moves import improve
from planner.sequencing.ruin import ruin_and_recreate, ruin_side_by_side
from planner.tolerances import tol

if TYPE_CHECKING:
    from planner.pipeline.problem import Run


SIDE_BY_SIDE_MAX = 2000
"""Most nodes of a tour whose ruin and recreate runs once per worker: each process holds the
translation and the candidates (at 5,000 MPs 200 MB and more each), and a plan that large
spends its search's budget in its starts."""

SIDE_BY_SIDE_MIN_SECONDS = 4.0
"""Fewest seconds left of the search for its ruin and recreate to run once per worker.
Starting the pool and loading the compiled steps in each worker took 0.8 to 1.0 s here when
the fork server already ran and about 4 s when the pool started it (the 3-MP plate, two
workers, idle machine); with less time left the seeds search little, and a plan given 1 s
ended its search 2 to 6 s after the search's budget, reporting no progress meanwhile (a
job's liveness check took that for a stall)."""


@dataclass
class _Search:
    """What every start of the joint search shares: the matrix, the candidates, the solver
    and the best tour so far (its poses, not its matrix: at 5,000 MPs each matrix's times
    and rotations are 400 MB, and with_poses gives the same matrix again)."""

    tm: TimeMatrix
    mps: MPSet
    candidates: Candidates
    config: PlanConfig
    solver: str
    seconds: float | StoppingCriterion
    params: SolverParams | Mapping[str, object] | None
    deadline: float | None
    best: Sequencing
    history: list[float]
    best_poses: list[Pose] | None = None
    workers: int = 1

    def objective(self, m: TimeMatrix, tour: list[int]) -> float:
        """The tour's time on ``m`` plus its poses' :func:`pose_cost`."""
        return tour_cost(tour, m.times) + pose_cost([m.poses[v - 1] for v in tour if v],
                                                    self.config)

    def keep(self, m: TimeMatrix, s: Sequencing, tour: list[int]) -> float:
        """Record ``tour`` on ``m`` when it beats the best so far; its objective."""
        value = self.objective(m, tour)
        if value < self.history[-1] - tol.time:
            self.best_poses = m.poses
            self.best = replace(s, tour=tour,
                                result=replace(s.result, cost=tour_cost(tour, m.times)))
            self.history.append(value)
        return value

    def stop(self) -> StoppingCriterion:
        """A fresh criterion for one solve."""
        if isinstance(self.seconds, (int, float)):
            return MaxRuntime(float(self.seconds))
        fresh: StoppingCriterion = copy.deepcopy(self.seconds)
        return fresh

    def tour(self, m: TimeMatrix, seed: int) -> Sequencing:
        """A tour on ``m`` without its bound."""
        return sequence(m, self.mps, self.solver, self.stop(), seed, self.params, bound=False)

    def first(self, least: FloatArray, seed: int) -> Sequencing | None:
        """A start's tour on the optimistic matrix (every pair at its least rotation, which
        a lazy matrix also bounds and patches its legs with); None when it finds no tour
        of computed legs. Its times are made for this solve alone (200 MB at 5,000 MPs)."""
        optimistic = replace(self.tm, times=self.tm.translation + least, rotation=least)
        try:
            return self.tour(optimistic, seed)
        except NoFiniteTourError:
            return None
        finally:
            del optimistic

    def rounds(self, tour: Sequencing, seed: int, report: Callable[[int], None]) -> None:
        """One start's rounds: exact orientations for the tour, a new tour on them, runs
        and single MPs moved; until a round gains nothing."""
        current = np.inf
        for r in range(self.config.orientation_rounds):
            if passed(self.deadline):
                return
            poses = list(self.tm.poses)
            picks = assign_orientations(tour.tour, self.candidates.poses,
                                        self.config.home_angles, self.config)
            for v, k in zip([v for v in tour.tour if v != 0], picks, strict=True):
                poses[v - 1] = self.candidates.poses[v - 1][k]
            moved = with_poses(self.tm, poses, self.config)
            self.keep(moved, tour, tour.tour)
            try:
                again = self.tour(moved, seed)
            except NoFiniteTourError:
                return
            del moved  # one round's matrix at a time
            order, polished = improve(again.tour, poses, self.candidates.poses,
                                      self.tm.translation, self.config.home_angles,
                                      self.config, self.deadline)
            value = self.keep(with_poses(self.tm, polished, self.config), again, order)
            report(r + 1)
            if not value < current - tol.time:
                return
            current, tour = value, replace(again, tour=order)


    def ruin(self, seed: int, search: SearchBudget) -> None:
        """:func:`planner.sequencing.ruin.ruin_and_recreate` from the best tour until the
        deadline (its steps without one), kept when it beats the best; with a deadline at
        least :data:`SIDE_BY_SIDE_MIN_SECONDS` away and more than one worker, once per
        worker from the same tour with seeds of its own
        (:func:`planner.sequencing.ruin.ruin_side_by_side`), up to ``search.ruin_seeds``,
        for tours of at most :data:`SIDE_BY_SIDE_MAX` nodes."""
        poses = self.best_poses if self.best_poses is not None else list(self.tm.poses)
        hot = (search.ruin_hot_share, search.ruin_hot_temperature)
        args = (self.best.tour, poses, self.candidates.poses, self.tm.translation,
                self.config.home_angles, self.config)
        side, deadline = min(self.workers, search.ruin_seeds), self.deadline
        if (deadline is not None and deadline - time.monotonic() >= SIDE_BY_SIDE_MIN_SECONDS
                and side > 1 and len(self.best.tour) <= SIDE_BY_SIDE_MAX):
            order, chosen = ruin_side_by_side(*args, deadline,
                                              [seed + k for k in range(side)], side,
                                              search.ruin_temperature, hot)
        else:
            order, chosen = ruin_and_recreate(*args, self.deadline, seed,
                                              search.ruin_temperature, hot=hot)
        self.keep(with_poses(self.tm, chosen, self.config), self.best, order)


def joint_sequence(tm: TimeMatrix, mps: MPSet, seq: Sequencing, candidates: Candidates,
                   config: PlanConfig, solver: str, seconds: float | StoppingCriterion,
                   seed: int, params: SolverParams | Mapping[str, object] | None,
                   report: Callable[[float], None] | None = None,
                   budget: float | None = None, search: SearchBudget = DEFAULT_BUDGET,
                   warm: list[str] | None = None, workers: int = 1
                   ) -> tuple[TimeMatrix, Sequencing, list[float]]:
    """Orientations chosen with the order.

    A first tour is found on an optimistic matrix (every pair at its least rotation over
    the two MPs' candidates, :func:`least_rotation`), so MPs that can share an orientation
    come together (``search.joint_starts`` such tours). Then, from each, for
    ``config.orientation_rounds`` rounds or until nothing gets cheaper: every MP's
    orientation exactly for the current tour (:func:`assign_orientations`), a new tour on
    the matrix those give, and runs then single MPs moved to better places and orientations
    (:func:`planner.sequencing.joint_moves.improve`: moves the alternation cannot make),
    whose tour starts the next round. With ``search.ruin_recreate`` the best tour of all
    starts is then searched by ruin and recreate until the budget ends
    (:func:`planner.sequencing.ruin.ruin_and_recreate`: many MPs out and back at once,
    which the one-at-a-time moves cannot do). The objective is the tour's time plus its poses'
    :func:`pose_cost`; when nothing beats the fixed rule's tour ``seq``, that tour is kept.

    Parameters
    ----------
    seconds : float or StoppingCriterion
        The solver's budget for each tour (the plan gives each ``joint_solve_share`` of
        its own), or a criterion (not yet used) each tour's solve gets a fresh copy of (a
        plan stopped by iterations: its every solve is then as repeatable as the first).
    budget : float, optional
        Seconds the whole search may take (the plan gives it ``joint_budget_share`` of its
        own): no round starts after it, and a local search running then stops where it is.
        None: no limit.
    search : SearchBudget
    warm : list of str, optional
        MP ids in an earlier plan's order (a cell's previous split): with
        ``search.warm_start`` the first start is that order (:func:`warm_tour`) instead of
        a solve.
    workers : int
        Processes ruin and recreate may use at once.

    Returns
    -------
    tm : TimeMatrix
        With the chosen orientations' angles and poses.
    seq : Sequencing
        The cheapest tour found, on ``tm``.
    history : list of float
        The objective of the fixed tour and of each kept improvement, s.
    """
    deadline = None if budget is None else time.monotonic() + budget
    state = _Search(tm, mps, candidates, config, solver, seconds, params, deadline, seq, [],
                    workers=workers)
    state.history.append(state.objective(tm, seq.tour))
    least = least_rotation(candidates.poses, config.home_angles, config)
    starts, rounds = search.joint_starts, config.orientation_rounds
    tell, ticking = _search_progress(report, budget, starts * rounds)
    with ticking:
        for start in range(starts):
            if passed(deadline):
                break
            if start == 0 and warm and search.warm_start:
                costs = tm.optimistic(np.asarray(seq.tour), tm.translation + least)
                tour: Sequencing | None = replace(seq, tour=warm_tour(warm, mps, seq.tour,
                                                                      costs))
            else:
                tour = state.first(least, seed + start)
            if tour is not None:  # else this start found no tour of computed legs
                state.rounds(tour, seed + start, functools.partial(_after, tell, start * rounds))
        if search.ruin_recreate and not passed(deadline):
            state.ruin(seed, search)
    best = tm if state.best_poses is None else with_poses(tm, state.best_poses, config)
    return best, state.best, state.history


def _after(tell: Callable[[int], None], before: int, done: int) -> None:
    """``tell`` the rounds done: ``before`` of earlier starts and ``done`` of this one."""
    tell(before + done)


def _search_progress(report: Callable[[float], None] | None, budget: float | None, rounds: int
                     ) -> tuple[Callable[[int], None], AbstractContextManager[None]]:
    """The joint search's progress: a callable its rounds call with how many are done, and
    a context to run the search in.

    With a budget the progress is the share of it spent, also reported by a thread
    (:func:`time_progress`) while the search runs, since its ruin and recreate reports
    nothing until the budget ends; the thread stops at the budget's end, so a search that
    overruns it shows no progress. Without, the share of its ``rounds`` done.
    """
    if report is None:
        return (lambda done: None), contextlib.nullcontext()
    if budget is None or budget <= 0:
        return (lambda done: report(min(1.0, done / rounds))), contextlib.nullcontext()
    began = time.monotonic()
    return ((lambda done: report(min(1.0, (time.monotonic() - began) / budget))),
            time_progress(report, MaxRuntime(budget)))


def warm_tour(order: list[str], mps: MPSet, nodes: list[int], costs: FloatArray) -> list[int]:
    """A tour of ``nodes`` (home, 0, first) in an earlier plan's ``order`` of MP ids: the
    nodes it names in that order, then each other one put in where it costs least
    (cheapest insertion, in the order of ``nodes``).

    Parameters
    ----------
    order : list of str
    mps : MPSet
        Node v >= 1 is MP v - 1.
    nodes : list of int
        The tour's nodes, home first.
    costs : (len(nodes), len(nodes)) float
        Between ``nodes``, in their order.

    Returns
    -------
    list of int
        Starting at home.

    Examples
    --------
    >>> from planner.points import MPSet
    >>> mps = MPSet([{"id": i, "type": "surface", "x": 0, "y": 0, "z": 0, "i": 0, "j": 0,
    ...               "k": 1} for i in "abc"])
    >>> line = np.abs(np.subtract.outer([0, 1, 2, 3], [0, 1, 2, 3])).astype(float)
    >>> warm_tour(["a", "c"], mps, [0, 1, 2, 3], line)  # b (node 2) goes between a and c
    [0, 1, 2, 3]
    """
    at = {v: k for k, v in enumerate(nodes)}
    index = {mp.id: k + 1 for k, mp in enumerate(mps)}
    tour = [0] + [index[i] for i in order if index.get(i, -1) in at and index[i] != 0]
    placed = set(tour)
    for v in nodes:
        if v in placed:
            continue
        here = np.array([at[u] for u in tour])
        after = np.roll(here, -1)
        added = costs[here, at[v]] + costs[at[v], after] - costs[here, after]
        added[~np.isfinite(added)] = np.inf
        p = int(np.argmin(added)) if np.isfinite(added).any() else len(tour) - 1
        tour.insert(p + 1, v)
        placed.add(v)
    return tour


def _earlier_tour(run: Run) -> list[str] | None:
    """The machine's order in its previous plan (a cell's earlier split), when its memo
    serves this plan's settings."""
    memo = run.options.memo
    return memo.tour if memo is not None and memo.serves(run.config) else None


@dataclass(frozen=True)
class JointOrientations:
    """What the orientations stage chose.

    Attributes
    ----------
    tm : TimeMatrix
        With the chosen orientations' angles and poses.
    seq : Sequencing
        The cheapest tour found, on ``tm``.
    candidates : Candidates
        Each MP's candidate poses (the polish and the joint bound read them again).
    stats : dict
        plan.json's orientation statistics.
    """

    tm: TimeMatrix
    seq: Sequencing
    candidates: Candidates
    stats: dict[str, float]


def choose_orientations(run: Run, tm: TimeMatrix, seq: Sequencing, checker: CollisionChecker,
                        frame: HeadFrame, report: StageReport) -> JointOrientations:
    """The orientations stage: each MP's candidate orientations (checked in the worker
    pools), then :func:`joint_sequence` from the fixed rule's tour ``seq``.

    With a time budget the search's solves get ``joint_solve_share`` of it each and the
    whole search ``joint_budget_share``; a plan stopped otherwise gives every solve a
    fresh copy of its criterion and the search no time limit.
    """
    budget = run.budget
    share = budget.candidate_share
    candidates = orientation_candidates(tm.points[1:], run.mps, tm.poses, run.config,
                                        checker.bvh, frame, run.workers,
                                        lambda f: report(share * f))
    each = run.share(budget.joint_solve_share)
    seconds: float | StoppingCriterion = each if each is not None else run.pristine_stop()
    fixed_cost, allowed = seq.result.cost, run.share(budget.joint_budget_share)
    started = time.monotonic()
    tm, seq, history = joint_sequence(
        tm, run.mps, seq, candidates, run.config, run.options.solver, seconds, run.seed,
        run.options.params, lambda f: report(share + (1 - share) * f), allowed, budget,
        _earlier_tour(run), run.workers)
    stats = {"orientation_palette": len(candidates.palette),
             "orientation_candidates": int(sum(candidates.counts)),
             "orientation_rounds_kept": len(history) - 1,
             "tour_cost_fixed_orientations": fixed_cost,
             "tour_cost_joint_orientations": seq.result.cost,
             "joint_search_seconds": time.monotonic() - started}
    if allowed is not None:  # the search's share of the plan's time limit
        stats["joint_search_budget"] = allowed
    return JointOrientations(tm, seq, candidates, stats)
