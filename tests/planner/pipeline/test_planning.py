"""The assembled plan, its summary, the baseline and JSON round trips."""

from __future__ import annotations

import numpy as np
import pytest

from planner.paths.assembly import Plan
from planner.pipeline import PlanResult, Problem, plan
from planner.points import MPSet
from planner.probe.touches import measuring_path
from planner.sequencing import MaxIterations
from tests.scenes import bridge_config, mp, wall_and_pocket

CFG = bridge_config(home=(100.0, 0.0, 300.0))


def _scene():
    body = wall_and_pocket()
    mps = MPSet([mp("A", (50, 0, 0), (0, 0, 1)), mp("B", (150, 0, 0), (0, 0, 1)),
                 {**mp("H", (40, -30, 0), (0, 0, 1), "hole"), "diameter": 10},
                 mp("W", (95, 0, 15), (-1, 0, 0)), mp("V", (105, 10, 15), (1, 0, 0)),
                 {**mp("Q", (140, -30, 0), (0, 0, 1), "square_slot"), "width": 8,
                  "length": 20, "ax": 1, "ay": 0, "az": 0},
                 mp("P", (175, 32, 0), (0, 0, 1))])
    return body, mps


@pytest.fixture(scope="module")
def result() -> PlanResult:
    body, mps = _scene()
    return plan(Problem(body, mps), CFG, stop=MaxIterations(50), workers=1)


def test_plan_visits_every_accessible_mp_once_and_skips_the_pocketed_one(result) -> None:
    """Each reachable MP appears once in the sequence; the one in the pocket is listed
    as inaccessible with its reason."""
    seq = result.plan.sequence
    assert sorted(seq) == ["A", "B", "H", "Q", "V", "W"]
    assert "P" in result.plan.summary.inaccessible


def test_reported_tour_cost_equals_the_cost_recomputed_from_the_moves(result) -> None:
    """Transition and rotation time summed over the moves is the tour cost."""
    s = result.plan.summary
    assert s.transition_time + s.rotation_time == pytest.approx(result.tour_cost)
    moves = result.plan.moves
    assert s.total_time == pytest.approx(sum(m.time for m in moves))
    for m in moves:
        if m.kind != "rotate":
            assert m.time == pytest.approx(m.length / CFG.speed)


def test_path_is_continuous_and_starts_and_ends_at_home(result) -> None:
    """Each move starts where the previous ended; the last ends at home. A rotation turns
    the stylus about the pivot 90 mm behind the tip, so the tip ends 90 mm from that pivot
    along the new stylus direction (bridge: (sin A sin B, -sin A cos B, -cos A))."""
    def stylus(angles):
        a, b = np.radians(angles)
        return np.array([np.sin(a) * np.sin(b), -np.sin(a) * np.cos(b), -np.cos(a)])

    moves = result.plan.moves
    assert np.allclose(moves[-1].end, CFG.home)
    pos = np.array(CFG.home)
    for m in moves:
        if m.kind == "rotate":
            pivot = pos - 90.0 * stylus(m.from_angles)
            np.testing.assert_allclose(m.end, pivot + 90.0 * stylus(m.angles), atol=1e-9)
            assert m.length == 0.0
        else:
            assert m.length == pytest.approx(float(np.linalg.norm(np.array(m.end) - pos)))
        pos = np.array(m.end)


def test_touches_follow_the_mp_types() -> None:
    """Surface: one touch; hole: hole_touches on the wall at the diameter; slot: six."""
    _, mps = _scene()
    by_id = {p.id: p for p in mps}
    path = measuring_path(by_id["A"], CFG)
    assert path.kinds.count("touch") == 1 and np.allclose(path.points[1], by_id["A"].position)
    path = measuring_path(by_id["H"], CFG)
    touches = path.points[1:][np.array(path.kinds) == "touch"]
    centre = by_id["H"].position - path.depth * by_id["H"].normal
    assert len(touches) == CFG.hole_touches
    assert np.allclose(np.linalg.norm(touches - centre, axis=1), 5.0)
    assert measuring_path(by_id["Q"], CFG).kinds.count("touch") == 6


def test_summary_counts_rotations_dummies_and_directions(result) -> None:
    """The Table 4 counts agree with the moves."""
    s = result.plan.summary
    moves = result.plan.moves
    assert s.rotations == sum(m.kind == "rotate" for m in moves)
    assert s.dummy_points == sum(m.kind == "dummy" for m in moves)
    # the touches' head angles, A0 at any B one direction; the plate (up) and the wall's two
    # faces (-x, +x) need at least two within the 45 deg touch limit
    touched = {(a, 0.0) if a == 0 else (a, b) for m in moves if m.kind == "touch"
               for a, b in [m.angles]}
    assert s.probe_directions == len(touched) >= 2
    assert s.dummy_points >= 1  # the wall lies between A and B


def test_baseline_measures_the_same_mps_and_costs_more(result) -> None:
    """The hand-programming baseline measures the same MPs and is not faster."""
    assert sorted(result.baseline.sequence) == sorted(result.plan.sequence)
    assert result.baseline.summary.total_time >= result.plan.summary.total_time - 1e-9
    rows = result.comparison()
    assert rows[-1][0] == "total inspection time (s)" and rows[-1][3] <= 0


def test_result_saves_and_loads_unchanged(tmp_path, result) -> None:
    """Everything in the result survives JSON."""
    path = tmp_path / "plan.json"
    result.save(path)
    back = PlanResult.load(path)
    assert back == result
    assert Plan.from_dict(result.plan.to_dict()) == result.plan


def test_same_seed_same_plan_with_a_seeded_solver() -> None:
    """Planning twice with simulated annealing and one seed gives the same plan."""
    body, mps = _scene()
    a = plan(Problem(body, mps), CFG, solver="sa", stop=MaxIterations(40), seed=3, workers=1)
    b = plan(Problem(body, mps), CFG, solver="sa", stop=MaxIterations(40), seed=3, workers=1)
    assert a.plan == b.plan and a.baseline == b.baseline


def test_mps_joined_only_through_home_are_measured_by_a_leg_via_home() -> None:
    """Two MPs either side of a wall too tall for k0 steps, each joined only to home above
    the wall, leave no finite tour of direct legs: the pair is joined through home's point
    (a via chain), the tour is solved again, both are measured and the plan replays clean."""
    from tests.scenes import plate_with_wall
    body = plate_with_wall(150.0)
    mps = MPSet([mp("A", (50, 0, 0), (0, 0, 1)), mp("B", (150, 0, 0), (0, 0, 1))])
    cfg = bridge_config(home=(100.0, 0.0, 400.0))
    result = plan(Problem(body, mps), cfg, stop=MaxIterations(10), workers=1)
    assert result.plan.summary.measured == 2
    assert result.matrix_stats["via"] == 1
    assert result.verification["contacts"] == []
    between = [m for m in result.plan.moves if m.mp == "B" and m.kind == "dummy"]
    assert max(m.end[2] for m in between) > 150.0  # over the wall, not through it


def test_mps_with_no_finite_tour_are_refused_naming_the_legs() -> None:
    """The same two MPs with max_local_time between the leg to home (4.7 s) and the chain
    through home (9.4 s): no finite tour, and the error names the leg between them."""
    from planner.errors import InputError
    from tests.scenes import plate_with_wall
    body = plate_with_wall(150.0)
    mps = MPSet([mp("A", (50, 0, 0), (0, 0, 1)), mp("B", (150, 0, 0), (0, 0, 1))])
    cfg = bridge_config(home=(100.0, 0.0, 400.0), max_local_time=6.0)
    with pytest.raises(InputError, match="A_inf.*(A -> B|B -> A)"):
        plan(Problem(body, mps), cfg, stop=MaxIterations(10), workers=1)


def test_the_compare_stage_reports_progress_within_each_solvers_run() -> None:
    """Four solvers of 2 s each are reported on as they go, at least every 1.5 s (it used
    to report once a solver had finished), up to 1."""
    import time

    from planner.sequencing import MaxRuntime
    body, mps = _scene()
    heard: list[tuple[float, float]] = []

    def progress(stage: str, fraction: float) -> None:
        if stage == "compare":
            heard.append((time.monotonic(), fraction))

    fixed = CFG.model_copy(update={"orientations": "fixed"})
    plan(Problem(body, mps), fixed, stop=MaxRuntime(0.2), workers=1, verify=False,
         compare_seconds=2.0, progress=progress)
    times = np.array([t for t, _ in heard])
    assert times[-1] - times[0] > 5.0, "the comparison did not run its solvers' budgets"
    assert np.diff(times).max() < 1.5, "a solver's run reported nothing"
    assert max(f for _, f in heard) == 1.0


def test_the_sequence_stage_reports_progress_while_the_solver_runs() -> None:
    """A 2 s solver budget is reported as it goes (the stage used to show 0 throughout)."""
    from planner.sequencing import MaxRuntime
    body, mps = _scene()
    seen: list[tuple[str, float]] = []
    plan(Problem(body, mps), CFG, solver="sa", stop=MaxRuntime(2.0), workers=1, verify=False,
         progress=lambda stage, f: seen.append((stage, f)))
    during = [f for stage, f in seen if stage == "sequence" and 0.0 < f < 1.0]
    assert len(during) >= 2 and during == sorted(during)
