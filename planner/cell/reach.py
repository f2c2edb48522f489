"""How far a cell's separating plane may move before an MP near it is lost.

Moving the plane hands the MPs it passes to the other machine, and brings the giving
machine's keep-out nearer the MPs it keeps. A horizontal arm reaches over the top of a body
only from its own side (its ram runs back over the body towards its column), so only MPs
near the plane can change hands: the range found here is where every MP between the moved
plane and the first one can still be measured by the machine it goes to, and every MP the
giving machine keeps near the moved plane by that machine, each judged by its closest free
orientation with the keep-out at the moved plane (the fixed rule's pose check). The offsets
where that holds are not one interval (an MP just beside the moved plane is lost; one plane
further on, it has room on the other side), so each candidate is checked, out from the first
plane, until an MP the receiver cannot measure lies farther from the moved plane than any part
reaches (then every farther plane hands it over too). The balancing puts the plane only at
those.

Whether a machine finds a free pose for an MP on its side is monotone in the plane's place:
moving the plane away from the MP moves the keep-out away and frees every pose it had and
perhaps more. So each MP the walk out from the first plane meets gets, for the machine it is
asked about, the nearest candidate plane that still leaves it a free pose, once, by
bisection over the candidates within a part's reach of it (a plane farther off keeps out
nothing any part reaches: one check without a keep-out decides those), and every candidate
is then judged by comparisons. The work is a few pose checks per MP met, where checking
each candidate's MPs again grew with the square of the MPs near the plane (more than 25 min
on one core for 5,000 whole-body MPs).
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np
import numpy.typing as npt

from planner.arrays import FloatArray, IntArray
from planner.cell.layout import home_keeps_out, keep_out, machine_config, sides
from planner.config import CellConfig, CellMachine, PlanConfig
from planner.geometry.bvh import BodyBVH, bvh_keep_out
from planner.machine import head_frame
from planner.paths.matrix import approach_points
from planner.paths.memo import part_reach
from planner.points import MPSet
from planner.probe.pose import choose_poses

REACH = 500.0
"""mm: the farthest the range reaches either way."""

__all__ = ["REACH", "Thresholds", "movable_offsets", "part_reach"]


def movable_offsets(bvh: BodyBVH, mps: MPSet, config: PlanConfig, cell: CellConfig,
                    machines: tuple[CellMachine, CellMachine], reach: float = REACH,
                    progress: Callable[[float], None] | None = None) -> list[float]:
    """The plane's offsets within ``reach`` of ``cell.plane_offset`` that leave out no MP
    measured with the plane there: each midpoint between two neighbouring MPs along the
    normal (where a balancing split puts the plane), the first offset among them.

    Parameters
    ----------
    bvh : BodyBVH
        The body (without a keep-out: each check sets its own).
    mps : MPSet
    config : PlanConfig
        The settings both machines share.
    cell : CellConfig
    machines : (CellMachine, CellMachine)
    reach : float
        mm, either way.
    progress : callable, optional
        Gets the share of the candidate planes judged.

    Returns
    -------
    list of float
        Sorted.
    """
    u = sides(mps.positions, cell, 0.0)
    base = cell.plane_offset
    window = max(part_reach(machine_config(config, m, keep_out(cell, 0, base)))
                 for m in machines)
    values = np.unique(u)
    middles = (values[1:] + values[:-1]) / 2
    candidates = np.unique(np.r_[base, middles[np.abs(middles - base) <= reach]])
    served = Thresholds(bvh, mps, config, cell, machines, candidates, window)
    report = progress or (lambda f: None)

    def own_side(offset: float) -> npt.NDArray[np.int64]:
        return np.where(u < offset, 0, 1)

    def homes_clear(offset: float) -> bool:
        return all(home_keeps_out(config, machines[s], keep_out(cell, s, offset))
                   for s in (0, 1))

    # which MPs near the plane are measured with it where it is (only those can be lost)
    at_base = np.zeros(len(mps), dtype=bool)
    for s in (0, 1):
        mine = np.flatnonzero((own_side(base) == s) & (np.abs(u - base) < reach + window))
        at_base[mine] = served(s, base, mine)
    allowed = [base]
    judged = 1
    for direction in (-1.0, 1.0):
        ahead = candidates[direction * (candidates - base) > 0]
        for offset in sorted(ahead, key=lambda o: abs(o - base)):
            judged += 1
            report(judged / len(candidates))
            lo, hi = min(base, offset), max(base, offset)
            moved = np.flatnonzero((u >= lo) & (u < hi))
            moved = moved[at_base[moved]]
            receiver = 1 if direction < 0 else 0  # lowering the plane gives to the second
            refused = moved[~served(receiver, offset, moved)]
            if len(refused) and (np.abs(u[refused] - offset) >= window).any():
                # an MP the plane has left far behind that the receiver cannot measure:
                # more room will not change that, and every farther plane hands it over
                break
            kept = np.flatnonzero((own_side(offset) == 1 - receiver)
                                  & (np.abs(u - offset) < window) & at_base)
            if (not len(refused) and served(1 - receiver, offset, kept).all()
                    and homes_clear(offset)):
                allowed.append(float(offset))
    report(1.0)
    return sorted(allowed)


class Thresholds:
    """Whether a machine finds a free pose for an MP with the plane at a candidate, from
    each MP's threshold, found when first asked.

    With the plane at ``candidates[j]`` the first machine holds the MPs with
    u < candidates[j] and finds a free pose for MP i exactly when j >= its threshold; the
    second holds the others and finds one exactly when j <= its threshold (a plane farther
    off keeps out less). A plane at least ``window`` from the MP keeps out no part that
    measures it: one pose check without a keep-out says whether any does, and bisection
    over the candidates nearer than that finds the threshold.

    Parameters
    ----------
    bvh, mps, config, cell, machines : as :func:`movable_offsets`
    candidates : (k,) float
        Sorted.
    window : float
        mm: the farthest any part is from an MP it measures (:func:`part_reach`).
    """

    def __init__(self, bvh: BodyBVH, mps: MPSet, config: PlanConfig, cell: CellConfig,
                 machines: tuple[CellMachine, CellMachine], candidates: FloatArray,
                 window: float) -> None:
        self.bvh, self.mps, self.config, self.cell = bvh, mps, config, cell
        self.machines, self.candidates, self.window = machines, candidates, window
        self.u = sides(mps.positions, cell, 0.0)
        self.approach = approach_points(mps, config)
        # the frame each machine's plan has: from the normals of its share at the first
        # plane (a placed cell's machines have their ram direction set; it is then fixed)
        share = self.u < cell.plane_offset
        self.frames = tuple(head_frame(machines[s].machine,
                                       mps.normals[share if s == 0 else ~share])
                            for s in (0, 1))
        self.far = window + cell.plane_gap / 2
        """mm: a plane at least this far from an MP keeps out no part that measures it."""
        self.known: tuple[dict[int, int], dict[int, int]] = ({}, {})
        self.free_far: tuple[dict[int, bool], dict[int, bool]] = ({}, {})
        self.checks = 0
        """Pose checks made."""

    def __call__(self, side: int, offset: float, which: IntArray) -> npt.NDArray[np.bool_]:
        """(k,) bool: machine ``side`` finds a free pose for each MP of ``which`` (each on
        its side of the plane) with the plane at ``offset``, a candidate."""
        j = int(np.searchsorted(self.candidates, offset))
        out = np.empty(len(which), dtype=bool)
        for k, i in enumerate(which.tolist()):
            if abs(offset - self.u[i]) >= self.far:
                out[k] = self.unbounded(side, i)
            elif side == 0:
                out[k] = self.threshold(side, i) <= j
            else:
                out[k] = self.threshold(side, i) >= j
        return out

    def unbounded(self, side: int, i: int) -> bool:
        """Machine ``side`` finds a free pose for MP i with no plane near it."""
        known = self.free_far[side]
        if i not in known:
            known[i] = self._free(side, i, None)
        return known[i]

    def threshold(self, side: int, i: int) -> int:
        """MP i's threshold for machine ``side``: ``len(candidates)`` (first machine) or
        -1 (second) when no plane on its side leaves it a free pose."""
        known = self.known[side]
        if i not in known:
            known[i] = self._find(side, i)
        return known[i]

    def _find(self, side: int, i: int) -> int:
        c, u = self.candidates, float(self.u[i])
        mine = int(np.searchsorted(c, u, side="right"))  # the first plane with u < c[j]
        if side == 0:  # planes mine .. k-1 hold the MP; the farther, the freer
            far = int(np.searchsorted(c, u + self.far, side="left"))
            if not self.unbounded(side, i):
                return len(c)
            return _bisect(lambda j: self._free(side, i, j), mine, far)
        # planes 0 .. mine-1 hold it, those from `near` on within reach of a part
        near = int(np.searchsorted(c, u - self.far, side="right"))
        if not self.unbounded(side, i):
            return -1
        return _bisect(lambda j: not self._free(side, i, j), near, mine) - 1

    def _free(self, side: int, i: int, j: int | None) -> bool:
        """Machine ``side`` finds a free pose for MP i with the plane at candidate j (None:
        with no keep-out)."""
        self.checks += 1
        limit = None if j is None else keep_out(self.cell, side, float(self.candidates[j]))
        cfg = machine_config(self.config, self.machines[side], limit)
        bvh = self.bvh.with_keep_out(bvh_keep_out(limit))
        pose = choose_poses(self.approach[i:i + 1], self.mps.normals[i:i + 1], cfg, bvh,
                            self.frames[side], MPSet([self.mps[i]]))[0]
        return pose.accessible


def _bisect(ok: Callable[[int], bool], lo: int, hi: int) -> int:
    """The least j in [lo, hi) with ``ok(j)`` for a monotone ``ok`` (False then True);
    ``hi`` when there is none."""
    while lo < hi:
        mid = (lo + hi) // 2
        if ok(mid):
            hi = mid
        else:
            lo = mid + 1
    return lo
