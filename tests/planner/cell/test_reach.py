"""Where a cell's plane may move: the thresholds found once per MP judge every candidate
plane as checking each split's MPs again does."""

from __future__ import annotations

import numpy as np
import numpy.typing as npt

from planner.arrays import BoolArray
from planner.cell import place_machines
from planner.cell.layout import home_keeps_out, keep_out, machine_config, sides
from planner.cell.reach import REACH, movable_offsets, part_reach
from planner.config import CellConfig, CellMachine, PlanConfig
from planner.geometry.bvh import BodyBVH
from planner.geometry.collision import CollisionChecker
from planner.machine import head_frame
from planner.paths.matrix import approach_points
from planner.points import MPSet
from planner.probe.pose import choose_poses
from tests.planner.cell.test_cell import BOX, _config, _sides
from tests.scenes import mp


def _movable_by_checking_every_split(bvh: BodyBVH, mps: MPSet, config: PlanConfig, cell: CellConfig,
                    machines: tuple[CellMachine, CellMachine],
                    reach: float = REACH) -> list[float]:
    """The allowed offsets as the planner found them before the thresholds: every
    candidate plane's MPs given to choose_poses again (quadratic, but it judges each
    split directly)."""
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


def _scene_mps() -> MPSet:
    """The box's faces, rows of MPs on its top across the plane (each row a little
    ragged), and some on the top's edges, which neither arm can measure."""
    rng = np.random.default_rng(5)
    top = [mp(f"T{k}{j}", (float(x), y + float(dy), 200), (0, 0, 1))
           for k, y in enumerate((-110.0, -70.0, -30.0, 25.0, 65.0, 105.0))
           for j, (x, dy) in enumerate(zip(rng.uniform(-180, 180, 5), rng.uniform(-3, 3, 5),
                                           strict=True))]
    edges = [mp(f"E{k}{s}", (x, s * 148.0, 198.0), (0, s * 0.7071, 0.7071))
             for k, x in enumerate((-150.0, 0.0, 150.0)) for s in (-1, 1)]
    return MPSet(_sides() + top + edges)


def test_thresholds_allow_exactly_the_planes_that_checking_every_split_allows() -> None:
    mps = _scene_mps()
    config = _config()
    assert config.cell is not None
    machines = place_machines(config.cell, BOX.bounds)
    bvh = CollisionChecker(BOX, config).bvh
    expected = _movable_by_checking_every_split(bvh, mps, config, config.cell, machines,
                                                reach=400.0)
    seen: list[float] = []
    got = movable_offsets(bvh, mps, config, config.cell, machines, reach=400.0,
                          progress=seen.append)
    assert got == expected
    assert len(expected) >= 5 and seen[-1] == 1.0
    # within a row the plane would leave an MP no room on either side
    u = sides(mps.positions, config.cell, 0.0)
    values = np.unique(u)
    middles = (values[1:] + values[:-1]) / 2
    assert len(got) < 1 + np.sum(np.abs(middles) <= 400.0)
