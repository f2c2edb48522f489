"""The bound stage: lower bounds on the tour's cost, to state the plan's gap."""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import replace

import numpy as np

from planner.config import PlanConfig
from planner.paths.matrix import TimeMatrix
from planner.pipeline.tours import Sequencing
from planner.probe.orientations import Candidates, rotation_bound
from planner.sequencing import Bound, TourProblem, tour_bound


def joint_lower_bound(tm: TimeMatrix, tour: Sequence[int], candidates: Candidates,
                      config: PlanConfig, seconds: float | None,
                      progress: Callable[[float], None] | None = None) -> dict[str, float]:
    """A lower bound on the tour cost over the MPs of ``tour`` in any of their candidate
    orientations: the Held-Karp bound of the tip-only translation (which no orientation
    changes) plus :func:`planner.probe.orientations.rotation_bound`.

    Returns
    -------
    dict
        ``joint_lower_bound`` and its parts ``joint_bound_translation`` and
        ``joint_bound_rotation``, s.
    """
    nodes = np.array(sorted(set(tour)))
    translation = tour_bound(TourProblem(tm.optimistic_translation(nodes)),
                             seconds=seconds, progress=progress).value
    rotation = rotation_bound([candidates.poses[v - 1] for v in nodes if v],
                              config.home_angles, config)
    return {"joint_lower_bound": translation + rotation,
            "joint_bound_translation": translation, "joint_bound_rotation": rotation}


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
