"""Holes and slots before and after their openings were modelled, in one run: the example on
a bridge and 300 DrivAer side MPs on a horizontal arm.

*Before* is the planner with ``openings = "ignored"`` (tip and stem not checked inside
holes and slots) touching 2 mm deep as it did (``sheet_thickness = 4`` gives that depth);
*after* is the defaults (a 1 mm sheet, its rims and wall modelled, touches at mid-wall).
Each plan is then measured against its own sheet with the openings modelled: the stem's
least distance from the rims over each measured feature's moves (the planner's exact
formula, the stylus each plan used) and the verifier's replay with the rims (moves with a
contact against an opening). Prints per scene and build: MPs measured, holes and slots
measured (and the rim's reasons for those left out), the inspection time, the mean and
largest tilt from the feature axis, the least rim distance and the rim contacts. The
DrivAer scene needs ../shared/data (skipped without it). Run:
``.venv/bin/python bench/bench_features.py [--time-limit 10] [--scenes example,drivaer]
[--builds before,after]``.
"""

from __future__ import annotations

import argparse
import collections
import time

import numpy as np
from scenes import DRIVAER, drivaer_side

from planner.config import PlanConfig
from planner.example import example
from planner.geometry.body import Body
from planner.machine import head_frame
from planner.pipeline import PlanResult, Problem, plan
from planner.points import MPSet
from planner.probe.feature_clearance import feature_report
from planner.sequencing import MaxRuntime
from planner.verify import verify_plan

BEFORE = {"openings": "ignored", "sheet_thickness": 4.0}
BUILDS = ["before", "after"]


def styli(result: PlanResult, mps: MPSet, config: PlanConfig) -> dict[str, np.ndarray]:
    """Each measured MP's stylus direction: the head's angles on its measuring moves."""
    frame = head_frame(config.machine, mps.normals)
    return {m.mp: frame.stylus(np.asarray(m.angles)) for m in result.plan.moves
            if m.kind in ("position", "touch", "retract") and m.mp is not None
            and m.angles is not None}


def report(label: str, result: PlanResult, body: Body, mps: MPSet, config: PlanConfig,
           wall: float) -> None:
    """One build's line and the measures of its features against its own sheet."""
    s = result.plan.summary
    types = {mp.id: mp.type for mp in mps}
    features = [k for k in result.plan.sequence if types[k].is_feature]
    total = sum(1 for mp in mps if mp.type.is_feature)
    measure = config.model_copy(update={"openings": "modelled"})
    found = feature_report(mps, result.plan.sequence, styli(result, mps, config), measure)
    t = time.perf_counter()
    replay = verify_plan(result.plan, mps, body, measure, workers=2)
    rim_moves = [c for c in replay.contacts if c.against == "opening"]
    tilts = [f["tilt"] for f in found]
    least = min(found, key=lambda f: f["rim_distance"])
    rims = collections.Counter(why.split(" within")[0] for k, why in s.inaccessible.items()
                               if types[k].is_feature and "rim" in why)
    print(f"  {label:6s} {s.measured} MPs measured, holes and slots {len(features)} of {total}; "
          f"inspection {s.total_time:.1f} s ({s.rotations} rotations, {s.rotation_time:.1f} s "
          f"turning); wall {wall:.1f} s")
    print(f"         tilt from the axis {np.mean(tilts):.1f} deg mean, {max(tilts):.1f} max; "
          f"least rim distance (stem) {least['rim_distance']:.2f} mm ({least['mp']}, "
          f"{least['tilt']:.1f} deg); replay with the rims: {len(rim_moves)} moves with a "
          f"contact on {len({c.mp for c in rim_moves})} features "
          f"({time.perf_counter() - t:.1f} s)")
    for why, n in rims.most_common():
        print(f"         {n} left out: {why}")


def run(name: str, body: Body, mps: MPSet, base: PlanConfig, seconds: float) -> None:
    print(f"{name}: {len(mps)} MPs, {sum(1 for mp in mps if mp.type.is_feature)} holes and "
          f"slots, {base.machine.kind.value}")
    for label, config in (("before", base.model_copy(update=BEFORE)), ("after", base)):
        if label not in BUILDS:
            continue
        t = time.perf_counter()
        result = plan(Problem(body, mps), config, stop=MaxRuntime(seconds))
        report(label, result, body, mps, config, time.perf_counter() - t)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--time-limit", type=float, default=10.0)
    ap.add_argument("--scenes", default="example,drivaer")
    ap.add_argument("--builds", default="before,after")
    args = ap.parse_args()
    BUILDS[:] = args.builds.split(",")
    scenes = args.scenes.split(",")
    if "example" in scenes:
        body, mps = example()
        run("example", body, mps, PlanConfig(machine={"kind": "bridge"}), args.time_limit)
    if "drivaer" in scenes:
        if not DRIVAER.exists():
            print("drivaer: skipped, ../shared/data is not there")
            return
        body, mps, config = drivaer_side(300)
        run("drivaer side", body, mps, config, args.time_limit)


if __name__ == "__main__":
    main()
