"""Paths: local paths between approach points, the time matrix, the assembled plan and
the hand-programming baseline."""

from planner.paths.assembly import Move, Plan, Summary, assemble
from planner.paths.baseline import baseline_plan
from planner.paths.chunks import MatrixStats
from planner.paths.localpath import LocalPath, LocalPathSearch, PathRule
from planner.paths.matrix import HOME, TimeMatrix, build_time_matrix, prepare

__all__ = [
    "HOME",
    "LocalPath",
    "LocalPathSearch",
    "MatrixStats",
    "Move",
    "PathRule",
    "Plan",
    "Summary",
    "TimeMatrix",
    "assemble",
    "baseline_plan",
    "build_time_matrix",
    "prepare",
]
