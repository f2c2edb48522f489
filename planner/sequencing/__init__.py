"""Sequencing: the tour from home through every accessible MP and back.

One entry point, :func:`solve`, with the default solver and the paper's three
methods behind it, their typed parameters, small stopping criteria, and a lower
bound for the gap.

Each name is imported on first use (:mod:`planner.exports`): :mod:`planner.sequencing.params`
loads without the compiled solvers.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from planner.exports import lazy_exports

if TYPE_CHECKING:
    from planner.sequencing.bound import Bound, lower_bound, tour_bound
    from planner.sequencing.params import (
        ACOParams,
        AnySolverParams,
        DefaultParams,
        GAParams,
        SAParams,
        SolverName,
        SolverParams,
    )
    from planner.sequencing.problem import TourProblem, tour_cost
    from planner.sequencing.result import SolveResult, Status
    from planner.sequencing.solvers import SOLVERS, Solver, solve, solver_name, solver_params
    from planner.sequencing.stop import (
        FirstOf,
        MaxIterations,
        MaxRuntime,
        NoImprovement,
        StoppingCriterion,
        passed,
    )

_EXPORTS = {
    "Bound": "planner.sequencing.bound",
    "lower_bound": "planner.sequencing.bound",
    "tour_bound": "planner.sequencing.bound",
    "ACOParams": "planner.sequencing.params",
    "AnySolverParams": "planner.sequencing.params",
    "DefaultParams": "planner.sequencing.params",
    "GAParams": "planner.sequencing.params",
    "SAParams": "planner.sequencing.params",
    "SolverName": "planner.sequencing.params",
    "SolverParams": "planner.sequencing.params",
    "TourProblem": "planner.sequencing.problem",
    "tour_cost": "planner.sequencing.problem",
    "SolveResult": "planner.sequencing.result",
    "Status": "planner.sequencing.result",
    "SOLVERS": "planner.sequencing.solvers",
    "Solver": "planner.sequencing.solvers",
    "solve": "planner.sequencing.solvers",
    "solver_name": "planner.sequencing.solvers",
    "solver_params": "planner.sequencing.solvers",
    "FirstOf": "planner.sequencing.stop",
    "MaxIterations": "planner.sequencing.stop",
    "MaxRuntime": "planner.sequencing.stop",
    "NoImprovement": "planner.sequencing.stop",
    "StoppingCriterion": "planner.sequencing.stop",
    "passed": "planner.sequencing.stop",
}
"""Each public name and the module it lives in."""

__all__ = [
    "SOLVERS",
    "ACOParams",
    "AnySolverParams",
    "Bound",
    "DefaultParams",
    "FirstOf",
    "GAParams",
    "MaxIterations",
    "MaxRuntime",
    "NoImprovement",
    "SAParams",
    "SolveResult",
    "Solver",
    "SolverName",
    "SolverParams",
    "Status",
    "StoppingCriterion",
    "TourProblem",
    "lower_bound",
    "passed",
    "solve",
    "solver_name",
    "solver_params",
    "tour_bound",
    "tour_cost",
]

__getattr__, __dir__ = lazy_exports(__name__, _EXPORTS)
