"""The paper's cell: two horizontal arms measuring the whole DrivAer body (../shared/data)
at the same time, one each side of the XOZ plane.

Draws ``--mps`` MPs over the whole body in the paper's mix (:func:`planner.example.
whole_body_mps`: a fifth from above, the rest half on each side), places two arms with the
``two-arms`` preset (homes 800 mm out from the body's sides, 300 mm above its top), and
plans the cell with the balanced split. Its first split is the paper's (the XOZ plane),
planned in full with the same code, so one run gives both. Prints, per split tried and for
the kept one per machine: MPs, measured, program time, the verifier's contacts and how far
the arm kept from the plane; then the makespan against the sum of the two programs, the
share of MPs measured, and the balanced makespan against the plane split's. Run:
``.venv/bin/python bench/bench_cell.py [--mps 300] [--time-limit 10]``.
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path

from planner.body_mps import whole_body_mps
from planner.config import PlanConfig
from planner.geometry.body import load_body
from planner.pipeline import Problem, plan
from planner.sequencing import MaxRuntime

DRIVAER = Path(__file__).resolve().parents[2] / "shared/data/drivaer_fastback_openfoam9/body.obj.gz"


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--mps", type=int, default=300)
    ap.add_argument("--time-limit", type=float, default=10.0)
    ap.add_argument("--orientations", choices=["joint", "fixed"], default="joint")
    ap.add_argument("--split", choices=["balanced", "plane"], default="balanced")
    ap.add_argument("--out", type=Path, help="also write plan.json and summary.txt here")
    args = ap.parse_args()
    if not DRIVAER.exists():
        raise SystemExit(f"{DRIVAER} is not here: the bench needs the shared data")
    car = load_body(DRIVAER, units="m")
    mps = whole_body_mps(car, args.mps)
    config = PlanConfig.from_dict({"orientations": args.orientations,
                                   "cell": {"preset": "two-arms", "split": args.split}})
    print(f"DrivAer whole body: {len(car.faces)} triangles, {len(mps)} MPs "
          f"({sum(m.id.startswith('L') for m in mps)} -Y side, "
          f"{sum(m.id.startswith('R') for m in mps)} +Y side, "
          f"{sum(m.id.startswith('T') for m in mps)} from above); orientations "
          f"{args.orientations}, {args.time_limit:g} s solver budget per machine", flush=True)
    t = time.perf_counter()
    result = plan(Problem(car, mps), config, stop=MaxRuntime(args.time_limit))
    wall = time.perf_counter() - t
    for k, trial in enumerate(result.trials):
        times = ", ".join(f"{m.name} {m.total_time:.1f} s ({m.measured} measured)"
                          for m in trial.machines)
        print(f"split {k} (plane at {trial.offset:+.1f} mm): {times}; makespan "
              f"{trial.makespan:.1f} s{' (kept)' if k == result.kept else ''}")
    for m in result.machines:
        v = m.result.verification if m.result is not None else {}
        least = min(v.get("keep_out_distance", {"-": float("nan")}).values())
        print(f"  {m.name:5s}: {len(m.mp_ids)} MPs on its side, {m.measured} measured, "
              f"{len(m.inaccessible)} left out; program {m.total_time:.1f} s; verifier "
              f"{len(v.get('contacts', []))} contacts, parts kept >= {least:.1f} mm from "
              f"its side of the gap")
    total = sum(m.total_time for m in result.machines)
    measured = sum(m.measured for m in result.machines)
    print(f"makespan {result.makespan:.1f} s against the sum of the programs {total:.1f} s: "
          f"{result.makespan / total:.3f}x; measured {measured} of {len(mps)} MPs "
          f"({100 * measured / len(mps):.1f}%); balanced makespan / plane split "
          f"{result.makespan / result.plane_split_makespan:.3f}x "
          f"({result.plane_split_makespan:.1f} s); {result.separation()}; wall {wall:.1f} s",
          flush=True)
    if args.out:
        args.out.mkdir(parents=True, exist_ok=True)
        result.save(args.out / "plan.json")
        (args.out / "summary.txt").write_text(result.summary() + "\n", encoding="utf-8")


if __name__ == "__main__":
    main()
