"""The ``assigned`` split of a cell: each MP to the machine that can measure it, the far
arm reaching across the body where only it can (:mod:`planner.cell.zones`).

Two screens of poses, each cheap beside planning: both machines with nothing kept out
(who can measure what; the claims are chosen from it), then the MPs near a claim again with
each machine's final region (who still can). Every other MP goes by the plane, as in the
paper's split: the regions are the plane's away from the claims.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from planner.arrays import IntArray
from planner.cell.layout import home_keeps_out, sides
from planner.cell.zones import Claim, Reach, assign, choose_claims, regions, screen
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
    claims : list of Claim
        What the far arms reach across the body with, MP by MP.
    notes : list of str
        What was given up, and why.
    why : dict
        MP index to why the far arm, the only one that measures it, was not given it.
    """

    owner: IntArray
    regions: tuple[Region, Region]
    claims: list[Claim]
    notes: list[str]
    why: dict[int, str]

    @property
    def across(self) -> int:
        """MPs the far arm was given across the plane."""
        return len({c.mp for c in self.claims})


def assigned_split(bvh: BodyBVH, mps: MPSet, config: PlanConfig, cell: CellConfig,
                   machines: tuple[CellMachine, CellMachine], offset: float,
                   margin: float) -> Assignment:
    """The claims, regions and shares, with the plane at ``offset`` elsewhere.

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
    claims, why = choose_claims(free, u, cell, margin)
    notes = []
    limits = regions(claims, cell, offset)
    homeless = [m.name for s, m in enumerate(machines)
                if not home_keeps_out(config, m, limits[s])]
    if homeless:  # a claim reaching a home: the plane alone
        notes.append(f"the reach across the body would come near {' and '.join(homeless)}'s "
                     f"home: the plane split instead")
        claims = []
        limits = regions(claims, cell, offset)
    near = _near_claims(free, claims, cell.plane_gap + margin)
    # only where a machine measured before: a region never frees a pose
    again = screen(bvh, mps, config, cell, machines, limits,
                   (near[free.can[0, near]], near[free.can[1, near]]))
    owner = (u >= offset).astype(np.int64)
    owner[near] = assign(_only(again, near), u, offset)[near]
    if why:
        reasons: dict[str, int] = {}
        for text in why.values():
            reasons[text] = reasons.get(text, 0) + 1
        notes.append("MPs only the far arm reaches, left out: " + "; ".join(
            f"{n} as {text}" for text, n in sorted(reasons.items())))
    return Assignment(owner, limits, claims, notes, why)


def _near_claims(reach: Reach, claims: list[Claim], gap: float) -> IntArray:
    """The MPs either machine's parts come within ``gap`` of a claim with (their own
    included)."""
    if not claims:
        return np.empty(0, dtype=np.int64)
    boxes = np.concatenate([c.boxes for c in claims])
    near = {i for (s, i), parts in reach.parts.items()
            if Claim(s, boxes, -1).near(parts, gap)}
    near |= {c.mp for c in claims}
    return np.array(sorted(near), dtype=np.int64)


def _only(reach: Reach, which: IntArray) -> Reach:
    """``reach`` with every MP outside ``which`` measured by neither machine."""
    keep = np.zeros(reach.can.shape[1], dtype=bool)
    keep[which] = True
    return Reach(reach.can & keep[None, :], reach.parts, reach.out)

