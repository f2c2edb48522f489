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
"""

from __future__ import annotations

import numpy as np
import numpy.typing as npt

from planner.arrays import BoolArray
from planner.cell.layout import home_keeps_out, keep_out, machine_config, sides
from planner.config import CellConfig, CellMachine, PlanConfig
from planner.geometry.bvh import BodyBVH
from planner.machine import head_frame
from planner.paths.matrix import approach_points
from planner.points import MPSet
from planner.probe.pose import choose_poses

REACH = 500.0
"""mm: the farthest the range reaches either way."""

def part_reach(config: PlanConfig) -> float:
    """mm: the farthest any part can be from an MP it measures (the approach distance and
    the touch depth, the pivot's distance from the tip, the widest of the head and the ram's
    diagonal, the largest clearance): MPs farther from the plane than this are measured
    alike wherever it is beyond them."""
    probe, machine = config.probe, config.machine
    widest = max(probe.head_diameter / 2, machine.ram_width / 2 * 2 ** .5,
                 probe.body_diameter / 2)
    clearance = float(max(vars(machine.clearances).values()))
    return float(config.safety_distance + config.touch_depth + probe.stylus_length
            + probe.body_length + widest + clearance)


def movable_offsets(bvh: BodyBVH, mps: MPSet, config: PlanConfig, cell: CellConfig,
                    machines: tuple[CellMachine, CellMachine],
                    reach: float = REACH) -> list[float]:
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

    Returns
    -------
    list of float
        Sorted.
    """
    u = sides(mps.positions, cell, 0.0)
    base = cell.plane_offset
    approach = approach_points(mps, config)
    window = max(part_reach(machine_config(config, m, keep_out(cell, 0, base)))
                 for m in machines)

    def own_side(offset: float) -> npt.NDArray[np.int64]:
        return np.where(u < offset, 0, 1)

    def served(side: int, offset: float, which: npt.NDArray[np.int64]) -> BoolArray:
        """(k,) bool: machine ``side`` finds a free pose for the MPs ``which`` with the
        plane at ``offset``."""
        if not len(which):
            return np.zeros(0, dtype=bool)
        limit = keep_out(cell, side, offset)
        cfg = machine_config(config, machines[side], limit)
        own = MPSet([mps[int(i)] for i in which])
        # the frame the machine's plan has: from the normals of its whole share
        frame = head_frame(cfg.machine, mps.normals[own_side(offset) == side])
        poses = choose_poses(approach[which], mps.normals[which], cfg,
                             bvh.with_keep_out((limit.unit, limit.offset)), frame, own)
        return np.array([p.accessible for p in poses], dtype=bool)

    def homes_clear(offset: float) -> bool:
        return all(home_keeps_out(config, machines[s], keep_out(cell, s, offset))
                   for s in (0, 1))

    # which MPs near the plane are measured with it where it is (only those can be lost)
    at_base = np.zeros(len(mps), dtype=bool)
    for s in (0, 1):
        near = np.flatnonzero((own_side(base) == s) & (np.abs(u - base) < reach + window))
        at_base[near] = served(s, base, near)
    values = np.unique(u)
    middles = (values[1:] + values[:-1]) / 2
    allowed = [base]
    for direction in (-1.0, 1.0):
        ahead = middles[(direction * (middles - base) > 0) & (np.abs(middles - base) <= reach)]
        for offset in sorted(ahead, key=lambda o: abs(o - base)):
            lo, hi = min(base, offset), max(base, offset)
            moved = np.flatnonzero((u >= lo) & (u < hi))
            receiver = 1 if direction < 0 else 0  # lowering the plane gives to the second
            kept = np.flatnonzero((own_side(offset) == 1 - receiver)
                                  & (np.abs(u - offset) < window))
            refused = moved[at_base[moved] & ~served(receiver, offset, moved)]
            if len(refused) and (np.abs(u[refused] - offset) >= window).any():
                # an MP the plane has left far behind that the receiver cannot measure:
                # more room will not change that, and every farther plane hands it over
                break
            if not len(refused) and not (at_base[kept] & ~served(1 - receiver, offset,
                                                                 kept)).any() and homes_clear(
                    offset):
                allowed.append(float(offset))
    return sorted(allowed)
