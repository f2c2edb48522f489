"""The example planned for each machine kind with whole-assembly checks, and verified,
against the tip-only build in the same run.

The tip-only build is the planner as it was before the machine model, but for its poses
(still checked with the whole assembly): prepare, matrix, sequence, and the path assembled
from the matrix's tip paths, turning at the approach points (no legs realised, no
verifier). The safe build is ``plan``. Both get the same sequencing budget. Prints per
machine kind: both builds' wall times and their ratio, MPs measured and left out (by
reason), the verifier's contacts and least distance per part, the plan's time, and the
stage times (prepare, matrix, sequence, legs: realising the tour's legs with the whole
assembly, verify). Run:
``.venv/bin/python bench/bench_safety.py [--kinds bridge,horizontal_arm] [--time-limit 10]``.
The example is built in memory; everything else is ``PlanConfig``'s defaults.
"""

from __future__ import annotations

import argparse
import time

from plan_report import print_result

from planner.config import PlanConfig
from planner.example import example
from planner.geometry.body import Body
from planner.paths.assembly import assemble
from planner.paths.matrix import build_time_matrix, prepare
from planner.pipeline import Problem, plan, sequence
from planner.points import MPSet
from planner.sequencing import MaxRuntime


def tip_only_build(body: Body, mps: MPSet, config: PlanConfig, seconds: float) -> float:
    """Wall seconds of the tip-only build (see the module)."""
    t = time.perf_counter()
    tm = build_time_matrix(prepare(body, config), mps, config)
    seq = sequence(tm, mps, "default", MaxRuntime(seconds))
    assemble(tm, mps, seq.tour, config, seq.inaccessible)
    return time.perf_counter() - t


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--kinds", default="bridge,horizontal_arm")
    ap.add_argument("--time-limit", type=float, default=10.0)
    args = ap.parse_args()
    body, mps = example()
    for kind in args.kinds.split(","):
        config = PlanConfig(machine={"kind": kind})
        tip_only = tip_only_build(body, mps, config, args.time_limit)
        t = time.perf_counter()
        result = plan(Problem(body, mps), config, stop=MaxRuntime(args.time_limit))
        wall = time.perf_counter() - t
        print(f"{kind}: tip-only build {tip_only:.1f} s, safe build {wall:.1f} s "
              f"({wall / tip_only:.2f}x)")
        print_result(kind, result, len(mps), wall)


if __name__ == "__main__":
    main()
