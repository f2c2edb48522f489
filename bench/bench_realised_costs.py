"""How far the tip-only matrix is from what the machine runs, and whether re-solving on
realised legs helps.

On the example (in memory, defaults but the machine kind), the tour is solved on the
tip-only matrix and realised leg by leg with the whole assembly (``safe_sequence``); this
prints the tour's cost on the matrix and realised. Then, for ``--rounds`` rounds, every leg
realised so far replaces its matrix entry (its realised time, or A_inf when unsafe), the
tour is solved again (``--resolve-limit`` s) and realised; each round prints the new tour's
cost on that updated matrix, realised, the MPs measured and the legs it had to realise.
Run: ``.venv/bin/python bench/bench_realised_costs.py [--kind bridge] [--rounds 3]``.
"""

from __future__ import annotations

import argparse
import itertools
import time

import numpy as np

from planner.arrays import FloatArray
from planner.config import PlanConfig
from planner.example import example
from planner.machine import head_frame
from planner.parallel import worker_count
from planner.paths.legs import LegPlanner
from planner.paths.matrix import build_time_matrix, prepare
from planner.pipeline import sequence
from planner.pipeline.repair import safe_sequence
from planner.sequencing import MaxRuntime


def _cost(tour: list[int], times: FloatArray) -> float:
    return float(sum(times[i, j] for i, j in itertools.pairwise([*tour, 0])))


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--kind", default="bridge")
    ap.add_argument("--time-limit", type=float, default=10.0)
    ap.add_argument("--resolve-limit", type=float, default=3.0)
    ap.add_argument("--rounds", type=int, default=3)
    args = ap.parse_args()
    body, mps = example()
    config = PlanConfig(machine={"kind": args.kind})
    workers = worker_count(None)
    checker = prepare(body, config)
    tm = build_time_matrix(checker, mps, config, workers=workers)
    legs = LegPlanner(tm, checker, config, head_frame(config.machine, mps.normals))
    seq = sequence(tm, mps, "default", MaxRuntime(args.time_limit), bound=False)
    t = time.perf_counter()
    safe, _ = safe_sequence(tm, mps, legs, seq, workers)
    print(f"{args.kind}: tour on the tip-only matrix {_cost(safe.tour, tm.times):.1f} s, "
          f"realised {safe.result.cost:.1f} s, {len(safe.tour) - 1} MPs "
          f"({time.perf_counter() - t:.1f} s to realise)")
    for r in range(args.rounds):
        times = tm.times.copy()
        for (i, j), leg in legs._cache.items():
            times[i, j] = np.inf if leg is None else leg.time
        again = sequence(tm, mps, "default", MaxRuntime(args.resolve_limit), times=times,
                         bound=False)
        known = len(legs._cache)
        t = time.perf_counter()
        real, _ = safe_sequence(tm, mps, legs, again, workers)
        print(f"  round {r + 1}: tour on the updated matrix {_cost(again.tour, times):.1f} s, "
              f"realised {real.result.cost:.1f} s, {len(real.tour) - 1} MPs, "
              f"{len(legs._cache) - known} legs realised ({time.perf_counter() - t:.1f} s)")


if __name__ == "__main__":
    main()
