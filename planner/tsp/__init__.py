"""Sequencing: the tour from home through every accessible MP and back.

One entry point, :func:`solve`, with the default solver and the paper's three
methods behind it, small stopping criteria, and a lower bound for the gap.
"""

from planner.tsp.bound import lower_bound
from planner.tsp.problem import TourProblem, tour_cost
from planner.tsp.result import SolveResult, Status
from planner.tsp.solve import SOLVERS, solve
from planner.tsp.stop import FirstOf, MaxIterations, MaxRuntime, NoImprovement, StoppingCriterion
from planner.tsp.tsplib import read_tsplib

__all__ = [
    "SOLVERS",
    "FirstOf",
    "MaxIterations",
    "MaxRuntime",
    "NoImprovement",
    "SolveResult",
    "Status",
    "StoppingCriterion",
    "TourProblem",
    "lower_bound",
    "read_tsplib",
    "solve",
    "tour_cost",
]
