"""The independent verifier: it finds contacts of every part, including those the tip-only
checks miss, and reports none where the assembly clears the body."""

from __future__ import annotations

import numpy as np
import pytest

from planner.config import PlanConfig
from planner.geometry.collision import CollisionChecker
from planner.paths.assembly import Move, Plan, Summary
from planner.points import MPSet
from planner.verify import replay, verify_plan
from tests.scenes import bridge_config, combine, mp, plate_with_wall, rectangle

LOW_WALL = plate_with_wall(120.0)  # plate z = 0, x 0..200, |y| <= 50; wall x = 100 to z = 120
WALL = plate_with_wall(150.0)
TOWARDS_WALL = (90.0, 90.0)  # A90B90: stylus along +X
AWAY_FROM_WALL = (90.0, -90.0)  # stylus along -X
MPS = MPSet([mp("A", (30, 0, 0), (0, 0, 1))])


def _plan(*moves: Move) -> Plan:
    return Plan("optimised", ["A"], list(moves), Summary(0, 0, 0, 0, 0, 0, 0, 0, 1))


def _config(home: tuple[float, float, float], angles: tuple[float, float]) -> PlanConfig:
    return bridge_config(home=home, home_angles=angles)


def test_a_leg_the_tip_clears_but_the_trailing_probe_body_cuts_the_wall_is_a_contact() -> None:
    """The tip runs from x = -100 to 40 at 100 mm over the plate, 60 mm short of the wall,
    with the stylus pointing back (-X): the probe body and head, up to 90 mm ahead of the
    tip, pass through the wall. The tip-only checks call the leg free; the verifier does not."""
    config = _config((-100.0, 0.0, 100.0), AWAY_FROM_WALL)
    a, b = np.array([-100.0, 0, 100]), np.array([40.0, 0, 100])
    assert CollisionChecker(LOW_WALL, config).segment_is_free(a, b)
    report = verify_plan(_plan(Move("transition", (40.0, 0.0, 100.0), 140.0, 1.6, "A",
                                    AWAY_FROM_WALL)), MPS, LOW_WALL, config)
    assert len(report.contacts) == 1
    contact = report.contacts[0]
    assert contact.move == 0 and contact.part in ("probe_body", "head")
    assert contact.tip[0] < 40.0  # found on the way, not only at the end


def test_the_same_leg_with_the_probe_trailing_behind_the_tip_is_clear() -> None:
    """Stylus along +X, the probe behind the tip: every part keeps its clearance."""
    config = _config((-100.0, 0.0, 100.0), TOWARDS_WALL)
    report = verify_plan(_plan(Move("transition", (40.0, 0.0, 100.0), 140.0, 1.6, "A",
                                    TOWARDS_WALL)), MPS, LOW_WALL, config)
    assert report.ok, report.contacts
    assert report.min_distance["tip"]["transition"] == pytest.approx(60.0 - 2.0, abs=0.1)
    assert set(report.min_distance) == {"tip", "stem", "probe_body", "head", "ram"}


def test_a_rotation_swings_the_tip_about_the_pivot_into_the_wall() -> None:
    """At (30, 0, 100) pointing down, the pivot is 90 mm above the tip; turning to A90B90
    swings the tip on a 90 mm radius to x = 120, through the wall at x = 100. Turning the
    other way (to -X) is clear. The tip never moves in the plan's own model of a rotation."""
    config = _config((30.0, 0.0, 100.0), (0.0, 0.0))
    into = verify_plan(_plan(Move("rotate", (30.0, 0.0, 100.0), 0.0, 90.3, "A", TOWARDS_WALL,
                                  (0.0, 0.0))), MPS, WALL, config)
    assert [c.kind for c in into.contacts] == ["rotate"]
    assert into.contacts[0].part in ("tip", "stem", "probe_body")
    away = verify_plan(_plan(Move("rotate", (30.0, 0.0, 100.0), 0.0, 90.3, "A", AWAY_FROM_WALL,
                                  (0.0, 0.0))), MPS, WALL, config)
    assert away.ok, away.contacts


def test_the_move_after_a_rotation_starts_where_the_tip_swung_to() -> None:
    """Turning from A0 to -X at T = (30, 0, 100) swings the tip to (-60, 0, 190). The next
    move, to (-60, 0, 100), then runs straight down through a small plate at z = 120; the
    same move from T (where the plan's own model leaves the tip) would pass under it."""
    body = combine(rectangle((-200, -50, 0), (400, 0, 0), (0, 100, 0)),
                   rectangle((-70, -10, 120), (20, 0, 0), (0, 20, 0)))
    config = _config((30.0, 0.0, 100.0), (0.0, 0.0))
    rotate = Move("rotate", (30.0, 0.0, 100.0), 0.0, 90.3, "A", AWAY_FROM_WALL, (0.0, 0.0))
    down = Move("transition", (-60.0, 0.0, 100.0), 90.0, 1.1, "A", AWAY_FROM_WALL)
    report = verify_plan(_plan(rotate, down), MPS, body, config)
    assert [(c.move, c.kind) for c in report.contacts] == [(1, "transition")]
    x, _, z = report.contacts[0].tip
    assert x == pytest.approx(-60.0) and 120.0 < z < 190.0
    straight = verify_plan(_plan(down), MPS, body, _config((30.0, 0.0, 100.0), AWAY_FROM_WALL))
    assert straight.ok, straight.contacts


def test_a_touch_stops_where_the_ball_meets_the_material() -> None:
    """A surface touch from 5 mm above the plate to the nominal point stops with the ball
    centre 2 mm above it; the stem, which leaves the 2 mm ball sqrt(2^2 - 1.25^2) = 1.56 mm
    behind its centre, ends 3.56 mm above the plate (0.5 mm touch clearance); the tip is
    exempt; no contact."""
    config = _config((30.0, 0.0, 5.0), (0.0, 0.0))
    report = verify_plan(_plan(Move("touch", (30.0, 0.0, 0.0), 5.0, 0.1, "A", (0.0, 0.0)),
                               Move("retract", (30.0, 0.0, 5.0), 5.0, 0.1, "A", (0.0, 0.0))),
                         MPS, WALL, config)
    assert report.ok, report.contacts
    assert report.min_distance["stem"]["touch"] == pytest.approx(2.0 + (4 - 1.25**2) ** 0.5,
                                                                abs=1e-6)
    assert "tip" not in report.min_distance


def test_the_verifier_reports_its_progress_stretch_by_stretch(
        monkeypatch: pytest.MonkeyPatch) -> None:
    """Replaying in stretches (in two workers, however few the moves), the share of moves
    done rises to 1 (the verify stage of a job moves while it runs)."""
    monkeypatch.setattr(replay, "POOL_MIN_MOVES", 0)
    config = _config((-100.0, 0.0, 200.0), AWAY_FROM_WALL)
    moves = [Move("transition", (-100.0 + 10 * k, 0.0, 200.0), 10.0, 0.1, "A", AWAY_FROM_WALL)
             for k in range(1, 9)]
    seen: list[float] = []
    report = verify_plan(_plan(*moves), MPS, LOW_WALL, config, workers=2, progress=seen.append)
    assert report.moves == 8 and seen == sorted(seen) and seen[-1] == 1.0 and len(seen) > 1
