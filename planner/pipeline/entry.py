"""The one entry point: a plan for one machine, or for a cell of two."""

from __future__ import annotations

from dataclasses import replace
from typing import Any

from planner.config import PlanConfig
from planner.pipeline.kinds import Result
from planner.pipeline.machine import plan_machine
from planner.pipeline.problem import PlanOptions, Problem
from planner.sequencing import StoppingCriterion


def plan(problem: Problem, config: PlanConfig | None = None,
         stop: StoppingCriterion | None = None, seed: int = 0,
         options: PlanOptions | None = None, **overrides: Any) -> Result:
    """Plan the inspection of ``problem``: on one machine, or, when ``config.cell`` is set,
    on the cell's two machines (the cell a strategy over the one machine's pipeline,
    :func:`planner.cell.strategy.plan_cell`).

    Parameters
    ----------
    problem : Problem
        The body among its fixture and table, and the MPs.
    config : PlanConfig, optional
    stop : StoppingCriterion, optional
        For the sequencing stage of each machine (default 10 s).
    seed : int
    options : PlanOptions, optional
        How the plan runs (solver, workers, progress, ...).
    **overrides
        Fields of :class:`PlanOptions` set on ``options`` (``solver="sa"``, ``workers=1``).

    Returns
    -------
    Result
        :class:`~planner.pipeline.result.PlanResult` for one machine,
        :class:`~planner.cell.result.CellResult` for a cell; both offer the
        :class:`~planner.pipeline.kinds.Result` protocol.

    Raises
    ------
    TypeError
        For an override that is not a field of :class:`PlanOptions`.
    """
    options = replace(options or PlanOptions(), **overrides)
    config = config or PlanConfig()
    if config.cell is not None:
        from planner.cell.strategy import plan_cell
        return plan_cell(problem, config, stop, seed, options)
    return plan_machine(problem, config, stop, seed, options)
