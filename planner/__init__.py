"""probepath's planner: collision-free, time-optimal CMM probe paths.

The pure library: geometry, collision tests, local paths, the time matrix, the pipeline.
It never imports the web service.

Each name below is imported when first used (``planner.plan``, ``from planner import
Body``): importing a submodule (``planner.config``, the command line's parser) does not
load the whole library (trimesh, numba, scipy) with it.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from planner.exports import lazy_exports

if TYPE_CHECKING:
    from planner.config import CollisionMode, PlanConfig, ProbeConfig
    from planner.errors import InputError
    from planner.example import write_example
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

_EXPORTS = {
    "Body": "planner.geometry.body",
    "body_from_arrays": "planner.geometry.body",
    "build_time_matrix": "planner.paths.matrix",
    "check_scene": "planner.geometry.scene",
    "choose_poses": "planner.probe.pose",
    "CollisionChecker": "planner.geometry.collision",
    "CollisionMode": "planner.config",
    "FixturePart": "planner.geometry.scene",
    "HOME": "planner.paths.matrix",
    "InputError": "planner.errors",
    "load_body": "planner.geometry.body",
    "load_fixture_part": "planner.geometry.scene",
    "LocalPath": "planner.paths.localpath",
    "LocalPathSearch": "planner.paths.localpath",
    "MatrixStats": "planner.paths.chunks",
    "MeasuringPoint": "planner.points",
    "MPSet": "planner.points",
    "MPType": "planner.points",
    "PathRule": "planner.paths.localpath",
    "plan": "planner.pipeline",
    "PlanConfig": "planner.config",
    "PlanOptions": "planner.pipeline",
    "PlanResult": "planner.pipeline",
    "Pose": "planner.probe.pose",
    "prepare": "planner.paths.matrix",
    "ProbeConfig": "planner.config",
    "Problem": "planner.pipeline",
    "read_mps_csv": "planner.io.mps",
    "Result": "planner.pipeline",
    "Scene": "planner.geometry.scene",
    "Table": "planner.geometry.scene",
    "TimeMatrix": "planner.paths.matrix",
    "write_example": "planner.example",
    "write_mps_csv": "planner.io.mps",
}
"""Each public name and the module it lives in."""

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
    "load_body",
    "load_fixture_part",
    "plan",
    "prepare",
    "read_mps_csv",
    "write_example",
    "write_mps_csv",
]


__getattr__, __dir__ = lazy_exports(__name__, _EXPORTS)
