"""The inspection-time matrix T (paper section 4.1, eqs. 6-7), built with all cores.

Node 0 is the home position, node i >= 1 the approach point of MP i-1. Entry
T[i, j] is the local path's length over v plus, when the head orientation
changes, the rotation time; ``inf`` (A_inf) where no local path exists or an
end is inaccessible.
"""

from __future__ import annotations

import functools
import itertools
import time
from collections.abc import Callable, Iterable, Mapping
from dataclasses import dataclass, field, replace
from typing import Any

import numpy as np
import numpy.typing as npt

from planner.arrays import FloatArray, IntArray
from planner.config import PlanConfig
from planner.errors import InputError
from planner.geometry.body import Body
from planner.geometry.collision import CollisionChecker
from planner.geometry.scene import Scene
from planner.machine import head_frame
from planner.parallel import map_in_workers, worker_count
from planner.paths.candidates import Earlier, LegBook, candidate_pairs
from planner.paths.chunks import ChunkRunner, MatrixStats, run_pairs
from planner.paths.localpath import LocalPath, LocalPathSearch, PathRule
from planner.paths.memo import HOME_ID, MatrixMemo
from planner.points import MPSet
from planner.probe.head import rotation_matrix
from planner.probe.pose import Pose, choose_poses

Progress = Callable[[float], None]

HOME = 0
"""Index of the home position in the matrix."""

POOL_MIN_POSES = 100
"""Fewer MPs than this have their poses chosen in this process: a pool's start (a fork
server importing the planner, the body's BVH rebuilt in each worker) costs one to three
seconds, an MP's pose some 15 ms (136 of the example's MPs in 1.9 s)."""


@dataclass
class TimeMatrix:
    """The inspection-time matrix with the local path behind every finite entry.

    Attributes
    ----------
    times : (N, N) float
        Seconds; ``inf`` is A_inf; N = number of MPs + 1 (home is node 0).
    translation, rotation : (N, N) float
        The two parts of ``times``.
    points : (N, 3) float
        Home, then the approach points Q_i.
    normals : (N, 3) float
        Home's configured normal, then the MP normals.
    angles : (N, 2) float
        Head (A, B) per node; NaN where inaccessible.
    poses : list of Pose
        Per MP (not home).
    paths : dict
        ``(i, j)`` with ``i < j`` to the :class:`LocalPath` from i to j.
    stats : MatrixStats
    book : LegBook, optional
        A lazy matrix's record of the pairs computed (see :mod:`planner.paths.candidates`):
        a pair not computed yet is A_inf in ``times`` and ``translation`` until it is, and
        :meth:`local_path` computes it when asked. None: every pair is computed.
    """

    times: FloatArray
    translation: FloatArray
    rotation: FloatArray
    points: FloatArray
    normals: FloatArray
    angles: FloatArray
    poses: list[Pose]
    paths: dict[tuple[int, int], LocalPath]
    stats: MatrixStats = field(default_factory=MatrixStats)
    book: LegBook | None = field(default=None, repr=False, compare=False)

    def __post_init__(self) -> None:
        if self.book is not None:
            self.book.track(self)

    @property
    def accessible(self) -> npt.NDArray[np.bool_]:
        """(N,) bool: home and the MPs with a feasible probe pose."""
        return np.concatenate([[True], [p.accessible for p in self.poses]])

    def local_path(self, i: int, j: int) -> LocalPath | None:
        """The local path from node i to node j, or None for A_inf."""
        if i == j:
            return LocalPath(np.empty((0, 3)), 0.0)
        if self.book is not None:
            self.book.compute([(i, j)])
        if i < j:
            return self.paths.get((i, j))
        found = self.paths.get((j, i))
        return None if found is None else found.reversed()

    def ensure(self, pairs: Iterable[tuple[int, int]]) -> int:
        """Compute the local paths of ``pairs`` a lazy matrix does not know yet (all at once,
        in the book's workers); returns how many."""
        return 0 if self.book is None else self.book.compute(pairs)

    def optimistic(self, nodes: IntArray, times: FloatArray | None = None) -> FloatArray:
        """The costs among ``nodes`` for a solver: ``times`` (default this matrix's),
        with each pair not computed yet at its bound, the straight line's time plus
        ``rotation`` (see :mod:`planner.paths.candidates`).

        Returns
        -------
        (len(nodes), len(nodes)) float
        """
        times = self.times if times is None else times
        block = times[np.ix_(nodes, nodes)]
        if self.book is None:
            return block
        unknown = ~self.book.known[np.ix_(nodes, nodes)]
        bound = self.book.bound(nodes, nodes) + self.rotation[np.ix_(nodes, nodes)]
        block[unknown] = bound[unknown]
        return block

    def optimistic_translation(self, nodes: IntArray) -> FloatArray:
        """:meth:`optimistic` of the translation alone (a lower bound on any tour's
        translation over ``nodes``)."""
        if self.book is None:
            return self.translation[np.ix_(nodes, nodes)]
        return self.book.bound(nodes, nodes)

    def polyline(self, i: int, j: int) -> FloatArray | None:
        """(k, 3) float: Q_i, the dummy points, Q_j; None for A_inf."""
        path = self.local_path(i, j)
        if path is None:
            return None
        return np.vstack([self.points[i], path.dummies, self.points[j]])


def prepare(body: Body | Scene, config: PlanConfig, progress: Progress | None = None,
            workers: int = 1) -> CollisionChecker:
    """Prepare the body for the matrix: refined nodes, their box tree and the triangle BVH.

    Parameters
    ----------
    body : Body or Scene
        A scene's fixture parts are prepared with the body (see
        :class:`planner.geometry.collision.CollisionChecker`).
    config : PlanConfig
    progress : callable, optional
        Called with the share of the three steps done.
    workers : int
        Processes refining the mesh.

    Returns
    -------
    CollisionChecker
    """
    return CollisionChecker(body, config, progress=progress, workers=workers)


def approach_points(mps: MPSet, config: PlanConfig) -> FloatArray:
    """Q_i = MP_i + d n_i for every MP.

    Parameters
    ----------
    mps : MPSet
    config : PlanConfig

    Returns
    -------
    (n, 3) float
    """
    result: FloatArray = mps.positions + config.safety_distance * mps.normals
    return result


def build_time_matrix(checker: CollisionChecker, mps: MPSet, config: PlanConfig,
                      workers: int | None = None,
                      progress: Progress | None = None,
                      chunk_runner: ChunkRunner | None = None,
                      lazy: bool | None = None,
                      memo: MatrixMemo | None = None) -> TimeMatrix:
    """Compute every local path and the inspection-time matrix (or, lazily, a candidate
    graph's: see :mod:`planner.paths.candidates`).

    Parameters
    ----------
    checker : CollisionChecker
        The prepared body (see :func:`prepare`).
    mps : MPSet
    config : PlanConfig
    workers : int, optional
        Processes to use; defaults to all cores. 1 computes in this process.
    progress : callable, optional
        Called with the fraction done, from 0 to 1.
    chunk_runner : callable, optional
        Computes the chunks of pairs elsewhere (e.g. on other machines): called with the
        chunks, the node points and the normals, it yields a :class:`ChunkResult` per
        chunk, in any order. Default: this machine's process pool.
    lazy : bool, optional
        Compute a candidate graph and the rest on demand (default: ``config.matrix``).
    memo : MatrixMemo, optional
        What earlier matrices of this machine found (a cell's earlier splits): the poses and
        local paths the keep-out's move cannot have changed are taken from it, not computed
        (counted in ``stats.reused_poses`` and ``stats.reused_pairs``). It is read only.

    Returns
    -------
    TimeMatrix

    Raises
    ------
    InputError
        When the home position is closer than D0 to the body.
    """
    workers = worker_count(workers)
    stats = MatrixStats(workers=workers)
    home = np.asarray(config.home, dtype=np.float64)
    if not checker.segment_is_free(home, home):
        raise InputError("config.home", f"the home position is within D0 = {config.clearance} mm "
                                        f"of {_what_is_near(checker, home, config)}")
    t0 = time.perf_counter()
    q = approach_points(mps, config)
    earlier = memo if memo is not None and memo.serves(config) else None
    poses = _poses(checker, q, mps, config, workers, earlier, stats)
    stats.pose_seconds = time.perf_counter() - t0
    points = np.vstack([home, q])
    ids = [HOME_ID, *(mp.id for mp in mps)]
    take = None if earlier is None else functools.partial(
        earlier.take, ids=ids, points=points, same=earlier.same_points(ids, points),
        config=config)
    home_n = np.asarray(config.home_normal, dtype=np.float64)
    normals = np.vstack([home_n / np.linalg.norm(home_n), mps.normals])
    angles = np.vstack([config.home_angles,
                        [p.angles if p.angles else (np.nan, np.nan) for p in poses]])
    mask = np.concatenate([[True], [p.accessible for p in poses]])
    usable = np.flatnonzero(mask)
    stats.all_pairs = len(usable) * (len(usable) - 1) // 2
    if lazy is None:
        lazy = config.matrix == "lazy" or (config.matrix == "auto"
                                           and len(mps) > config.full_matrix_mps)
    if lazy:
        return _lazy_matrix(checker, config, points, normals, angles, poses, mask, stats,
                            workers, progress, chunk_runner, take)
    ii, jj = np.triu_indices(len(usable), k=1)
    pairs = np.stack([usable[ii], usable[jj]], axis=1)
    t1 = time.perf_counter()
    paths = _full_paths(checker, config, points, normals, pairs, stats, workers, progress,
                        chunk_runner, take)
    stats.paths_seconds = time.perf_counter() - t1
    return _assemble(points, normals, angles, poses, paths, config, stats)


def _full_paths(checker: CollisionChecker, config: PlanConfig, points: FloatArray,
                normals: FloatArray, pairs: IntArray, stats: MatrixStats, workers: int,
                progress: Progress | None, chunk_runner: ChunkRunner | None,
                earlier: Earlier | None) -> dict[tuple[int, int], LocalPath]:
    """The local path of every pair (``(p, 2)`` node indices, ``i < j``): taken from an
    earlier matrix where it can be, computed otherwise; counted in ``stats``."""
    paths: dict[tuple[int, int], LocalPath] = {}

    def count(path: LocalPath | None) -> None:
        if path is None:
            stats.infeasible += 1
        elif len(path.dummies):
            stats.with_dummies += 1
        else:
            stats.direct += 1

    if earlier is not None:
        kept, found, rest = earlier(pairs.tolist())
        for p, path in zip(kept, found, strict=True):
            count(path)
            if path is not None:
                paths[p] = path
        stats.reused_pairs = len(kept)
        pairs = np.array(rest, dtype=np.int64).reshape(-1, 2)
    stats.pairs = len(pairs)
    for batch in run_pairs(checker, config, points, normals, pairs, workers, progress,
                            chunk_runner):
        stats.dsv_only_blocked += batch.dsv_only_blocked
        stats.fcl_only_blocked += batch.fcl_only_blocked
        for (i, j), path in zip(batch.pairs.tolist(), batch.paths, strict=True):
            count(path)
            if path is not None:
                paths[(i, j)] = path
    return paths


def _lazy_matrix(checker: CollisionChecker, config: PlanConfig, points: FloatArray,
                 normals: FloatArray, angles: FloatArray, poses: list[Pose],
                 usable: npt.NDArray[np.bool_], stats: MatrixStats, workers: int,
                 progress: Progress | None, chunk_runner: ChunkRunner | None,
                 earlier: Earlier | None = None) -> TimeMatrix:
    """The matrix with the candidate graph's local paths computed and a book for the rest
    (:mod:`planner.paths.candidates`)."""
    t1 = time.perf_counter()
    n = len(points)
    translation = np.full((n, n), np.inf)
    np.fill_diagonal(translation, 0.0)
    rot = rotation_matrix(angles, config)
    paths: dict[tuple[int, int], LocalPath] = {}
    book = LegBook(LocalPathSearch(checker, config), points, normals, usable, translation,
                   paths, stats, workers, chunk_runner, earlier)
    pairs = candidate_pairs(points, rot, usable, config, config.candidate_neighbours)
    stats.candidates = len(pairs)
    book.compute(map(tuple, pairs.tolist()), progress)
    times = translation + rot
    np.fill_diagonal(times, 0.0)
    stats.paths_seconds = time.perf_counter() - t1
    return TimeMatrix(times, translation, rot, points, normals, angles, poses, paths, stats,
                      book)


def with_via_points(tm: TimeMatrix, config: PlanConfig) -> TimeMatrix:
    """The matrix with A_inf pairs joined through other nodes' approach points.

    Where no local path joins two nodes, the shortest chain of local paths through other
    approach points (home included) does, when it is within ``max_local_time``: the probe
    passes those points without measuring, every piece of the chain keeps D0, and the head
    turns once, as on any leg. A set whose finite legs admit no tour (an MP whose few legs
    all lead into one small group) gets one this way. Shortest chains by Dijkstra
    (scipy.sparse.csgraph) on the translation lengths.

    Parameters
    ----------
    tm : TimeMatrix
    config : PlanConfig

    Returns
    -------
    TimeMatrix
        A new matrix; ``stats.via`` counts the pairs joined.
    """
    from scipy.sparse.csgraph import csgraph_from_dense, shortest_path  # only needed here

    usable = np.flatnonzero(tm.accessible)
    lengths = tm.translation[np.ix_(usable, usable)] * config.speed
    # inf marks the missing legs; a leg of length 0 (coinciding approach points) is an edge
    graph = csgraph_from_dense(lengths, null_value=np.inf)
    dist, pred = shortest_path(graph, method="D", directed=False, return_predecessors=True)
    paths = dict(tm.paths)
    joined = 0
    # the A_inf pairs a chain can join: on a lazy matrix only those computed (a pair not
    # computed yet is not A_inf, and its own local path may well exist)
    wanted = np.triu(~np.isfinite(lengths) & (dist <= config.max_local_length), k=1)
    if tm.book is not None:
        wanted &= tm.book.known[np.ix_(usable, usable)]
    for a, b in zip(*np.nonzero(wanted), strict=True):
        i, j = int(usable[a]), int(usable[b])
        if (i, j) in paths:
            continue
        chain = [int(b)]
        while chain[-1] != a:
            chain.append(int(pred[a, chain[-1]]))
        chain.reverse()  # a, ..., b
        dummies = []
        for x, y in itertools.pairwise(chain):
            piece = tm.local_path(int(usable[x]), int(usable[y]))
            assert piece is not None
            dummies.append(piece.dummies)
            if y != b:
                dummies.append(tm.points[usable[y]][None])
        paths[(i, j)] = LocalPath(np.vstack(dummies), float(dist[a, b]), PathRule.VIA)
        joined += 1
    stats = replace(tm.stats, via=joined, infeasible=tm.stats.infeasible - joined)
    joined_tm = _assemble(tm.points, tm.normals, tm.angles, tm.poses, paths, config, stats)
    if tm.book is None:
        return joined_tm
    tm.book.rebind(joined_tm.translation, joined_tm.paths, joined_tm.stats)
    return replace(joined_tm, book=tm.book)


def with_poses(tm: TimeMatrix, poses: list[Pose], config: PlanConfig) -> TimeMatrix:
    """The matrix with other head orientations for the MPs: same local paths and
    translations, rotation times for the new angles."""
    angles = np.vstack([config.home_angles,
                        [p.angles if p.angles else (np.nan, np.nan) for p in poses]])
    rot = rotation_matrix(angles, config)
    times = tm.translation + rot
    np.fill_diagonal(times, 0.0)
    return replace(tm, times=times, rotation=rot, angles=angles, poses=list(poses))


def _what_is_near(checker: CollisionChecker, point: FloatArray, config: PlanConfig) -> str:
    """What a point within D0 of the scene is near: the body, a fixture part or the table."""
    near = checker.bvh.nearest_fixture(point)
    if near is None or near[1] > config.clearance:
        return "the body"
    return "the table" if near[0] == "table" else f"the fixture's {near[0]}"


def _poses(checker: CollisionChecker, q: FloatArray, mps: MPSet, config: PlanConfig,
           workers: int = 1, memo: MatrixMemo | None = None,
           stats: MatrixStats | None = None) -> list[Pose]:
    # one frame for all: a horizontal arm's default ram direction comes from every normal
    frame = head_frame(config.machine, mps.normals)
    known: list[Pose | None] = [None] * len(mps)
    if memo is not None and memo.serves(config, frame.ram):
        known = [memo.pose(mp.id, q[i], mps.positions[i], config) for i, mp in enumerate(mps)]
    todo = np.array([i for i, p in enumerate(known) if p is None], dtype=np.int64)
    if stats is not None:
        stats.reused_poses = len(mps) - len(todo)
    state = {"bvh": checker.bvh, "q": q, "mps": mps, "config": config, "frame": frame}
    if len(todo) < POOL_MIN_POSES:
        workers = 1
    pieces = min(len(todo), 4 * workers) if workers > 1 else 1
    chunks = [c for c in np.array_split(todo, max(pieces, 1)) if len(c)]
    found = iter(p for chunk in map_in_workers(_pose_chunk, chunks, state, workers)
                 for p in chunk)
    poses = [p if p is not None else next(found) for p in known]
    out = []
    for i, pose in enumerate(poses):
        if pose.accessible and not checker.segment_is_free(q[i], q[i]):
            pose = Pose(None, float("nan"), f"the approach point is within D0 = "
                                            f"{config.clearance:g} mm of "
                                            f"{_what_is_near(checker, q[i], config)}")
        out.append(pose)
    return out


def _pose_chunk(state: Mapping[str, Any], chunk: IntArray) -> list[Pose]:
    mps: MPSet = state["mps"]
    return choose_poses(state["q"][chunk], mps.normals[chunk], state["config"], state["bvh"],
                        state["frame"], MPSet([mps[int(i)] for i in chunk]))


def _assemble(points: FloatArray, normals: FloatArray, angles: FloatArray, poses: list[Pose],
              paths: dict[tuple[int, int], LocalPath], config: PlanConfig,
              stats: MatrixStats) -> TimeMatrix:
    n = len(points)
    trans = np.full((n, n), np.inf)
    np.fill_diagonal(trans, 0.0)
    for (i, j), path in paths.items():
        trans[i, j] = trans[j, i] = path.length / config.speed
    rot = rotation_matrix(angles, config)
    times = trans + rot
    np.fill_diagonal(times, 0.0)
    return TimeMatrix(times, trans, rot, points, normals, angles, poses, paths, stats)
