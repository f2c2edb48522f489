"""Probe pose at each approach point: the head orientation that touches the MP best."""

from __future__ import annotations

from dataclasses import dataclass

import fcl
import numpy as np

from planner.arrays import FloatArray
from planner.config import ProbeConfig
from planner.geometry.bvh import BodyBVH, rotation_z_to
from planner.probe.head import index_grid, stylus_direction
from planner.tolerances import tol


@dataclass(frozen=True)
class Pose:
    """The head orientation chosen for one MP, or why there is none.

    Attributes
    ----------
    angles : (A, B) in degrees, or None when the MP is inaccessible.
    angle_to_normal : float
        Angle in degrees between the stylus and -normal (NaN when inaccessible).
    reason : str
        Empty when accessible, else why not.
    """

    angles: tuple[float, float] | None
    angle_to_normal: float
    reason: str = ""

    @property
    def accessible(self) -> bool:
        """True when a head orientation was found."""
        return self.angles is not None


class ProbeShape:
    """The probe as FCL solids: stylus stem, probe body and head housing.

    Radii grow by the configured pose clearance. The solids are created once
    and moved by :meth:`place`.
    """

    def __init__(self, probe: ProbeConfig) -> None:
        gap = probe.pose_clearance
        self._parts: list[tuple[fcl.CollisionObject, float, float]] = []
        start = 0.0
        for geom, length in (
            (fcl.Capsule(probe.stylus_diameter / 2 + gap, probe.stylus_length),
             probe.stylus_length),
            (fcl.Cylinder(probe.body_diameter / 2 + gap, probe.body_length), probe.body_length),
            (fcl.Cylinder(probe.head_diameter / 2 + gap, probe.head_length), probe.head_length),
        ):
            if length > 0:
                self._parts.append((fcl.CollisionObject(geom, fcl.Transform()),
                                    start + length / 2, length))
            start += length
        self._tip = fcl.CollisionObject(fcl.Sphere(probe.tip_diameter / 2 + gap), fcl.Transform())

    def place(self, tip: FloatArray, direction: FloatArray) -> list[fcl.CollisionObject]:
        """Put the probe with its tip centre at ``tip`` and stylus along ``direction``.

        Parameters
        ----------
        tip : (3,) float
        direction : (3,) float
            Unit vector from the head towards the tip.

        Returns
        -------
        list of fcl.CollisionObject
            Tip, stem, body and head, placed.
        """
        rot = rotation_z_to(direction)
        self._tip.setTransform(fcl.Transform(np.eye(3), tip))
        placed = [self._tip]
        for obj, offset, _ in self._parts:
            obj.setTransform(fcl.Transform(rot, tip - offset * direction))
            placed.append(obj)
        return placed


def choose_poses(approach: FloatArray, normals: FloatArray, probe: ProbeConfig,
                 bvh: BodyBVH) -> list[Pose]:
    """Choose the head orientation of every MP.

    Candidates are the index-grid orientations within ``probe.max_touch_angle``
    of -normal, tried from the closest; the first whose probe, with the tip at
    the approach point, keeps clear of the body wins.

    Parameters
    ----------
    approach : (n, 3) float
        Approach points Q_i.
    normals : (n, 3) float
        Unit MP normals.
    probe : ProbeConfig
    bvh : BodyBVH

    Returns
    -------
    list of Pose
    """
    grid = index_grid(probe)
    dirs = stylus_direction(grid)
    shape = ProbeShape(probe)
    limit = np.cos(np.radians(probe.max_touch_angle))
    cosines = -normals @ dirs.T
    poses = []
    for i in range(len(approach)):
        order = np.argsort(-cosines[i], kind="stable")
        within = order[cosines[i, order] >= limit - tol.cosine]
        if len(within) == 0:
            best = float(np.degrees(np.arccos(np.clip(cosines[i, order[0]], -1, 1))))
            poses.append(Pose(None, float("nan"),
                              f"no head orientation within {probe.max_touch_angle:g} deg of the "
                              f"normal (closest {best:.1f} deg)"))
            continue
        pose = None
        for g in within:
            if not bvh.any_collides(shape.place(approach[i], dirs[g])):
                angle = float(np.degrees(np.arccos(np.clip(cosines[i, g], -1, 1))))
                pose = Pose((float(grid[g, 0]), float(grid[g, 1])), angle)
                break
        poses.append(pose or Pose(None, float("nan"),
                                  f"the probe collides with the body in all {len(within)} head "
                                  f"orientations within {probe.max_touch_angle:g} deg"))
    return poses
