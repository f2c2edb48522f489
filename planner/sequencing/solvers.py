"""One entry point for every sequencing method: ``solve(problem, solver, stop, seed, params)``.

:data:`SOLVERS` is the one registry of methods: a run function and a parameter class for
each :class:`~planner.sequencing.params.SolverName`.
"""

from __future__ import annotations

import time
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from typing import Any, Generic, TypeVar

import fast_tsp
import numpy as np
import numpy.typing as npt

from planner.arrays import FloatArray, IntArray
from planner.errors import InputError
from planner.sequencing import metaheuristics as mh
from planner.sequencing.params import (
    ACOParams,
    DefaultParams,
    GAParams,
    SAParams,
    SolverName,
    SolverParams,
)
from planner.sequencing.problem import TourProblem, tour_cost
from planner.sequencing.result import SolveResult, Status
from planner.sequencing.stop import (
    FirstOf,
    MaxIterations,
    MaxRuntime,
    NoImprovement,
    StoppingCriterion,
)
from planner.tolerances import tol

_Found = tuple[IntArray, int, list[tuple[float, float]]]
MIN_TEMPERATURE = 1e-12
"""SA's temperature never cools below this (s), so acceptance stays a defined exp."""
_P = TypeVar("_P", bound=SolverParams)


@dataclass(frozen=True)
class Solver(Generic[_P]):
    """A sequencing method: its run function and the class of the parameters it takes."""

    run: Callable[[TourProblem, FloatArray, StoppingCriterion, int, _P], _Found]
    """Called with the problem, its penalised costs, the stop, the seed and the parameters;
    returns the tour, the iterations and the history of best costs."""
    params: type[_P]


def solver_name(solver: SolverName | str) -> SolverName:
    """The solver called ``solver``.

    Raises
    ------
    InputError
        For a name not in :data:`SOLVERS`, listing the valid ones.
    """
    if solver not in SOLVERS:
        raise InputError("solver.name", f"unknown solver {solver!r}; choose from "
                                        f"{', '.join(sorted(SOLVERS))}")
    return SolverName(solver)


def solver_params(solver: SolverName | str,
                  params: SolverParams | Mapping[str, object] | None = None) -> SolverParams:
    """The parameters of ``solver``: its defaults, ``params`` checked, or a mapping validated.

    Raises
    ------
    InputError
        For an unknown solver, a parameter object of another solver, an unknown key or an
        out-of-range value, naming the field (``solver.params.<key>``).
    """
    cls: type[SolverParams] = SOLVERS[solver_name(solver)].params
    if params is None:
        return cls()
    if isinstance(params, SolverParams):
        if not isinstance(params, cls):
            raise InputError("solver.params", f"{type(params).__name__} are the parameters of "
                                              f"solver {params.solver.value!r}; solver "
                                              f"{cls.solver.value!r} takes {cls.__name__}")
        return params
    return cls.from_dict(params)


def solve(problem: TourProblem, solver: SolverName | str = SolverName.DEFAULT,
          stop: StoppingCriterion | None = None, seed: int = 0,
          params: SolverParams | Mapping[str, object] | None = None) -> SolveResult:
    """Find a short tour from the start node through every node and back.

    Parameters
    ----------
    problem : TourProblem
    solver : SolverName or str
        One of :data:`SOLVERS`: ``default`` is a Lin-Kernighan local search (fast-tsp), far
        better than the paper's methods ``sa`` (simulated annealing), ``ga`` (genetic
        algorithm) and ``aco`` (ant colony optimisation).
    stop : StoppingCriterion, optional
        Defaults to 10 s of runtime.
    seed : int
        Seeds the paper's methods; the default solver takes no seed (its runs
        agree whenever it converges within the budget).
    params : SolverParams or mapping, optional
        The solver's parameters (``SAParams`` for ``sa``, and so on), or a mapping
        validated into them; missing ones default.

    Returns
    -------
    SolveResult
        The tour starts at ``problem.start``; ``cost`` is recomputed from the
        tour on the original costs.

    Raises
    ------
    InputError
        For an unknown solver or bad parameters (see :func:`solver_params`).
    """
    name = solver_name(solver)
    checked = solver_params(name, params)
    stop = stop or MaxRuntime(10.0)
    t0 = time.perf_counter()
    if problem.size <= 3:
        tour, iterations = np.arange(problem.size, dtype=np.int64), 0
        history: list[tuple[float, float]] = []
    else:
        run = SOLVERS[name].run
        tour, iterations, history = run(problem, problem.penalised(), stop, seed, checked)
    tour = problem.rotate(tour)
    cost = tour_cost(tour, problem.costs)
    status = Status.FEASIBLE if np.isfinite(cost) else Status.INFEASIBLE
    return SolveResult(tour, cost, status, iterations, time.perf_counter() - t0, name.value,
                       history)


# --- the default: fast-tsp's Lin-Kernighan search -----------------------------------------

_LIMIT = 20000  # largest scaled finite leg; A_inf legs get twice that
_MAX = 65535  # fast-tsp's largest distance


def _integer_costs(c: FloatArray, problem: TourProblem, limit: int = _LIMIT,
                   penalty: int | None = None) -> npt.NDArray[np.int64]:
    """Scale legs to integers for fast-tsp (at most 65535): the longest finite leg maps
    to ``limit``, A_inf legs to ``penalty`` (default twice ``limit``)."""
    finite = np.isfinite(problem.costs)
    top = max(problem.finite_max, tol.time)
    scaled = np.rint(np.minimum(c, top) * (limit / top)).astype(np.int64)
    scaled[~finite] = 2 * limit if penalty is None else penalty
    np.fill_diagonal(scaled, 0)
    return scaled


def _provable_costs(c: FloatArray, problem: TourProblem) -> tuple[npt.NDArray[np.int64], int]:
    """Integer legs under which every finite tour is cheaper than every tour with an A_inf
    leg, and the penalty used.

    A finite tour has ``n`` legs of at most ``limit``, so it costs at most ``n * limit``;
    the penalty is one more. With fast-tsp's 16-bit distances (and the asymmetric rewrite's
    offset, which must exceed every leg and fit beside it) the finite legs get only
    ``~32766 / (n + 1)`` levels, so this is the fallback when the finer scaling returned a
    tour with an A_inf leg, not the first try.
    """
    n = problem.size
    ceiling = _MAX - 1 if problem.symmetric else (_MAX - 3) // 2
    limit = max(1, ceiling // (n + 1))
    penalty = n * limit + 1
    return _integer_costs(c, problem, limit, penalty), penalty


def _budget(stop: StoppingCriterion) -> tuple[float, bool]:
    """fast-tsp takes a time budget: MaxRuntime gives it; the other criteria ask it to
    stop once it converges."""
    parts = stop.criteria if isinstance(stop, FirstOf) else (stop,)
    seconds = [p.seconds for p in parts if isinstance(p, MaxRuntime)]
    converge = any(isinstance(p, MaxIterations | NoImprovement) for p in parts)
    return (min(seconds) if seconds else float("inf")), converge or not seconds


def _fast_tsp(d: npt.NDArray[np.int64], symmetric: bool, offset: int, seconds: float,
              converge: bool, threads: int | None) -> IntArray:
    """fast-tsp on integer legs ``d`` (n, n); an asymmetric ``d`` through the
    Jonker-Volgenant rewrite with twin edges offset by ``offset`` (more than any leg)."""
    n = len(d)
    if symmetric:
        return np.array(fast_tsp.find_tour(d, duration_seconds=seconds, max_threads=threads,
                                           stop_when_converged=converge), dtype=np.int64)
    # Jonker-Volgenant: node i and its twin n + i, tied by a free edge; leg i -> j is the
    # edge (i, n + j), offset so that every tour uses all the free edges.
    sym = np.full((2 * n, 2 * n), _MAX, dtype=np.int64)
    sym[:n, n:] = np.minimum(d + offset, _MAX - 1)
    sym[n:, :n] = sym[:n, n:].T
    sym[np.arange(n), n + np.arange(n)] = 0
    sym[n + np.arange(n), np.arange(n)] = 0
    np.fill_diagonal(sym, 0)
    t = np.array(fast_tsp.find_tour(sym, duration_seconds=seconds, max_threads=threads,
                                    stop_when_converged=converge), dtype=np.int64)
    t = np.roll(t, -int(np.flatnonzero(t == 0)[0]))
    if t[1] - n != t[2]:  # walk the cycle the other way: i, twin of the next, next
        t = np.roll(t[::-1], 1)
    tour = t[::2]
    if not np.array_equal(t[1::2] - n, np.roll(tour, -1)):
        raise RuntimeError("the symmetric rewrite returned a tour that skips a twin edge")
    return tour


def _run_default(problem: TourProblem, c: FloatArray, stop: StoppingCriterion, seed: int,
                 params: DefaultParams) -> _Found:
    """fast-tsp on finely scaled legs; when that tour takes an A_inf leg, once more on legs
    scaled so that any finite tour is provably cheaper (:func:`_provable_costs`), keeping
    that tour when it is finite. (A penalty of twice the longest leg let a short tour with
    one A_inf leg beat every finite one.)"""
    seconds, converge = _budget(stop)
    tour = _fast_tsp(_integer_costs(c, problem), problem.symmetric, 2 * _LIMIT + 1, seconds,
                     converge, params.threads)
    if np.isfinite(tour_cost(tour, problem.costs)):
        return tour, 1, []
    d, penalty = _provable_costs(c, problem)
    second = _fast_tsp(d, problem.symmetric, penalty + 1, seconds, converge, params.threads)
    if np.isfinite(tour_cost(second, problem.costs)):
        return second, 2, []
    return tour, 2, []


# --- the paper's methods ----------------------------------------------------------------------

def _history_loop(step: Callable[[int], float], stop: StoppingCriterion,
                  first: float) -> tuple[int, list[tuple[float, float]]]:
    t0 = time.perf_counter()
    best, history, it = first, [(0.0, first)], 0
    while not stop(best):
        cost = step(it)
        it += 1
        if cost < best - tol.time:
            best = cost
            history.append((time.perf_counter() - t0, best))
    return it, history


def _start_tour(problem: TourProblem, rng: np.random.Generator) -> IntArray:
    rest = np.array([i for i in range(problem.size) if i != problem.start], dtype=np.int64)
    return np.concatenate([[problem.start], rng.permutation(rest)]).astype(np.int64)


def _run_sa(problem: TourProblem, c: FloatArray, stop: StoppingCriterion, seed: int,
            params: SAParams) -> _Found:
    rng = np.random.default_rng(seed)
    tour = _start_tour(problem, rng)
    cost = mh.cycle_cost(tour, c)
    best = tour.copy()
    state = {"cost": cost, "best": cost, "t": params.t0_fraction * cost / problem.size}
    moves = params.moves_per_temperature * problem.size
    sym = problem.symmetric

    def step(it: int) -> float:
        state["cost"], state["best"] = mh.anneal_epoch(
            tour, state["cost"], best, state["best"], c, state["t"], moves, sym,
            seed * 1_000_003 + it)
        state["t"] = max(state["t"] * params.cooling, MIN_TEMPERATURE)
        return state["best"]

    it, history = _history_loop(step, stop, cost)
    return best, it, history


def _run_ga(problem: TourProblem, c: FloatArray, stop: StoppingCriterion, seed: int,
            params: GAParams) -> _Found:
    rng = np.random.default_rng(seed)
    pop = np.array([_start_tour(problem, rng) for _ in range(params.population)])
    costs = np.array([mh.cycle_cost(p, c) for p in pop])

    def step(it: int) -> float:
        mh.genetic_generation(pop, costs, c, params.mutation, params.tournament,
                              params.elite, seed * 1_000_003 + it)
        return float(costs.min())

    it, history = _history_loop(step, stop, float(costs.min()))
    return pop[int(np.argmin(costs))].copy(), it, history


def _run_aco(problem: TourProblem, c: FloatArray, stop: StoppingCriterion, seed: int,
             params: ACOParams) -> _Found:
    rng = np.random.default_rng(seed)
    best = _start_tour(problem, rng)
    state = {"best": mh.cycle_cost(best, c)}
    eta = 1.0 / (c + tol.relative * max(problem.finite_max, 1.0))
    pher = np.full_like(c, problem.size / state["best"])

    def step(it: int) -> float:
        state["best"] = mh.colony_iteration(
            pher, eta, c, params.ants, params.alpha, params.beta, params.evaporation,
            problem.start, best, state["best"],
            seed * 1_000_003 + it)
        return state["best"]

    it, history = _history_loop(step, stop, state["best"])
    return best, it, history


SOLVERS: dict[SolverName, Solver[Any]] = {
    SolverName.DEFAULT: Solver(_run_default, DefaultParams),
    SolverName.SA: Solver(_run_sa, SAParams),
    SolverName.GA: Solver(_run_ga, GAParams),
    SolverName.ACO: Solver(_run_aco, ACOParams),
}
"""Every solver by name, with its run function and parameter class; one entry per
:class:`SolverName` (the CLI's ``--solver`` choices and the service's ``solver.name``)."""
