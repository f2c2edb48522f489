"""A plan as a list of stages, and the one entry point for a machine and for a cell.

``plan(Problem(body, mps), config, stop, seed, solver=..., workers=...)`` returns a
:class:`Result`: a :class:`PlanResult` for one machine, a cell's
:class:`~planner.cell.result.CellResult` when ``config.cell`` is set.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from planner.exports import lazy_exports

if TYPE_CHECKING:
    from planner.pipeline.budget import DEFAULT_BUDGET, SearchBudget
    from planner.pipeline.clock import Progress, StageClock
    from planner.pipeline.entry import plan
    from planner.pipeline.kinds import Result, ResultKind
    from planner.pipeline.load import load_result, read_result
    from planner.pipeline.machine import plan_machine
    from planner.pipeline.problem import PlanOptions, Problem, Run
    from planner.pipeline.result import PlanResult
    from planner.pipeline.tours import NoFiniteTourError, Sequencing, sequence

_EXPORTS = {
    "DEFAULT_BUDGET": "planner.pipeline.budget",
    "NoFiniteTourError": "planner.pipeline.tours",
    "PlanOptions": "planner.pipeline.problem",
    "PlanResult": "planner.pipeline.result",
    "Problem": "planner.pipeline.problem",
    "Progress": "planner.pipeline.clock",
    "Result": "planner.pipeline.kinds",
    "ResultKind": "planner.pipeline.kinds",
    "Run": "planner.pipeline.problem",
    "SearchBudget": "planner.pipeline.budget",
    "Sequencing": "planner.pipeline.tours",
    "StageClock": "planner.pipeline.clock",
    "load_result": "planner.pipeline.load",
    "plan": "planner.pipeline.entry",
    "plan_machine": "planner.pipeline.machine",
    "read_result": "planner.pipeline.load",
    "sequence": "planner.pipeline.tours",
}
"""Each public name and its module: imported on first use, so that a stage module (or the
cell's result, which reads :mod:`planner.pipeline.kinds`) loads without the others."""

__all__ = [
    "DEFAULT_BUDGET",
    "NoFiniteTourError",
    "PlanOptions",
    "PlanResult",
    "Problem",
    "Progress",
    "Result",
    "ResultKind",
    "Run",
    "SearchBudget",
    "Sequencing",
    "StageClock",
    "load_result",
    "plan",
    "plan_machine",
    "read_result",
    "sequence",
]


__getattr__, __dir__ = lazy_exports(__name__, _EXPORTS)
