"""Planning a cell: the MPs split between its two machines by the separating plane, each
machine planned on its own, and the plane moved to balance the two programs.

The programs run at the same time, so the cell's cycle time is the longer of the two (the
makespan). Balancing moves the plane, and with it the MPs near it, from the longer
program's side to the shorter's: the first move by the programs' mean time per MP, later
ones by interpolating the time difference over the MPs moved (a secant on the MPs'
order along the plane's normal). Every split tried is planned in full, and of those that
measure the most MPs the one with the least makespan is kept (a split that hands an arm
MPs it cannot reach is shorter, not better); the paper's split at ``plane_offset`` is the
first tried, so the kept split never measures fewer MPs than it, and takes no longer unless
it measures more.

Written here, not taken from a library: the search is one-dimensional over this
project's whole planner, which no packaged optimiser calls.
"""

from __future__ import annotations

import time
from collections.abc import Mapping, Sequence
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from planner.arrays import FloatArray
from planner.cell.layout import home_keeps_out, keep_out, machine_config, place_machines, sides
from planner.cell.reach import movable_offsets
from planner.config import CellConfig, PlanConfig
from planner.errors import InputError, PlanningError
from planner.geometry.body import Body
from planner.geometry.collision import CollisionChecker
from planner.geometry.dsv import NodeClearance
from planner.geometry.scene import Scene, as_scene
from planner.paths.assembly import save_json
from planner.paths.matrix import prepare
from planner.planning import PlanResult, Progress, plan
from planner.points import MPSet
from planner.sequencing import MaxRuntime, SolverParams, StoppingCriterion


@dataclass(frozen=True)
class MachinePlan:
    """One machine's share of a cell's split.

    Attributes
    ----------
    name : str
    config : PlanConfig
        What it was planned with (its machine, home and keep-out).
    mp_ids : list of str
        The MPs on its side, in the MP set's order.
    result : PlanResult or None
        None when no MP is on its side (or, read back, for a split not kept).

    total_time : float
        Its program's time, s (0 without MPs).
    measured : int
        MPs its program measures.
    """

    name: str
    config: PlanConfig
    mp_ids: list[str]
    result: PlanResult | None
    total_time: float = 0.0
    measured: int = 0

    @classmethod
    def of(cls, name: str, config: PlanConfig, mp_ids: list[str],
           result: PlanResult | None) -> MachinePlan:
        """With its time and count taken from ``result``."""
        if result is None:
            return cls(name, config, mp_ids, None)
        s = result.plan.summary
        return cls(name, config, mp_ids, result, s.total_time, s.measured)

    @property
    def inaccessible(self) -> dict[str, str]:
        """MPs on its side it leaves out, with the reasons."""
        return dict(self.result.plan.summary.inaccessible) if self.result is not None else {}

    def mps(self, mps: MPSet) -> MPSet | None:
        """Its MPs out of the cell's set (None without any)."""
        keep = set(self.mp_ids)
        return MPSet([m for m in mps if m.id in keep]) if keep else None

    def to_dict(self) -> dict[str, Any]:
        """Plain data for JSON (plan.json's ``machines``)."""
        r = self.result
        verification = r.verification if r is not None else {}
        return {"name": self.name, "total_time": self.total_time, "measured": self.measured,
                "inaccessible": self.inaccessible, "mp_ids": self.mp_ids,
                "summary": asdict(r.plan.summary) if r is not None else None,
                "home": list(self.config.home), "home_angles": list(self.config.home_angles),
                "config": self.config.model_dump(mode="json"),
                "keep_out_distance": verification.get("keep_out_distance", {}),
                "result": r.to_dict() if r is not None else None}

    @classmethod
    def from_dict(cls, data: Mapping[str, Any]) -> MachinePlan:
        """The inverse of :meth:`to_dict`."""
        result = data.get("result")
        return cls.of(data["name"], PlanConfig.from_dict(data["config"]),
                      list(data["mp_ids"]),
                      PlanResult.from_dict(result) if result is not None else None)


@dataclass(frozen=True)
class CellTrial:
    """One split of the MPs: the plane's offset and both machines' plans."""

    offset: float
    machines: tuple[MachinePlan, MachinePlan]

    @property
    def makespan(self) -> float:
        """The longer program's time, s."""
        return max(m.total_time for m in self.machines)

    @property
    def measured(self) -> int:
        """MPs the two programs measure."""
        return sum(m.measured for m in self.machines)

    @property
    def difference(self) -> float:
        """First machine's time minus the second's, s."""
        return self.machines[0].total_time - self.machines[1].total_time

    def to_dict(self) -> dict[str, Any]:
        """The split without the plans: offset, each machine's time and MPs, makespan."""
        return {"offset": self.offset, "makespan": self.makespan,
                "machines": [{"name": m.name, "total_time": m.total_time,
                              "measured": m.measured}
                             for m in self.machines]}


@dataclass(frozen=True)
class CellResult:
    """A cell's plans: every split tried, and the one kept.

    Attributes
    ----------
    cell : CellConfig
        With its machines placed.
    trials : list of CellTrial
        In the order tried; the first is the split at ``cell.plane_offset``.
    kept : int
        Index of the kept trial: the least makespan among those measuring the most MPs.
    stage_seconds : dict
        Wall time of each split planned, of finding the plane's range, and in all.
    movable : list of float or None
        Where the balancing could put the plane without losing an MP
        (:func:`planner.cell.reach.movable_offsets`); None when it did not look.
    notes : list of str
        What stopped the balancing early, if anything did.
    """

    cell: CellConfig
    trials: list[CellTrial]
    kept: int
    stage_seconds: dict[str, float]
    movable: list[float] | None = None
    notes: list[str] = field(default_factory=list)

    @property
    def machines(self) -> tuple[MachinePlan, MachinePlan]:
        """The kept split's machine plans."""
        return self.trials[self.kept].machines

    @property
    def makespan(self) -> float:
        """The kept split's makespan, s."""
        return self.trials[self.kept].makespan

    @property
    def offset(self) -> float:
        """The kept plane's offset, mm."""
        return self.trials[self.kept].offset

    @property
    def plane_split_makespan(self) -> float:
        """The makespan of the split at ``cell.plane_offset`` (the paper's rule), s."""
        return self.trials[0].makespan

    def machine(self, name: str) -> MachinePlan:
        """The kept plan of the machine called ``name``.

        Raises
        ------
        KeyError
            Naming the machines there are.
        """
        for m in self.machines:
            if m.name == name:
                return m
        raise KeyError(f"no machine {name!r} in this cell (it has "
                       f"{', '.join(m.name for m in self.machines)})")

    def to_dict(self) -> dict[str, Any]:
        """Plain data for JSON (the cell's plan.json)."""
        return {"kind": "cell", "makespan": self.makespan,
                "sum_of_times": sum(m.total_time for m in self.machines),
                "plane": {"normal": list(self.cell.unit_normal), "offset": self.offset,
                          "gap": self.cell.plane_gap},
                "split": self.cell.split, "plane_split_makespan": self.plane_split_makespan,
                "trials": [t.to_dict() for t in self.trials], "kept": self.kept,
                "machines": [m.to_dict() for m in self.machines],
                "cell": self.cell.model_dump(mode="json"),
                "movable": list(self.movable) if self.movable is not None else None,
                "notes": self.notes,
                "stage_seconds": self.stage_seconds}

    @classmethod
    def from_dict(cls, data: Mapping[str, Any]) -> CellResult:
        """The kept split of :meth:`to_dict` (the other trials keep only their figures)."""
        cell = CellConfig.model_validate(data["cell"])
        kept = MachinePlan.from_dict(data["machines"][0]), MachinePlan.from_dict(
            data["machines"][1])
        trials = [CellTrial(float(t["offset"]), kept) if k == data["kept"] else
                  _figures_only(t, kept) for k, t in enumerate(data["trials"])]
        movable = data.get("movable")
        return cls(cell, trials, int(data["kept"]), dict(data["stage_seconds"]),
                   [float(x) for x in movable] if movable is not None else None,
                   list(data.get("notes", [])))

    def save(self, path: str | Path) -> None:
        """Write the result as JSON."""
        save_json(self.to_dict(), path)

    def summary(self) -> str:
        """The makespan, the split, how the machines keep apart, and each machine's
        Table 4."""
        n = self.cell.unit_normal
        lines = [f"cell of {len(self.machines)} machines: makespan {self.makespan:.1f} s "
                 f"(sum of the programs {sum(m.total_time for m in self.machines):.1f} s)",
                 f"separating plane: normal ({n[0]:.3f}, {n[1]:.3f}, {n[2]:.3f}), offset "
                 f"{self.offset:.1f} mm, gap {self.cell.plane_gap:.1f} mm; split "
                 f"{self.cell.split}: the paper's split at {self.trials[0].offset:.1f} mm "
                 f"gives {self.plane_split_makespan:.1f} s"]
        if self.movable is not None:
            lines.append(f"  {len(self.movable)} places for the plane leave no MP out, from "
                         f"{min(self.movable):.1f} to {max(self.movable):.1f} mm")
        for t in self.trials:
            times = ", ".join(f"{m.name} {m.total_time:.1f} s ({m.measured} MPs)"
                              for m in t.machines)
            lines.append(f"  plane at {t.offset:8.1f} mm: {times}; makespan "
                         f"{t.makespan:.1f} s")
        lines.extend(f"  {note}" for note in self.notes)
        lines.append(self.separation())
        for m in self.machines:
            lines.append("")
            lines.append(f"== {m.name}: {m.total_time:.1f} s, {m.measured} MPs measured, "
                         f"{len(m.inaccessible)} left out")
            if m.result is not None:
                lines.append(m.result.summary())
        return "\n".join(lines)

    def separation(self) -> str:
        """How far each machine's parts stayed from the plane, as the verifier measured
        (the two swept volumes are at least the sum plus the gap apart)."""
        least = []
        for m in self.machines:
            d = (m.result.verification.get("keep_out_distance", {})
                 if m.result is not None else {})
            least.append(min(d.values()) if d else None)
        if any(d is None for d in least):
            return "separation: not verified for every machine"
        apart = sum(d for d in least if d is not None) + self.cell.plane_gap
        return ("separation (verifier): " + ", ".join(
            f"{m.name} keeps {d:.1f} mm" for m, d in zip(self.machines, least, strict=True))
            + f" from its side of the gap: the swept volumes stay {apart:.1f} mm apart")


def _figures_only(t: Mapping[str, Any], like: tuple[MachinePlan, MachinePlan]) -> CellTrial:
    """A trial rebuilt from its figures (no plans: only the kept split keeps them)."""
    machines = [MachinePlan(m["name"], like[k].config, [], None, float(m["total_time"]),
                            int(m["measured"])) for k, m in enumerate(t["machines"])]
    return CellTrial(float(t["offset"]), (machines[0], machines[1]))


def plan_cell(body: Body | Scene, mps: MPSet, config: PlanConfig, solver: str = "default",
              stop: StoppingCriterion | None = None, seed: int = 0,
              workers: int | None = None, progress: Progress | None = None,
              checker: CollisionChecker | None = None,
              params: SolverParams | Mapping[str, object] | None = None,
              verify: bool = True, bound_seconds: float | None = 30.0) -> CellResult:
    """Plan ``mps`` on ``body`` with the two machines of ``config.cell``.

    Each MP goes to the machine on whose side of the plane it lies; each machine is
    planned by :func:`planner.planning.plan` with its own machine model, home and keep-out
    (:mod:`planner.cell.layout`), so the verifier proves of each program that no part
    reaches into the gap about the plane. With ``split = "balanced"`` the plane then moves
    (:func:`next_offset`) while the programs differ by more than ``balance_tolerance`` of
    the makespan, for at most ``balance_rounds`` more splits.

    Parameters
    ----------
    body : Body or Scene
        A scene's fixture and table are obstacles of both machines.
    mps : MPSet
    config : PlanConfig
        With ``cell`` set; its other settings apply to both machines.
    solver, stop, seed, workers, params, verify, bound_seconds
        As :func:`planner.planning.plan`, for each machine.
    progress : callable, optional
        Called with (stage, fraction), the stage named ``"<machine> <stage>"``.
    checker : CollisionChecker, optional
        The body prepared for ``config``: its nodes are shared by the machines.

    Returns
    -------
    CellResult
    """
    if config.cell is None:
        raise ValueError("config.cell is not set")
    started = time.perf_counter()
    report = progress or (lambda stage, f: None)
    scene = as_scene(body)
    machines = place_machines(config.cell, scene.body.bounds)
    cell = config.cell.model_copy(update={"machines": machines, "preset": None})
    for side, machine in enumerate(machines):
        if not home_keeps_out(config, machine, keep_out(cell, side, cell.plane_offset)):
            where = (f"config.cell.machines.{side}.home" if config.cell.machines is not None
                     else "config.cell")
            raise InputError(where, f"machine {machine.name!r} rests at its home "
                             f"{machine.home} across the separating plane or within its gap "
                             f"(its side is the one the plane's normal points "
                             f"{'away from' if side == 0 else 'to'})")
    report("prepare", 0.0)
    checker = checker or prepare(scene, config)
    nodes = checker.dsv.nodes if isinstance(checker.dsv, NodeClearance) else None
    stop = stop or MaxRuntime(10.0)
    coordinate = sides(mps.positions, cell, 0.0)

    def split_at(offset: float) -> CellTrial:
        first = coordinate < offset
        shares = []
        for side, machine in enumerate(machines):
            mine = [m for m, here in zip(mps, first if side == 0 else ~first, strict=True)
                    if here]
            ids = [m.id for m in mine]
            cfg = machine_config(config, machine, keep_out(cell, side, offset))
            if not mine:
                shares.append(MachinePlan.of(machine.name, cfg, ids, None))
                continue
            result = plan(scene, MPSet(mine), cfg, solver=solver, stop=stop, seed=seed,
                          workers=workers, checker=CollisionChecker(scene, cfg, nodes=nodes),
                          params=params, verify=verify, bound_seconds=bound_seconds,
                          progress=_named(report, machine.name))
            shares.append(MachinePlan.of(machine.name, cfg, ids, result))
        return CellTrial(offset, (shares[0], shares[1]))

    seconds: dict[str, float] = {}
    notes: list[str] = []
    t = time.perf_counter()
    trials = [split_at(cell.plane_offset)]
    seconds["split 0"] = time.perf_counter() - t
    movable = None
    if cell.split == "balanced" and cell.balance_rounds:
        t = time.perf_counter()
        report("reach", 0.0)
        movable = movable_offsets(checker.bvh, mps, config, cell, machines)
        seconds["reach"] = time.perf_counter() - t
        for k in range(1, cell.balance_rounds + 1):
            last = trials[-1]
            if abs(last.difference) <= cell.balance_tolerance * last.makespan:
                break
            offset = next_offset(trials, coordinate, cell.plane_gap, movable)
            if offset is None:
                break
            t = time.perf_counter()
            try:
                trials.append(split_at(offset))
            except PlanningError as exc:  # the splits planned stand; balancing stops here
                notes.append(f"the split at {offset:.1f} mm could not be planned ({exc}); "
                             f"balancing stopped there")
                break
            finally:
                seconds[f"split {k}"] = time.perf_counter() - t
    # MPs measured first: a split that loses MPs is shorter, not better
    kept = min(range(len(trials)), key=lambda k: (-trials[k].measured, trials[k].makespan))
    report("done", 1.0)
    seconds["total"] = time.perf_counter() - started
    return CellResult(cell, trials, kept, seconds, movable, notes)


def _named(report: Progress, name: str) -> Progress:
    """``report`` with each stage named after the machine."""
    return lambda stage, f: report(f"{name} {stage}", f)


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
    last = trials[-1]
    if len(points) == 1:
        r0, d0 = points[0]
        a = [m.total_time / m.measured for m in last.machines if m.measured]
        mean = sum(a) / len(a) if a else 1.0  # an idle machine: the other's mean
        step = abs(d0) / (2 * mean)
        target = r0 - step if d0 > 0 else r0 + step
    else:
        below = [p for p in points if p[1] < 0]
        above = [p for p in points if p[1] > 0]
        if below and above:
            (r0, d0), (r1, d1) = max(below), min(above)
        else:
            # all on one side: extrapolate from the two trials nearest the crossing
            (r0, d0), (r1, d1) = points[:2] if not below else points[-2:]
        target = r0 - d0 * (r1 - r0) / (d1 - d0) if d1 != d0 else r0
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
