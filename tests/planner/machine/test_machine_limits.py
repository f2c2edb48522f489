"""The machine's limits: its travel, and a B axis that does not wrap through +-180 deg."""

from __future__ import annotations

import numpy as np
import pytest

from planner.geometry.bvh import BodyBVH
from planner.machine import head_frame
from planner.machine.sweep import AssemblySweep
from planner.paths.assembly import Move, Plan, Summary
from planner.points import MPSet
from planner.probe.head import rotation_time
from planner.probe.pose import choose_poses
from planner.verify import verify_plan
from tests.scenes import bridge_config, combine, mp, rectangle, sheet

# A wall y = -150 (x -200..200, z 0..200): at A90 the stylus (sin B, -cos B, 0) points to +Y
# near B = +-180 and to -Y at B = 0. From B170 to B-170 the short way passes B180 (+Y, away
# from the wall); the long way, within B's range, swings the tip through B0, 90 mm from the
# pivot towards the wall.
WALL = combine(rectangle((-200, -150, 0), (400, 0, 0), (0, 0, 200)))
TIP = np.array([0.0, 0.0, 100.0])
START, END = np.array([90.0, 170.0]), np.array([90.0, -170.0])


@pytest.mark.parametrize("b_wraps, free", [(False, False), (True, True)])
def test_a_b_turn_across_180_goes_the_allowed_way_and_is_checked_that_way(
        b_wraps: bool, free: bool) -> None:
    """Without wrapping B turns 340 deg through B0 (the tip swings to y = -179, through the
    wall): the sweep and the verifier both find it; with wrapping it turns 20 deg through
    B180 and is clear. The rotation's time follows the same way."""
    config = bridge_config(home=tuple(TIP), home_angles=tuple(START),
                        machine={"b_wraps": b_wraps})
    sweep = AssemblySweep(BodyBVH(WALL, config.clearance), config, head_frame(config.machine))
    ok, _ = sweep.rotation(TIP, START, END)
    assert ok is free
    turn = 20.0 if b_wraps else 340.0
    assert float(rotation_time(START, END, config)) == pytest.approx(
        turn / config.angular_speed + config.rotation_pause)
    move = Move("rotate", tuple(TIP), 0.0, 1.0, "A", tuple(END), tuple(START))
    report = verify_plan(Plan("optimised", ["A"], [move], Summary(0, 0, 0, 0, 0, 0, 0, 0, 1)),
                         MPSet([mp("A", (0, 0, 0), (0, 0, 1))]), WALL, config)
    assert report.ok is free


def test_an_mp_out_of_the_machines_travel_is_inaccessible_with_the_reason() -> None:
    """Pointing down at an MP on the sheet, the pivot is 95 mm above it: a Z travel up to
    50 mm cannot put it there, one up to 200 mm can."""
    q = np.array([[50.0, 0.0, 5.0]])
    n = np.array([[0.0, 0.0, 1.0]])
    body = sheet()
    low = bridge_config(machine={"travel_z": {"min": -100, "max": 50}})
    pose = choose_poses(q, n, low, BodyBVH(body, 4.0))[0]
    assert not pose.accessible and "out of the machine's travel" in pose.reason
    high = bridge_config(machine={"travel_z": {"min": -100, "max": 200}})
    assert choose_poses(q, n, high, BodyBVH(body, 4.0))[0].accessible
