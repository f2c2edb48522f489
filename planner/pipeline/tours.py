"""The sequencing stage (tours): a tour over the MPs a finite chain of local paths joins to home."""

from __future__ import annotations

import copy
from collections.abc import Mapping
from dataclasses import dataclass, replace
from typing import TYPE_CHECKING

import numpy as np

from planner.arrays import FloatArray
from planner.errors import InputError
from planner.paths.matrix import TimeMatrix, with_via_points
from planner.pipeline.budget import DEFAULT_BUDGET, SearchBudget
from planner.pipeline.clock import StageReport, time_progress
from planner.pipeline.lazy import lazy_solve
from planner.points import MPSet
from planner.sequencing import (
    MaxRuntime,
    SolveResult,
    SolverParams,
    StoppingCriterion,
    TourProblem,
    lower_bound,
    solve,
)

if TYPE_CHECKING:
    from planner.pipeline.problem import Run


@dataclass(frozen=True)
class Sequencing:
    """The tour over matrix nodes (starting at home, 0), how it was found, a lower bound
    on its cost, and the MPs left out with their reasons."""

    tour: list[int]
    result: SolveResult
    bound: float
    inaccessible: dict[str, str]


class NoFiniteTourError(InputError):
    """The solver found no tour whose legs all have a local path."""


def sequence(tm: TimeMatrix, mps: MPSet, solver: str = "default",
             stop: StoppingCriterion | None = None, seed: int = 0,
             params: SolverParams | Mapping[str, object] | None = None,
             times: FloatArray | None = None, bound: bool = True,
             budget: SearchBudget = DEFAULT_BUDGET) -> Sequencing:
    """The tour over accessible, joinable MPs, its cost, a lower bound, and the left-outs.

    MPs without a probe pose are left out with their reason; so are MPs that no
    chain of finite local paths joins to home (they cannot be in any finite tour).
    ``solver``, ``stop``, ``seed`` and ``params`` are :func:`planner.sequencing.solve`'s.
    ``times`` replaces the matrix's times (legs found unsafe or dearer since); without
    ``bound`` the lower bound is not computed (0). ``budget`` tunes a lazy matrix's
    solves (:func:`planner.pipeline.lazy.lazy_solve`).

    Returns
    -------
    Sequencing
    """
    inaccessible = {mps[i].id: p.reason for i, p in enumerate(tm.poses) if not p.accessible}
    usable = np.flatnonzero(tm.accessible)
    stop = stop or MaxRuntime(10.0)
    result = None
    for attempt in range(2):
        costs = tm.optimistic(usable, times)  # a lazy matrix's pairs not computed: bounds
        if attempt:  # the bounded legs kept leading to A_inf: the computed legs alone now
            assert tm.book is not None
            costs[~tm.book.known[np.ix_(usable, usable)]] = np.inf
        groups = TourProblem(costs).components()
        home_group = next(g for g in groups if 0 in g)
        for g in groups:
            if g is not home_group:
                for k in g:
                    inaccessible[mps[int(usable[k]) - 1].id] = (
                        "no chain of collision-free local paths joins it to home")
        nodes = usable[home_group]
        problem = TourProblem(costs if len(home_group) == len(costs)  # it copies
                              else costs[np.ix_(home_group, home_group)])
        del costs  # (N, N) at 5,000 MPs is 200 MB: the problem holds its own copy
        if tm.book is None:
            result = solve(problem, solver, stop, seed, params)
            break
        result = lazy_solve(tm, nodes, problem.costs, solver, stop, seed, params, budget)
        if result is not None:
            del problem  # (N, N): not two at once
            problem = TourProblem(tm.optimistic(nodes, times))
            break
    lazy_found = result is not None and tm.book is not None  # problem: the optimistic costs
    if result is None:
        result = solve(problem, solver, copy.deepcopy(stop), seed, params)
    if tm.book is not None and bound:  # the bound sees every pair not computed at its bound
        bounded = problem if lazy_found else TourProblem(tm.optimistic(nodes, times))
    if not result.is_feasible():
        t = result.tour
        legs = [(int(nodes[a]), int(nodes[b])) for a, b in zip(t, np.roll(t, -1), strict=True)
                if not np.isfinite(problem.costs[a, b])]
        names = ", ".join(f"{node_name(mps, a)} -> {node_name(mps, b)}" for a, b in legs[:5])
        raise NoFiniteTourError("mps", f"no tour without an A_inf leg was found; legs without a "
                                f"collision-free local path: {names}. Raise max_steps or "
                                "dummy_step, or leave these MPs out")
    found = lower_bound(bounded if tm.book is not None else problem,
                        upper=result.cost) if bound else 0.0
    return Sequencing([int(nodes[k]) for k in result.tour], result, found, inaccessible)



def node_name(mps: MPSet, node: int) -> str:
    """A matrix node's name: ``home`` or its MP's id."""
    return "home" if node == 0 else mps[node - 1].id


def first_tour(run: Run, tm: TimeMatrix, report: StageReport
               ) -> tuple[TimeMatrix, Sequencing, Run]:
    """The sequencing stage: the tour over the accessible MPs with each MP's fixed-rule
    pose; when the solver finds no tour without an A_inf leg, the approach points of other
    MPs become via points and it tries again.

    Returns
    -------
    tm : TimeMatrix
        With via points when they were needed.
    seq : Sequencing
        Without its bound (the bound stage adds it).
    run : Run
        With the criterion the retry used (a fresh one of the same seconds).
    """
    options = run.options
    try:
        with time_progress(report, run.stop):
            seq = sequence(tm, run.mps, options.solver, run.stop, run.seed, options.params,
                           bound=False, budget=run.budget)
    except NoFiniteTourError:  # pass other approach points on the way, and try again
        tm = with_via_points(tm, run.config)
        if isinstance(run.stop, MaxRuntime):
            run = replace(run, stop=MaxRuntime(run.stop.seconds))
        with time_progress(report, run.stop):
            seq = sequence(tm, run.mps, options.solver, run.stop, run.seed, options.params,
                           bound=False, budget=run.budget)
    return tm, seq, run
