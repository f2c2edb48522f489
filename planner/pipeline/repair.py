"""The legs stage: every leg of the tour realised with the whole probe assembly, and MPs
moved off the legs no safe route realises."""

from __future__ import annotations

import itertools
from collections.abc import Callable, Sequence
from dataclasses import replace

import numpy as np

from planner.paths.assembly import MEASURING
from planner.paths.legs import LegPlanner
from planner.paths.matrix import TimeMatrix, with_poses
from planner.pipeline.budget import DEFAULT_BUDGET, SearchBudget
from planner.pipeline.tours import Sequencing
from planner.points import MPSet
from planner.probe.pose import Pose
from planner.verify import Contact

UNSAFE_NEIGHBOURS = ("no safe place in the tour: the legs to and from it keep meeting "
                     "unsafe neighbours")
NO_SAFE_PLACE = ("no safe place in the tour: every leg tried to or from it brings a part of "
                 "the probe assembly closer to the body than its clearance")


class _Repair:
    """The tour being repaired, the legs realised on the way, and the MPs moved."""

    def __init__(self, tm: TimeMatrix, legs: LegPlanner, tour: list[int],
                 fallback: Sequence[Pose] | None, budget: SearchBudget) -> None:
        self.tm, self.legs, self.tour, self.fallback, self.budget = (tm, legs, tour,
                                                                     fallback, budget)
        self.realised: dict[tuple[int, int], float] = {}  # each leg's time (inf: unsafe)
        self.moved = 0
        self.tries: dict[int, int] = {}
        self.unsafe: dict[int, int] = {}  # unsafe legs met, per node

    def can_repose(self, node: int) -> bool:
        """``node`` has a ``fallback`` pose other than the one it has."""
        return self.fallback is not None and self.fallback[node - 1].angles not in (
            None, self.tm.poses[node - 1].angles)

    def repose(self, node: int) -> bool:
        """Give ``node`` its ``fallback`` pose, when it has another one (the legs planner
        then holds the matrix with it: ``legs.tm``)."""
        if self.fallback is None or not self.can_repose(node):
            return False
        poses = list(self.tm.poses)
        poses[node - 1] = self.fallback[node - 1]
        self.tm = with_poses(self.tm, poses, self.legs.config)
        self.legs.repose(self.tm)
        return True

    def safe(self, i: int, j: int) -> bool:
        """Whether leg (i, j) has a safe route (realised and remembered)."""
        leg = self.legs.leg(i, j)
        self.realised[i, j] = np.inf if leg is None else leg.time
        return leg is not None

    def insert(self, node: int, places: int) -> bool:
        """Put ``node`` where both its legs are safe, the ``places`` cheapest first."""
        cycle = [*self.tour, 0]
        # (integer arrays even when the tour has emptied: [] would index as floats)
        before = np.array(cycle[:-1], dtype=np.intp)
        after = np.array(cycle[1:], dtype=np.intp)
        times = self.tm.times
        with np.errstate(invalid="ignore"):  # inf - inf where both legs are A_inf
            extra = times[before, node] + times[node, after] - times[before, after]
        gaps = np.argsort(np.where(np.isfinite(extra), extra, np.inf), kind="stable").tolist()
        # one place at a time, in this process: a pool's start costs more than a few legs
        # (:data:`planner.paths.legs.POOL_MIN_LEGS`), and the second leg of a place whose
        # first is unsafe is never realised
        for p in gaps[:places]:
            if self.safe(cycle[p], node) and self.safe(node, cycle[p + 1]):
                self.tour.insert(p + 1, node)
                return True
        return False

    def take_off(self, bad: tuple[int, int]) -> int:
        """Take an end of the unsafe leg ``bad`` out of the tour: the end that keeps meeting
        unsafe legs (an MP no leg leaves safely would otherwise push every successor out
        in turn), else the leg's destination."""
        for end in bad:
            self.unsafe[end] = self.unsafe.get(end, 0) + 1
        i, j = bad
        node = i if i and (not j or self.unsafe[i] > self.unsafe[j]) else j
        self.tour.remove(node)
        self.moved += 1
        self.tries[node] = self.tries.get(node, 0) + 1
        return node

    def put_back(self, node: int) -> str | None:
        """Put a node taken off back; the reason it is left out, or None."""
        if self.tries[node] > self.budget.moves_per_mp:  # it keeps landing by unsafe legs
            return UNSAFE_NEIGHBOURS
        # with another pose to fall back on, a few places in this one, then all in that one
        places = (self.budget.fallback_tries if self.can_repose(node)
                  else self.budget.insert_tries)
        if self.insert(node, places) or (self.repose(node)
                                         and self.insert(node, self.budget.insert_tries)):
            return None
        return NO_SAFE_PLACE


def safe_sequence(tm: TimeMatrix, mps: MPSet, legs: LegPlanner, seq: Sequencing,
                  workers: int = 1, fallback: Sequence[Pose] | None = None,
                  progress: Callable[[float], None] | None = None,
                  budget: SearchBudget = DEFAULT_BUDGET) -> tuple[Sequencing, int]:
    """Realise every leg of the tour with the whole assembly and move MPs off unsafe ones.

    An MP at the end of a leg that no safe route realises is taken out and put back where
    both its new legs are safe, trying the ``budget.insert_tries`` cheapest places (by the
    matrix); an MP that fits nowhere is left out with that reason. The tour's cost is then
    the realised legs' time. With ``workers`` > 1 the tour's legs are realised side by
    side; the places tried for a moved MP one at a time.

    With ``fallback`` poses (the fixed rule's, when the orientations were chosen with the
    sequence), an MP about to be left out is first given its fallback pose and tried again;
    the matrix with it is then ``legs.tm``. ``progress`` gets the share of the tour's legs
    realised.

    Returns
    -------
    Sequencing
        The safe tour (its result's cost is the realised time, its left-outs include the
        MPs no safe leg reaches).
    moved : int
        MPs moved or left out.
    """
    repair = _Repair(tm, legs, list(seq.tour), fallback, budget)
    legs.prefetch(itertools.pairwise([*repair.tour, 0]), workers, progress)
    dropped: dict[str, str] = {}
    for _ in range(5 * len(repair.tour) + 10):
        cycle = [*repair.tour, 0]
        bad = next(((i, j) for i, j in itertools.pairwise(cycle) if not repair.safe(i, j)),
                   None)
        if bad is None:
            break
        node = repair.take_off(bad)
        why = repair.put_back(node)
        if why is not None:
            dropped[mps[node - 1].id] = why
    else:
        raise RuntimeError("the tour repair did not settle")  # pragma: no cover
    # a second chance for the MPs left out for their neighbours: those have changed since
    index = {mp.id: k + 1 for k, mp in enumerate(mps)}
    for mp_id, why in list(dropped.items()):
        if why == UNSAFE_NEIGHBOURS and repair.insert(index[mp_id], budget.insert_tries):
            del dropped[mp_id]
    cost = float(sum(repair.realised[i, j] for i, j in itertools.pairwise([*repair.tour, 0])))
    return replace(seq, tour=repair.tour, result=replace(seq.result, cost=cost),
                   inaccessible={**seq.inaccessible, **dropped}), repair.moved


def run_direction(seq: Sequencing, legs: LegPlanner, workers: int = 1) -> Sequencing:
    """The tour run the way round its legs are safer and quicker.

    On a symmetric matrix a tour and its reverse cost the same, and the solver returns
    either; but the machine's legs are not symmetric (the head turns at the leg's start,
    lifted or not), so one way round can meet unsafe legs the other does not. The legs of
    both ways that turn are realised (side by side in ``workers``; a leg that does not turn
    is the same either way) and the way with fewer unsafe legs, then the shorter realised
    time, is kept; a tie keeps ``seq`` as it is.

    Returns
    -------
    Sequencing
    """
    forward = list(itertools.pairwise([*seq.tour, 0]))
    back = [(j, i) for i, j in reversed(forward)]
    turns = {(i, j) for i, j in back if legs.tm.rotation[i, j] > 0}
    known = set(forward) | turns
    legs.prefetch(forward + sorted(turns), workers)

    def rank(pairs: list[tuple[int, int]]) -> tuple[int, float]:
        # a leg without a turn runs the same path in the same orientation either way, so
        # the reverse's unsafe legs and time differ only on the legs that turn
        got = [legs.leg(i, j) if (i, j) in known else legs.leg(j, i) for i, j in pairs]
        return (sum(g is None for g in got), sum(g.time for g in got if g is not None))

    if rank(back) < rank(forward):
        return replace(seq, tour=[0, *seq.tour[1:][::-1]])
    return seq


def take_back_contacts(contacts: list[Contact], seq: Sequencing, mps: MPSet,
                       legs: LegPlanner) -> Sequencing:
    """Feed a verifier's contacts back into the tour before it is re-solved.

    A contact on an MP's measuring moves leaves the MP out (its one pose is unsafe there);
    a contact on a leg (travel, dummy point, turn) marks that leg of the verified tour
    unsafe, so :func:`safe_sequence` moves one of its ends.

    Parameters
    ----------
    contacts : list of Contact
    seq : Sequencing
        The tour the verified plan was assembled from.
    mps : MPSet
    legs : LegPlanner
        Its cache gets the unsafe legs.

    Returns
    -------
    Sequencing
        The tour without the MPs left out, with their reasons.
    """
    node_of = {mp.id: k + 1 for k, mp in enumerate(mps)}
    cycle = [*seq.tour, 0]
    previous = {j: i for i, j in itertools.pairwise(cycle)}  # in the verified tour
    tour = list(seq.tour)
    dropped: dict[str, str] = {}
    for c in contacts:
        node = node_of[c.mp] if c.mp is not None else 0
        if c.kind in MEASURING and c.mp is not None:
            if node in tour:
                tour.remove(node)
                what = {"body": "body", "opening": "rims and wall of its opening",
                        "fixture": c.obstacle}.get(c.against, "keep-out's plane")
                dropped[c.mp] = (f"the verifier found the {c.part} {c.distance:.2f} mm from the "
                                 f"{what} (clearance {c.clearance:g} mm) on a {c.kind} move")
        elif node in previous:
            legs.forbid(previous[node], node)
    return replace(seq, tour=tour, inaccessible={**seq.inaccessible, **dropped})

