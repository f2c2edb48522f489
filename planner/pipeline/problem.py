"""What a plan is asked for (:class:`Problem`), how it is run (:class:`PlanOptions`), and
both as every stage reads them (:class:`Run`)."""

from __future__ import annotations

import copy
from collections.abc import Mapping
from dataclasses import dataclass
from typing import TYPE_CHECKING

from planner.config import PlanConfig
from planner.geometry.body import Body
from planner.geometry.collision import CollisionChecker
from planner.geometry.scene import Scene, as_scene
from planner.paths.chunks import ChunkRunner
from planner.paths.memo import MatrixMemo
from planner.pipeline.budget import DEFAULT_BUDGET, SearchBudget
from planner.pipeline.clock import Progress
from planner.points import MPSet
from planner.sequencing import MaxRuntime, SolverParams, StoppingCriterion

if TYPE_CHECKING:
    from planner.pipeline.arm import ArmRunner


class Problem:
    """The body among its fixture and table, and the MPs to measure on it.

    Parameters
    ----------
    body : Body or Scene
        A bare body is a scene without fixture or table.
    mps : MPSet
    """

    __slots__ = ("mps", "scene")

    def __init__(self, body: Body | Scene, mps: MPSet) -> None:
        self.scene: Scene = as_scene(body)
        self.mps = mps

    @property
    def body(self) -> Body:
        """The body alone."""
        return self.scene.body

    def __repr__(self) -> str:
        return (f"Problem({len(self.scene.body.faces)} triangles, {len(self.mps)} MPs, "
                f"{len(self.scene.fixture)} fixture parts)")


@dataclass(frozen=True)
class PlanOptions:
    """How a plan runs, beside its configuration (which says what the plan is).

    Attributes
    ----------
    solver : str
        See :func:`planner.sequencing.solve`.
    params : SolverParams or mapping, optional
        The solver's parameters (the comparison's runs keep their defaults).
    workers : int, optional
        Processes for the matrix, the poses, the legs and the verifier (default: all cores).
    progress : callable, optional
        Called with (stage name, fraction of that stage done); a cell names each stage
        ``"<machine> <stage>"``.
    checker : CollisionChecker, optional
        The body already prepared with this configuration's node spacing, clearance and
        collision mode (skips the preparation stage; a cell's machines share its nodes).
    chunk_runner : callable, optional
        Computes the matrix's chunks elsewhere (one machine only; see
        :func:`planner.paths.matrix.build_time_matrix`).
    compare_seconds : float, optional
        Also run every solver for this long on the same matrix (the paper's Table 3; one
        machine only).
    verify : bool
        Replay the optimised plan with the whole probe assembly
        (:func:`planner.verify.verify_plan`) and keep its report in the result.
    bound_seconds : float, optional
        Time budget of the lower bounds (None: until they converge); with orientations
        chosen with the sequence the tour's bound and the bound over every candidate
        orientation get half each.
    budget : SearchBudget
        The search's tuning constants.
    side_by_side : bool
        Plan a cell's two machines at the same time, each in a process of its own with
        half the workers (when there are at least two); False plans them one after the
        other with all the workers each (as before 0ba740f; kept to measure the
        difference).
    arm_runner : callable, optional
        Plans a cell's two machines elsewhere (:data:`planner.pipeline.arm.ArmRunner`: the
        service's Celery workers); overrides ``side_by_side``.
    reuse_splits : bool
        A cell's later splits take from each machine's earlier ones the poses and local
        paths the plane's move cannot have changed (:mod:`planner.paths.memo`); False
        computes every split's anew (kept to measure the difference).
    memo : MatrixMemo, optional
        What this machine's earlier plans in the same scene found (a cell's earlier
        splits): the matrix takes the poses and local paths it can from it, and the plan
        records its own in it (:mod:`planner.paths.memo`).
    """

    solver: str = "default"
    params: SolverParams | Mapping[str, object] | None = None
    workers: int | None = None
    progress: Progress | None = None
    checker: CollisionChecker | None = None
    chunk_runner: ChunkRunner | None = None
    compare_seconds: float | None = None
    verify: bool = True
    bound_seconds: float | None = 30.0
    budget: SearchBudget = DEFAULT_BUDGET
    side_by_side: bool = True
    arm_runner: ArmRunner | None = None
    reuse_splits: bool = True
    memo: MatrixMemo | None = None


@dataclass(frozen=True)
class Run:
    """One plan's fixed inputs as its stages read them.

    Attributes
    ----------
    problem : Problem
    config : PlanConfig
    stop : StoppingCriterion
        The sequencing stage's.
    seed : int
    options : PlanOptions
    workers : int
        Resolved from ``options.workers``.
    pristine : StoppingCriterion, optional
        A copy of ``stop`` taken before its first use (made when not given, and kept by
        :func:`dataclasses.replace`): what each of the joint search's solves gets a fresh
        copy of when the plan is not stopped by time.
    """

    problem: Problem
    config: PlanConfig
    stop: StoppingCriterion
    seed: int
    options: PlanOptions
    workers: int
    pristine: StoppingCriterion | None = None

    def __post_init__(self) -> None:
        if self.pristine is None:
            object.__setattr__(self, "pristine", copy.deepcopy(self.stop))

    @property
    def mps(self) -> MPSet:
        """The MPs."""
        return self.problem.mps

    @property
    def scene(self) -> Scene:
        """The body among its fixture and table."""
        return self.problem.scene

    @property
    def budget(self) -> SearchBudget:
        """The search's tuning constants."""
        return self.options.budget

    @property
    def seconds(self) -> float | None:
        """The sequencing budget in seconds, None when the plan is stopped otherwise."""
        return self.stop.seconds if isinstance(self.stop, MaxRuntime) else None

    def pristine_stop(self) -> StoppingCriterion:
        """A fresh copy of the criterion as it was before its first use."""
        fresh: StoppingCriterion = copy.deepcopy(self.pristine or self.stop)
        return fresh

    def share(self, fraction: float) -> float | None:
        """``fraction`` of the sequencing budget, s (None when not stopped by time)."""
        return None if self.seconds is None else self.seconds * fraction
