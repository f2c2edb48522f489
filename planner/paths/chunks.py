"""Chunks of node pairs and their local paths: computed in this process, in the worker pool,
or elsewhere through a chunk runner (the Celery helpers), for the full matrix and the lazy
one's book alike (:mod:`planner.paths.matrix`, :mod:`planner.paths.candidates`)."""

from __future__ import annotations

from collections.abc import Callable, Iterator, Mapping
from dataclasses import dataclass
from typing import Any

import numpy as np

from planner.arrays import FloatArray, IntArray
from planner.config import PlanConfig
from planner.geometry.collision import CollisionChecker
from planner.parallel import map_in_workers
from planner.paths.localpath import LocalPath, LocalPathSearch, PathRule

Progress = Callable[[float], None]

POOL_MIN_PAIRS = 3000
"""Fewer pairs than this are computed in this process: a pool's start costs about a second,
a pair a quarter to one millisecond (measured on DrivAer: 80 pairs in 0.02 s), so up to
this many are cheaper here."""


@dataclass
class MatrixStats:
    """Counts and stage times of one matrix build.

    Attributes
    ----------
    pairs : int
        Unordered pairs of accessible nodes examined.
    direct : int
        Pairs joined by a straight move.
    with_dummies : int
        Pairs that needed dummy points and got a path.
    infeasible : int
        Pairs with no local path (A_inf) among the accessible ones.
    dsv_only_blocked, fcl_only_blocked : int
        Straight moves that only the DSV test, or only the FCL test, found blocked
        (the two tests disagreeing; counted in mode ``both`` only).
    pose_seconds, paths_seconds : float
        Wall-clock time of the pose stage and of the local-path stage.
    workers : int
    via : int
        A_inf pairs joined through other approach points (:func:`with_via_points`).
    candidates : int
        Pairs of the candidate graph (a lazy matrix, see :mod:`planner.paths.candidates`);
        ``pairs`` counts these and every pair computed since.
    all_pairs : int
        Unordered pairs of accessible nodes (what a full matrix computes).
    lazy_rounds : int
        Solves the sequencing needed before its tour used computed legs only.
    reused_pairs, reused_poses : int
        Pairs and poses taken from an earlier matrix of the same machine (a cell's earlier
        split: :mod:`planner.paths.memo`), not computed; ``pairs`` counts the computed ones.
    """

    pairs: int = 0
    direct: int = 0
    with_dummies: int = 0
    infeasible: int = 0
    dsv_only_blocked: int = 0
    fcl_only_blocked: int = 0
    pose_seconds: float = 0.0
    paths_seconds: float = 0.0
    workers: int = 1
    via: int = 0
    candidates: int = 0
    all_pairs: int = 0
    lazy_rounds: int = 0
    reused_pairs: int = 0
    reused_poses: int = 0


@dataclass
class ChunkResult:
    """The local paths of one chunk of pairs, and where the two tests disagreed."""

    pairs: IntArray
    paths: list[LocalPath | None]
    dsv_only_blocked: int
    fcl_only_blocked: int

    def to_dict(self) -> dict[str, Any]:
        """Plain data (for sending between machines)."""
        return {"pairs": self.pairs.tolist(), "dsv_only_blocked": self.dsv_only_blocked,
                "fcl_only_blocked": self.fcl_only_blocked,
                "paths": [None if p is None else
                          {"dummies": p.dummies.tolist(), "length": p.length,
                           "rule": p.rule.value, "direction": p.direction, "steps": p.steps}
                          for p in self.paths]}

    @classmethod
    def from_dict(cls, data: dict[str, Any]) -> ChunkResult:
        """The inverse of :meth:`to_dict`."""
        paths = [None if p is None else
                 LocalPath(np.asarray(p["dummies"], dtype=np.float64).reshape(-1, 3),
                           float(p["length"]), PathRule(p["rule"]), int(p["direction"]),
                           int(p["steps"])) for p in data["paths"]]
        return cls(np.asarray(data["pairs"], dtype=np.int64).reshape(-1, 2), paths,
                   int(data["dsv_only_blocked"]), int(data["fcl_only_blocked"]))


ChunkRunner = Callable[[list[IntArray], FloatArray, FloatArray], Iterator[ChunkResult]]


def compute_chunk(search: LocalPathSearch, points: FloatArray, normals: FloatArray,
                  chunk: IntArray) -> ChunkResult:
    """The local paths of a chunk of pairs (node indices into ``points``).

    Parameters
    ----------
    search : LocalPathSearch
    points, normals : (N, 3) float
        Home and the approach points; their normals.
    chunk : (k, 2) int

    Returns
    -------
    ChunkResult
    """
    cap = search.config.max_local_length
    a, b = points[chunk[:, 0]], points[chunk[:, 1]]
    length = np.linalg.norm(b - a, axis=1)
    verdicts = search.checker.verdicts(a, b)
    paths: list[LocalPath | None] = []
    for (i, j), ln, ok in zip(chunk.tolist(), length.tolist(), verdicts.free.tolist(),
                              strict=True):
        if ln > cap:
            paths.append(None)
        elif ok:
            paths.append(LocalPath(np.empty((0, 3)), ln))
        else:
            paths.append(search.search_dummies(points[i], normals[i], points[j], normals[j],
                                               i, j))
    return ChunkResult(chunk, paths, verdicts.dsv_only_blocked, verdicts.fcl_only_blocked)


def run_pairs(checker: CollisionChecker, config: PlanConfig, points: FloatArray,
               normals: FloatArray, pairs: IntArray, workers: int,
               progress: Progress | None,
               chunk_runner: ChunkRunner | None) -> Iterator[ChunkResult]:
    if len(pairs) < POOL_MIN_PAIRS and chunk_runner is None:
        workers = 1
    rng = np.random.default_rng(0)
    order = rng.permutation(len(pairs))  # spread the expensive pairs over the chunks
    size = max(16, min(1000, len(pairs) // (workers * 64) + 1))
    chunks = [pairs[order[s:s + size]] for s in range(0, len(pairs), size)]
    done = 0
    _report(progress, done, len(pairs))
    if chunk_runner is not None:
        results: Iterator[ChunkResult] = chunk_runner(chunks, points, normals)
    else:
        state = {"search": LocalPathSearch(checker, config), "points": points,
                 "normals": normals}
        results = map_in_workers(_pair_chunk, chunks, state, workers, ordered=False)
    for batch in results:
        done += len(batch.pairs)
        _report(progress, done, len(pairs))
        yield batch


def _report(progress: Progress | None, done: int, total: int) -> None:
    if progress is not None:
        progress(done / total if total else 1.0)


def _pair_chunk(state: Mapping[str, Any], chunk: IntArray) -> ChunkResult:
    return compute_chunk(state["search"], state["points"], state["normals"], chunk)
