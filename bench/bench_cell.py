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

``--compare-arms`` plans the cell three ways in one run: its arms one after the other
(each with every core, as before the arms ran side by side), its arms side by side (the
default), and its larger arm (more MPs) alone, the body prepared anew each time; it prints
the walls, makespans and MPs measured. ``--memory`` plans in a child process and prints the
peak summed RSS of it and every process below it (sampled every 0.5 s, as
``bench_scale.py`` does). ``--compare-reuse`` plans the balanced cell twice in one run: its
later splits taking each machine's poses and legs from its earlier splits and starting its
joint search from the machine's previous tour (the default), and computing every split anew
from cold starts; it prints the walls, each split's matrix time and pairs computed and
reused, the makespans and MPs measured.
"""

from __future__ import annotations

import argparse
import json
import subprocess
import sys
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

from planner.body_mps import whole_body_mps
from planner.config import PlanConfig
from planner.geometry.body import load_body
from planner.pipeline import PlanOptions, Problem, plan
from planner.sequencing import MaxRuntime

DRIVAER = Path(__file__).resolve().parents[2] / "shared/data/drivaer_fastback_openfoam9/body.obj.gz"


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--mps", type=int, default=300)
    ap.add_argument("--time-limit", type=float, default=10.0)
    ap.add_argument("--orientations", choices=["joint", "fixed"], default="joint")
    ap.add_argument("--split", choices=["balanced", "plane", "assigned"], default="balanced")
    ap.add_argument("--compare-arms", action="store_true",
                    help="the arms in turn, side by side, and the larger arm alone")
    ap.add_argument("--compare-reuse", action="store_true",
                    help="the balanced cell with later splits reusing earlier legs, and anew")
    ap.add_argument("--memory", action="store_true",
                    help="plan in a child process and print the peak summed RSS")
    ap.add_argument("--out", type=Path, help="also write plan.json and summary.txt here")
    args = ap.parse_args()
    if not DRIVAER.exists():
        raise SystemExit(f"{DRIVAER} is not here: the bench needs the shared data")
    if args.memory:
        _in_a_child()
        return
    car = load_body(DRIVAER, units="m")
    mps = whole_body_mps(car, args.mps)
    config = PlanConfig.from_dict({"orientations": args.orientations,
                                   "cell": {"preset": "two-arms", "split": args.split}})
    print(f"DrivAer whole body: {len(car.faces)} triangles, {len(mps)} MPs "
          f"({sum(m.id.startswith('L') for m in mps)} -Y side, "
          f"{sum(m.id.startswith('R') for m in mps)} +Y side, "
          f"{sum(m.id.startswith('T') for m in mps)} from above); orientations "
          f"{args.orientations}, split {args.split}, {args.time_limit:g} s solver budget per "
          f"machine", flush=True)
    if args.compare_arms:
        _compare_arms(car, mps, config, args.time_limit)
        return
    if args.compare_reuse:
        _compare_reuse(car, mps, config, args.time_limit)
        return
    t = time.perf_counter()
    result = plan(Problem(car, mps), config, stop=MaxRuntime(args.time_limit))
    wall = time.perf_counter() - t
    _report(result, len(mps), wall)
    if args.out:
        args.out.mkdir(parents=True, exist_ok=True)
        result.save(args.out / "plan.json")
        (args.out / "summary.txt").write_text(result.summary() + "\n", encoding="utf-8")


def _report(result: Any, count: int, wall: float) -> None:
    for k, trial in enumerate(result.trials):
        times = ", ".join(f"{m.name} {m.total_time:.1f} s ({m.measured} measured)"
                          for m in trial.machines)
        print(f"split {k} (plane at {trial.offset:+.1f} mm): {times}; makespan "
              f"{trial.makespan:.1f} s{' (kept)' if k == result.kept else ''}")
    for m in result.machines:
        v = m.result.verification if m.result is not None else {}
        least = min(v.get("keep_out_distance", {"-": float("nan")}).values())
        ran = (f"; planned {m.planned[1] - m.planned[0]:.1f} s" if m.planned else "")
        print(f"  {m.name:5s}: {len(m.mp_ids)} MPs on its side, {m.measured} measured, "
              f"{len(m.inaccessible)} left out; program {m.total_time:.1f} s; verifier "
              f"{len(v.get('contacts', []))} contacts, parts kept >= {least:.1f} mm from "
              f"its side of the gap{ran}")
    total = sum(m.total_time for m in result.machines)
    measured = sum(m.measured for m in result.machines)
    print(f"makespan {result.makespan:.1f} s against the sum of the programs {total:.1f} s: "
          f"{result.makespan / total:.3f}x; measured {measured} of {count} MPs "
          f"({100 * measured / count:.1f}%); balanced makespan / plane split "
          f"{result.makespan / result.plane_split_makespan:.3f}x "
          f"({result.plane_split_makespan:.1f} s); {result.separation()}; wall {wall:.1f} s; "
          f"stages {json.dumps({k: round(v, 1) for k, v in result.stage_seconds.items()})}",
          flush=True)


def _plan_each(car: Any, mps: Any, config: PlanConfig, time_limit: float, what: str,
               variants: dict[str, PlanOptions],
               then: Callable[[Any], None] | None = None
               ) -> tuple[dict[str, Any], dict[str, float]]:
    """The cell planned once per variant's options, each reported as it ends (and given to
    ``then``); the results and walls by name."""
    results: dict[str, Any] = {}
    walls: dict[str, float] = {}
    for name, options in variants.items():
        t = time.perf_counter()
        results[name] = plan(Problem(car, mps), config, stop=MaxRuntime(time_limit),
                             options=options)
        walls[name] = time.perf_counter() - t
        print(f"-- {what} {name}:")
        _report(results[name], len(mps), walls[name])
        if then is not None:
            then(results[name])
    return results, walls


def _compare_arms(car: Any, mps: Any, config: PlanConfig, time_limit: float) -> None:
    """The cell with its arms in turn and side by side, then its larger arm alone."""
    results, walls = _plan_each(car, mps, config, time_limit, "arms", {
        "in turn": PlanOptions(side_by_side=False),
        "side by side": PlanOptions(side_by_side=True)})
    larger = max(results["side by side"].machines, key=lambda m: len(m.mp_ids))
    own = larger.mps(mps)
    t = time.perf_counter()
    alone: Any = plan(Problem(car, own), larger.config, stop=MaxRuntime(time_limit))
    walls["alone"] = time.perf_counter() - t
    print(f"-- the larger arm ({larger.name}, {len(own)} MPs) alone: measured "
          f"{alone.plan.summary.measured}, program {alone.plan.summary.total_time:.1f} s, "
          f"wall {walls['alone']:.1f} s")
    a, b = results["in turn"], results["side by side"]
    turn, side = walls["in turn"], walls["side by side"]
    print(f"wall: in turn {turn:.1f} s, side by side {side:.1f} s ({side / turn:.3f}x), the "
          f"larger arm alone {walls['alone']:.1f} s (side by side / alone "
          f"{side / walls['alone']:.3f}x); "
          f"makespan {a.makespan:.1f} s and {b.makespan:.1f} s; measured "
          f"{sum(m.measured for m in a.machines)} and {sum(m.measured for m in b.machines)}",
          flush=True)


def _compare_reuse(car: Any, mps: Any, config: PlanConfig, time_limit: float) -> None:
    """The cell with each machine's poses and legs kept from split to split, then anew."""
    results, walls = _plan_each(car, mps, config, time_limit, "splits", {
        "reusing": PlanOptions(reuse_splits=True), "anew": PlanOptions(reuse_splits=False)},
        _splits_reused)
    a, b = results["reusing"], results["anew"]
    print(f"wall: reusing {walls['reusing']:.1f} s, anew {walls['anew']:.1f} s "
          f"({walls['reusing'] / walls['anew']:.3f}x); makespan {a.makespan:.1f} s and "
          f"{b.makespan:.1f} s; measured {sum(m.measured for m in a.machines)} and "
          f"{sum(m.measured for m in b.machines)}; splits {len(a.trials)} and {len(b.trials)}",
          flush=True)


def _splits_reused(result: Any) -> None:
    """Per split and machine: the matrix's time, the pairs computed and those reused."""
    for k, trial in enumerate(result.trials):
        for m in trial.machines:
            if m.result is None:
                continue
            s, st = m.result.matrix_stats, m.result.stage_seconds
            print(f"   split {k} {m.name}: matrix {st.get('matrix', 0):.1f} s, pairs "
                  f"computed {s['pairs']}, reused {s.get('reused_pairs', 0)}, poses "
                  f"reused {s.get('reused_poses', 0)} of {len(m.mp_ids)}")


def _in_a_child() -> None:
    """This bench without ``--memory`` in a child process, its peak summed RSS sampled."""
    from bench_scale import TreeMemory
    argv = [a for a in sys.argv[1:] if a != "--memory"]
    child = subprocess.Popen([sys.executable, __file__, *argv])
    memory = TreeMemory(child.pid)
    child.wait()
    memory.stop()
    print(f"peak memory of all processes: RSS {memory.rss_kib / 1024**2:.2f} GiB, PSS "
          f"{memory.pss_kib / 1024**2:.2f} GiB", flush=True)
    if child.returncode:
        raise SystemExit(child.returncode)


if __name__ == "__main__":
    main()
