"""The ``probepath`` command line."""

from __future__ import annotations

import argparse
import json
import sys
import time
from collections.abc import Sequence
from pathlib import Path

import numpy as np
from tqdm import tqdm

from planner.body import UNIT_SCALE, load_body
from planner.config import CollisionMode, PlanConfig
from planner.errors import InputError
from planner.example import write_example
from planner.matrix import build_time_matrix, prepare
from planner.points import read_mps_csv


def _parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="probepath", description=__doc__)
    sub = p.add_subparsers(dest="command", required=True)
    ex = sub.add_parser("example", help="write the example body (STL) and its 543 MPs (CSV)")
    ex.add_argument("-o", "--outdir", type=Path, required=True)
    ex.add_argument("--seed", type=int, default=0)
    mx = sub.add_parser("matrix", help="compute the inspection-time matrix of a body and MPs")
    mx.add_argument("body", type=Path, help="mesh file (STL, OBJ, PLY, glTF/GLB, or .gz)")
    mx.add_argument("mps", type=Path, help="MP CSV file")
    mx.add_argument("--units", choices=sorted(UNIT_SCALE), default="mm")
    mx.add_argument("--config", type=Path, help="plan configuration (JSON or TOML)")
    mx.add_argument("--mode", choices=[m.value for m in CollisionMode])
    mx.add_argument("--workers", type=int)
    mx.add_argument("-o", "--output", type=Path, help="save the matrix as .npz")
    return p


def main(argv: Sequence[str] | None = None) -> int:
    """Run the command line; returns the exit status."""
    args = _parser().parse_args(argv)
    try:
        if args.command == "example":
            mesh, csv = write_example(args.outdir, seed=args.seed)
            print(f"wrote {mesh} and {csv}")
            return 0
        return _matrix(args)
    except InputError as exc:
        print(f"probepath: error: {exc}", file=sys.stderr)
        return 2


def _matrix(args: argparse.Namespace) -> int:
    config = PlanConfig.from_file(args.config) if args.config else PlanConfig()
    if args.mode:
        config = config.model_copy(update={"collision_mode": CollisionMode(args.mode)})
    body = load_body(args.body, units=args.units)
    mps = read_mps_csv(args.mps)
    t0 = time.perf_counter()
    checker = prepare(body, config)
    t1 = time.perf_counter()
    with tqdm(total=1.0, unit="", bar_format="{l_bar}{bar}| {elapsed}<{remaining}",
              desc="local paths", file=sys.stderr) as bar:
        def progress(fraction: float) -> None:
            bar.n = fraction
            bar.refresh()
        tm = build_time_matrix(checker, mps, config, workers=args.workers, progress=progress)
    t2 = time.perf_counter()
    summary = {
        "mps": len(mps), "nodes": checker.node_count, "triangles": len(body.faces),
        "inaccessible": {mps[i].id: p.reason for i, p in enumerate(tm.poses) if not p.accessible},
        "finite_entries": int(np.isfinite(tm.times).sum()),
        "prepare_seconds": round(t1 - t0, 2), "matrix_seconds": round(t2 - t1, 2),
        **{k: v for k, v in vars(tm.stats).items()},
    }
    print(json.dumps(summary, indent=2))
    if args.output:
        np.savez_compressed(args.output, times=tm.times, points=tm.points, angles=tm.angles,
                            ids=np.array(["HOME", *mps.ids]))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
