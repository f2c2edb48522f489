"""The ``assigned`` split of a cell: each MP to the machine that can measure it, the far
arm reaching across the body in zones (:mod:`planner.cell.zones`).

Three screens of poses, each cheap beside planning: both machines with nothing kept out
(who can measure what), the zones chosen from it, then the MPs near a zone again with each
machine's final region (who still can). Every other MP goes by the plane, as in the paper's
split: the regions are the plane's away from the zones.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from planner.arrays import IntArray
from planner.cell.layout import home_keeps_out, sides
from planner.cell.zones import Reach, Zone, assign, choose_zones, regions, screen
from planner.config import CellConfig, CellMachine, PlanConfig
from planner.geometry.bvh import BodyBVH
from planner.points import MPSet
from planner.region import Region

__all__ = ["Assignment", "assigned_split"]


@dataclass(frozen=True)
class Assignment:
    """The machines' shares and regions.

    Attributes
    ----------
    owner : (n,) int
        The machine (0 or 1) each MP goes to.
    regions : (Region, Region)
        What each machine keeps out of.
    zones : list of Zone
    notes : list of str
        What was given up, and why.
    """

    owner: IntArray
    regions: tuple[Region, Region]
    zones: list[Zone]
    notes: list[str]

    @property
    def across(self) -> int:
        """MPs measured by the machine across the plane from them (in the zones)."""
        return len({z.mp for z in self.zones})


def assigned_split(bvh: BodyBVH, mps: MPSet, config: PlanConfig, cell: CellConfig,
                   machines: tuple[CellMachine, CellMachine], offset: float,
                   margin: float) -> Assignment:
    """The zones, regions and shares with the plane at ``offset`` elsewhere.

    Parameters
    ----------
    bvh : BodyBVH
        The body (and fixture), no keep-out.
    mps : MPSet
    config : PlanConfig
    cell : CellConfig
        Placed (its machines set).
    machines : (CellMachine, CellMachine)
    offset : float
    margin : float
        mm: ``cell.zone_margin``.
    """
    u = sides(mps.positions, cell, 0.0)
    free = screen(bvh, mps, config, cell, machines)
    zones, why = choose_zones(free, u, cell, margin)
    notes = []
    limits = regions(zones, cell, offset)
    homeless = [m.name for s, m in enumerate(machines)
                if not home_keeps_out(config, m, limits[s])]
    if homeless:  # a zone reaching a home: the plane alone
        notes.append(f"the zones would reach {' and '.join(homeless)}'s home: the plane "
                     f"split instead")
        zones = []
        limits = regions(zones, cell, offset)
    near = _near_zones(free, zones, cell.plane_gap + margin)
    again = screen(bvh, mps, config, cell, machines, limits, near)
    owner = (u >= offset).astype(np.int64)
    owner[near] = assign(_only(again, near), u, cell, offset)[near]
    if why:
        reasons: dict[str, int] = {}
        for text in why.values():
            reasons[text] = reasons.get(text, 0) + 1
        notes.append("MPs only the far arm reaches, left out: " + "; ".join(
            f"{n} as {text}" for text, n in sorted(reasons.items())))
    return Assignment(owner, limits, zones, notes)


def _near_zones(reach: Reach, zones: list[Zone], gap: float) -> IntArray:
    """The MPs either machine's pose box comes within ``gap`` of a zone with (along, z)."""
    out = np.zeros(reach.can.shape[1], dtype=bool)
    for s in (0, 1):
        ok = reach.can[s]
        lo, hi = reach.low[s][:, [0, 2]], reach.high[s][:, [0, 2]]
        for z in zones:
            out |= ok & np.all(lo < z.high + gap, axis=1) & np.all(hi > z.low - gap, axis=1)
    found: IntArray = np.flatnonzero(out)
    return found


def _only(reach: Reach, which: IntArray) -> Reach:
    """``reach`` with every MP outside ``which`` measured by neither machine."""
    keep = np.zeros(reach.can.shape[1], dtype=bool)
    keep[which] = True
    return Reach(reach.can & keep[None, :], reach.low, reach.high, reach.out_low,
                 reach.out_high)

