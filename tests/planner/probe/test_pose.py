"""Probe pose at each approach point."""

from __future__ import annotations

import numpy as np
import pytest

from planner.geometry.bvh import BodyBVH
from planner.probe.head import stylus_direction
from planner.probe.pose import choose_poses
from tests.scenes import bridge_config, combine, rectangle, sheet


def _poses(body, q, n, **config):
    return choose_poses(np.array(q, dtype=float), np.array(n, dtype=float),
                        bridge_config(**config), BodyBVH(body, 4.0))


def test_stylus_points_against_the_normal_when_free() -> None:
    """On an open plate the stylus points straight into the surface (A0 for an upward
    normal), with zero angle to the normal."""
    (pose,) = _poses(sheet(200.0), [[100, 0, 5]], [[0, 0, 1]])
    assert pose.angles == (0.0, 0.0) and pose.angle_to_normal == pytest.approx(0.0)


def test_side_facing_normal_gets_a_horizontal_stylus() -> None:
    """A wall facing -Y is touched with the stylus along +Y: A90 B180."""
    wall = combine(rectangle((0, 0, 0), (200, 0, 0), (0, 0, 200)))
    (pose,) = _poses(wall, [[100, -5, 100]], [[0, -1, 0]])
    assert pose.angles in ((90.0, 180.0), (90.0, -180.0))


def test_downward_normal_is_out_of_the_heads_range() -> None:
    """A face looking down needs the stylus pointing up, beyond A = 105 deg."""
    (pose,) = _poses(sheet(200.0), [[100, 0, -5]], [[0, 0, -1]])
    assert not pose.accessible and "no head orientation within 45 deg" in pose.reason


def test_overhang_tilts_the_probe_away_from_it() -> None:
    """With a shelf over the MP's side, the vertical probe would hit it; the chosen
    orientation is the least tilt (one 7.5 deg index step) that leans the probe body
    to the open side."""
    body = combine(rectangle((0, -100, 0), (200, 0, 0), (0, 200, 0)),
                   rectangle((-100, -100, 60), (200, 0, 0), (0, 200, 0)))
    (pose,) = _poses(body, [[104, 0, 5]], [[0, 0, 1]])
    assert pose.accessible and pose.angles is not None
    assert pose.angles[0] == 7.5 and pose.angle_to_normal == pytest.approx(7.5)
    assert stylus_direction(pose.angles)[0] < 0  # tip lags behind: the head is at +x


def test_mp_inside_a_closed_box_is_inaccessible_with_the_reason() -> None:
    """An MP on the floor of a closed 30 mm box cannot take the probe in any orientation."""
    box = combine(rectangle((0, 0, 0), (100, 0, 0), (0, 100, 0)),
                  rectangle((0, 0, 30), (100, 0, 0), (0, 100, 0)),
                  rectangle((0, 0, 0), (100, 0, 0), (0, 0, 30)),
                  rectangle((0, 100, 0), (100, 0, 0), (0, 0, 30)),
                  rectangle((0, 0, 0), (0, 100, 0), (0, 0, 30)),
                  rectangle((100, 0, 0), (0, 100, 0), (0, 0, 30)))
    (pose,) = _poses(box, [[50, 50, 5]], [[0, 0, 1]])
    assert not pose.accessible and "collides with the body in all" in pose.reason
