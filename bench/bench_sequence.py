"""Benchmark of sequencing and planning on the 543-MP example and on TSPLIB.

Prints the optimised plan against a competent hand program of the same MPs (Table 4), the
paper's Table 3 (SA, ACO, GA and the default solver at equal budgets on the plan's own
matrix, with its chosen orientations, against one lower bound), and the default solver's
gap to the proven optimum on every TSPLIB instance in ../shared/data/tsplib. Run:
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
from planner.pipeline import Problem, plan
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
    cfg = PlanConfig(home=home, machine={"kind": "bridge"})
    print(f"example: {len(mps)} MPs, home ({args.home}), other settings PlanConfig's defaults")
    result = plan(Problem(body, mps), cfg, stop=MaxRuntime(args.budget),
                  compare_seconds=args.budget)
    print(f"plan: {result.plan.summary.measured} MPs measured, "
          f"{len(result.plan.summary.inaccessible)} left out; stages "
          + ", ".join(f"{k} {v:.1f} s" for k, v in result.stage_seconds.items()))
    print()
    print("Table 4: a competent hand program of the same MPs against the optimised plan")
    print(result.summary())
    print()

    # Table 3: every solver on the plan's own matrix (its chosen orientations), equal
    # budgets, one lower bound for all
    rows = result.solver_comparison
    print(f"Table 3: solvers on the plan's matrix, {args.budget:g} s each, 2 cores available")
    print(f"{'solver':10s}{'cost (s)':>11s}{'runtime (s)':>13s}{'iterations':>12s}"
          f"{'gap to bound':>14s}")
    costs = {}
    for row in rows:
        costs[row["solver"]] = row["cost"]
        print(f"{row['solver']:10s}{row['cost']:11.1f}{row['runtime']:13.1f}"
              f"{row['iterations']:12d}{100 * row['gap']:13.2f}%")
    print(f"lower bound (Held-Karp, one for all): {rows[0]['bound']:.1f} s "
          f"(converged: {result.matrix_stats.get('lower_bound_complete')}); default vs SA: "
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
