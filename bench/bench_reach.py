"""Where a cell's plane may move (the balancing's reach stage) on whole-body DrivAer MPs
(../shared/data): the thresholds found once per MP against checking every candidate split's
MPs again (the planner's way before 0ba740f, kept in tests/planner/cell/test_reach.py as the
reference).

Prints each way's seconds on one core and the allowed planes, and whether they agree. The
old way grows with the square of the MPs near the plane: ``--old`` runs it too (more than
25 min at 5,000 MPs). Run: ``.venv/bin/python bench/bench_reach.py [--mps 600] [--old]``.
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

from planner.body_mps import whole_body_mps
from planner.cell import place_machines
from planner.cell.reach import movable_offsets
from planner.config import PlanConfig
from planner.geometry.body import load_body
from planner.paths.matrix import prepare

ROOT = Path(__file__).resolve().parents[1]
DRIVAER = ROOT.parent / "shared/data/drivaer_fastback_openfoam9/body.obj.gz"


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--mps", type=int, default=600)
    ap.add_argument("--old", action="store_true", help="also check every split again")
    args = ap.parse_args()
    if not DRIVAER.exists():
        raise SystemExit(f"{DRIVAER} is not here: the bench needs the shared data")
    car = load_body(DRIVAER, units="m")
    mps = whole_body_mps(car, args.mps)
    config = PlanConfig.from_dict({"cell": {"preset": "two-arms", "split": "balanced"}})
    assert config.cell is not None
    machines = place_machines(config.cell, car.bounds)
    cell = config.cell.model_copy(update={"machines": machines, "preset": None})
    bvh = prepare(car, config).bvh
    t = time.perf_counter()
    new = movable_offsets(bvh, mps, config, cell, machines)
    seconds = time.perf_counter() - t
    print(f"{len(mps)} whole-body MPs: thresholds {seconds:.1f} s on one core, {len(new)} "
          f"allowed planes {[round(o, 1) for o in new]}", flush=True)
    if args.old:
        sys.path.insert(0, str(ROOT))
        from tests.planner.cell.test_reach import _movable_by_checking_every_split
        t = time.perf_counter()
        old = _movable_by_checking_every_split(bvh, mps, config, cell, machines)
        print(f"every split checked again: {time.perf_counter() - t:.1f} s, {len(old)} allowed;"
              f" the same planes: {old == new}", flush=True)


if __name__ == "__main__":
    main()
