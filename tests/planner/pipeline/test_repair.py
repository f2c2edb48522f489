"""Verify, then repair: a contact the verifier finds goes back into the tour, which is re-solved
until the program replays clean."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

import planner.pipeline.tours as pipeline_sequence
from planner.config import PlanConfig
from planner.geometry.collision import CollisionChecker
from planner.paths.legs import Leg, LegPlanner
from planner.pipeline import Problem, Sequencing, plan
from planner.pipeline.polish import polish_realised
from planner.pipeline.repair import take_back_contacts
from planner.points import MPSet
from planner.sequencing import MaxIterations
from planner.verify import Contact
from tests.scenes import bridge_config, mp, plate_with_wall

WALL = plate_with_wall(60.0)  # plate z = 0, x 0..200, |y| <= 50; wall x = 100 to z = 60
MPS = MPSet([mp("A", (30, 0, 0), (0, 0, 1)), mp("B", (170, 0, 0), (0, 0, 1))])
CONFIG = bridge_config(home=(100.0, 0.0, 400.0))
_REAL_SEQUENCE = pipeline_sequence.sequence


def test_a_leg_the_planner_gets_wrong_is_found_by_the_verifier_and_re_solved(
        monkeypatch) -> None:
    """The leg planner is made to route A -> B straight through the wall (as a planner bug
    would); the verifier finds the contact on that leg, the leg is marked unsafe, the tour is
    re-solved (B first, then A) and the final program replays with no contact."""
    realise = LegPlanner._realise
    straight: list[tuple[int, int]] = []

    def through_the_wall(self: LegPlanner, i: int, j: int) -> Leg | None:
        if (i, j) == (1, 2):
            straight.append((i, j))
            q_i, q_j = self.tm.points[i], self.tm.points[j]
            length = float(np.linalg.norm(q_j - q_i))
            return Leg(np.empty((0, 3)), False, q_i, q_j[None], length / self.config.speed)
        return realise(self, i, j)

    monkeypatch.setattr(LegPlanner, "_realise", through_the_wall)
    # every tour the plan asks for, the first and the joint search's
    monkeypatch.setattr("planner.pipeline.tours.sequence", _tour_a_then_b)
    monkeypatch.setattr("planner.pipeline.joint.sequence", _tour_a_then_b)
    result = plan(Problem(WALL, MPS), CONFIG, stop=MaxIterations(5), workers=1)
    assert straight, "the faulty leg was used"
    assert result.verification["contacts"] == []
    assert result.verification["repairs"] == 1
    assert result.plan.sequence == ["B", "A"]
    assert result.plan.summary.measured == 2


def _tour_a_then_b(*args, **kwargs):
    """The solver's answer with its tour fixed to home, A, B (so the faulty leg is in it)."""
    return replace(_REAL_SEQUENCE(*args, **kwargs), tour=[0, 1, 2])


class _Legs:
    def __init__(self) -> None:
        self.forbidden: list[tuple[int, int]] = []

    def forbid(self, i: int, j: int) -> None:
        self.forbidden.append((i, j))


def test_contacts_leave_out_mps_with_unsafe_touches_and_forbid_unsafe_legs() -> None:
    """A contact on a touch of B leaves B out with the verifier's reason; one on the travel
    into A forbids the leg from home to A; one on the way home forbids the verified tour's
    last leg, B to home (not A to home, although B has just been taken out)."""
    seq = Sequencing([0, 1, 2], None, 0.0, {})  # type: ignore[arg-type]
    legs = _Legs()
    contacts = [Contact(7, "touch", "B", "probe_body", 1.25, 3.0, (0.0, 0.0, 0.0)),
                Contact(2, "transition", "A", "head", 0.0, 5.0, (0.0, 0.0, 0.0)),
                Contact(30, "rotate", None, "ram", 4.0, 10.0, (0.0, 0.0, 0.0))]
    out = take_back_contacts(contacts, seq, MPS, legs)  # type: ignore[arg-type]
    assert out.tour == [0, 1]
    assert "probe_body 1.25 mm from the body (clearance 3 mm) on a touch" in out.inaccessible["B"]
    assert legs.forbidden == [(0, 1), (2, 0)]


class _MatrixLegs:
    """A leg planner whose legs cost what the matrix of the present poses says, and whose
    ``unsafe`` legs (pairs of nodes with the poses' angles) have no safe route: the repair
    and the polish are tested on their own, without geometry."""

    def __init__(self, tm, config: PlanConfig, unsafe=()) -> None:
        self.tm, self.config, self.unsafe = tm, config, set(unsafe)
        self.cache: dict = {}

    def _key(self, i: int, j: int):
        return (i, j, tuple(self.tm.angles[i]), tuple(self.tm.angles[j]))

    def leg(self, i: int, j: int) -> Leg | None:
        key = self._key(i, j)
        if key not in self.cache:
            self.cache[key] = None if key in self.unsafe else Leg(
                np.empty((0, 3)), False, self.tm.points[i], self.tm.points[j][None],
                float(self.tm.times[i, j]))
        return self.cache[key]

    def prefetch(self, pairs, workers: int, progress=None) -> None:
        for i, j in pairs:
            self.leg(i, j)

    def repose(self, tm) -> None:
        self.tm = tm

    def realised(self):
        for (i, j, ai, aj), leg in list(self.cache.items()):
            if (ai, aj) == self._key(i, j)[2:]:
                yield i, j, leg


def _polish_scene(unsafe_into_x: bool):
    from planner.paths.matrix import build_time_matrix, with_poses
    from planner.probe.orientations import Candidates
    from planner.probe.pose import Pose
    from planner.sequencing import tour_cost
    from planner.sequencing.result import SolveResult, Status
    from tests.scenes import sheet

    x, y = Pose((7.5, 0.0), 7.5), Pose((7.5, 90.0), 7.5)
    mps = MPSet([mp(f"M{k}", (20.0 * k, 0.0, 0.0), (0, 0, 1)) for k in range(1, 5)])
    config = bridge_config(home=(50.0, 0.0, 300.0), home_angles=(7.5, 0.0))
    tm = build_time_matrix(CollisionChecker(sheet(), config), mps, config, workers=1)
    given = with_poses(tm, [x, x, y, x], config)  # M3 in Y between MPs in X: two turns more
    unsafe = {(2, 3, (7.5, 0.0), (7.5, 0.0)), (3, 2, (7.5, 0.0), (7.5, 0.0)),
              (3, 4, (7.5, 0.0), (7.5, 0.0)), (4, 3, (7.5, 0.0), (7.5, 0.0)),
              (1, 3, (7.5, 0.0), (7.5, 0.0)), (3, 1, (7.5, 0.0), (7.5, 0.0)),
              (0, 3, (7.5, 0.0), (7.5, 0.0)), (3, 0, (7.5, 0.0), (7.5, 0.0))} \
        if unsafe_into_x else set()
    legs = _MatrixLegs(given, config, unsafe)
    tour = [0, 1, 2, 3, 4]
    cost = tour_cost(tour, given.times)
    seq = Sequencing(tour, SolveResult(tour, cost, Status.FEASIBLE, 0, 0.0, "default", []),
                     0.0, {})
    candidates = Candidates([[x, y]] * 4, np.array([[7.5, 0.0], [7.5, 90.0]]))
    return mps, legs, seq, candidates, config, cost, x, y


def test_the_polish_moves_an_mp_the_repair_left_in_another_orientation_back_among_its_own(
        ) -> None:
    """M3 was left in Y between MPs in X (as a repair leaves a moved MP): the polish gives it
    X, the head turns only at home, and the realised cost is the old one less the two turns
    of 90 deg (2 x 90.3 s)."""
    mps, legs, seq, candidates, config, cost, x, _ = _polish_scene(unsafe_into_x=False)
    out, moved = polish_realised(mps, legs, seq, candidates, config)
    assert [legs.tm.poses[v - 1] for v in out.tour if v] == [x] * 4
    assert sorted(out.tour) == [0, 1, 2, 3, 4] and not out.inaccessible and moved == 0
    assert out.result.cost == pytest.approx(cost - 2 * 90.3)


def test_the_polish_keeps_the_tour_when_the_quicker_one_has_no_safe_legs() -> None:
    """Every leg to and from M3 in X is unsafe: the polish's tour cannot be realised without
    moving M3 back into Y, which gains nothing, so the tour given stays (same poses, same
    cost, every MP measured)."""
    mps, legs, seq, candidates, config, cost, x, y = _polish_scene(unsafe_into_x=True)
    out, _ = polish_realised(mps, legs, seq, candidates, config)
    assert legs.unsafe & set(legs.cache), "the polish tried M3 in X"
    assert out.tour == seq.tour and out.result.cost == pytest.approx(cost)
    assert [legs.tm.poses[v - 1] for v in out.tour if v] == [x, x, y, x]
    assert not out.inaccessible
