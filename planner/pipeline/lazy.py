"""Solving on a lazy matrix: tours of computed legs from bounds on the rest."""

from __future__ import annotations

import copy
import time
from collections.abc import Mapping
from dataclasses import replace

from planner.arrays import FloatArray, IntArray
from planner.paths.candidates import pairs_of
from planner.paths.matrix import TimeMatrix
from planner.pipeline.budget import DEFAULT_BUDGET, SearchBudget
from planner.sequencing import (
    MaxRuntime,
    SolveResult,
    SolverParams,
    StoppingCriterion,
    TourProblem,
    solve,
    tour_cost,
)
from planner.tolerances import tol


def _patch(costs: FloatArray, tm: TimeMatrix, position: dict[int, int],
           pairs: list[tuple[int, int]]) -> None:
    """Put the computed legs of ``pairs`` (both ways) into ``costs``, whose row ``k`` is
    node ``nodes[k]`` (``position`` inverts that); pairs off those nodes are skipped."""
    book = tm.book
    assert book is not None
    for i, j in pairs:
        if i in position and j in position:
            a, b = position[i], position[j]
            costs[a, b] = book.translation[i, j] + tm.rotation[i, j]
            costs[b, a] = book.translation[j, i] + tm.rotation[j, i]


def lazy_solve(tm: TimeMatrix, nodes: IntArray, costs: FloatArray, solver: str,
               stop: StoppingCriterion, seed: int,
               params: SolverParams | Mapping[str, object] | None,
               budget: SearchBudget = DEFAULT_BUDGET) -> SolveResult | None:
    """The tour over ``nodes`` of a lazy matrix, every leg of it computed.

    Solves on ``costs`` (exact where the pair is computed, its bound elsewhere), computes
    every leg the tour uses that was only bounded, and solves again until the tour uses
    computed legs only: first with short budgets (``budget.lazy_share``), then once with
    the rest of the budget, then short again until that tour, too, is all computed
    (``budget.lazy_rounds`` solves at most). A tour whose bounded legs all come out at their
    bounds is such a tour once they are computed, at the cost the solver saw (at 5,000
    MPs every round's tour took a few dozen new legs, nearly all straight: requiring a
    tour without any took more rounds than the budget). A computed leg costs at least its
    bound, so a tour of computed legs is one the solver would also have found on the full
    matrix.

    Parameters
    ----------
    tm : TimeMatrix
        With a book; its pairs are computed in place.
    nodes : (n,) int
    costs : (n, n) float
        Patched in place as legs are computed.

    Returns
    -------
    SolveResult or None
        None when the rounds ran out with bounded legs in the tour.
    """
    book = tm.book
    assert book is not None  # (a lazy matrix has one)
    seconds = stop.seconds if isinstance(stop, MaxRuntime) else None
    short_seconds = min(seconds, max(0.5, seconds * budget.lazy_share)) if seconds else 0.0
    position = {int(v): k for k, v in enumerate(nodes)}
    phase, spent, started = "explore", 0.0, time.monotonic()  # explore, full (once), settle
    exact: SolveResult | None = None  # the last tour of computed legs only
    for _ in range(budget.lazy_rounds):
        # a criterion keeps its own clock: a new one for every solve
        each = MaxRuntime(short_seconds) if seconds else copy.deepcopy(stop)
        if phase == "full" and seconds is not None:
            each = MaxRuntime(max(short_seconds, seconds - spent))
        result = solve(TourProblem(costs), solver, each, seed, params)
        spent += result.runtime
        pending = book.unknown((int(nodes[a]), int(nodes[b]))
                               for a, b in pairs_of(result.tour.tolist()))
        exploring = phase == "explore"
        if phase == "full":
            phase = "settle"
        if pending:
            before = {p: costs[position[p[0]], position[p[1]]] for p in pending}
            book.compute(pending)
            tm.stats.lazy_rounds += 1
            # an end whose leg came out dearer than its bound (a panel between, a cavity's
            # wall) is where the bounds mislead: compute its other near pairs at once
            dearer = [(i, j) for (i, j), bound in before.items()
                      if book.translation[i, j] + tm.rotation[i, j]
                      > bound + budget.lazy_slack]
            more = book.around([v for p in dearer for v in p], budget.lazy_widen)
            more += book.between(dearer, budget.lazy_region)
            book.compute(more)
            _patch(costs, tm, position, pending + more)
            # legs that came out at their bounds leave the tour as the solver priced it:
            # computed now, it is a tour of computed legs (most bounded legs are straight)
            if any(costs[position[i], position[j]] > bound + tol.time
                   for (i, j), bound in before.items()):
                if exploring and seconds is not None:
                    # a budget above the floor is wall time, computes included; the floor
                    # is solving time (short solves' computes would end the rounds at once)
                    floor = budget.lazy_min_seconds
                    took = time.monotonic() - started if seconds > floor else spent
                    if took > max(seconds, floor):
                        return exact  # the budget is gone and the bounds still mislead
                continue
            result = replace(result, cost=tour_cost(result.tour, costs))
        if exploring and seconds is not None and spent < seconds:
            exact, phase = result, "full"
            continue
        return result
    return exact

