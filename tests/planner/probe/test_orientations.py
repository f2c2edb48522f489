"""Head orientations chosen with the sequence: the cover, the exact assignment."""

from __future__ import annotations

import itertools

import numpy as np
import pytest

from planner.probe.head import index_grid, rotation_time, stylus_direction
from planner.probe.orientations import assign_orientations, cone_cover
from planner.probe.pose import Pose
from tests.scenes import bridge_config

CFG = bridge_config()


def _total(tour_angles: list[tuple[float, float]], home: tuple[float, float]) -> float:
    stops = [home, *tour_angles, home]
    return float(sum(rotation_time(np.array(a), np.array(b), CFG)
                     for a, b in itertools.pairwise(stops)))


def test_the_assignment_is_the_cheapest_of_every_combination() -> None:
    """On random tours of 5 MPs with 3 candidates each, the dynamic programme's rotation
    time equals the best of all 243 combinations (enumerated)."""
    rng = np.random.default_rng(1)
    grid = index_grid(CFG.probe)
    for _ in range(20):
        choices = [[Pose((float(a), float(b)), 0.0) for a, b in grid[rng.choice(len(grid), 3)]]
                   for _ in range(5)]
        tour = [0, 3, 1, 5, 2, 4]
        picks = assign_orientations(tour, choices, (0.0, 0.0), CFG)
        got = _total([choices[v - 1][k].angles for v, k in zip(tour[1:], picks, strict=True)],
                     (0.0, 0.0))
        best = min(_total([choices[v - 1][k].angles for v, k in zip(tour[1:], combo,
                                                                        strict=True)],
                          (0.0, 0.0))
                   for combo in itertools.product(range(3), repeat=5))
        assert got == best


def test_one_shared_orientation_is_chosen_over_alternating_ones() -> None:
    """Two MPs that each could take A30B0 or their own closer orientation: the assignment
    takes the shared one for both (one rotation out and back instead of three)."""
    shared = Pose((30.0, 0.0), 10.0)
    choices = [[Pose((37.5, 90.0), 0.0), shared], [Pose((37.5, -90.0), 0.0), shared]]
    assert assign_orientations([0, 1, 2], choices, (30.0, 0.0), CFG) == [1, 1]


def test_the_cover_serves_every_mp_within_the_touch_limit() -> None:
    """Every normal that some grid orientation serves within 45 deg is served by one of the
    cover's orientations, and the cover is far smaller than the grid."""
    rng = np.random.default_rng(2)
    normals = rng.normal(size=(300, 3))
    normals /= np.linalg.norm(normals, axis=1, keepdims=True)
    dirs = stylus_direction(index_grid(CFG.probe))
    cover = cone_cover(normals, dirs, 45.0)
    cos = np.cos(np.radians(45.0)) - 1e-9
    servable = ((-normals @ dirs.T) >= cos).any(axis=1)
    served = ((-normals @ dirs[cover].T) >= cos).any(axis=1)
    assert np.array_equal(served, servable)
    assert 0 < len(cover) <= 12 < len(dirs)


def test_joint_orientations_share_one_direction_where_the_fixed_rule_alternates() -> None:
    """MPs whose normals lean 25 deg alternately to either side: the fixed rule takes each
    one's closest orientation and turns the head between every pair; chosen with the
    sequence, one vertical orientation serves all of them. Same MPs, fewer rotations, less
    time, and the verifier finds no contact in either plan. The summary shows the price:
    every touch then leans 25 deg (the 15-30 band), where the fixed rule's lean least."""
    from planner.pipeline import Problem, plan
    from planner.points import MPSet
    from planner.sequencing import MaxIterations
    from tests.scenes import mp, sheet

    s, c = np.sin(np.radians(25)), np.cos(np.radians(25))
    mps = MPSet([mp(f"M{k}", (40.0 + 40 * k, 40.0 + 30 * (k % 2), 0.0),
                    (0.0, s if k % 2 else -s, c)) for k in range(8)])
    got = {}
    for mode in ("fixed", "joint"):
        config = bridge_config(home=(200.0, 100.0, 400.0), orientations=mode)
        got[mode] = plan(Problem(sheet(400.0), mps), config, stop=MaxIterations(20), workers=1)
    fixed, joint = got["fixed"].plan.summary, got["joint"].plan.summary
    assert sorted(got["joint"].plan.sequence) == sorted(got["fixed"].plan.sequence)
    assert fixed.measured == joint.measured == 8
    assert fixed.rotations >= 3 and joint.rotations < fixed.rotations
    assert joint.probe_directions < fixed.probe_directions
    assert joint.total_time < fixed.total_time
    assert got["joint"].verification["contacts"] == got["fixed"].verification["contacts"] == []
    assert got["joint"].matrix_stats["orientation_palette"] >= 1
    assert joint.touch_angles == {"15-30": 8}
    assert joint.touch_angle_max == pytest.approx(25.0)
    assert fixed.touch_angle_mean < joint.touch_angle_mean


def test_the_optimistic_matrix_takes_each_pairs_least_rotation() -> None:
    """Every entry is the least rotation time over the two MPs' candidate pairs (the
    candidates enumerated pair by pair); home is one orientation; MPs without candidates
    are out of reach."""
    from planner.probe.orientations import least_rotation

    rng = np.random.default_rng(3)
    grid = index_grid(CFG.probe)
    choices = [[Pose((float(a), float(b)), 0.0) for a, b in grid[rng.choice(len(grid), k)]]
               for k in (1, 3, 2, 4, 3)] + [[]]
    got = least_rotation(choices, (0.0, 0.0), CFG)
    nodes = [[(0.0, 0.0)], *[[p.angles for p in c] for c in choices]]
    for i, j in itertools.product(range(len(nodes)), repeat=2):
        if i == j:
            assert got[i, j] == 0.0
        elif not nodes[i] or not nodes[j]:
            assert got[i, j] == np.inf
        else:
            want = min(float(rotation_time(np.array(a), np.array(b), CFG))
                       for a in nodes[i] for b in nodes[j])
            assert got[i, j] == want


def test_the_touch_weight_trades_a_leaning_touch_against_rotation() -> None:
    """From home at A30B0 an MP can be touched without turning but leaning 40 deg, or after
    a 7.5 deg turn (out and back: 15.6 s) square to its surface. The default small weight
    keeps the lean; at 1 s per degree the turn is cheaper; with 40 deg preferred the lean
    is free again."""
    choices = [[Pose((37.5, 0.0), 0.0), Pose((30.0, 0.0), 40.0)]]

    def pick(**kw: float) -> int:
        return assign_orientations([0, 1], choices, (30.0, 0.0), bridge_config(**kw))[0]

    assert pick() == 1
    assert pick(touch_angle_weight=1.0) == 0
    assert pick(touch_angle_weight=1.0, preferred_touch_angle=40.0) == 1


def test_a_preferred_touch_angle_beyond_the_touch_limit_is_refused() -> None:
    import pydantic
    import pytest

    with pytest.raises(pydantic.ValidationError, match="preferred_touch_angle"):
        bridge_config(preferred_touch_angle=50.0)


def _turns(tour: list[int], poses: list, home: tuple[float, float]) -> int:
    held = [home, *[poses[v - 1].angles for v in tour if v], home]
    return sum(a != b for a, b in itertools.pairwise(held))


X, Y = Pose((45.0, 90.0), 0.0), Pose((45.0, -90.0), 0.0)


def test_reinsertion_moves_an_mp_into_the_orientation_of_its_neighbours() -> None:
    """MP 4 can be measured in X or Y and was given Y between X-measured MPs: the head
    turns four times. Taken out and put back in X, it costs nothing extra: two turns."""
    from planner.sequencing.joint_moves import reinsert

    choices = [[X], [X], [X], [Y, X]]
    tour, poses = reinsert([0, 1, 4, 2, 3], [X, X, X, Y], choices, np.zeros((5, 5)),
                           (0.0, 0.0), CFG)
    assert _turns([0, 1, 4, 2, 3], [X, X, X, Y], (0.0, 0.0)) == 4
    assert poses[3] == X and _turns(tour, poses, (0.0, 0.0)) == 2
    assert sorted(tour) == [0, 1, 2, 3, 4] and tour[0] == 0


def test_a_stretch_in_one_orientation_moves_where_single_mps_cannot() -> None:
    """X X Y Y X X: moving either X MP of the last pair alone saves no turn (the other
    still needs one), so the single-MP search leaves the tour; moving the pair as a run
    joins the X stretches: three turns instead of four."""
    from planner.sequencing.joint_moves import move_runs, reinsert

    choices = [[X], [X], [Y], [Y], [X], [X]]
    start, given = [0, 1, 2, 3, 4, 5, 6], [X, X, Y, Y, X, X]
    free = np.zeros((7, 7))
    single, single_poses = reinsert(start, given, choices, free, (0.0, 0.0), CFG)
    assert _turns(single, single_poses, (0.0, 0.0)) == 4
    tour, poses = move_runs(start, given, choices, free, (0.0, 0.0), CFG)
    assert _turns(tour, poses, (0.0, 0.0)) == 3
    assert sorted(tour) == start and tour[0] == 0


def test_an_mp_measured_at_a_zero_keeps_the_b_of_its_neighbours() -> None:
    """Between two MPs at A22.5 B-165, one MP points straight along the B axis (A0): with
    only (0, 0) the head turns B through 165 deg there and back (2 x 187.8 s); offered at
    every B of the palette it is measured at A0 B-165, and the two turns are A's 22.5 deg
    (2 x 22.8 s)."""
    from planner.probe.orientations import with_held_b

    side = Pose((22.5, -165.0), 5.0)
    down = Pose((0.0, 0.0), 3.0)
    held = with_held_b([down], [-165.0, 90.0])
    assert [p.angles for p in held] == [(0.0, 0.0), (0.0, -165.0), (0.0, 90.0)]
    assert {p.angle_to_normal for p in held} == {3.0}
    home = (22.5, -165.0)
    alone = assign_orientations([0, 1, 2, 3], [[side], [down], [side]], home, CFG)
    assert alone == [0, 0, 0]
    assert _total([side.angles, down.angles, side.angles], home) == pytest.approx(2 * 187.8)
    picks = assign_orientations([0, 1, 2, 3], [[side], held, [side]], home, CFG)
    assert held[picks[1]].angles == (0.0, -165.0)
    assert _total([side.angles, (0.0, -165.0), side.angles], home) == pytest.approx(2 * 22.8)


def test_a_pose_off_a_zero_gets_no_other_b() -> None:
    """Away from A0 the B angle moves the stylus: such a pose is offered as it is."""
    from planner.probe.orientations import with_held_b

    assert with_held_b([Pose((7.5, 0.0), 1.0)], [-165.0, 90.0]) == [Pose((7.5, 0.0), 1.0)]


def _best_rotation(choices: list[list[Pose]], home: tuple[float, float]) -> float:
    """The least rotation time over every order, each priced by the exact assignment."""
    best = np.inf
    for order in itertools.permutations(range(1, len(choices) + 1)):
        tour = [0, *order]
        picks = assign_orientations(tour, choices, home, CFG)
        best = min(best, _total([choices[v - 1][k].angles for v, k in
                                 zip(order, picks, strict=True)], home))
    return best


def test_the_rotation_bound_is_what_the_head_must_sweep_and_no_tour_beats_it() -> None:
    """One MP only at A30 B90, one at A60 B-45 or A45 B-30, one with an A0 candidate (B
    free): A must reach 45 and come back (90 deg), B 90 and -30 (240 deg), with at least two
    pauses: 330.6 s. The best of all orders, each exactly assigned, turns three times along
    that sweep: 330.9 s."""
    from planner.probe.orientations import rotation_bound

    choices = [[Pose((30.0, 90.0), 0.0)], [Pose((60.0, -45.0), 0.0), Pose((45.0, -30.0), 0.0)],
               [Pose((15.0, 120.0), 0.0), Pose((0.0, 0.0), 0.0)]]
    assert rotation_bound(choices, (0.0, 0.0), CFG) == pytest.approx(330.6)
    assert _best_rotation(choices, (0.0, 0.0)) == pytest.approx(330.9)


def test_no_order_and_assignment_turns_the_head_in_less_than_the_rotation_bound() -> None:
    """Random candidate sets of 5 MPs on the index grid: the bound is never above the best
    rotation time over all 120 orders with their exact assignments."""
    from planner.probe.orientations import rotation_bound

    rng = np.random.default_rng(3)
    grid = index_grid(CFG.probe)
    for _ in range(15):
        choices = [[Pose((float(a), float(b)), 0.0)
                    for a, b in grid[rng.choice(len(grid), int(rng.integers(1, 4)))]]
                   for _ in range(5)]
        home = (0.0, 0.0)
        bound = rotation_bound(choices, home, CFG)
        assert 0.0 < bound <= _best_rotation(choices, home) + 1e-9


def test_the_direction_weight_gives_up_a_direction_only_one_mp_uses() -> None:
    """MPs 1-3 can only be measured at A45 B90; MP 4, last before home (A45 B97.5), at
    home's orientation (no lean) or at A45 B90 (leaning 20 deg, 0.2 s of touch cost). Either
    way the head turns 7.5 deg twice, so without a direction weight MP 4 keeps its own
    direction (two in all); at 1 s per direction it joins the others (one)."""
    from planner.probe.head import direction_of
    from planner.sequencing.joint_moves import reinsert

    x, own = Pose((45.0, 90.0), 0.0), Pose((45.0, 97.5), 0.0)
    lean = Pose((45.0, 90.0), 20.0)
    choices = [[x], [x], [x], [own, lean]]
    home = (45.0, 97.5)
    for weight, want in ((0.0, 2), (1.0, 1)):
        config = CFG.model_copy(update={"direction_weight": weight})
        tour, poses = reinsert([0, 1, 2, 3, 4], [x, x, x, own], choices, np.zeros((5, 5)),
                               home, config)
        assert len({direction_of(p.angles) for p in poses}) == want
        assert sorted(tour) == [0, 1, 2, 3, 4]


def test_a_zero_at_any_b_is_one_probe_direction() -> None:
    """A0 B0 and A0 B-165 point the same way; A7.5 B0 and A7.5 B90 do not."""
    from planner.probe.head import direction_of

    assert direction_of((0.0, -165.0)) == direction_of((0.0, 0.0))
    assert direction_of((7.5, 0.0)) != direction_of((7.5, 90.0))


def _random_runs(seed: int) -> tuple[list[int], list[Pose], list[list[Pose]], np.ndarray]:
    """A tour of 40 MPs in a plane, each with 1 to 3 of four orientations, given one at
    random (many short runs to move)."""
    rng = np.random.default_rng(seed)
    grid = [Pose((45.0, b), 0.0) for b in (-90.0, 0.0, 90.0, 180.0)]
    choices = [[grid[k] for k in rng.choice(4, rng.integers(1, 4), replace=False)]
               for _ in range(40)]
    given = [c[int(rng.integers(len(c)))] for c in choices]
    points = rng.uniform(0, 400, size=(41, 2))
    translation = np.linalg.norm(points[:, None] - points[None], axis=2) / 85.0
    return [0, *rng.permutation(np.arange(1, 41)).tolist()], given, choices, translation


def _tour_time(tour: list[int], poses: list[Pose], translation: np.ndarray) -> float:
    """Translation plus rotation time of ``tour`` from home (45, 0) and back."""
    return (sum(translation[a, b] for a, b in itertools.pairwise([*tour, 0]))
            + _total([poses[v - 1].angles for v in tour if v], (45.0, 0.0)))


def test_the_run_search_ends_where_no_run_move_is_cheaper() -> None:
    """After a move the scan goes on from where the run was (no restart from the tour's
    start): on random tours it still ends in a local optimum, from which one more pass
    moves nothing, and it costs no more than where it started."""
    from planner.sequencing.joint_moves import move_runs

    for seed in range(5):
        start, given, choices, translation = _random_runs(seed)
        tour, poses = move_runs(start, given, choices, translation, (45.0, 0.0), CFG,
                                passes=100)
        again, again_poses = move_runs(tour, poses, choices, translation, (45.0, 0.0), CFG,
                                       passes=1)
        assert (again, again_poses) == (tour, poses)
        assert sorted(tour) == sorted(start) and tour[0] == 0
        assert all(poses[v - 1] in choices[v - 1] for v in tour if v)
        assert (_tour_time(tour, poses, translation)
                <= _tour_time(start, given, translation) + 1e-9)


def test_the_local_searches_stop_at_their_deadline_with_the_tour_they_have() -> None:
    """A deadline already past: neither search moves anything (the tour comes back as it
    was given); without one the same tour gets cheaper."""
    import time

    from planner.sequencing.joint_moves import improve

    start, given, choices, translation = _random_runs(7)
    past = time.monotonic() - 1.0
    tour, poses = improve(start, given, choices, translation, (45.0, 0.0), CFG, past)
    assert (tour, poses) == (start, given)
    moved, _ = improve(start, given, choices, translation, (45.0, 0.0), CFG)
    assert moved != start


def test_the_palette_takes_the_covers_then_the_orientations_the_fixed_rule_gives_most() -> None:
    """Capped one above the covers' size, the palette holds every cover orientation and,
    of the fixed rule's, the one it gives three MPs, not the one it gives one."""
    from planner.machine import head_frame
    from planner.points import MPSet
    from planner.probe.orientations import COVER_LIMITS, orientation_palette
    from tests.scenes import mp

    normals = [(0.0, 0.0, 1.0), (0.0, 0.6, 0.8), (0.0, -0.6, 0.8), (0.6, 0.0, 0.8)]
    mps = MPSet([mp(f"M{k}", (10.0 * k, 0.0, 0.0), n) for k, n in enumerate(normals)])
    frame = head_frame(CFG.machine, mps.normals)
    grid = index_grid(CFG.probe)
    dirs = frame.stylus(grid)
    covers = {(float(a), float(b)) for g in COVER_LIMITS
              for a, b in grid[cone_cover(mps.normals, dirs, g * CFG.probe.max_touch_angle)]}
    popular, lonely = (52.5, 90.0), (52.5, -90.0)
    assert popular not in covers and lonely not in covers
    fixed = [Pose(popular, 0.0)] * 3 + [Pose(lonely, 0.0)]
    capped = bridge_config(orientation_palette_size=len(covers) + 1)
    got = {tuple(a) for a in orientation_palette(mps, fixed, capped, frame).tolist()}
    assert got == covers | {popular}
    whole = {tuple(a) for a in orientation_palette(mps, fixed, CFG, frame).tolist()}
    assert whole == covers | {popular, lonely}


def test_a_spent_joint_budget_keeps_the_fixed_rules_tour(monkeypatch) -> None:
    """With no time for the joint search (its share of the budget 0) the plan keeps the
    fixed rule's orientations and tour, and says no round was kept; with its budget the
    same scene's joint search finds the shared orientation."""
    from planner.pipeline import Problem, SearchBudget, plan
    from planner.points import MPSet
    from planner.sequencing import MaxRuntime
    from tests.scenes import mp, sheet

    s, c = np.sin(np.radians(25)), np.cos(np.radians(25))
    mps = MPSet([mp(f"M{k}", (40.0 + 40 * k, 40.0 + 30 * (k % 2), 0.0),
                    (0.0, s if k % 2 else -s, c)) for k in range(8)])
    config = bridge_config(home=(200.0, 100.0, 400.0))

    def planned(budget: SearchBudget) -> dict:
        return plan(Problem(sheet(400.0), mps), config, stop=MaxRuntime(0.5), workers=1,
                    budget=budget).matrix_stats

    with_time = planned(SearchBudget())
    spent = planned(SearchBudget(joint_budget_share=0.0))
    assert spent["orientation_rounds_kept"] == 0
    assert spent["tour_cost_joint_orientations"] == spent["tour_cost_fixed_orientations"]
    assert with_time["orientation_rounds_kept"] >= 1
    assert with_time["tour_cost_joint_orientations"] < with_time["tour_cost_fixed_orientations"]


def test_the_nearest_on_tour_are_each_nodes_cheapest_there_and_back_across_blocks(
        monkeypatch) -> None:
    import planner.sequencing.joint_moves as joint_moves

    monkeypatch.setattr(joint_moves, "NEAR_BLOCK", 7)  # several blocks, the last one short
    rng = np.random.default_rng(3)
    translation = rng.uniform(1.0, 100.0, (40, 40))
    np.fill_diagonal(translation, 0.0)  # each node nearest itself unless left out
    translation[5, 9] = translation[9, 5] = np.inf  # no local path either way
    nodes = rng.permutation(40)[:30]  # not every node, not in index order
    nearest = joint_moves.nearest_on_tour(translation, nodes, 4)
    assert nearest.shape == (30, 4)
    for k, v in enumerate(nodes):
        others = [int(w) for w in nodes if w != v]
        ranked = sorted(others, key=lambda w: translation[v, w] + translation[w, v])
        assert set(nearest[k].tolist()) == set(ranked[:4])


def test_a_tour_shorter_than_the_places_gives_every_other_node_and_itself_last() -> None:
    from planner.sequencing.joint_moves import nearest_on_tour

    translation = np.array([[0.0, 1.0, 5.0], [1.0, 0.0, 2.0], [5.0, 2.0, 0.0]])
    nearest = nearest_on_tour(translation, np.array([0, 1, 2]), 40)
    assert nearest.shape == (3, 3)
    assert nearest[:, -1].tolist() == [0, 1, 2]  # itself, at inf, after both others
