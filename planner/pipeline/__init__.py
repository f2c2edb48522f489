"""A plan as a list of stages, and the one entry point for a machine and for a cell.

``plan(Problem(body, mps), config, stop, seed, solver=..., workers=...)`` returns a
:class:`Result`: a :class:`PlanResult` for one machine, a cell's
:class:`~planner.cell.result.CellResult` when ``config.cell`` is set.
"""

from planner.pipeline.budget import DEFAULT_BUDGET, SearchBudget
from planner.pipeline.clock import Progress, StageClock
from planner.pipeline.entry import plan
from planner.pipeline.kinds import Result, ResultKind
from planner.pipeline.load import load_result, read_result
from planner.pipeline.machine import plan_machine
from planner.pipeline.problem import PlanOptions, Problem, Run
from planner.pipeline.result import PlanResult
from planner.pipeline.tours import NoFiniteTourError, Sequencing, sequence

__all__ = ["DEFAULT_BUDGET", "NoFiniteTourError", "PlanOptions", "PlanResult", "Problem",
           "Progress", "Result", "ResultKind", "Run", "SearchBudget", "Sequencing",
           "StageClock", "load_result", "plan", "plan_machine", "read_result", "sequence"]
