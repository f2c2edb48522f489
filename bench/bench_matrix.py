"""Benchmark of the inspection-time matrix on the 543-MP example body (about 1M nodes).

Prints mesh preparation time, the matrix build time in modes dsv, fcl and both, the pairs
needing dummy points, and the peak resident memory of all processes during each build. Then,
on one core and the same sampled pairs, the local-path search in mode dsv with the naive node
scan (the paper's procedure without an index) and with the box tree, and their ratio (the
like-for-like figure); the naive time is also extrapolated to all pairs and set against the
measured matrix builds, labelled as an extrapolation. Run: ``make bench`` or
``.venv/bin/python bench/bench_matrix.py [--modes both,fcl,dsv] [--workers 2] [--sample 150]``.
The example body is built in memory and home is ``HOME`` below.
"""

from __future__ import annotations

import argparse
import multiprocessing as mp
import os
import threading
import time
from collections.abc import Callable
from typing import TypeVar

import numpy as np

from planner.config import CollisionMode, PlanConfig
from planner.example import example
from planner.geometry.collision import CollisionChecker
from planner.geometry.dsv import NaiveNodeScan
from planner.geometry.nodes import refine_nodes
from planner.paths.localpath import LocalPath, LocalPathSearch
from planner.paths.matrix import approach_points, build_time_matrix

T = TypeVar("T")
HOME = (2300.0, -2500.0, 1900.0)


def _rss_kib(pid: int) -> int:
    try:
        with open(f"/proc/{pid}/status") as fh:
            for line in fh:
                if line.startswith("VmRSS:"):
                    return int(line.split()[1])
    except OSError:
        pass
    return 0


class PeakMemory:
    """Samples the summed RSS of this process and its children (shared pages count twice)."""

    def __init__(self) -> None:
        self.peak_kib = 0
        self._stop = threading.Event()
        self._thread = threading.Thread(target=self._run, daemon=True)

    def _run(self) -> None:
        while not self._stop.is_set():
            pids = [os.getpid(), *(c.pid for c in mp.active_children() if c.pid)]
            self.peak_kib = max(self.peak_kib, sum(_rss_kib(p) for p in pids))
            self._stop.wait(0.05)

    def __enter__(self) -> PeakMemory:
        self._thread.start()
        return self

    def __exit__(self, *exc: object) -> None:
        self._stop.set()
        self._thread.join()


def timed(fn: Callable[[], T]) -> tuple[T, float]:
    t = time.perf_counter()
    out = fn()
    return out, time.perf_counter() - t


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--modes", default="both,fcl,dsv")
    ap.add_argument("--workers", type=int, default=os.cpu_count() or 1)
    ap.add_argument("--sample", type=int, default=60, help="pairs for the naive scan")
    ap.add_argument("--mps", type=int, default=0, help="use only the first N MPs (0: all)")
    args = ap.parse_args()

    (body, mps), t_gen = timed(example)
    if args.mps:
        from planner.points import MPSet
        mps = MPSet(list(mps)[: args.mps])
    print(f"example: {len(body.faces)} triangles, {len(mps)} MPs, generated in {t_gen:.1f} s")
    base = PlanConfig(home=HOME, machine={"kind": "bridge"})
    nodes, t_nodes = timed(lambda: refine_nodes(body, base.node_spacing))
    print(f"mesh preparation: refine to l = {base.node_spacing} mm -> {len(nodes)} nodes "
          f"in {t_nodes:.1f} s")
    timings: dict[str, float] = {}
    for mode in args.modes.split(","):
        cfg = base.model_copy(update={"collision_mode": CollisionMode(mode)})
        checker, t_prep = timed(lambda cfg=cfg: CollisionChecker(body, cfg, nodes=nodes)
                                if cfg.collision_mode != CollisionMode.FCL
                                else CollisionChecker(body, cfg))
        with PeakMemory() as mem:
            tm, t_build = timed(lambda cfg=cfg, checker=checker: build_time_matrix(
                checker, mps, cfg, workers=args.workers))
        timings[mode] = t_build
        s = tm.stats
        print(f"mode {mode:4s}: index/BVH {t_prep:5.1f} s, matrix {t_build:6.1f} s on "
              f"{args.workers} workers ({s.pairs} pairs: {s.direct} direct, {s.with_dummies} "
              f"with dummy points, {s.infeasible} A_inf; disagreements dsv-only "
              f"{s.dsv_only_blocked}, fcl-only {s.fcl_only_blocked}; "
              f"{int((~tm.accessible).sum())} inaccessible MPs); "
              f"peak RSS all processes {mem.peak_kib / 1024**2:.2f} GiB")

    # the paper's procedure without an index against the box tree: mode dsv, one core, this
    # process, the same sampled pairs (the like-for-like ratio); then an extrapolation
    cfg = base.model_copy(update={"collision_mode": CollisionMode.DSV})
    naive = CollisionChecker(body, cfg, nodes=nodes)
    naive.dsv = NaiveNodeScan(nodes, cfg.clearance, cfg.search_margin)
    indexed = CollisionChecker(body, cfg, nodes=nodes)
    q = np.vstack([HOME, approach_points(mps, cfg)])
    n = np.vstack([[0, 0, 1.0], mps.normals])
    rng = np.random.default_rng(0)
    pairs = [tuple(rng.choice(len(q), 2, replace=False)) for _ in range(args.sample)]

    def find(checker: CollisionChecker, i: int, j: int) -> LocalPath | None:
        return LocalPathSearch(checker, cfg).find(q[i], n[i], q[j], n[j])

    find(naive, *pairs[0])  # warm-up (compiled kernels), not timed
    find(indexed, *pairs[0])
    # pair by pair, naive then box tree, so both meet the same machine load; each search once
    # and fresh (no verdict is cached), both after the warm-up above
    got_naive: list[LocalPath | None] = []
    got_index: list[LocalPath | None] = []
    t_naive = t_index = 0.0
    for i, j in pairs:
        t = time.perf_counter()
        got_naive.append(find(naive, i, j))
        t_naive += time.perf_counter() - t
        t = time.perf_counter()
        got_index.append(find(indexed, i, j))
        t_index += time.perf_counter() - t
    same = all((a is None) == (b is None) for a, b in zip(got_naive, got_index, strict=True))
    per_pair = t_naive / len(pairs)
    per_pair_index = t_index / len(pairs)
    print(f"sampled pairs, mode dsv, one core: naive scan {per_pair * 1e3:.1f} ms per pair "
          f"over {len(pairs)} sampled pairs, box tree {per_pair_index * 1e3:.3f} ms per pair on "
          f"the same pairs (interleaved, each once); same verdicts: {same}")
    print(f"ratio naive / box tree, same {len(pairs)} pairs, one core: "
          f"{per_pair / per_pair_index:.0f}x")
    total_pairs = len(q) * (len(q) - 1) // 2
    extrapolated = per_pair * total_pairs
    print(f"extrapolation (not measured): naive {per_pair * 1e3:.1f} ms x {total_pairs} pairs "
          f"(home and all {len(mps)} approach points) = {extrapolated:.0f} s on one core, "
          f"{extrapolated / args.workers:.0f} s if split perfectly over {args.workers}")
    for mode, t in timings.items():
        print(f"extrapolated naive on {args.workers} / measured matrix mode {mode} on "
              f"{args.workers} workers (not like for like: different pair counts, the matrix "
              f"includes probe poses): {extrapolated / args.workers / t:.0f}x")


if __name__ == "__main__":
    main()
