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
from dataclasses import dataclass, field
from typing import Any

from planner.cell.arms import Arm, plan_arms
from planner.cell.assigned import Assignment, assigned_split
from planner.cell.balance import next_offset
from planner.cell.layout import home_keeps_out, keep_out, machine_config, place_machines, sides
from planner.cell.reach import movable_offsets
from planner.cell.result import CellResult, CellTrial, MachinePlan
from planner.config import CellConfig, CellMachine, KeepOut, PlanConfig
from planner.errors import InputError, PlanningError
from planner.geometry.collision import CollisionChecker
from planner.parallel import worker_count
from planner.paths.matrix import prepare
from planner.paths.memo import MatrixMemo
from planner.pipeline.problem import PlanOptions, Problem
from planner.points import MPSet
from planner.region import Region
from planner.sequencing import MaxRuntime, StoppingCriterion
from planner.verify.separation import Program, separation


def plan_cell(problem: Problem, config: PlanConfig, stop: StoppingCriterion | None = None,
              seed: int = 0, options: PlanOptions | None = None) -> CellResult:
    """Plan ``problem`` with the two machines of ``config.cell``.

    Each MP goes to the machine on whose side of the plane it lies; each machine is
    planned by :func:`planner.pipeline.machine.plan_machine` with its own machine model,
    home and keep-out (:mod:`planner.cell.layout`), so the verifier proves of each program
    that no part reaches into the gap about the plane. With ``split = "balanced"`` the
    plane then moves (:func:`planner.cell.balance.next_offset`) while the programs differ
    by more than ``balance_tolerance`` of the makespan, for at most ``balance_rounds`` more
    splits.

    Parameters
    ----------
    problem : Problem
        A scene's fixture and table are obstacles of both machines.
    config : PlanConfig
        With ``cell`` set; its other settings apply to both machines.
    stop, seed : as :func:`planner.pipeline.plan`, for each machine.
    options : PlanOptions, optional
        As for one machine; ``progress`` gets each stage as ``"<machine> <stage>"``, and
        ``checker`` (the body prepared for ``config``) shares its nodes with the machines.

    Returns
    -------
    CellResult
    """
    if config.cell is None:
        raise ValueError("config.cell is not set")
    started = time.perf_counter()
    options = options or PlanOptions()
    report = options.progress or (lambda stage, f: None)
    cell, machines = _placed(config, config.cell, problem)
    if cell.split == "assigned":
        # the far arm reaches into the body: out back along its ram is its way in and out
        config = config.model_copy(update={"exit_routes": True})
    report("prepare", 0.0)
    # the body prepared once, with every core (as one machine's plan prepares it)
    checker = options.checker or prepare(problem.scene, config,
                                         lambda f: report("prepare", f),
                                         worker_count(options.workers))
    splits = _Splits(problem, config, cell, machines, stop or MaxRuntime(10.0), seed,
                     options, checker)
    seconds: dict[str, float] = {}
    notes: list[str] = []
    assignment = None
    if cell.split == "assigned":
        t = time.perf_counter()
        report("assign", 0.0)
        assignment = assigned_split(checker.bvh, problem.mps, config, cell, machines,
                                    cell.plane_offset, cell.zone_margin)
        notes += assignment.notes
        notes.append(f"assigned: {assignment.across} MPs given to the far arm across the "
                     f"body")
        seconds["assign"] = time.perf_counter() - t
    t = time.perf_counter()
    trials = [splits.at(cell.plane_offset, assignment)]
    seconds["split 0"] = time.perf_counter() - t
    if assignment is not None:
        _say_why(trials[0], problem.mps, assignment.why)
    movable = None
    if cell.split == "balanced" and cell.balance_rounds and not _balanced(trials[0], cell):
        t = time.perf_counter()
        report("reach", 0.0)
        movable = movable_offsets(checker.bvh, problem.mps, config, cell, machines,
                                  progress=lambda f: report("reach", f))
        seconds["reach"] = time.perf_counter() - t
        _balance(splits, trials, movable, seconds, notes)
    # MPs measured first: a split that loses MPs is shorter, not better
    kept = min(range(len(trials)), key=lambda k: (-trials[k].measured, trials[k].makespan))
    apart = None
    if options.verify:
        t = time.perf_counter()
        apart = arms_apart(trials[kept], problem.mps, cell)
        seconds["arm gap"] = time.perf_counter() - t
    report("done", 1.0)
    seconds["total"] = time.perf_counter() - started
    return CellResult(cell, trials, kept, seconds, movable, notes, apart)


def _say_why(trial: CellTrial, mps: MPSet, why: dict[int, str]) -> None:
    """Put first in each left-out MP's reason why the far arm was not given it."""
    for m in trial.machines:
        if m.result is None:
            continue
        left_out = m.result.plan.summary.inaccessible
        for i, text in why.items():
            mp_id = mps[i].id
            if mp_id in left_out:
                left_out[mp_id] = f"the far arm: {text}; {left_out[mp_id]}"


def arms_apart(trial: CellTrial, mps: MPSet, cell: CellConfig) -> dict[str, Any] | None:
    """The verifier's least distance between the trial's two programs over every pair of
    their poses (None when a machine has no program).

    Raises
    ------
    PlanningError
        When they come closer than ``cell.arm_gap``.
    """
    programs = []
    for m in trial.machines:
        own = m.mps(mps)
        if m.result is None or own is None:
            return None
        programs.append(Program(m.name, m.result.plan, own, m.config))
    found = separation(programs[0], programs[1])
    if found.distance < cell.arm_gap:
        where = ("" if found.near is None else ": " + " and ".join(
            f"{n.program}'s {n.part} on move {n.move} ({n.kind}"
            + (f" of {n.mp})" if n.mp else ")") for n in found.near))
        raise PlanningError(f"the two programs come within {found.distance:.1f} mm of each "
                            f"other (cell.arm_gap {cell.arm_gap:g} mm): they could meet{where}")
    return {**found.to_dict(), "arm_gap": cell.arm_gap}


def _placed(config: PlanConfig, cell: CellConfig, problem: Problem
            ) -> tuple[CellConfig, tuple[CellMachine, CellMachine]]:
    """The cell with its machines placed about the body; each must rest on its own side.

    Raises
    ------
    InputError
        Naming the machine whose home lies across the plane or within its gap.
    """
    machines = place_machines(cell, problem.scene.body.bounds)
    placed = cell.model_copy(update={"machines": machines, "preset": None})
    for side, machine in enumerate(machines):
        if not home_keeps_out(config, machine, keep_out(placed, side, placed.plane_offset)):
            where = (f"config.cell.machines.{side}.home" if cell.machines is not None
                     else "config.cell")
            raise InputError(where, f"machine {machine.name!r} rests at its home "
                             f"{machine.home} across the separating plane or within its gap "
                             f"(its side is the one the plane's normal points "
                             f"{'away from' if side == 0 else 'to'})")
    return placed, machines


@dataclass(frozen=True)
class _Splits:
    """Plans a split of the MPs at a plane offset: each machine its side's MPs, with what
    its earlier splits found (``memos``, by machine name: :mod:`planner.paths.memo`)."""

    problem: Problem
    config: PlanConfig
    cell: CellConfig
    machines: tuple[CellMachine, CellMachine]
    stop: StoppingCriterion
    seed: int
    options: PlanOptions
    checker: CollisionChecker
    memos: dict[str, MatrixMemo] = field(default_factory=dict)

    def at(self, offset: float, assignment: Assignment | None = None) -> CellTrial:
        """Both machines' plans with the plane at ``offset`` (side by side where the cores
        allow: :func:`planner.cell.arms.plan_arms`), or with an assignment's shares and
        regions."""
        mps = self.problem.mps
        first = (sides(mps.positions, self.cell, 0.0) < offset if assignment is None
                 else assignment.owner == 0)
        limits: tuple[KeepOut | Region, KeepOut | Region] = (
            (keep_out(self.cell, 0, offset), keep_out(self.cell, 1, offset))
            if assignment is None else assignment.regions)
        arms: list[Arm | None] = []
        for side, machine in enumerate(self.machines):
            mine = [m for m, here in zip(mps, first if side == 0 else ~first, strict=True)
                    if here]
            cfg = machine_config(self.config, machine, limits[side])
            memo = (self.memos.setdefault(machine.name, MatrixMemo())
                    if self.options.reuse_splits else None)
            arms.append(Arm(machine.name, cfg, MPSet(mine), memo) if mine else None)
        planned = iter(plan_arms([a for a in arms if a is not None], self.problem.scene,
                                 self.checker, self.stop, self.seed, self.options))
        shares = []
        for side, (machine, arm) in enumerate(zip(self.machines, arms, strict=True)):
            if arm is None:
                cfg = machine_config(self.config, machine, limits[side])
                shares.append(MachinePlan.of(machine.name, cfg, [], None))
                continue
            done = next(planned)
            if done.memo is not None:  # planned elsewhere without it: the old one stands
                self.memos[machine.name] = done.memo
            shares.append(MachinePlan.of(machine.name, arm.config, [m.id for m in arm.mps],
                                         done.result, (done.started, done.finished)))
        return CellTrial(offset, (shares[0], shares[1]))


def _balanced(trial: CellTrial, cell: CellConfig) -> bool:
    """True when the split's programs differ by at most ``balance_tolerance`` of its
    makespan (the balancing has nothing to do, nor the plane's reach to be found)."""
    return abs(trial.difference) <= cell.balance_tolerance * trial.makespan


def _balance(splits: _Splits, trials: list[CellTrial], movable: list[float] | None,
             seconds: dict[str, float], notes: list[str]) -> None:
    """Move the plane towards equal programs, appending each split planned to ``trials``,
    its time to ``seconds`` and what stopped the balancing early to ``notes``."""
    cell = splits.cell
    coordinate = sides(splits.problem.mps.positions, cell, 0.0)
    for k in range(1, cell.balance_rounds + 1):
        if _balanced(trials[-1], cell):
            return
        offset = next_offset(trials, coordinate, cell.plane_gap, movable)
        if offset is None:
            return
        t = time.perf_counter()
        try:
            trials.append(splits.at(offset))
        except PlanningError as exc:  # the splits planned stand; balancing stops here
            notes.append(f"the split at {offset:.1f} mm could not be planned ({exc}); "
                         f"balancing stopped there")
            return
        finally:
            seconds[f"split {k}"] = time.perf_counter() - t
