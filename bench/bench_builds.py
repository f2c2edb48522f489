"""The rack's probe builds against the single probe, like for like (issue 42).

Each scene is planned twice in one run, same MPs, configuration, solver budget and seed:
first with one build (``probes = [straight]``: the paper's single probe, the planner before
the rack), then with the default builds (the straight stylus and a 200 mm extension, a
change at the rack 20 s). Scenes:

- ``readme``: the README's first job, the example on the two-arm cell among the example
  fixture (its sill pillars and clamps) on a table at z = -400 mm;
- ``drivaer``: ``--mps`` MPs over the whole DrivAer body (both sides and the top,
  ../shared/data) on the two-arm cell.

Prints per run: MPs measured, changes and their time, the makespan, the wall time and the
verifier's contacts; per scene the ratios. Run:
``.venv/bin/python bench/bench_builds.py [--scenes readme,drivaer] [--mps 600]
[--time-limit 10] [--split balanced|plane]``.
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path
from typing import Any

from planner.body_mps import whole_body_mps
from planner.config import PlanConfig
from planner.example import example
from planner.example_fixture import sill_fixture
from planner.geometry.body import Body, load_body
from planner.geometry.scene import Scene, Table
from planner.pipeline import Problem, plan
from planner.points import MPSet
from planner.sequencing import MaxRuntime

DRIVAER = Path(__file__).resolve().parents[2] / "shared/data/drivaer_fastback_openfoam9/body.obj.gz"


def _run(name: str, scene: Body | Scene, mps: MPSet, config: PlanConfig,
         seconds: float) -> dict[str, Any]:
    """Plan once on the cell; what the bench prints of it."""
    t = time.perf_counter()
    cell = plan(Problem(scene, mps), config, stop=MaxRuntime(seconds))
    wall = time.perf_counter() - t
    results = [m.result for m in cell.machines if m.result is not None]
    measured = sum(m.measured for m in cell.machines)
    changes = sum(r.plan.summary.changes for r in results)
    change_time = sum(r.plan.summary.change_time for r in results)
    first = config.probes[0].name
    extension = sum(sum(b != first for b in r.plan.summary.builds.values()) for r in results)
    contacts = sum(len(r.verification.get("contacts", [])) for r in results)
    per_arm = ", ".join(f"{m.name} {m.measured}" for m in cell.machines)
    apart = cell.arm_distance
    between = ("" if apart is None else f"; the programs at least {apart['distance']:.1f} mm "
               f"apart ({cell.stage_seconds.get('arm gap', 0.0):.1f} s to measure)")
    splits = sum(k.startswith("split") for k in cell.stage_seconds)
    print(f"  {name}: {measured} of {len(mps)} measured ({per_arm}); {extension} by a build "
          f"other than the first; {changes} changes, {change_time:.1f} s; makespan "
          f"{cell.makespan:,.1f} s; wall {wall:.1f} s ({splits} splits); verifier "
          f"{contacts} contacts{between}", flush=True)
    return {"measured": measured, "makespan": cell.makespan, "wall": wall}


def _compare(label: str, scene: Body | Scene, mps: MPSet, config: PlanConfig,
             seconds: float) -> None:
    print(f"{label}: {len(mps)} MPs", flush=True)
    one = config.model_copy(update={"probes": config.probes[:1]})
    before = _run("one build (straight)   ", scene, mps, one, seconds)
    after = _run("rack (straight, ext200)", scene, mps, config, seconds)
    per = [r["makespan"] / max(r["measured"], 1) for r in (before, after)]
    print(f"  {label}: {after['measured'] - before['measured']:+d} MPs measured; makespan per "
          f"measured MP {per[1]:.2f} s against {per[0]:.2f} s ({per[1] / per[0]:.3f}x); wall "
          f"{after['wall'] / before['wall']:.2f}x", flush=True)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--scenes", default="readme,drivaer")
    ap.add_argument("--mps", type=int, default=600, help="DrivAer MPs over the whole body")
    ap.add_argument("--time-limit", type=float, default=10.0, help="solver budget, s")
    ap.add_argument("--split", choices=["balanced", "plane"], default="balanced",
                    help="the cell's split: balanced (the default configuration's; the two "
                    "runs may plan different numbers of splits) or plane (one split each)")
    args = ap.parse_args()
    scenes = args.scenes.split(",")
    cell = PlanConfig.from_dict({"cell": {"preset": "two-arms", "split": args.split}})
    if "readme" in scenes:
        body, mps = example()
        parts, _ = sill_fixture(body)
        _compare("README first job (example, cell, fixture, table z -400)",
                 Scene(body, parts, Table(-400.0)), mps, cell, args.time_limit)
    if "drivaer" in scenes:
        if not DRIVAER.exists():
            raise SystemExit(f"{DRIVAER} is not here: the DrivAer run needs the shared data")
        car = load_body(DRIVAER, units="m")
        _compare(f"DrivAer whole body, {args.mps} MPs, cell", car, whole_body_mps(car, args.mps),
                 cell, args.time_limit)


if __name__ == "__main__":
    main()
