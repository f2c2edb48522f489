"""Legs as the machine runs them: the whole assembly swept along translations and through
head rotations about the pivot, with a lifted turn where the turn at the approach point
would sweep the probe through the body."""

from __future__ import annotations

import numpy as np

from planner.config import PlanConfig
from planner.geometry.collision import CollisionChecker
from planner.machine import head_frame
from planner.machine.sweep import AssemblySweep
from planner.paths.legs import LegPlanner
from planner.paths.matrix import build_time_matrix
from planner.points import MPSet
from planner.verify import verify_plan
from tests.scenes import bridge_config, mp, plate_with_wall

LOW_WALL = plate_with_wall(120.0)  # plate z = 0, x 0..200, |y| <= 50; wall x = 100 to z = 120
PLUS_X = np.array([1.0, 0.0, 0.0])


def _sweep(body, config: PlanConfig | None = None) -> AssemblySweep:
    config = config or bridge_config()
    return AssemblySweep(CollisionChecker(body, config).bvh, config, head_frame(config.machine))


def test_a_translation_with_the_probe_ahead_of_the_tip_through_a_wall_is_blocked() -> None:
    """The tip stops 60 mm short of the wall; with the stylus pointing back (-X) the probe
    body and head ahead of it cross the wall, with the stylus along +X they trail behind."""
    sweep = _sweep(LOW_WALL)
    a, b = np.array([-100.0, 0, 100]), np.array([40.0, 0, 100])
    assert not sweep.translation_is_free(a, b, -PLUS_X)
    assert sweep.translation_is_free(a, b, PLUS_X)


def test_a_rotation_that_swings_the_tip_into_the_wall_is_blocked_and_ends_swung() -> None:
    """Pointing down at (30, 0, 100), a turn to +X swings the tip through the wall; a turn to
    -X is free and leaves the tip 90 mm from the pivot along -X, at (-60, 0, 190)."""
    sweep = _sweep(plate_with_wall(150.0))
    tip = np.array([30.0, 0, 100])
    free, _ = sweep.rotation(tip, np.array([0.0, 0.0]), np.array([90.0, 90.0]))
    assert not free
    free, swung = sweep.rotation(tip, np.array([0.0, 0.0]), np.array([90.0, -90.0]))
    assert free
    np.testing.assert_allclose(swung, [-60.0, 0.0, 190.0], atol=1e-9)


def test_a_turn_next_to_a_wall_is_made_at_a_lifted_point_and_the_verifier_agrees() -> None:
    """From a plate MP 60 mm before a 100 mm wall (probe down) to an MP on the wall's face
    (stylus +X): turning at the plate MP's approach point would swing the tip through the
    wall, so the leg lifts along the normal, turns above the wall, and comes back down; the
    planned leg replays without contact."""
    body = plate_with_wall(100.0)
    mps = MPSet([mp("P", (40, 0, 0), (0, 0, 1)), mp("W", (100, 0, 60), (-1, 0, 0))])
    config = bridge_config(home=(40.0, 0.0, 400.0))
    checker = CollisionChecker(body, config)
    tm = build_time_matrix(checker, mps, config, workers=1)
    assert tm.poses[0].angles == (0.0, 0.0) and tm.poses[1].angles == (90.0, 90.0)
    legs = LegPlanner(tm, checker, config, head_frame(config.machine, mps.normals))
    sweep = legs.sweep
    free_at_q, _ = sweep.rotation(tm.points[1], tm.angles[1], tm.angles[2])
    assert not free_at_q
    leg = legs.leg(1, 2)
    assert leg is not None and leg.rotates and len(leg.lift) == 1
    lift = leg.lift[0] - tm.points[1]
    assert lift[0] == 0 and lift[1] == 0 and lift[2] > 0  # straight up, along the normal
    assert leg.time > tm.times[1, 2]  # the lift costs time the matrix did not know of

    from planner.paths.assembly import assemble
    plan = assemble(tm, mps, [0, 1, 2], config, {}, legs=legs.leg)
    report = verify_plan(plan, mps, body, config)
    assert report.ok, report.contacts


def test_a_leg_the_tip_clears_under_a_bar_but_the_probe_would_cut_is_lifted_over_it() -> None:
    """Two plate MPs with the probe pointing down and a bar 70 mm up between them: the tip
    passes 65 mm under the bar (the tip-only path is straight), but the probe body and head
    above the tip would cut through it, so the leg is lifted off both normals over the bar;
    the planned leg replays without contact."""
    from tests.scenes import combine, rectangle

    body = combine(rectangle((0, -50, 0), (200, 0, 0), (0, 100, 0)),
                   rectangle((90, -50, 70), (20, 0, 0), (0, 100, 0)))
    mps = MPSet([mp("A", (40, 0, 0), (0, 0, 1)), mp("B", (160, 0, 0), (0, 0, 1))])
    config = bridge_config(home=(40.0, 0.0, 400.0))
    checker = CollisionChecker(body, config)
    tm = build_time_matrix(checker, mps, config, workers=1)
    assert tm.angles[1].tolist() == tm.angles[2].tolist() == [0.0, 0.0]
    path = tm.local_path(1, 2)
    assert path is not None and len(path.dummies) == 0  # straight for the tip
    legs = LegPlanner(tm, checker, config, head_frame(config.machine, mps.normals))
    leg = legs.leg(1, 2)
    assert leg is not None and not leg.rotates and len(leg.path) > 1  # not straight
    assert min(p[2] for p in leg.path[:-1]) > 70.0 + config.clearance  # over the bar
    from planner.paths.assembly import assemble
    plan = assemble(tm, mps, [0, 1, 2], config, {}, legs=legs.leg)
    report = verify_plan(plan, mps, body, config)
    assert report.ok, report.contacts


def test_a_leg_is_realised_for_the_poses_it_joins_and_kept_when_a_pose_comes_back() -> None:
    """Plate MP P (down) to wall MP W: realised with W at +X it turns; with W given A0 (no
    turn) it is another leg, and the planner reports only that one as realised in the
    present poses; with W's pose back, the first leg is returned as it was (not realised
    again)."""
    from planner.paths.matrix import with_poses
    from planner.probe.pose import Pose

    body = plate_with_wall(100.0)
    mps = MPSet([mp("P", (40, 0, 0), (0, 0, 1)), mp("W", (100, 0, 60), (-1, 0, 0))])
    config = bridge_config(home=(40.0, 0.0, 400.0))
    checker = CollisionChecker(body, config)
    tm = build_time_matrix(checker, mps, config, workers=1)
    legs = LegPlanner(tm, checker, config, head_frame(config.machine, mps.normals))
    turning = legs.leg(1, 2)
    assert turning is not None and turning.rotates
    down = with_poses(tm, [tm.poses[0], Pose((0.0, 0.0), 90.0)], config)
    legs.repose(down)
    straight = legs.leg(1, 2)
    assert straight is not None and not straight.rotates
    assert [(i, j) for i, j, _ in legs.realised()] == [(1, 2)]
    assert next(leg for _, _, leg in legs.realised()) is straight
    legs.repose(tm)
    assert legs.leg(1, 2) is turning


def test_a_turn_possible_nowhere_near_the_body_is_made_outside_its_envelope(
        monkeypatch) -> None:
    """Plate MP P (probe down) to an MP W on the face of a 200 mm wall (stylus +X), with
    lifts of one 10 mm step only: the turn swings the tip through the wall at or above P,
    and into the plate at or beside W, so without a turn outside the leg is unsafe. With
    it, the probe goes up out of the body's envelope, turns above the wall, comes down to W,
    and the verifier agrees."""
    from planner.paths.assembly import assemble

    body = plate_with_wall(200.0)
    mps = MPSet([mp("P", (20, 0, 0), (0, 0, 1)), mp("W", (100, 0, 60), (-1, 0, 0))])
    config = bridge_config(home=(20.0, 0.0, 600.0), max_steps=1)
    checker = CollisionChecker(body, config)
    tm = build_time_matrix(checker, mps, config, workers=1)
    frame = head_frame(config.machine, mps.normals)
    assert frame.stylus(tm.angles[1])[2] < -0.99 and frame.stylus(tm.angles[2])[0] > 0.99
    legs = LegPlanner(tm, checker, config, frame)
    leg = legs.leg(1, 2)
    assert leg is not None and leg.rotates
    assert leg.lift[-1][2] > 200.0 + config.probe.stylus_length  # turned above the wall
    plan = assemble(tm, mps, [0, 1, 2], config, {}, legs=legs.leg)
    report = verify_plan(plan, mps, body, config)
    assert report.ok, report.contacts

    monkeypatch.setattr(LegPlanner, "_turn_outside", lambda self, i, j: None)
    assert LegPlanner(tm, checker, config, frame).leg(1, 2) is None


def test_prefetch_reports_the_share_of_legs_realised() -> None:
    """The legs stage of a job moves while the tour's legs are realised."""
    body = plate_with_wall(30.0)
    config = bridge_config(home=(100.0, 0.0, 300.0))
    mps = MPSet([mp(f"P{k}", (20.0 + 15 * k, 0.0, 0.0), (0, 0, 1)) for k in range(5)])
    checker = CollisionChecker(body, config)
    tm = build_time_matrix(checker, mps, config, workers=1)
    legs = LegPlanner(tm, checker, config, head_frame(config.machine, mps.normals))
    seen: list[float] = []
    pairs = [(0, 1), (1, 2), (2, 3), (3, 4), (4, 5), (5, 0)]
    legs.prefetch(pairs, 1, seen.append)
    assert np.allclose(seen, [k / 6 for k in range(1, 7)])
    seen.clear()
    legs.prefetch(pairs, 1, seen.append)  # all cached: nothing to report
    assert seen == []


def test_a_placement_shifted_from_the_last_equals_one_made_anew() -> None:
    """Translations with one stylus reuse the last placement, shifted: every part is where
    placing it anew puts it, and a new stylus is placed anew."""
    from planner.machine.model import place_parts

    config = bridge_config()
    sweep = _sweep(LOW_WALL, config)
    down = np.array([0.0, 0.0, -1.0])
    tilted = np.array([0.6, 0.0, -0.8])
    for tip, stylus in [((10.0, 5.0, 200.0), down), ((-30.0, 2.0, 150.0), down),
                        ((40.0, 0.0, 120.0), tilted), ((0.0, -10.0, 300.0), tilted)]:
        got = sweep._placed(np.array(tip), stylus)
        fresh = {p.name: p for p in place_parts(np.array(tip), stylus, sweep.frame, config)}
        assert set(got) == set(fresh)
        for name, part in fresh.items():
            np.testing.assert_allclose(got[name].centre, part.centre, atol=1e-9)
            np.testing.assert_array_equal(got[name].rotation, part.rotation)
            assert (got[name].radius, got[name].length, got[name].clearance) == \
                (part.radius, part.length, part.clearance)
