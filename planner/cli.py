"""The ``probepath`` command line: the planner's commands.

:func:`build_parser` makes the command tree; the service (``app.cli``) adds its own
commands to the same tree, so ``probepath --help`` lists them all. ``python -m planner.cli``
runs the planner's commands alone.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
import time
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import TYPE_CHECKING, TextIO

from planner.config import CELL_PRESETS, CellConfig, CollisionMode, MachineKind, PlanConfig
from planner.errors import InputError, PlanningError
from planner.geometry.units import TESSELLATION, UNIT_SCALE, UP_AXES
from planner.sequencing.params import SolverName

if TYPE_CHECKING:  # the commands import what they run: --help starts in a fraction of a second
    from tqdm import tqdm

    from planner.geometry.scene import FixturePart, Scene
    from planner.points import MPSet

Command = Callable[[argparse.Namespace], int]


def build_parser() -> tuple[argparse.ArgumentParser, argparse._SubParsersAction[
        argparse.ArgumentParser]]:
    """The parser with the planner's commands, and its sub-command group for more.

    Each command sets ``handler``, a function of the parsed arguments that returns the
    exit status.
    """
    p = argparse.ArgumentParser(prog="probepath", description="Offline programming for CMMs: "
                                "collision-free, time-optimal probe paths.")
    sub = p.add_subparsers(dest="command", required=True, metavar="COMMAND")
    ex = sub.add_parser("example", help="write the example body (STL) and its 543 MPs (CSV)",
                        description="Write the example body (STL) and its 543 MPs (CSV).")
    ex.add_argument("-o", "--outdir", type=Path, required=True)
    ex.add_argument("--seed", type=int, default=0)
    ex.add_argument("--fixture", action="store_true",
                    help="also write a body-in-white fixture of our design (locator pillars "
                    "under the sill, clamps over it, STL each) under OUTDIR/fixture and print "
                    "the plan command that uses it with its table")
    ex.set_defaults(handler=_example)
    pl = sub.add_parser("plan", help="plan the probe path; writes plan.json, program.dms, "
                        "report.html and summary.txt",
                        description="Plan the probe path of a body and its MPs.")
    _inputs(pl)
    pl.add_argument("--solver", choices=sorted(name.value for name in SolverName),
                    default="default")
    pl.add_argument("--time-limit", type=float, default=10.0, help="sequencing budget, s")
    pl.add_argument("--solver-params", type=Path, metavar="FILE",
                    help="the solver's parameters, a JSON or TOML table (for sa: t0_fraction, "
                    "moves_per_temperature, cooling); unknown keys are refused")
    pl.add_argument("--seed", type=int, default=0)
    pl.add_argument("--orientations", choices=["fixed", "joint"],
                    help="head orientations: chosen with the sequence (joint, the default "
                    "configuration's), or each MP's closest free one (fixed)")
    pl.add_argument("--bound-time", type=float, default=30.0, metavar="S",
                    help="time budget of the lower bounds, s (half each for the tour's and, with "
                         "joint orientations, the one over all candidates; the plan says "
                         "when it ran out)")
    pl.add_argument("--compare", type=float, metavar="S",
                    help="also run every solver for S seconds (Table 3 in the report)")
    pl.add_argument("--cell", choices=list(CELL_PRESETS),
                    help="plan a cell of two machines placed by this preset (two-arms: two "
                    "horizontal arms facing each other across the XOZ plane); the config's "
                    "cell settings (plane, split, standoff) apply. Writes <machine>.dms per "
                    "machine instead of program.dms")
    pl.add_argument("-o", "--outdir", type=Path, required=True)
    pl.set_defaults(handler=_plan)
    mx = sub.add_parser("matrix", help="compute the inspection-time matrix of a body and MPs",
                        description="Compute the inspection-time matrix and print its counts "
                        "as JSON.")
    _inputs(mx)
    mx.add_argument("--mode", choices=[m.value for m in CollisionMode])
    mx.add_argument("-o", "--output", type=Path, help="save the matrix as .npz")
    mx.set_defaults(handler=_matrix)
    cp = sub.add_parser("compare", help="compare the solvers on one matrix (the paper's Table 3)",
                        description="Run SA, ACO, GA and the default solver on the matrix "
                        "of the fixed rule's orientations, against one lower bound (`plan "
                        "--compare S` runs them on the plan's own matrix).")
    _inputs(cp)
    cp.add_argument("--time-limit", type=float, default=10.0, help="budget per solver, s")
    cp.add_argument("--seed", type=int, default=0)
    cp.add_argument("--bound-time", type=float, default=30.0, metavar="S",
                    help="time budget of the lower bound, s")
    cp.set_defaults(handler=_compare)
    return p, sub


def _inputs(p: argparse.ArgumentParser) -> None:
    p.add_argument("body", type=Path, help="mesh file (STL, OBJ, PLY, glTF/GLB, or .gz)")
    p.add_argument("mps", type=Path, help="MP file: CSV, JSON or QIF 3.0 plan")
    p.add_argument("--units", choices=sorted(UNIT_SCALE), default="mm",
                   help="unit of the mesh's coordinates (default mm)")
    p.add_argument("--up", choices=UP_AXES, default="z",
                   help="the mesh's up axis: y turns a Y-up file (glTF's convention) into the "
                   "machine's Z-up frame (default z)")
    p.add_argument("--transform", type=_matrix_argument, metavar="JSON",
                   help="rigid 4x4 transform into the machine frame, as JSON (after --up; its "
                   "translation in --units)")
    p.add_argument("--fixture", nargs="+", action="append", metavar="FILE [KEY=VALUE]",
                   help="a fixture part (mesh or STEP file), repeatable; after the file, any "
                   "of name=NAME (default: the file's name), units=, up=, transform=JSON (each "
                   "default: the body's)")
    p.add_argument("--table-z", type=float, metavar="Z",
                   help="the top of the table or floor plate the body stands over, mm in the "
                   "machine frame")
    p.add_argument("--table-extent", type=float, nargs=4,
                   metavar=("XMIN", "XMAX", "YMIN", "YMAX"),
                   help="the table's extent, mm (default: a floor plate reaching everywhere)")
    p.add_argument("--tessellation", type=float, default=TESSELLATION, metavar="MM",
                   help=f"STEP files: the largest distance of a triangle from the exact "
                   f"surface (default {TESSELLATION:g} mm)")
    p.add_argument("--config", type=Path, help="plan configuration (JSON or TOML)")
    p.add_argument("--machine", choices=[k.value for k in MachineKind],
                   help="the machine that carries the head: a bridge (vertical ram from "
                   "above) or a horizontal arm (its ram from the side the MPs face most); "
                   "overrides the config's machine.kind (default: the config's, a horizontal "
                   "arm with its ram from the side the MPs face)")
    p.add_argument("--workers", type=int, help="processes for the matrix (default: all cores)")


def _matrix_argument(text: str) -> list[list[float]]:
    try:
        value = json.loads(text)
    except json.JSONDecodeError as exc:
        raise argparse.ArgumentTypeError(f"not JSON: {exc}") from exc
    if (not isinstance(value, list) or len(value) != 4
            or not all(isinstance(r, list) and len(r) == 4 for r in value)):
        raise argparse.ArgumentTypeError("expected a JSON 4x4 matrix")
    if not all(type(x) in (int, float) and math.isfinite(x) for r in value for x in r):
        raise argparse.ArgumentTypeError("the 4x4 matrix must hold finite numbers only")
    return value


def run(parser: argparse.ArgumentParser, argv: Sequence[str] | None = None) -> int:
    """Parse ``argv`` and run its command; returns the exit status.

    Usage errors exit with status 2 (argparse's rule); bad input is reported on
    standard error naming the field, also with status 2; a plan the verifier cannot pass
    exits 1 with the reason. A command that sets
    ``passes_on=True`` gets the arguments it does not know as ``args.passed_on``.
    """
    args, unknown = parser.parse_known_args(argv)
    if unknown and not getattr(args, "passes_on", False):
        parser.error(f"unrecognized arguments: {' '.join(unknown)}")
    args.passed_on = unknown
    handler: Command = args.handler
    try:
        return handler(args)
    except InputError as exc:
        print(f"probepath: error: {exc}", file=sys.stderr)
        return 2
    except PlanningError as exc:  # valid input, but no program the verifier passes
        print(f"probepath: error: {exc}", file=sys.stderr)
        return 1


def main(argv: Sequence[str] | None = None) -> int:
    """Run the planner's command line; returns the exit status."""
    parser, _ = build_parser()
    return run(parser, argv)


def _example(args: argparse.Namespace) -> int:
    # the generators only here: the other commands (and --help) start without them
    from planner.example import write_example
    from planner.example_fixture import write_example_fixture
    from planner.geometry.body import load_body
    mesh, csv = write_example(args.outdir, seed=args.seed)
    print(f"wrote {mesh} and {csv}")
    if args.fixture:
        files, table = write_example_fixture(load_body(mesh), args.outdir / "fixture")
        print(f"wrote {len(files)} fixture parts to {args.outdir / 'fixture'}; plan with them:")
        print(f"  probepath plan {mesh} {csv} --table-z {table.z:g} "
              + " ".join(f"--fixture {f}" for f in files) + " -o OUTDIR")
    return 0


def _load(args: argparse.Namespace) -> tuple[PlanConfig, Scene, MPSet]:
    from planner.geometry.body import load_body
    from planner.geometry.scene import Scene, Table, check_scene
    from planner.io.mps import read_mps_file

    config = PlanConfig.from_file(args.config) if args.config else PlanConfig()
    if args.machine is not None:
        if getattr(args, "cell", None) or config.cell is not None:
            raise InputError("machine", "a cell (--cell or the config's cell) places its own "
                             "machines; give either --machine or a cell")
        data = config.model_dump(mode="json")  # validated again: the ram must suit the kind
        config = PlanConfig.from_dict({**data, "machine": {**data["machine"],
                                                           "kind": args.machine}})
    body = load_body(args.body, units=args.units, transform=args.transform, up=args.up,
                     tessellation=args.tessellation)
    parts = tuple(_fixture_part(spec, args) for spec in args.fixture or [])
    table = None
    if args.table_z is not None:
        extent = args.table_extent
        table = Table(args.table_z, None if extent is None else (extent[0], extent[1]),
                      None if extent is None else (extent[2], extent[3]))
    elif args.table_extent is not None:
        raise InputError("table_extent", "give the table's top with --table-z too")
    scene = Scene(body, parts, table)
    check_scene(scene)
    return config, scene, read_mps_file(args.mps)


FIXTURE_KEYS = ("name", "units", "up", "transform")


def _fixture_part(spec: list[str], args: argparse.Namespace) -> FixturePart:
    """One ``--fixture FILE [KEY=VALUE ...]``: the file, read with the body's units, up axis
    and transform unless the keys say otherwise."""
    from planner.geometry.scene import load_fixture_part

    path, options = Path(spec[0]), {}
    for item in spec[1:]:
        key, sep, value = item.partition("=")
        if not sep or key not in FIXTURE_KEYS:
            raise InputError(f"fixture {path.name}", f"{item!r} is not one of "
                             f"{', '.join(k + '=' for k in FIXTURE_KEYS)}")
        options[key] = value
    transform = args.transform
    if "transform" in options:
        try:
            transform = _matrix_argument(options["transform"])
        except argparse.ArgumentTypeError as exc:
            raise InputError(f"fixture {path.name}", f"transform: {exc}") from exc
    units, up = options.get("units", args.units), options.get("up", args.up)
    if units not in UNIT_SCALE:
        raise InputError(f"fixture {path.name}", f"unknown unit {units!r}; use one of "
                                                 f"{sorted(UNIT_SCALE)}")
    if up not in UP_AXES:
        raise InputError(f"fixture {path.name}", f"unknown up axis {up!r}; use one of "
                                                 f"{list(UP_AXES)}")
    if not path.is_file():
        raise InputError(f"fixture {path.name}", f"no such file: {path}")
    return load_fixture_part(path, options.get("name"), units=units,  # type: ignore[arg-type]
                             transform=transform, up=up,
                             tessellation=args.tessellation)


def _matrix(args: argparse.Namespace) -> int:
    import numpy as np

    from planner.paths.matrix import build_time_matrix, prepare

    config, body, mps = _load(args)
    if args.mode:
        config = config.model_copy(update={"collision_mode": CollisionMode(args.mode)})
    t0 = time.perf_counter()
    checker = prepare(body, config)
    t1 = time.perf_counter()
    bar = _Bar()
    tm = build_time_matrix(checker, mps, config, workers=args.workers,
                           progress=lambda f: bar("local paths", f))
    bar.close()
    t2 = time.perf_counter()
    summary = {
        "mps": len(mps), "nodes": checker.node_count, "triangles": len(body.body.faces),
        "fixture_parts": len(body.fixture),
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


class _Bar:
    """Progress on standard error: a bar per stage on a terminal; otherwise (a log file, a
    pipe) one line when a stage starts and one when it ends, not a redraw per report."""

    def __init__(self, stream: TextIO | None = None) -> None:
        self.stream = stream or sys.stderr
        self.tty = bool(getattr(self.stream, "isatty", lambda: False)())
        self.stage = ""
        self.started = 0.0
        self.bar: tqdm[None] | None = None

    def __call__(self, stage: str, fraction: float) -> None:
        if stage == "done" or stage.endswith(" done"):  # a plan's (a cell machine's) last
            # report ends its last stage; it is no stage of its own
            self.close()
            return
        if stage != self.stage:
            self.close()
            self.stage, self.started = stage, time.perf_counter()
            if self.tty:
                from tqdm import tqdm
                self.bar = tqdm(total=1.0, desc=stage, file=self.stream, mininterval=0.2,
                                bar_format="{l_bar}{bar}| {elapsed}")
            else:
                print(f"{stage} ...", file=self.stream, flush=True)
        if self.bar is not None:
            self.bar.update(fraction - self.bar.n)  # redrawn at most every mininterval

    def close(self) -> None:
        if self.bar is not None:
            self.bar.close()
            self.bar = None
        elif self.stage and not self.tty:
            print(f"{self.stage} done in {time.perf_counter() - self.started:.1f} s",
                  file=self.stream, flush=True)
        self.stage = ""


def _plan(args: argparse.Namespace) -> int:
    from planner.io.outputs import write_outputs
    from planner.pipeline import Problem, plan
    from planner.sequencing import SOLVERS, MaxRuntime

    params = None
    if args.solver_params is not None:  # read before the inputs: a bad file fails at once
        params = SOLVERS[SolverName(args.solver)].params.from_file(args.solver_params)
    config, body, mps = _load(args)
    if args.orientations:
        config = config.model_copy(update={"orientations": args.orientations})
    if args.cell:
        cell = config.cell or CellConfig(preset=args.cell)
        config = config.model_copy(update={"cell": cell.model_copy(
            update={"preset": args.cell, "machines": None})})
    bar = _Bar()
    result = plan(Problem(body, mps), config, MaxRuntime(args.time_limit), args.seed,
                  solver=args.solver, workers=args.workers, progress=bar,
                  compare_seconds=None if config.cell is not None else args.compare,
                  params=params, bound_seconds=args.bound_time)
    bar.close()
    written = write_outputs(result, body, mps, config, args.outdir)
    print(result.summary())
    print(f"wrote {', '.join(written)} to {args.outdir}")
    return 0


def _compare(args: argparse.Namespace) -> int:
    import numpy as np

    from planner.paths.matrix import build_time_matrix, prepare
    from planner.pipeline import sequence
    from planner.sequencing import MaxRuntime, TourProblem, tour_bound

    config, body, mps = _load(args)
    checker = prepare(body, config)
    bar = _Bar()
    tm = build_time_matrix(checker, mps, config, workers=args.workers,
                           progress=lambda f: bar("matrix", f))
    bar.close()
    runs = [(name, sequence(tm, mps, name, MaxRuntime(args.time_limit), args.seed, bound=False))
            for name in ("sa", "aco", "ga", "default")]
    # one bound for all four, so that every gap has the same yardstick
    nodes = np.array(sorted(runs[0][1].tour))
    bound = tour_bound(TourProblem(tm.optimistic(nodes)),  # a lazy matrix's bounds too
                       upper=min(s.result.cost for _, s in runs), seconds=args.bound_time)
    print(f"{'solver':10s}{'cost (s)':>12s}{'runtime (s)':>13s}{'iterations':>12s}{'gap':>9s}")
    for name, seq in runs:
        r = seq.result
        gap = 100 * (r.cost - bound.value) / bound.value if bound.value else 0.0
        print(f"{name:10s}{r.cost:12.1f}{r.runtime:13.1f}{r.iterations:12d}{gap:8.2f}%")
    print(f"lower bound {bound.value:.1f} s"
          + ("" if bound.complete else f" (its {args.bound_time:g} s budget ran out)"))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
