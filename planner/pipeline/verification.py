"""The assemble and verify stages: the program assembled from the realised legs, replayed
by the independent verifier, and repaired while it finds a contact."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

from planner.errors import PlanningError
from planner.paths.assembly import Plan, assemble
from planner.paths.legs import LegPlanner
from planner.paths.matrix import TimeMatrix
from planner.pipeline.clock import StageClock
from planner.pipeline.problem import Run
from planner.pipeline.repair import safe_sequence, take_back_contacts
from planner.pipeline.tours import Sequencing
from planner.probe.pose import Pose
from planner.verify import verify_plan


@dataclass(frozen=True)
class Verified:
    """The program the verifier passed (or the assembled one, unverified).

    Attributes
    ----------
    plan : Plan
    seq : Sequencing
        The tour it was assembled from.
    tm : TimeMatrix
        The matrix of its poses.
    verification : dict
        The verifier's report with ``repairs``; empty when not verified.
    repairs : int
        Times the verifier's contacts were fed back.
    moved : int
        MPs those repairs moved or left out.
    """

    plan: Plan
    seq: Sequencing
    tm: TimeMatrix
    verification: dict[str, Any]
    repairs: int
    moved: int


def assemble_verified(run: Run, legs: LegPlanner, seq: Sequencing,
                      fallback: Sequence[Pose] | None, clock: StageClock) -> Verified:
    """Assemble the program; with ``run.options.verify`` replay it with the whole probe
    among body, fixture and table, and while the verifier finds a contact feed it back
    (:func:`~planner.pipeline.repair.take_back_contacts`), repair the tour and assemble
    again, ``budget.verify_rounds`` times at most.

    Raises
    ------
    PlanningError
        When contacts remain after the last repair.
    """
    clock.seconds.setdefault("assemble", 0.0)
    clock.seconds.setdefault("verify", 0.0)
    repairs = moved = 0
    while True:
        with clock.stage("assemble", announce=False):
            plan = assemble(legs.tm, run.mps, seq.tour, run.config, seq.inaccessible,
                            legs=legs.leg)
        if not run.options.verify:
            return Verified(plan, seq, legs.tm, {}, repairs, moved)
        with clock.stage("verify") as report:
            check = verify_plan(plan, run.mps, run.scene, run.config, run.workers,
                                progress=report)
        if not check.contacts:
            return Verified(plan, seq, legs.tm, {**check.to_dict(), "repairs": repairs},
                            repairs, moved)
        if repairs == run.budget.verify_rounds:
            first = check.contacts[0]
            raise PlanningError(
                f"the verifier still finds {len(check.contacts)} contacts after {repairs} "
                f"repairs (first: the {first.part} on move {first.move}, a {first.kind} "
                f"of {first.mp or 'home'})")
        repairs += 1
        with clock.stage("legs", announce=False):
            seq = take_back_contacts(check.contacts, seq, run.mps, legs)
            seq, more = safe_sequence(legs.tm, run.mps, legs, seq, run.workers, fallback,
                                      budget=run.budget)
            moved += more
