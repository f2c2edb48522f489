"""Sequencing: the tour from home through every accessible MP and back.

One entry point, :func:`solve`, with the default solver and the paper's three
methods behind it, their typed parameters, small stopping criteria, and a lower
bound for the gap.
"""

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
from planner.sequencing.solve import SOLVERS, Solver, solve, solver_name, solver_params
from planner.sequencing.stop import (
    FirstOf,
    MaxIterations,
    MaxRuntime,
    NoImprovement,
    StoppingCriterion,
    passed,
)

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
