"""Verify, then repair: a contact the verifier finds goes back into the tour, which is re-solved
until the program replays clean."""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from planner import planning
from planner.config import PlanConfig
from planner.paths.legs import Leg, LegPlanner
from planner.planning import Sequencing, plan, take_back_contacts
from planner.points import MPSet
from planner.sequencing import MaxIterations
from planner.verify import Contact
from tests.scenes import mp, plate_with_wall

WALL = plate_with_wall(60.0)  # plate z = 0, x 0..200, |y| <= 50; wall x = 100 to z = 60
MPS = MPSet([mp("A", (30, 0, 0), (0, 0, 1)), mp("B", (170, 0, 0), (0, 0, 1))])
CONFIG = PlanConfig(home=(100.0, 0.0, 400.0))
_REAL_SEQUENCE = planning.sequence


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
    monkeypatch.setattr("planner.planning.sequence", _tour_a_then_b)
    result = plan(WALL, MPS, CONFIG, stop=MaxIterations(5), workers=1)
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
