"""A cell machine's share of a split as its plan is asked for (:class:`Arm`), what planning
it gave (:class:`ArmPlan`), and the runner that plans a split's arms elsewhere
(:data:`ArmRunner`; :mod:`planner.cell.arms` plans them here)."""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass

from planner.config import PlanConfig
from planner.paths.memo import MatrixMemo
from planner.pipeline.clock import Progress
from planner.pipeline.result import PlanResult
from planner.points import MPSet


@dataclass(frozen=True)
class Arm:
    """One machine's share of a split, as its plan is asked for, with what the machine's
    earlier splits found (:mod:`planner.paths.memo`; None: nothing)."""

    name: str
    config: PlanConfig
    mps: MPSet
    memo: MatrixMemo | None = None


@dataclass(frozen=True)
class ArmPlan:
    """What planning an arm gave: its result, when it ran (Unix time, s), and the arm's memo
    with this plan's poses and local paths recorded (None: planned without one)."""

    result: PlanResult
    started: float
    finished: float
    memo: MatrixMemo | None = None


PlanHere = Callable[[Arm, Progress], ArmPlan]
"""Plans one arm in the calling process, its stages reported to the given callback."""

ArmRunner = Callable[[Sequence[Arm], PlanHere], list[ArmPlan]]
"""Plans a split's arms, some elsewhere: given the arms and how to plan one here, their
plans in the order of the arms."""


