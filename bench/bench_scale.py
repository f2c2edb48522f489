"""Scale: whole-body MP sets on the DrivAer body (../shared/data), planned as users run it.

Each size is planned by ``probepath plan``'s own call (:func:`planner.pipeline.plan`: bridge,
orientations chosen with the sequence unless ``--orientations fixed``, the verifier on) in a
child process of its own, so its wall time includes the body's preparation and its memory is
its own. While it runs,
this process samples, every 0.5 s, the resident memory of the child and all its
descendants (the fork server and the worker pools): the sum of their RSS (pages the
processes share count once per process: an upper bound) and of their PSS (shared pages
split between the processes that map them). Prints per size the stages, the pairs whose
local paths were computed, the MPs measured, the verifier's contacts and the peaks; then
the wall of the largest size against the smallest's.

``--compare N`` also builds, for N MPs, the full matrix and the lazy one in one process and
sequences both with the fixed rule and the same solver and budget (the stage the matrix
feeds); the lazy tour's cost on the full matrix against the full matrix's own tour is the
like-for-like figure for the candidate graph (:mod:`planner.paths.candidates`).

Run: ``.venv/bin/python bench/bench_scale.py [--sizes 500,5000] [--compare 2000]
[--time-limit 30]``.
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import threading
import time
from pathlib import Path
from typing import IO

DRIVAER = Path(__file__).resolve().parents[2] / "shared/data/drivaer_fastback_openfoam9/body.obj.gz"
HOME = (1490.0, 0.0, 2300.0)
"""Above the middle of the DrivAer body (its box: x -40 to 3020 mm, z 0 to 1420 mm)."""


def _descendants(root: int) -> list[int]:
    """``root`` and every process below it (the kernel's children lists: no /proc scan)."""
    found, frontier = [], [root]
    while frontier:
        pid = frontier.pop()
        found.append(pid)
        try:
            for task in os.listdir(f"/proc/{pid}/task"):
                with open(f"/proc/{pid}/task/{task}/children") as fh:
                    frontier += [int(c) for c in fh.read().split()]
        except OSError:
            continue
    return found


def _memory_kib(pid: int) -> tuple[int, int]:
    """(RSS, PSS) of one process in KiB; zeros when it is gone."""
    try:
        with open(f"/proc/{pid}/smaps_rollup") as fh:
            fields = dict(line.split(":", 1) for line in fh if ":" in line)
        return (int(fields["Rss"].split()[0]), int(fields["Pss"].split()[0]))
    except (OSError, KeyError, ValueError):
        return (0, 0)


class TreeMemory:
    """Peak summed RSS and PSS of a process and its descendants, sampled in a thread, and
    the peak RSS while each stage ran (``stage`` is set as the child reports them)."""

    def __init__(self, pid: int, every: float = 0.5) -> None:
        self.pid, self.every = pid, every
        self.rss_kib = self.pss_kib = 0
        self.stage = "start"
        self.by_stage: dict[str, int] = {}
        self.at_peak: tuple[int, int] = (0, 0)  # (the plan's process, the rest) RSS, KiB
        self._stop = threading.Event()
        self._thread = threading.Thread(target=self._run, daemon=True)
        self._thread.start()

    def _run(self) -> None:
        while not self._stop.is_set():
            rss = pss = own = 0
            for p in _descendants(self.pid):
                r, s = _memory_kib(p)
                rss, pss = rss + r, pss + s
                own = r if p == self.pid else own
            if rss > self.rss_kib:
                self.at_peak = (own, rss - own)
            self.rss_kib, self.pss_kib = max(self.rss_kib, rss), max(self.pss_kib, pss)
            self.by_stage[self.stage] = max(self.by_stage.get(self.stage, 0), rss)
            self._stop.wait(self.every)

    def stop(self) -> None:
        self._stop.set()
        self._thread.join()


def one(count: int, time_limit: float, matrix: str, orientations: str) -> dict[str, object]:
    """Plan ``count`` whole-body MPs (in this process); the figures as plain data."""
    from planner.body_mps import whole_body_mps
    from planner.config import PlanConfig
    from planner.geometry.body import load_body
    from planner.pipeline import Problem, plan
    from planner.sequencing import MaxRuntime

    t = time.perf_counter()
    car = load_body(DRIVAER, units="m")
    mps = whole_body_mps(car, count)
    config = PlanConfig(home=HOME, matrix=matrix, orientations=orientations,
                        machine={"kind": "bridge"})
    stages: list[str] = []

    def progress(stage: str, fraction: float) -> None:  # where the time goes, on stderr
        if not stages or stages[-1] != stage:
            stages.append(stage)
            print(f"  [{count} MPs] {time.perf_counter() - t:7.1f} s: {stage}", file=sys.stderr,
                  flush=True)

    result = plan(Problem(car, mps), config, stop=MaxRuntime(time_limit), progress=progress)
    st = result.matrix_stats
    return {"mps": len(mps), "wall": time.perf_counter() - t, "stages": result.stage_seconds,
            "pairs": st["pairs"], "all_pairs": st["all_pairs"], "candidates": st["candidates"],
            "lazy_rounds": st["lazy_rounds"], "measured": result.plan.summary.measured,
            "total_time": result.plan.summary.total_time, "tour_cost": result.tour_cost,
            "contacts": len(result.verification["contacts"]),
            "moves": result.verification["moves"],
            "bound_complete": st.get("lower_bound_complete")}


def compare(count: int, time_limit: float) -> None:
    """The fixed rule's tour on the full matrix and on the lazy one, same solver and budget."""
    from planner.body_mps import whole_body_mps
    from planner.config import PlanConfig
    from planner.geometry.body import load_body
    from planner.paths.matrix import build_time_matrix, prepare
    from planner.pipeline import sequence
    from planner.sequencing import MaxRuntime, tour_cost

    car = load_body(DRIVAER, units="m")
    mps = whole_body_mps(car, count)
    config = PlanConfig(home=HOME, machine={"kind": "bridge"})
    checker = prepare(car, config)
    t = time.perf_counter()
    full = build_time_matrix(checker, mps, config, lazy=False)
    full_build = time.perf_counter() - t
    t = time.perf_counter()
    full_seq = sequence(full, mps, stop=MaxRuntime(time_limit), bound=False)
    full_solve = time.perf_counter() - t
    t = time.perf_counter()
    lazy = build_time_matrix(checker, mps, config, lazy=True)
    lazy_build = time.perf_counter() - t
    t = time.perf_counter()
    lazy_seq = sequence(lazy, mps, stop=MaxRuntime(time_limit), bound=False)
    lazy_solve = time.perf_counter() - t
    on_full = tour_cost(lazy_seq.tour, full.times)
    print(f"compare at {len(mps)} MPs, fixed rule, default solver, {time_limit:g} s budget:")
    print(f"  full matrix: {full.stats.all_pairs} pairs in {full_build:.1f} s; tour "
          f"{full_seq.result.cost:.1f} s, sequenced in {full_solve:.1f} s")
    print(f"  lazy matrix: {lazy.stats.pairs} pairs computed ({lazy.stats.candidates} "
          f"candidates, {100 * lazy.stats.pairs / lazy.stats.all_pairs:.1f}% of all) in "
          f"{lazy_build:.1f} s + {lazy_solve:.1f} s sequencing ({lazy.stats.lazy_rounds} "
          f"rounds); tour {lazy_seq.result.cost:.1f} s, on the full matrix {on_full:.1f} s")
    print(f"  lazy tour / full tour, both on the full matrix: {on_full / full_seq.result.cost:.4f}"
          f" ({100 * (on_full / full_seq.result.cost - 1):+.2f}%)", flush=True)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--sizes", default="500,5000", help="MP counts, comma separated")
    ap.add_argument("--compare", type=int, default=0, metavar="N",
                    help="also compare the full and the lazy matrix's tours at N MPs")
    ap.add_argument("--time-limit", type=float, default=30.0)
    ap.add_argument("--matrix", choices=["auto", "full", "lazy"], default="auto")
    ap.add_argument("--orientations", choices=["joint", "fixed"], default="joint")
    ap.add_argument("--one", type=int, help=argparse.SUPPRESS)
    args = ap.parse_args()
    if not DRIVAER.exists():
        raise SystemExit(f"{DRIVAER} is not here: the bench needs the shared data")
    if args.one:
        import faulthandler
        import signal
        faulthandler.register(signal.SIGUSR1)  # kill -USR1 <pid>: where it is, on stderr
        print(json.dumps(one(args.one, args.time_limit, args.matrix, args.orientations)))
        return
    print(f"DrivAer whole body (planner.example.whole_body_mps), bridge, home {HOME}, "
          f"orientations {args.orientations}, --time-limit {args.time_limit:g}, matrix "
          f"{args.matrix}, {os.cpu_count()} cores", flush=True)
    if args.compare:
        compare(args.compare, args.time_limit)
    walls = {}
    for count in [int(c) for c in args.sizes.split(",") if c]:
        child = subprocess.Popen([sys.executable, __file__, "--one", str(count),
                                  "--time-limit", str(args.time_limit), "--matrix", args.matrix,
                                  "--orientations", args.orientations],
                                 stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        memory = TreeMemory(child.pid)

        def note_stages(stream: IO[str], memory: TreeMemory = memory) -> None:
            for line in stream:  # "  [N MPs]   t s: stage": passed on, and the stage noted
                print(line, end="", file=sys.stderr, flush=True)
                if line.lstrip().startswith("[") and ": " in line:
                    memory.stage = line.rsplit(": ", 1)[1].strip()

        echo = threading.Thread(target=note_stages, args=(child.stderr,), daemon=True)
        echo.start()
        out: str = child.stdout.read() if child.stdout else ""
        child.wait()
        echo.join(5)
        memory.stop()
        if child.returncode:
            raise SystemExit(f"the plan of {count} MPs failed (exit {child.returncode})")
        r = json.loads(out.strip().splitlines()[-1])
        walls[count] = r["wall"]
        stages = ", ".join(f"{k} {v:.1f} s" for k, v in r["stages"].items())
        print(f"{r['mps']} MPs: wall {r['wall']:.1f} s ({stages}); pairs computed "
              f"{r['pairs']} of {r['all_pairs']} ({r['candidates']} candidates, "
              f"{r['lazy_rounds']} lazy rounds); measured {r['measured']}, program "
              f"{r['total_time']:.1f} s; verifier {r['moves']} moves, {r['contacts']} "
              f"contacts; peak memory of all processes: RSS {memory.rss_kib / 1024**2:.2f} "
              f"GiB, PSS {memory.pss_kib / 1024**2:.2f} GiB", flush=True)
        print("  peak RSS of all processes by stage: " + ", ".join(
            f"{k} {v / 1024**2:.2f} GiB" for k, v in memory.by_stage.items()), flush=True)
        print(f"  at the peak: the plan's process {memory.at_peak[0] / 1024**2:.2f} GiB, its "
              f"workers and fork server {memory.at_peak[1] / 1024**2:.2f} GiB", flush=True)
    if len(walls) > 1:
        small, large = min(walls), max(walls)
        print(f"wall {large} MPs / wall {small} MPs: {walls[large] / walls[small]:.2f}x")


if __name__ == "__main__":
    main()
