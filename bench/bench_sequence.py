"""Benchmark of sequencing and planning on the 543-MP example and on TSPLIB.

Prints the paper's Table 3 (SA, ACO, GA and the default solver at equal budgets on one
matrix, with the lower bound and each gap), the optimised plan against the
hand-programming baseline (Table 4), and the default solver's gap to the proven optimum
on every TSPLIB instance in ../shared/data/tsplib. Run:
``.venv/bin/python bench/bench_sequence.py [--budget 10] [--skip-tsplib] [--home X,Y,Z]``
(home defaults to ``HOME`` below, a corner beside the body; ``probepath plan``'s is
PlanConfig's).
"""

from __future__ import annotations

import argparse
import csv
import time
from pathlib import Path

from planner.config import PlanConfig
from planner.example import example
from planner.io.tsplib import read_tsplib
from planner.planning import plan, sequence
from planner.sequencing import FirstOf, MaxRuntime, NoImprovement, TourProblem, solve

HOME = (2300.0, -2500.0, 1900.0)
TSPLIB = Path(__file__).resolve().parents[2] / "shared/data/tsplib"


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--budget", type=float, default=10.0, help="seconds per solver")
    ap.add_argument("--skip-tsplib", action="store_true")
    ap.add_argument("--home", default=",".join(f"{c:g}" for c in HOME),
                    help="home position X,Y,Z in mm (probepath plan's default is "
                    f"{','.join(f'{c:g}' for c in PlanConfig().home)})")
    args = ap.parse_args()
    home = tuple(float(c) for c in args.home.split(","))

    body, mps = example()
    cfg = PlanConfig(home=home)
    print(f"example: {len(mps)} MPs, home ({args.home}), other settings PlanConfig's defaults")
    result = plan(body, mps, cfg, stop=MaxRuntime(args.budget))
    print(f"plan: {result.plan.summary.measured} MPs measured, "
          f"{len(result.plan.summary.inaccessible)} left out; stages "
          + ", ".join(f"{k} {v:.1f} s" for k, v in result.stage_seconds.items()))
    print()
    print("Table 4: hand-programming baseline against the optimised plan")
    print(result.summary())
    print()

    # Table 3: the same matrix for every solver, equal budgets
    from planner.paths.matrix import build_time_matrix, prepare
    tm = build_time_matrix(prepare(body, cfg), mps, cfg)
    print(f"Table 3: solvers on the example matrix, {args.budget:g} s each, 2 cores available")
    print(f"{'solver':10s}{'cost (s)':>11s}{'runtime (s)':>13s}{'iterations':>12s}"
          f"{'gap to bound':>14s}")
    costs = {}
    for name in ("sa", "aco", "ga", "default"):
        seq = sequence(tm, mps, name, MaxRuntime(args.budget), seed=0)
        r = seq.result
        costs[name] = r.cost
        print(f"{name:10s}{r.cost:11.1f}{r.runtime:13.1f}{r.iterations:12d}"
              f"{100 * (r.cost - seq.bound) / seq.bound:13.2f}%")
    print(f"lower bound (Held-Karp): {seq.bound:.1f} s; default vs SA: "
          f"{100 * (costs['default'] - costs['sa']) / costs['sa']:.1f}%")

    if args.skip_tsplib or not (TSPLIB / "optima.csv").is_file():
        return
    print()
    print(f"TSPLIB: default solver, at most {args.budget:g} s each (stops once converged)")
    gaps = []
    for row in csv.DictReader((TSPLIB / "optima.csv").open()):
        ext = "atsp" if row["type"] == "ATSP" else "tsp"
        _, costs_ij = read_tsplib(TSPLIB / f"{row['name']}.{ext}")
        problem = TourProblem(costs_ij.astype(float))
        t = time.perf_counter()
        r = solve(problem, "default", FirstOf(MaxRuntime(args.budget), NoImprovement(0)))
        opt = int(row["optimum"])
        gap = 100 * (r.cost - opt) / opt
        gaps.append(gap)
        print(f"{row['name']:9s}{row['type']:>5s}{problem.size:6d}  optimum {opt:7d}  "
              f"found {r.cost:9.0f}  gap {gap:6.3f}%  {time.perf_counter() - t:5.1f} s")
    print(f"mean gap {sum(gaps) / len(gaps):.3f}% over {len(gaps)} instances")


if __name__ == "__main__":
    main()
