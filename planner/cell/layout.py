"""Where a cell's machines stand and what each may not enter.

A cell is two machines measuring one body at the same time, one each side of a separating
plane (:class:`planner.config.CellConfig`). Each machine is planned as a machine of its
own whose keep-out (:class:`planner.config.KeepOut`) is the other side of the plane, moved
``plane_gap / 2`` towards it: its parts keep their clearances from that plane as from the
body, so the two machines' swept volumes lie in disjoint half-spaces and cannot meet, in
whatever order or timing the two programs run.
"""

from __future__ import annotations

import numpy as np

from planner.arrays import FloatArray
from planner.config import (
    AxisRange,
    CellConfig,
    CellMachine,
    KeepOut,
    MachineConfig,
    MachineKind,
    PlanConfig,
)
from planner.errors import InputError
from planner.machine.model import Part, farthest_along, head_frame, place_parts
from planner.region import Region

HOME_ABOVE = 300.0
"""mm: how far above the body's top the preset's homes are."""


def place_machines(cell: CellConfig, bounds: FloatArray) -> tuple[CellMachine, CellMachine]:
    """The cell's machines: as given, or placed by its preset from the body's box.

    ``two-arms``: two horizontal arms facing each other along the plane's normal, each
    home ``cell.standoff`` out from the body's box on its own side, at the box's middle
    along the body and :data:`HOME_ABOVE` above its top; the first machine's ram runs back
    along -normal, the second's along +normal. With ``cell.travel_margin`` each pivot's
    travel is the box grown by it.

    Parameters
    ----------
    cell : CellConfig
    bounds : (2, 3) float
        The body's box (lowest and highest corner).

    Returns
    -------
    (CellMachine, CellMachine)

    Raises
    ------
    InputError
        When the preset's plane normal is vertical (two arms face each other
        horizontally).
    """
    if cell.machines is not None:
        return cell.machines
    n = np.asarray(cell.unit_normal, dtype=np.float64)
    flat = np.array([n[0], n[1], 0.0])
    if np.linalg.norm(flat) < 1e-6:
        raise InputError("config.cell.plane_normal",
                         "the two-arms preset needs a plane normal with a horizontal part")
    flat /= np.linalg.norm(flat)
    lo, hi = np.asarray(bounds, dtype=np.float64)
    corners = np.array([[x, y, z] for x in (lo[0], hi[0]) for y in (lo[1], hi[1])
                        for z in (lo[2], hi[2])])
    reach = corners @ flat
    centre = (lo + hi) / 2
    travel = {}
    if cell.travel_margin is not None:
        m = cell.travel_margin
        travel = {f"travel_{axis}": AxisRange(min=float(lo[k] - m), max=float(hi[k] + m))
                  for k, axis in enumerate("xyz")}
    machines = []
    for name, sign, end in (("left", -1.0, reach.min()), ("right", 1.0, reach.max())):
        home = centre + (end - centre @ flat + sign * cell.standoff) * flat
        home[2] = hi[2] + HOME_ABOVE
        machine = MachineConfig(kind=MachineKind.HORIZONTAL_ARM,
                                ram_direction=tuple(float(c) for c in sign * flat), **travel)
        machines.append(CellMachine(name=name, machine=machine,
                                    home=tuple(float(c) for c in home)))
    return machines[0], machines[1]


def keep_out(cell: CellConfig, side: int, offset: float) -> KeepOut:
    """What machine ``side`` (0: first, 1: second) of the cell may not enter with the plane
    at ``offset``: the other side, from ``plane_gap / 2`` short of the plane."""
    n = cell.unit_normal
    half = cell.plane_gap / 2
    if side == 0:
        return KeepOut(normal=n, offset=offset - half)
    return KeepOut(normal=(-n[0], -n[1], -n[2]), offset=-(offset + half))


def machine_config(config: PlanConfig, machine: CellMachine, limit: KeepOut | Region | None
                   ) -> PlanConfig:
    """The configuration one machine of a cell is planned with: ``config`` with the
    machine's own machine model, home and head angles, and its keep-out (None: none)."""
    return config.model_copy(update={
        "machine": machine.machine.model_copy(update={"keep_out": limit}),
        "home": machine.home, "home_angles": machine.home_angles, "cell": None,
        "rack": config.rack.model_copy(update={"position": machine.rack_position})})


def sides(positions: FloatArray, cell: CellConfig, offset: float) -> FloatArray:
    """(n,) float: each point's signed distance beyond the plane at ``offset`` (negative on
    the first machine's side)."""
    n = np.asarray(cell.unit_normal, dtype=np.float64)
    result: FloatArray = np.asarray(positions, dtype=np.float64) @ n - offset
    return result


def home_keeps_out(config: PlanConfig, machine: CellMachine, limit: KeepOut | Region
                   ) -> bool:
    """True when the machine's whole assembly at its home (tip at ``home``, head at
    ``home_angles``) keeps every part's clearance from the keep-out (a region's:
    :meth:`planner.region.Region.extents_clear`)."""
    cfg = machine_config(config, machine, limit)
    frame = head_frame(cfg.machine)
    tip = np.asarray(machine.home, dtype=np.float64)
    parts = place_parts(tip, frame.stylus(np.asarray(machine.home_angles)), frame, cfg)
    if isinstance(limit, Region):
        return all(bool(limit.extents_clear(*part_extent(p, limit.frame), p.clearance)[0])
                   for p in parts)
    n = np.asarray(limit.unit, dtype=np.float64)
    return all(farthest_along(p, n) + p.clearance <= limit.offset for p in parts)


def part_extent(part: Part, frame: FloatArray) -> tuple[FloatArray, FloatArray]:
    """(3,) float each: the part's lowest and highest coordinates along the frame's columns
    (its clearance not included)."""
    high = np.array([farthest_along(part, frame[:, k]) for k in range(3)])
    low = -np.array([farthest_along(part, -frame[:, k]) for k in range(3)])
    return low, high
