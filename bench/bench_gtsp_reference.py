"""Is the joint search's tour one that independent solvers can improve? Our search against
OR-Tools and LKH-3 on the same orientation problem, priced alike.

For the example (543 MPs, the CLI's defaults) and, with ``--drivaer``, ``--mps`` MPs on the
DrivAer body's -Y side (a horizontal arm): the time matrix, every MP's candidate orientations
and the joint search's first tour as a plan makes them (``bench/scenes.py``), then ruin and
recreate from it for ``--search`` s (the plan's search at ``--time-limit 10`` has 20 s), as
the plan runs it (its hot phase). That tour is the reference's start. The orientation problem
is then written as a generalised TSP: a node per (MP, candidate) whose angles the tour uses
(plus the ``--extra`` commonest others; an MP with none of them keeps all its candidates),
an arc's cost the tip-only translation plus the head's rotation time plus the arriving
touch's cost (what the search minimises), one node of every MP's set visited. Each solver
gets ``--seconds`` more:

- our search again, from its tour (the like-for-like budget);
- OR-Tools' routing solver (guided local search over the sets as disjunctions), once warm
  from our tour and once from its own first solution;
- LKH-3 (elkai) on the Noon-Bean transformation of the sets into an asymmetric TSP, when
  elkai is installed.

Every tour found is priced by :func:`planner.sequencing.ruin.assigned_cost` (its order's
exact orientations over all candidates, so never dearer than the solver's own picks), and
printed with its ratio to our search's tour. The references are not part of the product:
install them outside the lock (OR-Tools is Apache-2.0; LKH is for non-commercial use, so
elkai appears only here). Run:
``.venv/bin/pip install ortools==9.15.6755 elkai==2.0.1`` then
``.venv/bin/python bench/bench_gtsp_reference.py [--drivaer] [--seconds 120]``.
"""

from __future__ import annotations

import argparse
import time
from collections import Counter

import numpy as np
from scenes import search_instances

from planner.config import PlanConfig
from planner.pipeline import SearchBudget
from planner.probe.head import rotation_time
from planner.probe.orientations import assign_orientations, touch_cost
from planner.sequencing.ruin import assigned_cost, ruin_and_recreate

SCALE = 100
"""The references' integer costs are in hundredths of a second."""


class SetsProblem:
    """The orientation problem as a generalised TSP over the angles a tour uses.

    Attributes
    ----------
    mp : (K,) int
        Each node's matrix node (0 is home, alone in its set).
    angles : list of (A, B)
        Each node's orientation.
    cost : (K, K) float
        Translation plus rotation plus the arriving touch's cost; inf within a set and where
        no local path exists.
    start : list of int
        The tour's nodes after home, each MP at its exact orientation for the tour.
    """

    def __init__(self, tour: list[int], choices: list, translation: np.ndarray,
                 config: PlanConfig, extra: int) -> None:
        pick = assign_orientations(tour, choices, config.home_angles, config)
        used = {choices[v - 1][k].angles for v, k in zip(tour[1:], pick, strict=True)}
        common = Counter(p.angles for v in tour[1:] for p in choices[v - 1])
        used |= {a for a, _ in common.most_common(extra)}
        rows = [(0, config.home_angles, 0.0)]
        for v in tour[1:]:
            kept = [p for p in choices[v - 1] if p.angles in used] or choices[v - 1]
            rows += [(v, p.angles, touch_cost(p, config)) for p in kept]
        self.mp = np.array([r[0] for r in rows])
        self.angles = [r[1] for r in rows]
        angles = np.array(self.angles, dtype=np.float64)
        lean = np.array([r[2] for r in rows])
        self.cost = (translation[np.ix_(self.mp, self.mp)] + lean[None, :]
                     + rotation_time(angles[:, None, :], angles[None, :, :], config))
        self.cost[self.mp[:, None] == self.mp[None, :]] = np.inf
        self.sets = [np.flatnonzero(self.mp == v) for v in tour]
        at = {(int(self.mp[k]), a): k for k, a in enumerate(self.angles)}
        self.start = [at[v, choices[v - 1][k].angles] for v, k in zip(tour[1:], pick,
                                                                       strict=True)]

    def integer(self, infinite: int) -> np.ndarray:
        """(K, K) int64: the costs in hundredths of a second, ``infinite`` for inf."""
        finite = np.isfinite(self.cost)
        return np.where(finite, np.round(np.where(finite, self.cost, 0) * SCALE),
                        infinite).astype(np.int64)

    def order(self, nodes: list[int]) -> list[int]:
        """The matrix nodes of a route of set nodes, from home."""
        start = nodes.index(0)
        route = [int(self.mp[k]) for k in nodes[start:] + nodes[:start]]
        if sorted(route) != sorted(int(self.mp[s[0]]) for s in self.sets):
            raise RuntimeError("the reference's route does not visit every MP once")
        return route


def ortools_route(problem: SetsProblem, seconds: float, warm: bool) -> list[int]:
    """OR-Tools' guided local search on the sets (each a disjunction of one node), from
    the problem's tour (``warm``) or its own start."""
    from ortools.constraint_solver import pywrapcp, routing_enums_pb2

    cost = problem.integer(10**9)
    np.fill_diagonal(cost, 0)
    manager = pywrapcp.RoutingIndexManager(len(cost), 1, 0)
    model = pywrapcp.RoutingModel(manager)
    model.SetArcCostEvaluatorOfAllVehicles(model.RegisterTransitMatrix(cost.tolist()))
    for members in problem.sets[1:]:
        model.AddDisjunction([manager.NodeToIndex(int(k)) for k in members], 10**13, 1)
    params = pywrapcp.DefaultRoutingSearchParameters()
    params.first_solution_strategy = routing_enums_pb2.FirstSolutionStrategy.PATH_CHEAPEST_ARC
    params.local_search_metaheuristic = (
        routing_enums_pb2.LocalSearchMetaheuristic.GUIDED_LOCAL_SEARCH)
    params.time_limit.FromMilliseconds(int(1000 * seconds))
    if warm:
        model.CloseModelWithParameters(params)
        start = model.ReadAssignmentFromRoutes([problem.start], True)
        found = model.SolveFromAssignmentWithParameters(start, params)
    else:
        found = model.SolveWithParameters(params)
    index, nodes = model.Start(0), []
    while not model.IsEnd(index):
        nodes.append(manager.IndexToNode(index))
        index = found.Value(model.NextVar(index))
    return problem.order(nodes)


def lkh_route(problem: SetsProblem, seconds: float) -> list[int]:
    """LKH-3 (elkai) on the Noon-Bean asymmetric TSP of the sets: within a set a cycle of
    free arcs, and an arc leaving a set from node u priced as the one from u's successor,
    plus a penalty above any tour's cost, so that a tour walks each set whole and is in the
    set at its first node."""
    from elkai import _elkai

    cost = problem.integer(3 * 10**6)
    n, penalty = len(cost), 3 * 10**5
    succ = np.empty(n, dtype=np.int64)
    for members in problem.sets:
        succ[members] = np.roll(members, -1)
    arcs = np.full((n, n), 3 * 10**6 + penalty, dtype=np.int64)
    between = problem.mp[:, None] != problem.mp[None, :]
    arcs[between] = cost[succ][between] + penalty
    arcs[np.arange(n), succ] = 0
    np.fill_diagonal(arcs, 0)
    text = [f"TYPE : ATSP\nDIMENSION : {n}\nEDGE_WEIGHT_TYPE : EXPLICIT\n"
            "EDGE_WEIGHT_FORMAT : FULL_MATRIX\nEDGE_WEIGHT_SECTION"]
    text += [" ".join(map(str, row)) for row in arcs.tolist()]
    params = f"RUNS = 1\nTIME_LIMIT = {seconds}\nPROBLEM_FILE = :stdin:\nTRACE_LEVEL = 0\n"
    walk = [k - 1 for k in _elkai.solve_problem(params, "\n".join(text) + "\n")]
    entered = [v for k, v in enumerate(walk) if problem.mp[v] != problem.mp[walk[k - 1]]]
    return problem.order(entered)


def _search(tour: list[int], choices: list, translation: np.ndarray, config: PlanConfig,
            seconds: float) -> list[int]:
    """Ruin and recreate from ``tour`` for ``seconds``, as the plan runs it."""
    budget = SearchBudget()
    chosen = [c[0] if c else None for c in choices]
    order, _ = ruin_and_recreate(tour, chosen, choices, translation, config.home_angles,
                                 config, time.monotonic() + seconds, 0,
                                 budget.ruin_temperature,
                                 hot=(budget.ruin_hot_share, budget.ruin_hot_temperature))
    return order


def _compare(name: str, tour: list[int], choices: list, translation: np.ndarray,
             config: PlanConfig, args: argparse.Namespace) -> None:
    def price(order: list[int]) -> float:
        return assigned_cost(order, choices, translation, config.home_angles, config)

    ours = _search(tour, choices, translation, config, args.search)
    base = price(ours)
    problem = SetsProblem(ours, choices, translation, config, args.extra)
    print(f"{name}: our search's tour {base:.1f} s after {args.search:.0f} s; the sets: "
          f"{len(problem.mp)} nodes over {len(problem.sets)} MPs and home", flush=True)
    runs = {"our search, again": lambda: _search(ours, choices, translation, config,
                                                 args.seconds),
            "OR-Tools GLS from our tour": lambda: ortools_route(problem, args.seconds,
                                                                True),
            "OR-Tools GLS from its own start": lambda: ortools_route(problem, args.seconds,
                                                                     False)}
    try:
        import elkai  # noqa: F401
        runs["LKH-3 on the Noon-Bean ATSP"] = lambda: lkh_route(problem, args.seconds)
    except ImportError:
        print("  (elkai not installed: LKH-3 left out)")
    for label, run in runs.items():
        began = time.monotonic()
        found = price(run())
        spent = time.monotonic() - began
        if not np.isfinite(found):
            print(f"  {label:32s} no tour of computed legs in {spent:5.1f} s", flush=True)
            continue
        print(f"  {label:32s} {found:8.1f} s ({found / base:.4f}x ours) in {spent:5.1f} s",
              flush=True)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--drivaer", action="store_true")
    ap.add_argument("--mps", type=int, default=300)
    ap.add_argument("--search", type=float, default=20.0)
    ap.add_argument("--seconds", type=float, default=120.0)
    ap.add_argument("--extra", type=int, default=0)
    ap.add_argument("--solve", type=float, default=3.0)
    args = ap.parse_args()
    for name, tour, choices, translation, config in search_instances(args.drivaer, args.mps,
                                                                     args.solve):
        _compare(name, tour, choices, translation, config, args)

if __name__ == "__main__":
    main()
