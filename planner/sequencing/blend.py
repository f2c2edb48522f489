"""A lower bound on a tour whose legs' rotation is bounded two ways at once.

Each leg's rotation is at least its pair's least rotation (``least``, the two MPs' candidate
sets' nearest orientations), and the whole tour's rotation is at least a global floor (the
head's unavoidable travel, :func:`planner.probe.orientations.rotation_bound`). Neither
bound uses the other's information: the pair bound lets neighbours share an orientation,
the floor lets the tour order itself by orientation. For any weight theta in [0, 1]

    cost = sum(T_e) + sum(R_e) >= sum(T_e + theta L_e) + (1 - theta) floor,

so the Held-Karp bound of ``T + theta L`` plus ``(1 - theta) floor`` is a bound for every
theta; this module takes the best of a few. The exact minimum over tours of ``T + theta
L`` is concave in theta (a minimum of functions linear in it), so the weights are found by
a golden-section search on [0, 1].

Written here: the blend is this project's rotation model; the Held-Karp bound under it is
:func:`planner.sequencing.bound.tour_bound`.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from planner.arrays import FloatArray
from planner.sequencing.bound import tour_bound
from planner.sequencing.problem import TourProblem

WEIGHTS_TRIED = 6
"""Weights the golden-section search evaluates: 0 and 1, then four inside."""

_GOLDEN = (np.sqrt(5.0) - 1.0) / 2.0


@dataclass(frozen=True)
class BlendedBound:
    """The best blended bound found and how it was found.

    Attributes
    ----------
    value : float
        Seconds; at least ``translation_bound + floor`` (theta 0).
    theta : float
        The weight of the pair bound in the best blend.
    translation_bound : float
        The Held-Karp bound of the translation alone (theta 0, without the floor).
    floor : float
        The global rotation floor.
    complete : bool
        The Held-Karp bound of the kept weight converged within its time (one that did not
        is still a bound, a looser one).
    seconds : float
    """

    value: float
    theta: float
    translation_bound: float
    floor: float
    complete: bool
    seconds: float


def blended_bound(translation: FloatArray, least: FloatArray, floor: float,
                  seconds: float | None = None,
                  progress: Callable[[float], None] | None = None) -> BlendedBound:
    """The largest ``HK(translation + theta least) + (1 - theta) floor`` over the weights a
    golden-section search on [0, 1] tries (:data:`WEIGHTS_TRIED`).

    Parameters
    ----------
    translation : (n, n) float
        Per leg, a lower bound on its translation time (inf: no local path).
    least : (n, n) float
        Per leg, a lower bound on its rotation time (symmetric, 0 on the diagonal).
    floor : float
        A lower bound on the rotation time of the whole tour.
    seconds : float, optional
        The whole search's time: half for theta 0, the rest shared among the others (None:
        each until it converges).
    progress : callable, optional
        Called with the share of the weights done.

    Returns
    -------
    BlendedBound

    Examples
    --------
    Home and three MPs on a line, the middle MP needing a turn from every other node: the
    floor alone says a turn there and back (2 s), the pairs a turn on each of that MP's two
    legs (3 s); any tour pays both, and the blend keeps the larger.

    >>> t = np.abs(np.subtract.outer([0, 1, 2, 3], [0, 1, 2, 3])).astype(float)
    >>> least = np.zeros((4, 4)); least[2, [0, 1, 3]] = least[[0, 1, 3], 2] = 1.5
    >>> b = blended_bound(t, least, floor=2.0)
    >>> round(b.translation_bound, 6), round(b.value, 6)
    (6.0, 9.0)
    """
    t0 = time.perf_counter()
    done: dict[float, float] = {}
    converged: dict[float, bool] = {}

    def value(theta: float) -> float:
        if theta not in done:
            found = tour_bound(TourProblem(translation + theta * least),
                               seconds=_share(seconds, t0, len(done)))
            converged[theta] = found.complete
            done[theta] = found.value + (1.0 - theta) * floor
            if progress is not None:
                progress(min(1.0, len(done) / WEIGHTS_TRIED))
        return done[theta]

    value(0.0)
    value(1.0)
    lo, hi = 0.0, 1.0
    x1, x2 = hi - _GOLDEN * (hi - lo), lo + _GOLDEN * (hi - lo)
    while len(done) < WEIGHTS_TRIED:
        if value(x1) >= value(x2):
            hi, x2 = x2, x1
            x1 = hi - _GOLDEN * (hi - lo)
        else:
            lo, x1 = x1, x2
            x2 = lo + _GOLDEN * (hi - lo)
    theta = max(done, key=lambda k: done[k])
    return BlendedBound(done[theta], theta, done[0.0] - floor, floor, converged[theta],
                        time.perf_counter() - t0)


def _share(seconds: float | None, t0: float, tried: int) -> float | None:
    """The time of the next weight's bound: half the budget for theta 0 (the translation
    alone converges slowest: about 5,000 steps on the example against about 1,800 with the
    pairs' rotation added), then what is left shared evenly among the weights to come."""
    if seconds is None:
        return None
    if tried == 0:
        return seconds / 2
    left = seconds - (time.perf_counter() - t0)
    return max(0.0, left / (WEIGHTS_TRIED - tried))
