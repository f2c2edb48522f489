"""probepath's planner: collision-free, time-optimal CMM probe paths.

The pure library: geometry, collision tests, local paths, the time matrix.
It never imports the web service.
"""

from planner.config import CollisionMode, PlanConfig, ProbeConfig
from planner.errors import InputError
from planner.example import example, write_example
from planner.geometry.body import Body, body_from_arrays, load_body
from planner.geometry.collision import CollisionChecker
from planner.geometry.scene import FixturePart, Scene, Table, check_scene, load_fixture_part
from planner.io.mps import read_mps_csv, write_mps_csv
from planner.paths.chunks import MatrixStats
from planner.paths.localpath import LocalPath, LocalPathSearch, PathRule
from planner.paths.matrix import HOME, TimeMatrix, build_time_matrix, prepare
from planner.pipeline import PlanOptions, PlanResult, Problem, Result, plan
from planner.points import MeasuringPoint, MPSet, MPType
from planner.probe.pose import Pose, choose_poses

__all__ = [
    "HOME",
    "Body",
    "CollisionChecker",
    "CollisionMode",
    "FixturePart",
    "InputError",
    "LocalPath",
    "LocalPathSearch",
    "MPSet",
    "MPType",
    "MatrixStats",
    "MeasuringPoint",
    "PathRule",
    "PlanConfig",
    "PlanOptions",
    "PlanResult",
    "Pose",
    "ProbeConfig",
    "Problem",
    "Result",
    "Scene",
    "Table",
    "TimeMatrix",
    "body_from_arrays",
    "build_time_matrix",
    "check_scene",
    "choose_poses",
    "example",
    "load_body",
    "load_fixture_part",
    "plan",
    "prepare",
    "read_mps_csv",
    "write_example",
    "write_mps_csv",
]
