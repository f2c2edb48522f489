"""The compare stage: every solver on the plan's own matrix (the paper's Table 3)."""

from __future__ import annotations

import functools
from collections.abc import Callable
from typing import Any

from planner.paths.matrix import TimeMatrix
from planner.pipeline.bounds import Bounds
from planner.pipeline.clock import StageClock, time_progress
from planner.pipeline.problem import Run
from planner.pipeline.tours import sequence
from planner.sequencing import MaxRuntime

SOLVERS = ("sa", "aco", "ga", "default")
"""The solvers compared, in the paper's order and then ours."""


def compare_solvers(run: Run, tm: TimeMatrix, bounds: Bounds,
                    clock: StageClock) -> list[dict[str, Any]]:
    """Each of :data:`SOLVERS` for ``run.options.compare_seconds`` on ``tm``, with its
    defaults, and its gap to one bound shared by all (the bound's step size depends on the
    upper cost it is given, so a bound per run moved every gap against its own yardstick).

    Returns
    -------
    list of dict
        Per solver: ``solver``, ``cost``, ``runtime``, ``iterations``, ``bound``, ``gap``.
    """
    seconds = run.options.compare_seconds
    assert seconds is not None
    with clock.stage("compare") as report:
        runs = []
        for k, name in enumerate(SOLVERS):
            # within a solve, the share of its time spent (a solve may take minutes)
            with time_progress(functools.partial(_within, report, k), MaxRuntime(seconds)):
                runs.append((name, sequence(tm, run.mps, name, MaxRuntime(seconds),
                                            run.seed, bound=False, budget=run.budget)))
            report((k + 1) / len(SOLVERS))
        common = bounds.over(runs[0][1].tour, min(r.result.cost for _, r in runs))
    return [{"solver": name, "cost": r.result.cost, "runtime": r.result.runtime,
             "iterations": r.result.iterations, "bound": common,
             "gap": (r.result.cost - common) / common if common else 0.0}
            for name, r in runs]


def _within(report: Callable[[float], None], k: int, fraction: float) -> None:
    """The compare stage's progress ``fraction`` of the way through solver ``k``'s solve."""
    report((k + fraction) / len(SOLVERS))
