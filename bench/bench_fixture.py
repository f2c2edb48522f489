"""The body in its fixture, on its table, against the body alone: what the fixture costs.

Two scenes, each planned twice in one run, like for like (same MPs, configuration, solver
budget and seed), first without and then with the fixture of
:func:`planner.example_fixture.sill_fixture` (locator pillars under the sills, clamps from
the table over them, the table's top 600 mm under the body):

- the example (the left side of a body in white, its 543 MPs), one bridge CMM;
- the whole DrivAer body (../shared/data) with ``--mps`` MPs over it, the paper's cell of
  two horizontal arms (``cell = "two-arms"``); ``--split plane`` (the default) plans the
  paper's one split in both runs, ``--split balanced`` as many as the balancing asks (which
  differs when the fixture changes what each arm measures: the wall time then counts splits,
  not the fixture's cost).

Prints per run: MPs measured, the program's time (a cell's makespan), the wall time, the
verifier's contacts against body and fixture, the least distance any part kept from the
fixture and the table, and the MPs the fixture hides; then per scene the share measured with
the fixture against without it and the wall-time ratio (the issue's bound: at most 1.3x).
The body-only plan is also replayed among the fixture: the contacts it would have had.
Run: ``.venv/bin/python bench/bench_fixture.py [--mps 600] [--time-limit 10]
[--split plane|balanced]``.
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
from planner.geometry.scene import Scene, check_scene
from planner.pipeline import Problem, plan
from planner.points import MPSet
from planner.sequencing import MaxRuntime
from planner.verify import verify_plan

DRIVAER = Path(__file__).resolve().parents[2] / "shared/data/drivaer_fastback_openfoam9/body.obj.gz"


def _one(name: str, scene: Body | Scene, mps: MPSet, config: PlanConfig,
         seconds: float) -> dict[str, Any]:
    """Plan once; what the bench prints of it."""
    t = time.perf_counter()
    if config.cell is not None:
        cell = plan(Problem(scene, mps), config, stop=MaxRuntime(seconds))
        wall = time.perf_counter() - t
        results = [m.result for m in cell.machines if m.result is not None]
        measured = sum(m.measured for m in cell.machines)
        program = cell.makespan
        splits = {k: v for k, v in cell.stage_seconds.items() if k.startswith("split")}
        reach = cell.stage_seconds.get("reach", 0.0)
        print(f"    {len(splits)} splits planned ("
              + ", ".join(f"{k} {v:.1f} s" for k, v in splits.items())
              + f"), finding the plane's places {reach:.1f} s, the rest (preparing the scene) "
              f"{wall - sum(splits.values()) - reach:.1f} s", flush=True)
        plans = [(m.result.plan, m.mps(mps), m.config) for m in cell.machines
                 if m.result is not None]
    else:
        result = plan(Problem(scene, mps), config, stop=MaxRuntime(seconds))
        wall = time.perf_counter() - t
        results, measured, program = [result], result.plan.summary.measured, \
            result.plan.summary.total_time
        plans = [(result.plan, mps, config)]
    contacts = sum(len(r.verification.get("contacts", [])) for r in results)
    least = [d for r in results for d in r.verification.get("fixture_distance", {}).values()]
    hidden = sum(1 for r in results for why in r.plan.summary.inaccessible.values()
                 if "fixture" in why or "table" in why)
    print(f"{name}: {measured} of {len(mps)} MPs measured, program {program:,.1f} s, wall "
          f"{wall:.1f} s, verifier {contacts} contacts"
          + (f", least distance of any part from fixture and table {min(least):.1f} mm, "
             f"{hidden} MPs hidden by the fixture" if least else ""), flush=True)
    return {"measured": measured, "program": program, "wall": wall, "plans": plans}


def _compare(label: str, body: Body, mps: MPSet, config: PlanConfig, seconds: float) -> None:
    parts, table = sill_fixture(body)
    scene = Scene(body, parts, table)
    check_scene(scene)
    print(f"{label}: {len(body.faces)} triangles, {len(mps)} MPs; fixture "
          f"{len(parts)} boxes ({', '.join(p.name for p in parts)}), table top z = "
          f"{table.z:.1f} mm", flush=True)
    bare = _one(f"  {label} without the fixture", body, mps, config, seconds)
    held = _one(f"  {label} with the fixture   ", scene, mps, config, seconds)
    crossed = 0
    for p, own, cfg in bare["plans"]:  # the body-only programs, replayed among the fixture
        crossed += sum(c.against == "fixture" for c in verify_plan(p, own, scene, cfg,
                                                                  workers=2).contacts)
    print(f"  {label}: with the fixture {held['measured']} measured against "
          f"{bare['measured']} ({100 * held['measured'] / max(bare['measured'], 1):.1f}%), "
          f"program {held['program'] / bare['program']:.3f}x, wall "
          f"{held['wall'] / bare['wall']:.2f}x; the body-only programs replayed among the "
          f"fixture: {crossed} moves with a contact", flush=True)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--mps", type=int, default=600, help="DrivAer MPs over the whole body")
    ap.add_argument("--time-limit", type=float, default=10.0, help="solver budget, s")
    ap.add_argument("--skip-example", action="store_true")
    ap.add_argument("--skip-drivaer", action="store_true")
    ap.add_argument("--split", choices=["plane", "balanced"], default="plane",
                    help="the cell's split: plane (one split each: like for like) or balanced "
                    "(as many splits as the balancing asks, which may differ)")
    args = ap.parse_args()
    if not args.skip_example:
        body, mps = example()
        _compare("example, bridge", body, mps, PlanConfig(machine={"kind": "bridge"}),
                 args.time_limit)
    if not args.skip_drivaer:
        if not DRIVAER.exists():
            raise SystemExit(f"{DRIVAER} is not here: the DrivAer run needs the shared data")
        car = load_body(DRIVAER, units="m")
        config = PlanConfig.from_dict({"cell": {"preset": "two-arms", "split": args.split}})
        _compare(f"DrivAer, two-arm cell ({args.split} split)", car,
                 whole_body_mps(car, args.mps), config, args.time_limit)


if __name__ == "__main__":
    main()
