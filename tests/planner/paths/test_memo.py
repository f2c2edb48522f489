"""A machine's next matrix in a cell takes from its earlier ones what the plane's move cannot
have changed: the same matrix as one built from nothing, with only the moved MPs' legs
computed when the rest lie far from the plane."""

from __future__ import annotations

import numpy as np
import pytest
import trimesh

from planner.cell import keep_out, place_machines
from planner.cell.layout import machine_config
from planner.config import PlanConfig
from planner.geometry.body import Body, body_from_arrays
from planner.geometry.collision import CollisionChecker
from planner.machine import head_frame
from planner.paths.localpath import LocalPath, PathRule
from planner.paths.matrix import TimeMatrix, build_time_matrix
from planner.paths.memo import HOME_ID, MatrixMemo, part_reach
from planner.points import MPSet
from planner.probe.pose import Pose
from tests.scenes import mp


def _long_box() -> Body:
    """600 x 2000 x 200 mm on z = 0 (y from -1000 to 1000, its top at z = 200), with a fin
    60 mm tall on the top at x = 250 between two MPs that lean towards the plane."""
    box = trimesh.creation.box(extents=(600.0, 2000.0, 200.0))
    box.apply_translation((0.0, 0.0, 100.0))
    fin = trimesh.creation.box(extents=(10.0, 160.0, 60.0))
    fin.apply_translation((250.0, -180.0, 230.0))
    both = trimesh.util.concatenate([box, fin])
    return body_from_arrays(np.asarray(both.vertices), np.asarray(both.faces))


BODY = _long_box()
NEAR_Y = (-20.0, -60.0, -100.0, -140.0, -180.0, -220.0)
"""The top MPs near the XOZ plane, on the left arm's side of it."""


def _mps() -> MPSet:
    records = []
    for k, x in enumerate((-200.0, 200.0)):
        for z in (60.0, 140.0):
            records.append(mp(f"LF{k}{z:.0f}", (x, -1000.0, z), (0, -1, 0)))
            records.append(mp(f"RF{k}{z:.0f}", (x, 1000.0, z), (0, 1, 0)))
        for y in (-800.0, -700.0, 700.0, 800.0):
            records.append(mp(f"T{k}{y:+.0f}", (x, y, 200.0), (0, 0, 1)))
    records += [mp(f"N{y:+.0f}", (0.0, y, 200.0), (0, 0, 1)) for y in NEAR_Y]
    # either side of the fin: the way over it leans towards the plane (n_i + n_j)
    records += [mp(f"N{x:.0f}S", (x, -180.0, 200.0), (0, 0.6, 0.8)) for x in (220.0, 280.0)]
    return MPSet(records)


MPS = _mps()
CONFIG = PlanConfig.from_dict({"cell": {"preset": "two-arms", "standoff": 300.0}})
assert CONFIG.cell is not None
MACHINES = place_machines(CONFIG.cell, BODY.bounds)
CHECKER = CollisionChecker(BODY, CONFIG)


def _arm(side: int, offset: float) -> tuple[PlanConfig, MPSet, CollisionChecker]:
    """Machine ``side``'s configuration, MPs and checker with the plane at ``offset``."""
    assert CONFIG.cell is not None
    cfg = machine_config(CONFIG, MACHINES[side], keep_out(CONFIG.cell, side, offset))
    y = MPS.positions[:, 1]
    mine = (y < offset) if side == 0 else (y >= offset)
    return cfg, MPSet([m for m, here in zip(MPS, mine, strict=True) if here]), \
        CHECKER.for_machine(cfg)


def _matrix(side: int, offset: float, memo: MatrixMemo | None = None) -> TimeMatrix:
    cfg, mps, checker = _arm(side, offset)
    tm = build_time_matrix(checker, mps, cfg, workers=1, memo=memo)
    if memo is not None:  # as plan_machine records it
        memo.record(cfg, head_frame(cfg.machine, mps.normals).ram,
                    [HOME_ID, *(m.id for m in mps)], tm.points, tm.poses, tm.paths,
                    np.ones(tm.times.shape, dtype=bool))
    return tm


def _entries(tm: TimeMatrix) -> dict[tuple[str, str], tuple[float, bytes]]:
    """Every pair's translation time and dummy points, by node name."""
    ids = [HOME_ID, *(f"{p}" for p in range(len(tm.points) - 1))]
    out = {}
    for i in range(len(tm.points)):
        for j in range(i + 1, len(tm.points)):
            path = tm.paths.get((i, j))
            out[(ids[i], ids[j])] = (float(tm.translation[i, j]),
                                     b"" if path is None else path.dummies.tobytes())
    return out


def _same_matrix(a: TimeMatrix, b: TimeMatrix) -> None:
    np.testing.assert_array_equal(a.translation, b.translation)
    np.testing.assert_array_equal(a.angles, b.angles)
    assert [p.reason for p in a.poses] == [p.reason for p in b.poses]
    assert _entries(a) == _entries(b)


def test_a_later_split_computes_only_the_moved_mps_legs_when_the_rest_lie_far_from_the_plane(
        ) -> None:
    """The plane moves from 0 to -250 mm: the six near top MPs go to the right arm. Every
    other MP lies farther from both planes than any part or dummy point reaches, so the left
    arm computes nothing again and the right arm only the legs with a moved MP, and both
    matrices equal those built from nothing."""
    memos = [MatrixMemo(), MatrixMemo()]
    for side in (0, 1):
        first = _matrix(side, 0.0, memos[side])
        assert first.stats.reused_pairs == 0 and first.stats.reused_poses == 0
    old_right = len(_arm(1, 0.0)[1])
    cfg, right, _ = _arm(1, -250.0)
    far = [m for m in right if not m.id.startswith("N")]
    assert len(far) == old_right and len(right) == old_right + len(NEAR_Y) + 2
    half = CONFIG.cell.plane_gap / 2  # type: ignore[union-attr]
    reach = part_reach(cfg) + cfg.max_steps * cfg.dummy_step + cfg.clearance
    assert min(m.position[1] for m in far) - (-250.0 + half) > reach  # the premise
    stays = [m for m in _arm(0, -250.0)[1]]
    assert (-250.0 - half) - max(m.position[1] for m in stays) > reach

    left = _matrix(0, -250.0, memos[0])
    assert left.stats.pairs == 0 and left.stats.reused_poses == len(left.poses)
    assert left.stats.reused_pairs == left.stats.all_pairs
    _same_matrix(left, _matrix(0, -250.0))

    later = _matrix(1, -250.0, memos[1])
    usable = later.accessible
    moved = np.array([False] + [m.id.startswith("N") for m in right])
    assert usable[moved].sum() == len(NEAR_Y) + 2  # the right arm reaches every moved MP
    with_moved = sum(1 for i in range(len(usable)) for j in range(i + 1, len(usable))
                     if usable[i] and usable[j] and (moved[i] or moved[j]))
    assert later.stats.pairs == with_moved
    assert later.stats.reused_pairs == later.stats.all_pairs - with_moved
    assert later.stats.reused_poses == old_right
    _same_matrix(later, _matrix(1, -250.0))


@pytest.mark.parametrize("offsets", [(0.0, -250.0, -120.0, -60.0, -160.0)])
def test_splits_near_the_moved_mps_give_the_matrix_built_from_nothing(
        offsets: tuple[float, ...]) -> None:
    """The plane walks back and forth through the near MPs, each arm's memo kept from split
    to split: near the plane the keep-out changes the legs of MPs that stay (so a memo that
    kept every leg would be wrong), and each matrix still equals the one built from nothing."""
    memos = [MatrixMemo(), MatrixMemo()]
    changed = False
    for k, offset in enumerate(offsets):
        for side in (0, 1):
            fresh = _matrix(side, offset)
            _same_matrix(_matrix(side, offset, memos[side]), fresh)
            if k:
                before = _matrix(side, offsets[k - 1])
                stay = set(_arm(side, offset)[1].ids) & set(_arm(side, offsets[k - 1])[1].ids)
                changed |= _differs_on(before, _arm(side, offsets[k - 1])[1], fresh,
                                       _arm(side, offset)[1], stay)
    assert changed, "no leg of an MP that stayed changed: the scene tests nothing"


def _differs_on(a: TimeMatrix, a_mps: MPSet, b: TimeMatrix, b_mps: MPSet,
                ids: set[str]) -> bool:
    """True when some pair of ``ids`` has another translation time in ``a`` than in ``b``."""
    ia = {m.id: k + 1 for k, m in enumerate(a_mps)}
    ib = {m.id: k + 1 for k, m in enumerate(b_mps)}
    names = sorted(ids)
    return any(a.translation[ia[x], ia[y]] != b.translation[ib[x], ib[y]]
               for x in names for y in names if x < y)


def _memo(path: LocalPath | None, offset: float) -> tuple[MatrixMemo, PlanConfig]:
    """A memo holding one leg from A (0, -50, 205) to B (0, 50, 205)... found with the left
    arm's keep-out at ``offset``."""
    cfg = machine_config(CONFIG, MACHINES[0], keep_out(CONFIG.cell, 0, offset))  # type: ignore[arg-type]
    memo = MatrixMemo()
    memo.record(cfg, np.array([0.0, -1.0, 0.0]), [HOME_ID, "A", "B"],
                np.array([[0.0, -900.0, 500.0], [0.0, -300.0, 205.0], [0.0, -200.0, 205.0]]),
                [Pose((0.0, 0.0), 0.0), Pose((0.0, 0.0), 0.0)],
                {} if path is None else {(1, 2): path},
                np.array([[True, False, False], [False, True, True], [False, True, True]]))
    return memo, cfg


QA, QB = np.array([0.0, -300.0, 205.0]), np.array([0.0, -200.0, 205.0])
OVER = LocalPath(np.array([[0.0, -250.0, 235.0]]), 120.0, PathRule.RULE1, -1, 3)
ASIDE = LocalPath(np.array([[0.0, -150.0, 205.0]]), 120.0, PathRule.RULE1, -1, 3)


@pytest.mark.parametrize(("path", "was", "now", "kept"), [
    (OVER, 0.0, 0.0, True),           # the same keep-out
    (OVER, 0.0, -150.0, True),        # tighter, the path keeps D0 from the new plane
    (ASIDE, 0.0, -150.0, False),      # tighter, its dummy point lies beyond the new plane
    (None, 0.0, -150.0, True),        # tighter: what was blocked stays blocked
    (None, -150.0, 0.0, False),       # looser, near the old plane: it may be free now
    (OVER, -150.0, 0.0, False),       # looser: a shorter candidate may be free now
    (LocalPath(np.empty((0, 3)), 100.0), -150.0, 0.0, True),  # looser: straight stays free
    (OVER, 500.0, 600.0, True),       # looser, far from the old plane: it changed nothing
])
def test_a_leg_is_kept_only_where_the_keep_outs_move_cannot_change_the_search(
        path: LocalPath | None, was: float, now: float, kept: bool) -> None:
    """The rules, case by case (the left arm's keep-out is y > offset - 10)."""
    memo, _ = _memo(path, was)
    cfg = machine_config(CONFIG, MACHINES[0], keep_out(CONFIG.cell, 0, now))  # type: ignore[arg-type]
    ok, found = memo.leg("A", "B", QA, QB, cfg)
    assert ok is kept
    back_ok, back = memo.leg("B", "A", QB, QA, cfg)
    assert back_ok is kept
    if kept and path is not None:
        assert found is not None and back is not None
        np.testing.assert_array_equal(back.dummies, found.dummies[::-1])


def test_a_memo_of_other_settings_serves_no_matrix() -> None:
    """Another clearance (or machine) means other legs: the memo is not read."""
    memo, cfg = _memo(OVER, 0.0)
    assert memo.serves(cfg)
    assert not memo.serves(cfg.model_copy(update={"clearance": 5.0}))
    other = machine_config(CONFIG, MACHINES[1], keep_out(CONFIG.cell, 1, 0.0))  # type: ignore[arg-type]
    assert not memo.serves(other)
