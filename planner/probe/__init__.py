"""The probe: head angles on the index grid, poses at the approach points, touches."""

from planner.probe.head import index_grid, rotation_angle, rotation_time, stylus_direction
from planner.probe.pose import Pose, ProbeShape, choose_poses, in_travel
from planner.probe.touches import measuring_path

__all__ = [
    "Pose",
    "ProbeShape",
    "choose_poses",
    "in_travel",
    "index_grid",
    "measuring_path",
    "rotation_angle",
    "rotation_time",
    "stylus_direction",
]
