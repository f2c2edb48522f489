"""300 MPs on one side of the DrivAer body, planned for a horizontal arm on that side.

The MPs (``planner.example.side_mps``) are sampled by casting rays from the body's -Y side
(+Y direction) at random points of its length and height; each first hit becomes an MP
with the face normal turned towards the ray (the free side), in the paper's type mix scaled
to 300 (199 surface, 19 trim, 49 holes, 8 threads, 16 circular and 9 square slots; sizes as
in the example). The machine is a horizontal arm whose ram comes from -Y (the side the MPs
face); home is 800 mm off the body's side at mid-length, 300 mm above its top. Prints MPs
measured and left out (by reason), the verifier's report and the stage times, for
``--kinds`` (default ``horizontal_arm,bridge``: the bridge for comparison). Needs
../shared/data. Run:
``.venv/bin/python bench/bench_drivaer_side.py [--mps 300] [--time-limit 10]``.
"""

from __future__ import annotations

import argparse
import time

from plan_report import print_result
from scenes import drivaer_side

from planner.config import PlanConfig
from planner.pipeline import Problem, plan
from planner.sequencing import MaxRuntime


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--mps", type=int, default=300)
    ap.add_argument("--kinds", default="horizontal_arm,bridge")
    ap.add_argument("--time-limit", type=float, default=10.0)
    args = ap.parse_args()
    t = time.perf_counter()
    body, mps, arm = drivaer_side(args.mps)
    print(f"DrivAer body: {len(body.faces)} triangles, {len(mps)} MPs on its -Y side "
          f"({time.perf_counter() - t:.1f} s to load and sample)")
    for kind in args.kinds.split(","):
        config = PlanConfig(machine={"kind": kind}, home=arm.home)
        t = time.perf_counter()
        result = plan(Problem(body, mps), config, stop=MaxRuntime(args.time_limit))
        wall = time.perf_counter() - t
        print_result(kind, result, len(mps), wall)


if __name__ == "__main__":
    main()
