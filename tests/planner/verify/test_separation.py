"""The least distance between two programs over every pair of poses: parallel rams at a
known distance, a crossing, and a head turn whose swing alone comes near the other."""

from __future__ import annotations

import numpy as np
import pytest

from planner.config import PlanConfig
from planner.paths.assembly import Move, MoveKind, Plan, Summary
from planner.points import MPSet
from planner.verify.separation import Program, separation
from tests.scenes import bridge_config, mp

MPS = MPSet([mp("m", (0, 0, 0), (0, 0, 1))])
NOTHING = Summary(0.0, 0.0, 0.0, 0, 0, 0, 0, 0.0, 0)


def _travel(name: str, config: PlanConfig, *points: tuple[float, float, float]) -> Program:
    moves = [Move(MoveKind.TRANSITION, p, 0.0, 0.0, None, (0.0, 0.0)) for p in points]
    return Program(name, Plan(name, [], moves, NOTHING), MPS, config)


def test_two_bridges_side_by_side_are_their_rams_gap_apart() -> None:
    """Rams 100 mm wide on axes 300 mm apart, moving in parallel: 200 mm between them; with
    the axes 105 mm apart, 5 mm."""
    a = _travel("a", bridge_config(home=(0.0, 0.0, 500.0)), (200.0, 0.0, 500.0))
    far = _travel("b", bridge_config(home=(0.0, 300.0, 500.0)), (200.0, 300.0, 500.0))
    near = _travel("b", bridge_config(home=(0.0, 105.0, 500.0)), (200.0, 105.0, 500.0))
    assert separation(a, far).distance == pytest.approx(200.0, abs=0.01)
    nearest = separation(a, far).near
    assert nearest is not None and [n.part for n in nearest] == ["ram", "ram"]
    assert separation(a, near).distance == pytest.approx(5.0, abs=0.01)


def test_a_move_across_the_others_path_meets_it() -> None:
    a = _travel("a", bridge_config(home=(0.0, 0.0, 500.0)), (200.0, 0.0, 500.0))
    across = _travel("b", bridge_config(home=(100.0, 400.0, 500.0)), (100.0, -400.0, 500.0))
    assert separation(a, across).distance == 0.0


def test_a_head_turn_is_swept_not_only_its_ends() -> None:
    """A bridge's head turns from A0 to A90 B0 about its pivot 90 mm above the tip: the tip
    swings through the point 10 mm short of Q, 100 mm from the pivot at 45 deg, and comes
    nowhere near Q at either end (some 70 mm). A horizontal arm rests with its tip at Q,
    pointing back along the radius' plane. Tip to tip: 10 mm less both radii, 6 mm."""
    pivot = np.array([0.0, 0.0, 590.0])
    q = pivot + 100.0 * np.array([0.0, -np.sqrt(0.5), -np.sqrt(0.5)])
    turn = Move(MoveKind.ROTATE, (0.0, -90.0, 590.0), 0.0, 90.3, None, (90.0, 0.0),
                (0.0, 0.0))
    a = Program("a", Plan("a", [], [turn], NOTHING), MPS, bridge_config(home=(0.0, 0.0, 500.0)))
    arm = PlanConfig(machine={"kind": "horizontal_arm", "ram_direction": (0.0, -1.0, 0.0)},
                     home=tuple(q))
    b = Program("b", Plan("b", [], [], NOTHING), MPS, arm)
    found = separation(a, b)
    assert 5.0 < found.distance <= 6.0 + 1e-6
    assert found.near is not None
    turning, resting = found.near
    assert (turning.program, turning.move, turning.kind, turning.part) == ("a", 0, "rotate",
                                                                          "tip")
    assert (resting.program, resting.move, resting.kind, resting.part) == ("b", -1, "home",
                                                                          "tip")
    assert turning.build == resting.build == "straight"
    # the same two programs with the turn left out keep the end poses' distance
    still = Program("a", Plan("a", [], [], NOTHING), MPS, bridge_config(home=(0.0, 0.0, 500.0)))
    assert separation(still, b).distance > 50.0
