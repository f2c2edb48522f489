"""The inspection-time matrix."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from numpy.testing import assert_allclose

from planner import parallel
from planner.errors import InputError
from planner.geometry.body import body_from_arrays
from planner.paths import chunks
from planner.paths import matrix as matrix_module
from planner.paths.matrix import HOME, build_time_matrix, prepare
from planner.points import MPSet
from planner.probe.head import rotation_time
from tests.scenes import bridge_config, mp, plate_with_wall, sheet, wall_and_pocket

CFG = bridge_config(home=(100.0, 0.0, 300.0))


def _scene():
    body = wall_and_pocket()
    mps = MPSet([mp("A", (50, 0, 0), (0, 0, 1)), mp("B", (150, 0, 0), (0, 0, 1)),
                 mp("C", (40, -30, 0), (0, 0, 1)), mp("W", (95, 0, 15), (-1, 0, 0)),
                 mp("V", (105, 10, 15), (1, 0, 0)), mp("P", (175, 32, 0), (0, 0, 1))])
    return body, mps


@pytest.fixture(scope="module")
def matrix():
    body, mps = _scene()
    return build_time_matrix(prepare(body, CFG), mps, CFG, workers=1)


def test_home_is_node_0_and_the_diagonal_is_zero(matrix) -> None:
    """Node 0 is the home position; no move costs nothing."""
    assert_allclose(matrix.points[HOME], CFG.home)
    assert np.all(np.diag(matrix.times) == 0)
    assert matrix.times.shape == (7, 7)


def test_entries_are_length_over_speed_plus_rotation(matrix) -> None:
    """Eq. 6-7: each finite entry is the local path's length / v plus the rotation time."""
    n = len(matrix.points)
    for i in range(n):
        for j in range(n):
            path = matrix.polyline(i, j)
            if path is None:
                assert matrix.times[i, j] == np.inf
                continue
            length = np.linalg.norm(np.diff(path, axis=0), axis=1).sum()
            rot = rotation_time(matrix.angles[i], matrix.angles[j], CFG) if i != j else 0.0
            assert matrix.times[i, j] == pytest.approx(length / CFG.speed + rot)


def test_matrix_is_symmetric_through_path_inversion(matrix) -> None:
    """Every test is symmetric, so the reverse of each path serves the other direction."""
    assert_allclose(matrix.times, matrix.times.T)


def test_mp_in_a_closed_pocket_is_inaccessible_with_an_infinite_row(matrix) -> None:
    """The pocketed MP gets no pose, a reason, and A_inf to and from everything."""
    p = 6
    assert not matrix.accessible[p]
    assert "collides" in matrix.poses[p - 1].reason
    assert np.all(np.isinf(np.delete(matrix.times[p], p)))


def test_wall_pair_has_dummy_points_and_rotation(matrix) -> None:
    """A and B sit either side of the wall: their path has a dummy point; W and V face
    opposite ways so moving between them rotates the head."""
    assert len(matrix.local_path(1, 2).dummies) == 1
    assert matrix.rotation[4, 5] > 0
    assert matrix.stats.with_dummies > 0 and matrix.stats.direct > 0


def test_two_workers_give_the_same_matrix_and_paths(monkeypatch: pytest.MonkeyPatch) -> None:
    """The pool computes exactly what one process does (its poses and pairs in two workers
    however few they are)."""
    monkeypatch.setattr(chunks, "POOL_MIN_PAIRS", 0)
    monkeypatch.setattr(matrix_module, "POOL_MIN_POSES", 0)
    body, mps = _scene()
    checker = prepare(body, CFG)
    one = build_time_matrix(checker, mps, CFG, workers=1)
    two = build_time_matrix(checker, mps, CFG, workers=2)
    assert np.array_equal(one.times, two.times)
    assert one.paths.keys() == two.paths.keys()
    for key, path in one.paths.items():
        assert np.array_equal(path.dummies, two.paths[key].dummies)


def test_a_small_matrix_starts_no_worker_pool(monkeypatch: pytest.MonkeyPatch) -> None:
    """Below the pools' thresholds (:data:`planner.paths.chunks.POOL_MIN_PAIRS`,
    :data:`planner.paths.matrix.POOL_MIN_POSES`) two workers compute in this process: a
    pool's start would cost more than the work."""
    def no_pool() -> None:
        raise AssertionError("a worker pool was started")

    body, mps = _scene()
    checker = prepare(body, CFG)
    monkeypatch.setattr(parallel, "_context", no_pool)
    assert len(mps) < matrix_module.POOL_MIN_POSES
    build_time_matrix(checker, mps, CFG, workers=2)
    monkeypatch.setattr(matrix_module, "POOL_MIN_POSES", 0)  # the check can fail
    with pytest.raises(AssertionError, match="a worker pool was started"):
        build_time_matrix(checker, mps, CFG, workers=2)


def test_progress_rises_to_one() -> None:
    """The progress callback sees fractions that never fall and end at 1."""
    body, mps = _scene()
    seen: list[float] = []
    build_time_matrix(prepare(body, CFG), mps, CFG, workers=1, progress=seen.append)
    assert seen[-1] == 1.0 and seen == sorted(seen) and seen[0] == 0.0


def test_home_inside_the_clearance_is_refused() -> None:
    """A home position within D0 of the body is an error naming config.home."""
    body, mps = _scene()
    cfg = bridge_config(home=(50.0, 0.0, 2.0))
    with pytest.raises(InputError) as err:
        build_time_matrix(prepare(body, cfg), mps, cfg, workers=1)
    assert err.value.field == "config.home"


def _moved(body, mps, rot_quarters: int, shift):
    c, s = [(1, 0), (0, 1), (-1, 0), (0, -1)][rot_quarters % 4]
    rot = np.array([[c, -s, 0], [s, c, 0], [0, 0, 1.0]])
    shift = np.asarray(shift, dtype=float)
    moved_body = body_from_arrays(body.vertices @ rot.T + shift, body.faces)
    moved = []
    for p in mps:
        pos, n = rot @ p.position + shift, rot @ p.normal
        moved.append(mp(p.id, tuple(pos), tuple(n)))
    return moved_body, MPSet(moved), rot, shift


@settings(max_examples=6, deadline=None)
@given(st.integers(0, 3), st.tuples(*[st.floats(-5000, 5000)] * 3))
def test_matrix_is_unchanged_by_moving_body_mps_and_home_together(quarters, shift) -> None:
    """Translating everything, or turning it about Z by quarter turns (which keeps the
    machine axes and the head's B grid), leaves every entry unchanged."""
    body, mps = plate_with_wall(30.0), MPSet([
        mp("A", (50, 0, 0), (0, 0, 1)), mp("B", (150, 0, 0), (0, 0, 1)),
        mp("W", (95, 0, 15), (-1, 0, 0)), mp("V", (105, 10, 15), (1, 0, 0))])
    ref = build_time_matrix(prepare(body, CFG), mps, CFG, workers=1)
    mbody, mmps, rot, t = _moved(body, mps, quarters, shift)
    cfg = bridge_config(home=tuple(rot @ np.array(CFG.home) + t))
    got = build_time_matrix(prepare(mbody, cfg), mmps, cfg, workers=1)
    assert_allclose(got.translation, ref.translation, rtol=1e-9, atol=1e-9)
    assert_allclose(got.times - got.rotation, ref.times - ref.rotation, rtol=1e-9, atol=1e-9)
    assert np.array_equal(np.isinf(got.times), np.isinf(ref.times))


def test_chunks_computed_elsewhere_in_any_order_give_the_same_matrix() -> None:
    """A chunk runner that sends each chunk through plain data and returns them in reverse
    order builds exactly the matrix the process pool builds."""
    from planner.paths.chunks import ChunkResult, compute_chunk
    from planner.paths.localpath import LocalPathSearch

    body, mps = _scene()
    checker = prepare(body, CFG)
    ref = build_time_matrix(checker, mps, CFG, workers=1)

    def runner(chunks, points, normals):
        search = LocalPathSearch(checker, CFG)
        done = [compute_chunk(search, points, normals, c).to_dict() for c in chunks]
        return (ChunkResult.from_dict(d) for d in reversed(done))

    got = build_time_matrix(checker, mps, CFG, chunk_runner=runner)
    assert np.array_equal(got.times, ref.times)
    assert {k: p.dummies.tolist() for k, p in got.paths.items()} == {
        k: p.dummies.tolist() for k, p in ref.paths.items()}


def test_an_a_inf_pair_is_joined_through_another_approach_point() -> None:
    """Three MPs on a sheet, the local path A -> C removed (as if blocked): the via matrix
    joins A and C through B's approach point, |QA QB| + |QB QC| long, with the head turning
    once (A and C share their orientation, so no rotation time)."""
    from planner.paths.localpath import PathRule
    from planner.paths.matrix import _assemble, with_via_points

    mps = MPSet([mp("A", (20, 0, 0), (0, 0, 1)), mp("B", (50, 30, 0), (0, 0, 1)),
                 mp("C", (80, 0, 0), (0, 0, 1))])
    cfg = bridge_config(home=(50.0, 0.0, 300.0))
    tm = build_time_matrix(prepare(sheet(), cfg), mps, cfg, workers=1)
    paths = {k: v for k, v in tm.paths.items() if k != (1, 3)}
    blocked = _assemble(tm.points, tm.normals, tm.angles, tm.poses, paths, cfg, tm.stats)
    assert blocked.local_path(1, 3) is None
    joined = with_via_points(blocked, cfg)
    path = joined.local_path(1, 3)
    assert path is not None and path.rule == PathRule.VIA
    np.testing.assert_allclose(path.dummies, [[50.0, 30.0, 5.0]])
    assert path.length == pytest.approx(2 * np.hypot(30.0, 30.0))
    assert joined.times[3, 1] == pytest.approx(path.length / cfg.speed)
    assert joined.stats.via == 1
