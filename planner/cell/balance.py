"""Balancing a cell: where to put the separating plane next, towards equal programs.

Written here, not taken from a library: the search is one-dimensional over this
project's whole planner, which no packaged optimiser calls.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from planner.arrays import FloatArray
from planner.cell.result import CellTrial


def _target(points: list[tuple[int, float]], last: CellTrial) -> float:
    """The rank (MPs on the first side) where the programs' difference crosses zero: from
    one trial by the programs' mean time per MP, from more by linear interpolation between
    the two nearest trials either side of it (or the two nearest, all on one side)."""
    if len(points) == 1:
        r0, d0 = points[0]
        a = [m.total_time / m.measured for m in last.machines if m.measured]
        mean = sum(a) / len(a) if a else 1.0  # an idle machine: the other's mean
        step = abs(d0) / (2 * mean)
        return r0 - step if d0 > 0 else r0 + step
    below = [p for p in points if p[1] < 0]
    above = [p for p in points if p[1] > 0]
    if below and above:
        (r0, d0), (r1, d1) = max(below), min(above)
    else:
        # all on one side: extrapolate from the two trials nearest the crossing
        (r0, d0), (r1, d1) = points[:2] if not below else points[-2:]
    return r0 - d0 * (r1 - r0) / (d1 - d0) if d1 != d0 else r0


def next_offset(trials: Sequence[CellTrial], coordinate: FloatArray, gap: float,
                allowed: Sequence[float] | None = None) -> float | None:
    """Where to put the plane next, towards equal programs; None when no untried split
    is left in that direction.

    The splits are ranked by how many MPs lie on the first machine's side. From one
    trial, the MPs to move are the difference over the two programs' mean time per MP;
    from more, the rank where the difference crosses zero by linear interpolation between
    the two nearest trials on either side of it (or the last two, when all lie on one
    side). Only ranks between the trials either side of the crossing are taken. Among the
    ranks within two of the target, the plane goes into the widest space between two
    neighbouring MPs, at its middle (MPs closer than ``gap`` to the plane are left out by
    both machines); with ``allowed`` offsets, the allowed one nearest the target.

    Parameters
    ----------
    trials : sequence of CellTrial
    coordinate : (n,) float
        The MPs' positions along the plane's normal.
    gap : float
    allowed : sequence of float, optional
        The offsets the plane may take (:func:`planner.cell.reach.movable_offsets`): the
        one whose split is nearest the target, among those not tried.

    Returns
    -------
    float or None
    """
    u = np.sort(np.asarray(coordinate, dtype=np.float64))
    n = len(u)

    def rank(offset: float) -> int:
        return int(np.searchsorted(u, offset, side="left"))

    done = {rank(t.offset) for t in trials}
    points = sorted((rank(t.offset), t.difference) for t in trials)
    target = _target(points, trials[-1])
    # the crossing lies between the last split with the first program shorter and the
    # first with it longer (more MPs on the first side make it longer)
    shorter = [r for r, d in points if d < 0]
    longer = [r for r, d in points if d > 0]
    low = max(shorter) if shorter else -1
    high = min(longer) if longer else n + 1

    def room(r: int) -> float:
        lo = u[r - 1] if r > 0 else -np.inf
        hi = u[r] if r < n else np.inf
        return float(hi - lo)

    def at(r: int) -> float:
        if r == 0:
            return float(u[0] - gap)
        if r == n:
            return float(u[-1] + gap)
        return float((u[r - 1] + u[r]) / 2)

    if allowed is not None:
        inside = {rank(o): o for o in allowed if low < rank(o) < high and rank(o) not in done}
        if not inside:
            return None
        return inside[min(inside, key=lambda r: (abs(r - target), -room(r)))]
    centre = round(min(max(target, 0.0), float(n)))
    options = [r for r in range(centre - 2, centre + 3)
               if 0 <= r <= n and low < r < high and r not in done]
    if not options:
        return None
    best = max(options, key=lambda r: (room(r), -abs(r - target)))
    return at(best)
