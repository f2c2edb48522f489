"""The bound stage: lower bounds on the tour's cost, to state the plan's gap."""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import replace
from typing import Any

import numpy as np

from planner.config import PlanConfig
from planner.paths.matrix import TimeMatrix
from planner.pipeline.tours import Sequencing
from planner.probe.orientations import Candidates, least_rotation, rotation_bound
from planner.sequencing import Bound, TourProblem, tour_bound
from planner.sequencing.blend import blended_bound


def joint_lower_bound(tm: TimeMatrix, tour: Sequence[int], candidates: Candidates,
                      config: PlanConfig, seconds: float | None,
                      progress: Callable[[float], None] | None = None) -> dict[str, Any]:
    """A lower bound on the tour cost over the MPs of ``tour`` in any of their candidate
    orientations: :func:`planner.sequencing.blend.blended_bound` of the tip-only translation
    (which no orientation changes), each pair's least rotation over the two MPs' candidates
    (:func:`least_rotation`) and the head's unavoidable travel
    (:func:`planner.probe.orientations.rotation_bound`).

    Returns
    -------
    dict
        ``joint_lower_bound`` (s), its parts ``joint_bound_translation`` (the translation's
        bound alone) and ``joint_bound_rotation`` (the rest), the travel's floor
        ``joint_bound_rotation_floor``, the blend's weight ``joint_bound_theta``, whether
        that weight's Held-Karp bound converged (``joint_bound_complete``) and the seconds it took
        (``joint_bound_seconds``).
    """
    nodes = np.array(sorted(set(tour)))
    least = least_rotation(candidates.poses, config.home_angles, config)[np.ix_(nodes, nodes)]
    floor = rotation_bound([candidates.poses[v - 1] for v in nodes if v],
                           config.home_angles, config)
    found = blended_bound(tm.optimistic_translation(nodes), least, floor, seconds, progress)
    return {"joint_lower_bound": found.value,
            "joint_bound_translation": found.translation_bound,
            "joint_bound_rotation": found.value - found.translation_bound,
            "joint_bound_rotation_floor": floor, "joint_bound_theta": found.theta,
            "joint_bound_complete": found.complete, "joint_bound_seconds": found.seconds}


class Bounds:
    """Lower bounds of the tip-only matrix over sets of nodes, each computed once, each
    within ``seconds`` (the last one's :class:`Bound` is kept for the plan's statistics)."""

    def __init__(self, tm: TimeMatrix, seconds: float | None,
                 progress: Callable[[float], None] | None = None) -> None:
        self.tm, self.seconds, self.progress = tm, seconds, progress
        self._known: dict[tuple[int, ...], Bound] = {}
        self.last: Bound | None = None

    def over(self, nodes: Sequence[int], upper: float) -> float:
        """The bound over ``nodes`` (home among them), ``upper`` a tour cost on them."""
        key = tuple(sorted(nodes))
        if key not in self._known:
            index = np.array(key)
            self._known[key] = tour_bound(TourProblem(self.tm.optimistic(index)),
                                          upper=upper, seconds=self.seconds,
                                          progress=self.progress)
        self.last = self._known[key]
        return self.last.value

    def bounded(self, seq: Sequencing) -> Sequencing:
        """``seq`` with the bound over the MPs its tour visits.

        Realised legs cost at least as much as their tip-only entries but for the few a
        swung start shortens, so this is a close bound, not a certified one.
        """
        return replace(seq, bound=self.over(seq.tour, seq.result.cost))
