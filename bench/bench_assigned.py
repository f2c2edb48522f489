"""The cell's assigned split against its balanced plane, like for like (issue 42).

Each scene is planned twice in one run, same MPs, builds (the default: straight and a
200 mm extension on a rack), solver budget and seed: first with ``split = "balanced"``
(the plane moved to balance the programs: the default), then with ``split = "assigned"``
(each MP to the arm that can measure it, the far arm reaching across the body in zones).
Scenes:

- ``readme``: the README's first job, the example on the two-arm cell among the example
  fixture (its sill pillars and clamps) on a table at z = -400 mm;
- ``whole``: the tests' whole body-in-white (tests/cell_scenes.py: both sides with a door
  opening, MPs on both faces of each side and on the roof, a fixture under both sills);
- ``drivaer``: ``--mps`` MPs over the whole DrivAer body (both sides and the top,
  ../shared/data).

Prints per run: MPs measured, changes, the makespan, the wall time, the verifier's contacts
and the two programs' least distance; per scene the differences. Run:
``.venv/bin/python bench/bench_assigned.py [--scenes readme,whole,drivaer] [--mps 600]
[--time-limit 10]``.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from bench_builds import DRIVAER, _run

from planner.body_mps import whole_body_mps
from planner.config import PlanConfig
from planner.example import example
from planner.example_fixture import sill_fixture
from planner.geometry.body import Body, load_body
from planner.geometry.scene import Scene, Table
from planner.points import MPSet


def _compare(label: str, scene: Body | Scene, mps: MPSet, standoff: float | None,
             seconds: float) -> None:
    print(f"{label}: {len(mps)} MPs", flush=True)
    runs = []
    for split in ("balanced", "assigned"):
        cell: dict[str, object] = {"preset": "two-arms", "split": split}
        if standoff is not None:
            cell["standoff"] = standoff
        runs.append(_run(f"{split:8}", scene, mps, PlanConfig.from_dict({"cell": cell}),
                         seconds))
    before, after = runs
    per = [r["makespan"] / max(r["measured"], 1) for r in runs]
    print(f"  {label}: {after['measured'] - before['measured']:+d} MPs measured; makespan per "
          f"measured MP {per[1]:.2f} s against {per[0]:.2f} s ({per[1] / per[0]:.3f}x); wall "
          f"{after['wall'] / before['wall']:.2f}x", flush=True)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--scenes", default="readme,whole,drivaer")
    ap.add_argument("--mps", type=int, default=600, help="DrivAer MPs over the whole body")
    ap.add_argument("--time-limit", type=float, default=10.0, help="solver budget, s")
    args = ap.parse_args()
    scenes = args.scenes.split(",")
    if "readme" in scenes:
        body, mps = example()
        parts, _ = sill_fixture(body)
        _compare("README first job (example, cell, fixture, table z -400)",
                 Scene(body, parts, Table(-400.0)), mps, None, args.time_limit)
    if "whole" in scenes:
        sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
        from tests.cell_scenes import whole_body_mps as box_mps
        from tests.cell_scenes import whole_body_scene

        _compare("whole body-in-white (tests/cell_scenes.py, standoff 600)",
                 whole_body_scene(), box_mps(), 600.0, args.time_limit)
    if "drivaer" in scenes:
        if not DRIVAER.exists():
            raise SystemExit(f"{DRIVAER} is not here: the DrivAer run needs the shared data")
        car = load_body(DRIVAER, units="m")
        _compare(f"DrivAer whole body, {args.mps} MPs, cell", car, whole_body_mps(car, args.mps),
                 None, args.time_limit)


if __name__ == "__main__":
    main()
