"""One entry point for every sequencing method: ``solve(problem, solver, stop, seed)``."""

from __future__ import annotations

import time
from collections.abc import Callable
from typing import Any

import fast_tsp
import numpy as np
import numpy.typing as npt

from planner.tsp import metaheuristics as mh
from planner.tsp.problem import TourProblem, tour_cost
from planner.tsp.result import SolveResult, Status
from planner.tsp.stop import FirstOf, MaxIterations, MaxRuntime, NoImprovement, StoppingCriterion

FloatArray = npt.NDArray[np.float64]
IntArray = npt.NDArray[np.int64]
Params = dict[str, Any]
_Run = Callable[[TourProblem, FloatArray, StoppingCriterion, int, Params],
                tuple[IntArray, int, list[tuple[float, float]]]]


def solve(problem: TourProblem, solver: str = "default", stop: StoppingCriterion | None = None,
          seed: int = 0, params: Params | None = None) -> SolveResult:
    """Find a short tour from the start node through every node and back.

    Parameters
    ----------
    problem : TourProblem
    solver : {"default", "sa", "ga", "aco"}
        ``default`` is a Lin-Kernighan local search (fast-tsp), far better than
        the paper's methods ``sa`` (simulated annealing), ``ga`` (genetic
        algorithm) and ``aco`` (ant colony optimisation).
    stop : StoppingCriterion, optional
        Defaults to 10 s of runtime.
    seed : int
        Seeds the paper's methods; the default solver takes no seed (its runs
        agree whenever it converges within the budget).
    params : dict, optional
        Method parameters (see each method's defaults in :data:`SOLVERS`).

    Returns
    -------
    SolveResult
        The tour starts at ``problem.start``; ``cost`` is recomputed from the
        tour on the original costs.
    """
    if solver not in SOLVERS:
        raise ValueError(f"unknown solver {solver!r}; choose from {sorted(SOLVERS)}")
    stop = stop or MaxRuntime(10.0)
    t0 = time.perf_counter()
    if problem.size <= 3:
        tour, iterations = np.arange(problem.size, dtype=np.int64), 0
        history: list[tuple[float, float]] = []
    else:
        run, defaults = SOLVERS[solver]
        tour, iterations, history = run(problem, problem.penalised(), stop, seed,
                                        {**defaults, **(params or {})})
    tour = problem.rotate(tour)
    cost = tour_cost(tour, problem.costs)
    status = Status.FEASIBLE if np.isfinite(cost) else Status.INFEASIBLE
    return SolveResult(tour, cost, status, iterations, time.perf_counter() - t0, solver, history)


# --- the default: fast-tsp's Lin-Kernighan search -----------------------------------------

_LIMIT = 20000  # largest scaled finite leg; A_inf legs get twice that


def _integer_costs(c: FloatArray, problem: TourProblem) -> npt.NDArray[np.int64]:
    """Scale legs to integers for fast-tsp (at most 65535): the longest finite leg maps
    to 20000, A_inf legs to 40000."""
    finite = np.isfinite(problem.costs)
    top = max(problem.finite_max, 1e-9)
    scaled = np.rint(np.minimum(c, top) * (_LIMIT / top)).astype(np.int64)
    scaled[~finite] = 2 * _LIMIT
    np.fill_diagonal(scaled, 0)
    return scaled


def _budget(stop: StoppingCriterion) -> tuple[float, bool]:
    """fast-tsp takes a time budget: MaxRuntime gives it; the other criteria ask it to
    stop once it converges."""
    parts = stop.criteria if isinstance(stop, FirstOf) else (stop,)
    seconds = [p.seconds for p in parts if isinstance(p, MaxRuntime)]
    converge = any(isinstance(p, MaxIterations | NoImprovement) for p in parts)
    return (min(seconds) if seconds else float("inf")), converge or not seconds


def _run_default(problem: TourProblem, c: FloatArray, stop: StoppingCriterion, seed: int,
                 params: Params) -> tuple[IntArray, int, list[tuple[float, float]]]:
    seconds, converge = _budget(stop)
    d = _integer_costs(c, problem)
    n = problem.size
    threads = params.get("threads", 1)
    if problem.symmetric:
        tour = np.array(fast_tsp.find_tour(d, duration_seconds=seconds, max_threads=threads,
                                           stop_when_converged=converge), dtype=np.int64)
        return tour, 1, []
    # Jonker-Volgenant: node i and its twin n + i, tied by a free edge; leg i -> j is the
    # edge (i, n + j), offset by M so that every tour uses all the free edges.
    big = 65535
    m = 2 * _LIMIT + 1
    sym = np.full((2 * n, 2 * n), big, dtype=np.int64)
    sym[:n, n:] = np.minimum(d + m, big - 1)
    sym[n:, :n] = sym[:n, n:].T
    sym[np.arange(n), n + np.arange(n)] = 0
    sym[n + np.arange(n), np.arange(n)] = 0
    np.fill_diagonal(sym, 0)
    sym = np.minimum(sym, big)
    t = np.array(fast_tsp.find_tour(sym, duration_seconds=seconds, max_threads=threads,
                                    stop_when_converged=converge), dtype=np.int64)
    t = np.roll(t, -int(np.flatnonzero(t == 0)[0]))
    if t[1] - n != t[2]:  # walk the cycle the other way: i, twin of the next, next
        t = np.roll(t[::-1], 1)
    tour = t[::2]
    if not np.array_equal(t[1::2] - n, np.roll(tour, -1)):
        raise RuntimeError("the symmetric rewrite returned a tour that skips a twin edge")
    return tour, 1, []


# --- the paper's methods ----------------------------------------------------------------------

def _history_loop(step: Callable[[int], float], stop: StoppingCriterion,
                  first: float) -> tuple[int, list[tuple[float, float]]]:
    t0 = time.perf_counter()
    best, history, it = first, [(0.0, first)], 0
    while not stop(best):
        cost = step(it)
        it += 1
        if cost < best - 1e-9:
            best = cost
            history.append((time.perf_counter() - t0, best))
    return it, history


def _start_tour(problem: TourProblem, rng: np.random.Generator) -> IntArray:
    rest = np.array([i for i in range(problem.size) if i != problem.start], dtype=np.int64)
    return np.concatenate([[problem.start], rng.permutation(rest)]).astype(np.int64)


def _run_sa(problem: TourProblem, c: FloatArray, stop: StoppingCriterion, seed: int,
            params: Params) -> tuple[IntArray, int, list[tuple[float, float]]]:
    rng = np.random.default_rng(seed)
    tour = _start_tour(problem, rng)
    cost = mh.cycle_cost(tour, c)
    best = tour.copy()
    state = {"cost": cost, "best": cost, "t": float(params["t0_fraction"]) * cost / problem.size}
    moves = int(params["moves_per_temperature"]) * problem.size
    sym = problem.symmetric

    def step(it: int) -> float:
        state["cost"], state["best"] = mh.anneal_epoch(
            tour, state["cost"], best, state["best"], c, state["t"], moves, sym,
            seed * 1_000_003 + it)
        state["t"] = max(state["t"] * float(params["cooling"]), 1e-12)
        return state["best"]

    it, history = _history_loop(step, stop, cost)
    return best, it, history


def _run_ga(problem: TourProblem, c: FloatArray, stop: StoppingCriterion, seed: int,
            params: Params) -> tuple[IntArray, int, list[tuple[float, float]]]:
    rng = np.random.default_rng(seed)
    size = int(params["population"])
    pop = np.array([_start_tour(problem, rng) for _ in range(size)])
    costs = np.array([mh.cycle_cost(p, c) for p in pop])

    def step(it: int) -> float:
        mh.genetic_generation(pop, costs, c, float(params["mutation"]),
                              int(params["tournament"]), int(params["elite"]),
                              seed * 1_000_003 + it)
        return float(costs.min())

    it, history = _history_loop(step, stop, float(costs.min()))
    return pop[int(np.argmin(costs))].copy(), it, history


def _run_aco(problem: TourProblem, c: FloatArray, stop: StoppingCriterion, seed: int,
             params: Params) -> tuple[IntArray, int, list[tuple[float, float]]]:
    rng = np.random.default_rng(seed)
    best = _start_tour(problem, rng)
    state = {"best": mh.cycle_cost(best, c)}
    eta = 1.0 / (c + 1e-9 * max(problem.finite_max, 1.0))
    pher = np.full_like(c, problem.size / state["best"])

    def step(it: int) -> float:
        state["best"] = mh.colony_iteration(
            pher, eta, c, int(params["ants"]), float(params["alpha"]), float(params["beta"]),
            float(params["evaporation"]), problem.start, best, state["best"],
            seed * 1_000_003 + it)
        return state["best"]

    it, history = _history_loop(step, stop, state["best"])
    return best, it, history


SOLVERS: dict[str, tuple[_Run, Params]] = {
    "default": (_run_default, {"threads": 1}),
    "sa": (_run_sa, {"t0_fraction": 1.0, "cooling": 0.98, "moves_per_temperature": 20}),
    "ga": (_run_ga, {"population": 100, "mutation": 0.3, "tournament": 3, "elite": 2}),
    "aco": (_run_aco, {"ants": 20, "alpha": 1.0, "beta": 3.0, "evaporation": 0.1}),
}
"""Each solver's run function and default parameters."""
