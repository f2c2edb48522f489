"""Sequencing solvers on TSPLIB instances with proven optima, and on small A_inf cases."""

from __future__ import annotations

import csv
from pathlib import Path

import numpy as np
import pytest

from planner.io.tsplib import read_tsplib
from planner.sequencing import (
    FirstOf,
    GAParams,
    MaxIterations,
    MaxRuntime,
    NoImprovement,
    SAParams,
    TourProblem,
    lower_bound,
    solve,
    tour_cost,
)

TSPLIB = Path(__file__).resolve().parents[4] / "shared/data/tsplib"
OPTIMA = ({r["name"]: (r["type"], int(r["optimum"]))
           for r in csv.DictReader((TSPLIB / "optima.csv").open())}
          if (TSPLIB / "optima.csv").is_file() else {})
needs_tsplib = pytest.mark.skipif(not OPTIMA, reason="shared TSPLIB data not present")


def _load(name: str) -> TourProblem:
    kind = OPTIMA[name][0]
    _, costs = read_tsplib(TSPLIB / f"{name}.{'atsp' if kind == 'ATSP' else 'tsp'}")
    return TourProblem(costs.astype(float))


@needs_tsplib
@pytest.mark.parametrize("name", sorted(OPTIMA))
def test_default_solver_reaches_the_optimum_or_stays_within_1_percent(name: str) -> None:
    """Small instances (up to 200 nodes) solve to the proven optimum, the others within 1%;
    the reported cost is the cost recomputed from the tour, and no node is visited twice.

    The budget, 1.5 s, is about four times what the slowest of them needs on a quiet core
    here: ftv170 reaches its optimum in 0.4 s (0.1% above it after 0.3 s), every instance
    over 200 nodes is within 0.15% of its optimum after 0.3 s."""
    problem = _load(name)
    opt = OPTIMA[name][1]
    result = solve(problem, "default", FirstOf(MaxRuntime(1.5), NoImprovement(0)))
    assert sorted(result.tour.tolist()) == list(range(problem.size))
    assert result.cost == tour_cost(result.tour, problem.costs)
    limit = opt if problem.size <= 200 else opt * 1.01
    assert opt <= result.cost <= limit


@needs_tsplib
def test_opt_tours_in_the_files_cost_the_listed_optimum() -> None:
    """The TSPLIB reader's distances reproduce every bundled optimal tour's cost."""
    for path in sorted(TSPLIB.glob("*.opt.tour")):
        name = path.name.removesuffix(".opt.tour")
        problem = _load(name)
        body = path.read_text().split("TOUR_SECTION")[1].split()
        tour = [int(x) - 1 for x in body if x.lstrip("-").isdigit() and int(x) > 0]
        assert tour_cost(tour[: problem.size], problem.costs) == OPTIMA[name][1], name


@needs_tsplib
@pytest.mark.parametrize("name", ["kroA100", "ftv70", "gr120"])
def test_lower_bound_never_exceeds_the_optimum(name: str) -> None:
    """Held-Karp (symmetric) and assignment (asymmetric) bounds stay below the optimum,
    and the Held-Karp bound comes within 3% of it."""
    problem = _load(name)
    opt = OPTIMA[name][1]
    bound = lower_bound(problem, upper=opt)
    assert bound <= opt + 1e-6
    if problem.symmetric:
        assert bound >= 0.97 * opt


def _random(n: int, seed: int, asymmetric: bool = False) -> TourProblem:
    rng = np.random.default_rng(seed)
    xy = rng.random((n, 2)) * 1000
    c = np.linalg.norm(xy[:, None] - xy[None], axis=2)
    if asymmetric:
        c = c + rng.random((n, n)) * 50
    return TourProblem(c)


@pytest.mark.parametrize("solver", ["sa", "ga", "aco"])
def test_same_seed_same_tour_for_the_papers_methods(solver: str) -> None:
    """With an iteration budget, the same seed gives the same tour, another seed may not."""
    problem = _random(40, 1)
    a = solve(problem, solver, MaxIterations(30), seed=5)
    b = solve(problem, solver, MaxIterations(30), seed=5)
    assert np.array_equal(a.tour, b.tour) and a.cost == b.cost and a.iterations == 30


def test_ga_population_is_honoured() -> None:
    """Seeded alike, the default 100 start tours begin with the 2 of ``population=2``, so the
    default GA's first best cost is strictly lower (equal if the parameter were ignored)."""
    problem = _random(40, 4)
    small = solve(problem, "ga", MaxIterations(1), seed=3,
                  params=GAParams(population=2, elite=1))
    default = solve(problem, "ga", MaxIterations(1), seed=3)
    assert default.history[0][1] < small.history[0][1]


def test_sa_params_object_and_mapping_agree_and_cooling_changes_the_tour() -> None:
    """``SAParams(cooling=0.5)`` and ``{"cooling": 0.5}`` give the same tour; with the default
    cooling (0.98) the same seed ends elsewhere."""
    problem = _random(40, 5)
    a = solve(problem, "sa", MaxIterations(30), seed=1, params=SAParams(cooling=0.5))
    b = solve(problem, "sa", MaxIterations(30), seed=1, params={"cooling": 0.5})
    c = solve(problem, "sa", MaxIterations(30), seed=1)
    assert np.array_equal(a.tour, b.tour) and a.cost == b.cost
    assert a.cost != c.cost


def test_default_solver_is_repeatable_once_converged() -> None:
    """Run twice to convergence, the default solver returns the same tour."""
    problem = _random(60, 2)
    a = solve(problem, "default", FirstOf(MaxRuntime(5.0), NoImprovement(0)))
    b = solve(problem, "default", FirstOf(MaxRuntime(5.0), NoImprovement(0)))
    assert a.cost == b.cost


@pytest.mark.parametrize("solver", ["default", "sa", "ga", "aco"])
def test_every_solver_starts_at_home_and_visits_each_node_once(solver: str) -> None:
    """Tours start at the start node and are permutations, on asymmetric costs too."""
    problem = TourProblem(_random(30, 3, asymmetric=True).costs, start=7)
    result = solve(problem, solver, MaxIterations(20))
    assert result.tour[0] == 7
    assert sorted(result.tour.tolist()) == list(range(30))


@pytest.mark.parametrize("solver", ["default", "sa", "ga", "aco"])
def test_a_inf_legs_are_avoided_when_a_finite_tour_exists(solver: str) -> None:
    """Forbidding most legs but leaving a finite tour: every solver's tour is finite."""
    n = 12
    c = np.full((n, n), np.inf)
    ring = np.arange(n)
    c[ring, np.roll(ring, -1)] = 1.0
    c[np.roll(ring, -1), ring] = 1.0
    c[0, 6] = c[6, 0] = 3.0
    result = solve(TourProblem(c), solver, FirstOf(MaxIterations(300), MaxRuntime(5.0)))
    assert result.is_feasible() and result.cost == n


def test_no_finite_tour_is_reported_with_the_groups_that_cannot_be_joined() -> None:
    """Two islands of nodes: the tour is infeasible and the components name the islands."""
    c = np.full((6, 6), np.inf)
    for group in ([0, 1, 2], [3, 4, 5]):
        for i in group:
            for j in group:
                c[i, j] = 1.0
    problem = TourProblem(c)
    result = solve(problem, "default", MaxRuntime(1.0))
    assert not result.is_feasible()
    assert [g.tolist() for g in problem.components()] == [[0, 1, 2], [3, 4, 5]]


def test_stopping_criteria_refuse_negative_budgets() -> None:
    """Bad budgets are refused with a clear error."""
    for make in (MaxRuntime, MaxIterations, NoImprovement):
        with pytest.raises(ValueError, match=">= 0"):
            make(-1)
    with pytest.raises(ValueError, match="unknown solver"):
        solve(_random(5, 0), "lkh")


def _sparse_instances(count: int, n: int = 8) -> list[np.ndarray]:
    """Random asymmetric and symmetric instances with about 45% A_inf legs."""
    rng = np.random.default_rng(0)
    out = []
    for k in range(count):
        c = rng.uniform(1, 100, (n, n))
        mask = rng.random((n, n)) < 0.45
        if k % 2 == 0:
            c, mask = (c + c.T) / 2, mask | mask.T
        c[mask] = np.inf
        np.fill_diagonal(c, 0)
        out.append(c)
    return out


def _brute_force(c: np.ndarray) -> tuple[float, tuple[int, ...]]:
    """The optimum over every tour from node 0 (enumeration, independent of the solvers)."""
    import itertools
    best: tuple[float, tuple[int, ...]] = (np.inf, ())
    for rest in itertools.permutations(range(1, len(c))):
        t = (0, *rest)
        cost = float(sum(c[a, b] for a, b in zip(t, (*t[1:], 0), strict=True)))
        best = min(best, (cost, t))
    return best


def test_the_default_solver_finds_the_finite_optimum_where_a_2x_penalty_prefers_a_inf() -> None:
    """On 8-node instances with a finite optimum, the default solver returns that optimum.
    Among them are instances where, under the old integer legs (A_inf twice the longest leg,
    and through the asymmetric rewrite's offset and 16-bit cap only about 1.3 times), a tour
    with an A_inf leg is cheaper than every finite tour: the case that made the solver
    report "infeasible" (39 of 197 such instances before the fix)."""
    from planner.sequencing.solvers import _LIMIT, _integer_costs
    checked = counterexamples = 0
    for c in _sparse_instances(80):
        best, _ = _brute_force(c)
        if not np.isfinite(best):
            continue
        checked += 1
        problem = TourProblem(c)
        old = _integer_costs(c, problem).astype(float)
        if not problem.symmetric:  # what the old rewrite gave fast-tsp: legs offset, capped
            old = np.minimum(old + 2 * _LIMIT + 1, 65534)
            np.fill_diagonal(old, 0)
        _, old_tour = _brute_force(old)
        legs = zip(old_tour, (*old_tour[1:], 0), strict=True)
        counterexamples += any(not np.isfinite(c[a, b]) for a, b in legs)
        got = solve(TourProblem(c), "default", MaxIterations(1))
        assert got.is_feasible() and got.cost == pytest.approx(best, rel=1e-9)
    assert checked >= 30 and counterexamples >= 3


def test_a_bound_out_of_time_says_so_and_stays_below_the_tour() -> None:
    """With no time at all the Held-Karp search stops after its first block (a few ms) and
    marks the bound incomplete; with time it converges (complete) to a tighter bound. Both
    stay below a tour the solver found, and the block-wise search gives the unbudgeted
    bound."""
    from planner.sequencing import tour_bound
    from planner.sequencing.bound import BLOCK_WORK

    problem = _random(300, 5)
    tour = solve(problem, stop=MaxRuntime(2.0))
    none = tour_bound(problem, upper=tour.cost, seconds=0.0)
    full = tour_bound(problem, upper=tour.cost)
    assert not none.complete and none.iterations == BLOCK_WORK // 300**2
    assert full.complete and full.iterations > 0
    assert none.value <= full.value <= tour.cost + 1e-6
    assert full.value >= 0.97 * tour.cost
    assert full.value == lower_bound(problem, upper=tour.cost)
