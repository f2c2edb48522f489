"""Local paths computed when a tour may use them: a candidate graph first, the rest on demand.

A tour uses short legs: of the 12.5 M pairs of 5,000 MPs, a good tour takes 5,001, nearly
all between near neighbours, and most far pairs have no local path at all (the body lies
between them). So the matrix starts from a candidate graph, each node's
``candidate_neighbours`` nearest in a lower-bound metric (straight-line time plus the
rotation between the two poses) and its nearest few by distance alone (the joint
orientation search changes the rotations), and a :class:`LegBook` holds what is known:
the exact local paths computed so far, and for every other pair its optimistic bound, the
straight line's time (a local path is a polyline through dummy points, never shorter than
the straight line, and A_inf is dearer than any).

What only the sequencing sees: :func:`planner.pipeline.tours.sequence` solves on exact costs where
known and bounds elsewhere, computes every bounded leg its tour uses, and solves again until
the tour uses exact legs only (lazy evaluation: with valid bounds, the tour a solver finds
is one it could have found on the full matrix). Everything else sees a bounded pair as
A_inf (the conservative reading): the orientation search's moves, the repair's places,
the baseline's sweeps. A leg asked for by node pair (:meth:`planner.paths.matrix.
TimeMatrix.local_path`) is computed when it is not known yet.

The book computes pairs the way the full matrix does (:func:`planner.paths.matrix.
compute_chunk`), in this process for a few, in the process pool or through a chunk
runner (the Celery helpers) for many; every matrix that shares its translation array is
patched in place when pairs are computed.
"""

from __future__ import annotations

import weakref
from collections.abc import Callable, Iterable
from typing import Any, Protocol

import numpy as np
import numpy.typing as npt
from scipy.spatial import cKDTree

from planner.arrays import FloatArray, IntArray
from planner.config import PlanConfig
from planner.paths.chunks import (
    POOL_MIN_PAIRS,
    ChunkResult,
    ChunkRunner,
    MatrixStats,
    compute_chunk,
    run_pairs,
)
from planner.paths.localpath import LocalPath, LocalPathSearch

Earlier = Callable[[list[tuple[int, int]]],
                   tuple[list[tuple[int, int]], list[LocalPath | None], list[tuple[int, int]]]]
"""Splits pairs into those an earlier matrix answers, their local paths, and the rest."""


class _Matrix(Protocol):
    """What the book patches of a matrix it tracks (a :class:`~planner.paths.matrix.
    TimeMatrix`; named by its parts, so that this module does not import the matrix's)."""

    times: FloatArray
    translation: FloatArray
    rotation: FloatArray

DISTANCE_NEIGHBOURS = 4
"""Each node's nearest by distance alone, beside its nearest in the lower-bound metric: the
legs a tour takes once the joint orientation search has changed the rotations."""


def candidate_pairs(points: FloatArray, rotation: FloatArray, usable: npt.NDArray[np.bool_],
                    config: PlanConfig, k: int) -> IntArray:
    """The candidate graph: each usable node's ``k`` nearest in straight-line time plus
    rotation, and its :data:`DISTANCE_NEIGHBOURS` nearest by distance.

    Parameters
    ----------
    points : (N, 3) float
        Home, then the approach points.
    rotation : (N, N) float
        Rotation times of the poses (inf where a node has none).
    usable : (N,) bool
        Home and the accessible MPs.
    config : PlanConfig
    k : int

    Returns
    -------
    (m, 2) int
        Unordered pairs, ``i < j``, each once.
    """
    nodes = np.flatnonzero(usable)
    if len(nodes) < 2:
        return np.empty((0, 2), dtype=np.int64)
    from scipy.spatial.distance import cdist  # a block of rows at a time, in C

    k = min(k, len(nodes) - 1)
    near_count = min(DISTANCE_NEIGHBOURS, len(nodes) - 1)
    picked = []
    for rows in np.array_split(nodes, max(1, len(nodes) // 512)):
        dist = cdist(points[rows], points[nodes])
        dist[np.arange(len(rows)), np.searchsorted(nodes, rows)] = np.inf  # not itself
        cost = dist / config.speed + rotation[np.ix_(rows, nodes)]
        by_time = np.argpartition(cost, k - 1, axis=1)[:, :k]
        by_distance = np.argpartition(dist, near_count - 1, axis=1)[:, :near_count]
        ends = nodes[np.concatenate([by_time, by_distance], axis=1)]
        a = np.repeat(rows, ends.shape[1])
        picked.append(np.stack([a, ends.ravel()], axis=1))
    pairs = np.concatenate(picked)
    pairs = np.stack([pairs.min(axis=1), pairs.max(axis=1)], axis=1)
    return np.unique(pairs, axis=0)


class LegBook:
    """What is known of the local paths between a matrix's nodes (see the module).

    Parameters
    ----------
    search : LocalPathSearch
        Computes a pair's local path.
    points, normals : (N, 3) float
        Home and the approach points; their normals.
    usable : (N,) bool
        Home and the accessible MPs (pairs with another end are A_inf, known).
    translation : (N, N) float
        The matrix's translation times: patched in place as pairs are computed (inf for
        the bounded ones until then).
    paths : dict
        The matrix's local paths, ``(i, j)`` with ``i < j``: added to in place.
    stats : MatrixStats
        Counts of the pairs computed: added to in place.
    workers : int
    chunk_runner : callable, optional
        Computes chunks of pairs elsewhere (see :func:`planner.paths.matrix.
        build_time_matrix`).
    earlier : callable, optional
        Splits pairs into those an earlier matrix answers, their paths, and the rest
        (:meth:`planner.paths.memo.MatrixMemo.take` for this matrix's nodes): those are
        taken, not computed.
    """

    def __init__(self, search: LocalPathSearch, points: FloatArray, normals: FloatArray,
                 usable: npt.NDArray[np.bool_], translation: FloatArray,
                 paths: dict[tuple[int, int], LocalPath], stats: MatrixStats, workers: int,
                 chunk_runner: ChunkRunner | None = None, earlier: Earlier | None = None
                 ) -> None:
        self.search = search
        self.points, self.normals = points, normals
        self.usable = usable
        self.translation = translation
        self.paths = paths
        self.stats = stats
        self.workers = workers
        self.chunk_runner = chunk_runner
        self.earlier = earlier
        # a pair is known when computed, and when an end has no pose (A_inf for certain)
        self.known = ~(usable[:, None] & usable[None, :])
        np.fill_diagonal(self.known, True)
        self._tracked: list[weakref.ref[_Matrix]] = []
        self._tree: cKDTree | None = None
        self._usable_nodes = np.flatnonzero(usable)

    def __getstate__(self) -> dict[str, Any]:
        # for the worker processes (legs, verifier): no runner or tracked matrices to send,
        # and a worker asking for an unknown pair computes it itself
        state = dict(self.__dict__)
        state.update(_tracked=[], chunk_runner=None, workers=1, _tree=None, earlier=None)
        return state

    def track(self, tm: _Matrix) -> None:
        """Patch ``tm.times`` whenever pairs are computed (``tm`` shares the translation)."""
        self._tracked = [r for r in self._tracked if r() is not None]
        if tm.translation is self.translation:
            self._tracked.append(weakref.ref(tm))

    def rebind(self, translation: FloatArray, paths: dict[tuple[int, int], LocalPath],
               stats: MatrixStats) -> None:
        """Hold a new matrix's translation, paths and statistics (its finite pairs known):
        the matrices tracked so far are no longer patched."""
        self.translation, self.paths, self.stats = translation, paths, stats
        self.known |= np.isfinite(translation)
        self._tracked = []

    def bound(self, rows: IntArray, cols: IntArray) -> FloatArray:
        """Optimistic translation times of the pairs ``rows`` x ``cols`` (a block): the
        straight line's time, exact where the pair is known.

        Returns
        -------
        (len(rows), len(cols)) float
        """
        from scipy.spatial.distance import cdist  # the block's straight lines, in C

        straight = cdist(self.points[rows], self.points[cols]) / self.search.config.speed
        straight[straight > self.search.config.max_local_time] = np.inf
        known = self.known[np.ix_(rows, cols)]
        block: FloatArray = np.where(known, self.translation[np.ix_(rows, cols)], straight)
        return block

    def _hoods(self, nodes: list[int], count: int) -> dict[int, list[int]]:
        """Each of ``nodes`` with itself and its ``count`` nearest usable nodes."""
        if self._tree is None:
            self._tree = cKDTree(self.points[self._usable_nodes])
        k = min(count + 1, len(self._usable_nodes))
        _, near = self._tree.query(self.points[nodes], k=k)
        return dict(zip(nodes, self._usable_nodes[np.atleast_2d(near)].tolist(), strict=True))

    def around(self, nodes: Iterable[int], count: int) -> list[tuple[int, int]]:
        """The pairs not computed yet between each of ``nodes`` and its ``count`` nearest
        usable nodes (by distance)."""
        hoods = self._hoods(list(dict.fromkeys(nodes)), count)
        return self.unknown((v, w) for v, near in hoods.items() for w in near if w != v)

    def between(self, pairs: Iterable[tuple[int, int]], count: int) -> list[tuple[int, int]]:
        """The pairs not computed yet between the neighbourhoods of each pair's ends (each
        end and its ``count`` nearest usable nodes): where a long leg came out A_inf, the
        other legs between the same two regions."""
        pairs = list(pairs)
        hood = self._hoods(list(dict.fromkeys(v for p in pairs for v in p)), count)
        return self.unknown((a, b) for i, j in pairs for a in hood[i] for b in hood[j]
                            if a != b)

    def unknown(self, pairs: Iterable[tuple[int, int]]) -> list[tuple[int, int]]:
        """The pairs among ``pairs`` not computed yet (in their order, each once)."""
        return [p for p in dict.fromkeys((min(i, j), max(i, j)) for i, j in pairs)
                if not self.known[p]]

    def compute(self, pairs: Iterable[tuple[int, int]],
                progress: Callable[[float], None] | None = None) -> int:
        """Compute the local paths of ``pairs`` not known yet (or take them from an earlier
        matrix); returns how many became known.

        Many go to the pool (or the chunk runner), a few are computed here. The
        translation, the paths, the statistics and every tracked matrix's times are
        patched in place.
        """
        todo = self.unknown(pairs)
        taken = 0
        if todo and self.earlier is not None:
            kept, paths, todo = self.earlier(todo)
            if kept:
                self.record(ChunkResult(np.array(kept, dtype=np.int64), paths, 0, 0),
                            reused=True)
            taken = len(kept)
        if not todo:
            return taken
        chunk = np.array(todo, dtype=np.int64)
        batches: Iterable[ChunkResult]
        if len(todo) < POOL_MIN_PAIRS or (self.workers <= 1 and self.chunk_runner is None):
            batches = [compute_chunk(self.search, self.points, self.normals, chunk)]
        else:
            batches = run_pairs(self.search.checker, self.search.config, self.points,
                                 self.normals, chunk, self.workers, progress,
                                 self.chunk_runner)
        for batch in batches:
            self.record(batch)
        if progress is not None:
            progress(1.0)
        return taken + len(todo)

    def record(self, batch: ChunkResult, reused: bool = False) -> None:
        """Take in a computed :class:`~planner.paths.matrix.ChunkResult` (``reused``: taken
        from an earlier matrix, counted as such)."""
        speed = self.search.config.speed
        rows, cols = batch.pairs[:, 0], batch.pairs[:, 1]
        values = np.full(len(rows), np.inf)
        s = self.stats
        s.dsv_only_blocked += batch.dsv_only_blocked
        s.fcl_only_blocked += batch.fcl_only_blocked
        for k, ((i, j), path) in enumerate(zip(batch.pairs.tolist(), batch.paths,
                                               strict=True)):
            if reused:
                s.reused_pairs += 1
            else:
                s.pairs += 1
            if path is None:
                s.infeasible += 1
                continue
            self.paths[(i, j)] = path
            values[k] = path.length / speed
            if len(path.dummies):
                s.with_dummies += 1
            else:
                s.direct += 1
        for a, b in ((rows, cols), (cols, rows)):
            self.translation[a, b] = values
            self.known[a, b] = True
        alive = [tm for tm in (r() for r in self._tracked) if tm is not None]
        for tm in {id(tm.times): tm for tm in alive}.values():
            for a, b in ((rows, cols), (cols, rows)):
                tm.times[a, b] = self.translation[a, b] + tm.rotation[a, b]


def pairs_of(tour: Iterable[int]) -> list[tuple[int, int]]:
    """The legs of a closed tour, home included."""
    t = list(tour)
    return list(zip(t, t[1:] + t[:1], strict=True))
