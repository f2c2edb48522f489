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

from planner.body import UNIT_SCALE, Body, load_body
from planner.config import CollisionMode, PlanConfig
from planner.dmis import write_dmis
from planner.errors import InputError
from planner.example import write_example
from planner.matrix import build_time_matrix, prepare
from planner.mpimport import read_mp_file
from planner.planning import plan, sequence
from planner.points import MPSet
from planner.report import report_html
from planner.tsp import SOLVERS, MaxRuntime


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
    pl = sub.add_parser("plan", help="plan the probe path; writes plan.json and summary.txt")
    _inputs(pl)
    pl.add_argument("--solver", choices=sorted(SOLVERS), default="default")
    pl.add_argument("--time-limit", type=float, default=10.0, help="sequencing budget, s")
    pl.add_argument("--seed", type=int, default=0)
    pl.add_argument("--compare", type=float, metavar="S",
                    help="also run every solver for S seconds (Table 3 in the report)")
    pl.add_argument("-o", "--outdir", type=Path, required=True)
    cp = sub.add_parser("compare", help="compare the solvers on one matrix (the paper's Table 3)")
    _inputs(cp)
    cp.add_argument("--time-limit", type=float, default=10.0, help="budget per solver, s")
    cp.add_argument("--seed", type=int, default=0)
    return p


def _inputs(p: argparse.ArgumentParser) -> None:
    p.add_argument("body", type=Path, help="mesh file (STL, OBJ, PLY, glTF/GLB, or .gz)")
    p.add_argument("mps", type=Path, help="MP file: CSV, JSON or QIF 3.0 plan")
    p.add_argument("--units", choices=sorted(UNIT_SCALE), default="mm")
    p.add_argument("--config", type=Path, help="plan configuration (JSON or TOML)")
    p.add_argument("--workers", type=int)


def main(argv: Sequence[str] | None = None) -> int:
    """Run the command line; returns the exit status."""
    args = _parser().parse_args(argv)
    try:
        if args.command == "example":
            mesh, csv = write_example(args.outdir, seed=args.seed)
            print(f"wrote {mesh} and {csv}")
            return 0
        commands = {"matrix": _matrix, "plan": _plan, "compare": _compare}
        return commands[args.command](args)
    except InputError as exc:
        print(f"probepath: error: {exc}", file=sys.stderr)
        return 2


def _matrix(args: argparse.Namespace) -> int:
    config = PlanConfig.from_file(args.config) if args.config else PlanConfig()
    if args.mode:
        config = config.model_copy(update={"collision_mode": CollisionMode(args.mode)})
    body = load_body(args.body, units=args.units)
    mps = read_mps_file(args.mps)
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


class _Bar:
    """A progress bar per stage on standard error."""

    def __init__(self) -> None:
        self.stage = ""
        self.bar: tqdm[None] | None = None

    def __call__(self, stage: str, fraction: float) -> None:
        if stage != self.stage:
            self.close()
            self.stage = stage
            self.bar = tqdm(total=1.0, desc=stage, file=sys.stderr,
                            bar_format="{l_bar}{bar}| {elapsed}")
        assert self.bar is not None
        self.bar.n = fraction
        self.bar.refresh()

    def close(self) -> None:
        if self.bar is not None:
            self.bar.close()
            self.bar = None


def read_mps_file(path: Path, type_from_label: bool = False) -> MPSet:
    """MPs from a CSV, JSON or QIF file, by its suffix; every rejected row is named."""
    return read_mp_file(path.name, path.read_bytes(), type_from_label).mpset()


def _load(args: argparse.Namespace) -> tuple[PlanConfig, Body, MPSet]:
    config = PlanConfig.from_file(args.config) if args.config else PlanConfig()
    return config, load_body(args.body, units=args.units), read_mps_file(args.mps)


def _plan(args: argparse.Namespace) -> int:
    config, body, mps = _load(args)
    bar = _Bar()
    result = plan(body, mps, config, solver=args.solver, stop=MaxRuntime(args.time_limit),
                  seed=args.seed, workers=args.workers, progress=bar,
                  compare_seconds=args.compare)
    bar.close()
    args.outdir.mkdir(parents=True, exist_ok=True)
    result.save(args.outdir / "plan.json")
    (args.outdir / "program.dms").write_text(write_dmis(result.plan, mps, config),
                                             encoding="utf-8")
    (args.outdir / "report.html").write_text(report_html(result, body, mps), encoding="utf-8")
    text = result.summary()
    (args.outdir / "summary.txt").write_text(text + "\n", encoding="utf-8")
    print(text)
    print(f"wrote plan.json, program.dms, report.html and summary.txt to {args.outdir}")
    return 0


def _compare(args: argparse.Namespace) -> int:
    config, body, mps = _load(args)
    checker = prepare(body, config)
    bar = _Bar()
    tm = build_time_matrix(checker, mps, config, workers=args.workers,
                           progress=lambda f: bar("matrix", f))
    bar.close()
    print(f"{'solver':10s}{'cost (s)':>12s}{'runtime (s)':>13s}{'iterations':>12s}{'gap':>9s}")
    for name in ("sa", "aco", "ga", "default"):
        seq = sequence(tm, mps, name, MaxRuntime(args.time_limit), args.seed)
        r = seq.result
        gap = 100 * (r.cost - seq.bound) / seq.bound if seq.bound else 0.0
        print(f"{name:10s}{r.cost:12.1f}{r.runtime:13.1f}{r.iterations:12d}{gap:8.2f}%")
    return 0
