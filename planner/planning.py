"""One call from body and MPs to the optimised plan and its hand-programming baseline."""

from __future__ import annotations

import contextlib
import copy
import itertools
import threading
import time
from collections.abc import Callable, Iterator, Mapping, Sequence
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any

import numpy as np

from planner.arrays import FloatArray, IntArray
from planner.config import PlanConfig
from planner.errors import InputError, PlanningError
from planner.geometry.body import Body
from planner.geometry.collision import CollisionChecker
from planner.geometry.scene import Scene, as_scene
from planner.machine import describe_machine, head_frame
from planner.parallel import worker_count
from planner.paths.assembly import Plan, Summary, assemble, save_json
from planner.paths.baseline import baseline_plan
from planner.paths.candidates import pairs_of
from planner.paths.chunks import ChunkRunner
from planner.paths.legs import LegPlanner
from planner.paths.matrix import (
    TimeMatrix,
    build_time_matrix,
    prepare,
    with_poses,
    with_via_points,
)
from planner.points import MPSet
from planner.probe.feature_clearance import feature_report, worst_features
from planner.probe.orientations import (
    Candidates,
    assign_orientations,
    improve,
    least_rotation,
    orientation_candidates,
    pose_cost,
    rotation_bound,
)
from planner.probe.pose import Pose
from planner.sequencing import (
    Bound,
    MaxRuntime,
    SolveResult,
    SolverParams,
    StoppingCriterion,
    TourProblem,
    lower_bound,
    passed,
    solve,
    tour_bound,
    tour_cost,
)
from planner.tolerances import tol
from planner.verify import Contact, verify_plan

Progress = Callable[[str, float], None]


@dataclass(frozen=True)
class PlanResult:
    """The optimised plan, the baseline, and how they were found.

    Attributes
    ----------
    plan : Plan
    baseline : Plan
    solver : str
    tour_cost : float
        Transition and rotation time of the optimised tour (the sequencing objective).
    lower_bound : float
        On that objective.
    stage_seconds : dict
        Wall-clock time of each stage.
    matrix_stats : dict
    """

    plan: Plan
    baseline: Plan
    solver: str
    tour_cost: float
    lower_bound: float
    stage_seconds: dict[str, float]
    matrix_stats: dict[str, Any] = field(default_factory=dict)
    solver_comparison: list[dict[str, Any]] = field(default_factory=list)
    """The paper's Table 3 on this matrix, when asked for: solver, cost, runtime,
    iterations and gap to the lower bound."""
    verification: dict[str, Any] = field(default_factory=dict)
    """The independent verifier's report on the optimised plan (see
    :class:`planner.verify.Verification`); empty when it was not run."""
    machine: dict[str, Any] = field(default_factory=dict)
    """The machine model the plan is for (see :func:`planner.machine.describe_machine`)."""
    features: list[dict[str, Any]] = field(default_factory=list)
    """Each measured hole, thread and slot: its tilt and least rim distance (see
    :func:`planner.probe.feature_clearance.feature_report`)."""
    scene: dict[str, Any] = field(default_factory=dict)
    """The fixture parts (name, file digest, triangles, box) and the table the plan was made
    among (see :meth:`planner.geometry.scene.Scene.summary`); empty for a bare body."""

    @property
    def gap(self) -> float:
        """(tour cost - lower bound) / lower bound."""
        return (self.tour_cost - self.lower_bound) / self.lower_bound if self.lower_bound else 0.0

    def comparison(self) -> list[tuple[str, float, float, float]]:
        """Table 4 rows: (label, baseline, optimised, improvement rate in %)."""
        rows = []
        for (label, base), (_, opt) in zip(self.baseline.summary.rows(),
                                           self.plan.summary.rows(), strict=True):
            rate = (opt - base) / base * 100 if base else 0.0
            rows.append((label, float(base), float(opt), rate))
        return rows

    def summary(self) -> str:
        """A readable Table 4 with the improvement rates, gap and stage times."""
        lines = [f"{'':34s}{'baseline':>12s}{'optimised':>12s}{'change':>9s}"]
        for label, base, opt, rate in self.comparison():
            shown = [Summary.format_value(label, v) for v in (base, opt)]
            lines.append(f"{label:34s}{shown[0]:>12s}{shown[1]:>12s}{rate:8.1f}%")
        s = self.plan.summary
        lines.append(f"MPs measured: {s.measured}, inaccessible: {len(s.inaccessible)}")
        lines.extend(f"  {k}: {why}" for k, why in s.inaccessible.items())
        lines.append("baseline: a competent hand program of the same MPs (each MP's closest "
                     "free tip, grouped by tip, nearest-neighbour sweeps)")
        lines.append(f"optimised {s.touch_line()}")
        lines.append(f"baseline  {self.baseline.summary.touch_line()}")
        fixed = self.fixed_orientations()
        if fixed:
            lines.append(fixed)
        line = (f"solver {self.solver}: tour {self.tour_cost:.1f} s, lower bound "
                f"{self.lower_bound:.1f} s, gap {100 * self.gap:.2f}%")
        if self.matrix_stats.get("lower_bound_complete") is False:
            line += (f" (the bound stopped at its time limit after "
                     f"{self.matrix_stats['lower_bound_seconds']:.1f} s, before converging: "
                     "a converged bound is higher, the true gap smaller)")
        lines.append(line)
        if self.verification:
            v = self.verification
            least = {part: min(kinds.values()) for part, kinds in v["min_distance"].items()}
            lines.append(f"verifier: {v['moves']} moves replayed with the whole probe, "
                         f"{len(v['contacts'])} with a contact; least distance (mm) "
                         + ", ".join(f"{p} {d:.1f}" for p, d in least.items()))
        worst = worst_features(self.features)
        if worst:
            lines.append(worst)
        lines.append("stages: " + ", ".join(f"{k} {v:.1f} s" for k, v in
                                            self.stage_seconds.items()))
        return "\n".join(lines)

    def fixed_orientations(self) -> str:
        """The joint orientations against the fixed rule with the same solver and budget, on
        the tip-only matrix (empty when the plan used the fixed rule)."""
        st = self.matrix_stats
        if "tour_cost_fixed_orientations" not in st:
            return ""
        fixed, joint = st["tour_cost_fixed_orientations"], st["tour_cost_joint_orientations"]
        line = (f"orientations chosen with the sequence: tour {joint:.1f} s on the matrix "
                f"against {fixed:.1f} s with each MP's closest free orientation, same solver "
                f"and budget ({joint / fixed:.2f}x)")
        if st.get("joint_lower_bound"):
            # the bound is on the tip-only matrix: set it against the tour on that matrix
            # (realised legs may be shorter where a turn swings the tip on its way)
            bound, on_matrix = st["joint_lower_bound"], st["tour_cost_on_matrix"]
            line += (f"; on the matrix no tour in any of the candidate orientations takes "
                     f"less than {bound:.1f} s (this tour {on_matrix:.1f} s, gap "
                     f"{100 * (on_matrix - bound) / bound:.1f}%)")
        return line

    def to_dict(self) -> dict[str, Any]:
        """Plain data for JSON."""
        return {"plan": self.plan.to_dict(), "baseline": self.baseline.to_dict(),
                "solver": self.solver, "tour_cost": self.tour_cost,
                "lower_bound": self.lower_bound, "stage_seconds": self.stage_seconds,
                "matrix_stats": self.matrix_stats, "solver_comparison": self.solver_comparison,
                "verification": self.verification, "machine": self.machine,
                "features": self.features, "scene": self.scene}

    @classmethod
    def from_dict(cls, data: dict[str, Any]) -> PlanResult:
        """The inverse of :meth:`to_dict`."""
        return cls(Plan.from_dict(data["plan"]), Plan.from_dict(data["baseline"]),
                   data["solver"], data["tour_cost"], data["lower_bound"],
                   dict(data["stage_seconds"]), dict(data["matrix_stats"]),
                   list(data.get("solver_comparison", [])), dict(data.get("verification", {})),
                   dict(data.get("machine", {})), list(data.get("features", [])),
                   dict(data.get("scene", {})))

    def save(self, path: str | Path) -> None:
        """Write the result as JSON."""
        save_json(self.to_dict(), path)

    @classmethod
    def load(cls, path: str | Path) -> PlanResult:
        """Read a result written by :meth:`save`."""
        import json
        return cls.from_dict(json.loads(Path(path).read_text(encoding="utf-8")))


@dataclass(frozen=True)
class Sequencing:
    """The tour over matrix nodes (starting at home, 0), how it was found, a lower bound
    on its cost, and the MPs left out with their reasons."""

    tour: list[int]
    result: SolveResult
    bound: float
    inaccessible: dict[str, str]


class NoFiniteTourError(InputError):
    """The solver found no tour whose legs all have a local path."""


def sequence(tm: TimeMatrix, mps: MPSet, solver: str = "default",
             stop: StoppingCriterion | None = None, seed: int = 0,
             params: SolverParams | Mapping[str, object] | None = None,
             times: FloatArray | None = None, bound: bool = True) -> Sequencing:
    """The tour over accessible, joinable MPs, its cost, a lower bound, and the left-outs.

    MPs without a probe pose are left out with their reason; so are MPs that no
    chain of finite local paths joins to home (they cannot be in any finite tour).
    ``solver``, ``stop``, ``seed`` and ``params`` are :func:`planner.sequencing.solve`'s.
    ``times`` replaces the matrix's times (legs found unsafe or dearer since); without
    ``bound`` the lower bound is not computed (0).

    Returns
    -------
    Sequencing
    """
    inaccessible = {mps[i].id: p.reason for i, p in enumerate(tm.poses) if not p.accessible}
    usable = np.flatnonzero(tm.accessible)
    stop = stop or MaxRuntime(10.0)
    result = None
    for attempt in range(2):
        costs = tm.optimistic(usable, times)  # a lazy matrix's pairs not computed: bounds
        if attempt:  # the bounded legs kept leading to A_inf: the computed legs alone now
            assert tm.book is not None
            costs[~tm.book.known[np.ix_(usable, usable)]] = np.inf
        groups = TourProblem(costs).components()
        home_group = next(g for g in groups if 0 in g)
        for g in groups:
            if g is not home_group:
                for k in g:
                    inaccessible[mps[int(usable[k]) - 1].id] = (
                        "no chain of collision-free local paths joins it to home")
        nodes = usable[home_group]
        problem = TourProblem(costs if len(home_group) == len(costs)  # it copies
                              else costs[np.ix_(home_group, home_group)])
        del costs  # (N, N) at 5,000 MPs is 200 MB: the problem holds its own copy
        if tm.book is None:
            result = solve(problem, solver, stop, seed, params)
            break
        result = _lazy_solve(tm, nodes, problem.costs, solver, stop, seed, params)
        if result is not None:
            del problem  # (N, N): not two at once
            problem = TourProblem(tm.optimistic(nodes, times))
            break
    lazy_found = result is not None and tm.book is not None  # problem: the optimistic costs
    if result is None:
        result = solve(problem, solver, copy.deepcopy(stop), seed, params)
    if tm.book is not None and bound:  # the bound sees every pair not computed at its bound
        bounded = problem if lazy_found else TourProblem(tm.optimistic(nodes, times))
    if not result.is_feasible():
        t = result.tour
        legs = [(int(nodes[a]), int(nodes[b])) for a, b in zip(t, np.roll(t, -1), strict=True)
                if not np.isfinite(problem.costs[a, b])]
        names = ", ".join(f"{_name(mps, a)} -> {_name(mps, b)}" for a, b in legs[:5])
        raise NoFiniteTourError("mps", f"no tour without an A_inf leg was found; legs without a "
                                f"collision-free local path: {names}. Raise max_steps or "
                                "dummy_step, or leave these MPs out")
    found = lower_bound(bounded if tm.book is not None else problem,
                        upper=result.cost) if bound else 0.0
    return Sequencing([int(nodes[k]) for k in result.tour], result, found, inaccessible)


LAZY_ROUNDS = 48
"""Solves on a lazy matrix (see :func:`_lazy_solve`) before the pairs not computed are
taken as A_inf."""

LAZY_MIN_SECONDS = 5.0
"""Solving time the first rounds may take to find the legs a tour uses even when the budget
is smaller (a budget of one short solve would otherwise leave the bounds untested). A larger
budget bounds their wall time, computing legs included; then the solver has the computed
legs alone."""

LAZY_WIDEN = 20
"""Near pairs computed around an end of a leg that came out dearer than its bound."""

LAZY_REGION = 12
"""Each end's nearest whose pairs across a long leg that came out dearer than its bound
are computed (the other ways between the same two regions)."""

LAZY_SLACK = 0.5
"""Seconds a computed leg may exceed its bound before its ends' near pairs are computed
(a leg past a flange by a dummy point or two is not a misleading bound)."""

LAZY_SHARE = 1 / 32
"""The share of the sequencing budget of each solve that only finds which bounded legs a
tour would use (the solver has its whole budget once the tour uses computed legs only)."""


def _lazy_solve(tm: TimeMatrix, nodes: IntArray, costs: FloatArray, solver: str,
                stop: StoppingCriterion, seed: int,
                params: SolverParams | Mapping[str, object] | None) -> SolveResult | None:
    """The tour over ``nodes`` of a lazy matrix, every leg of it computed.

    Solves on ``costs`` (exact where the pair is computed, its bound elsewhere), computes
    every leg the tour uses that was only bounded, and solves again until the tour uses
    computed legs only: first with short budgets (:data:`LAZY_SHARE`), then once with
    the rest of the budget, then short again until that tour, too, is all computed
    (:data:`LAZY_ROUNDS` solves at most). A tour whose bounded legs all come out at their
    bounds is such a tour once they are computed, at the cost the solver saw (at 5,000
    MPs every round's tour took a few dozen new legs, nearly all straight: requiring a
    tour without any took more rounds than the budget). A computed leg costs at least its
    bound, so a tour of computed legs is one the solver would also have found on the full
    matrix.

    Parameters
    ----------
    tm : TimeMatrix
        With a book; its pairs are computed in place.
    nodes : (n,) int
    costs : (n, n) float
        Patched in place as legs are computed.

    Returns
    -------
    SolveResult or None
        None when the rounds ran out with bounded legs still in the tour.
    """
    book = tm.book
    assert book is not None
    seconds = stop.seconds if isinstance(stop, MaxRuntime) else None
    short_seconds = min(seconds, max(0.5, seconds * LAZY_SHARE)) if seconds else 0.0
    position = {int(v): k for k, v in enumerate(nodes)}
    phase, spent = "explore", 0.0  # then "full" (one solve), then "settle"
    started = time.monotonic()  # the explore's limit counts its computes too
    exact: SolveResult | None = None  # the last tour of computed legs only
    for _ in range(LAZY_ROUNDS):
        # a criterion keeps its own clock: a new one for every solve
        budget = MaxRuntime(short_seconds) if seconds else copy.deepcopy(stop)
        if phase == "full" and seconds is not None:
            budget = MaxRuntime(max(short_seconds, seconds - spent))
        result = solve(TourProblem(costs), solver, budget, seed, params)
        spent += result.runtime
        pending = book.unknown((int(nodes[a]), int(nodes[b]))
                               for a, b in pairs_of(result.tour.tolist()))
        exploring = phase == "explore"
        if phase == "full":
            phase = "settle"
        if pending:
            before = {p: costs[position[p[0]], position[p[1]]] for p in pending}
            book.compute(pending)
            tm.stats.lazy_rounds += 1
            # an end whose leg came out dearer than its bound (a panel between, a cavity's
            # wall) is where the bounds mislead: compute its other near pairs at once
            dearer = [(i, j) for (i, j), bound in before.items()
                      if book.translation[i, j] + tm.rotation[i, j] > bound + LAZY_SLACK]
            more = book.around([v for p in dearer for v in p], LAZY_WIDEN)
            more += book.between(dearer, LAZY_REGION)
            book.compute(more)
            for i, j in pending + [p for p in more if p[0] in position and p[1] in position]:
                a, b = position[i], position[j]
                costs[a, b] = book.translation[i, j] + tm.rotation[i, j]
                costs[b, a] = book.translation[j, i] + tm.rotation[j, i]
            # legs that came out at their bounds leave the tour as the solver priced it:
            # computed now, it is a tour of computed legs (most bounded legs are straight)
            if any(costs[position[i], position[j]] > bound + tol.time
                   for (i, j), bound in before.items()):
                if exploring and seconds is not None:
                    # a budget above the floor is wall time, computes included; the floor
                    # is solving time (short solves' computes would end the rounds at once)
                    took = time.monotonic() - started if seconds > LAZY_MIN_SECONDS else spent
                    if took > max(seconds, LAZY_MIN_SECONDS):
                        return exact  # the budget is gone and the bounds still mislead
                continue
            result = replace(result, cost=tour_cost(result.tour, costs))
        if exploring and seconds is not None and spent < seconds:
            exact, phase = result, "full"
            continue
        return result
    return exact


CANDIDATE_SHARE = 0.25
"""The share of the orientations stage's progress its candidates' checks report (the joint
search reports the rest)."""

JOINT_STARTS = 4
"""Tours on the optimistic matrix the joint search starts from (the solver's runs differ,
and which local optimum a start ends in varies more than the tour of one solve)."""

JOINT_BUDGET_SHARE = 2.0
"""The joint search's whole budget, as a share of the sequencing budget. The example's
4 starts take about 1.1 times a 10 s budget (bench/README.md), so the limit binds only at
scale: at 5,000 MPs one round's local search alone took minutes."""

POLISH_BUDGET_SHARE = 0.5
"""The realised polish's budget (:func:`polish_realised`), as a share of the sequencing
budget: on the example its rounds take a few seconds; at 5,000 MPs each took tens."""

JOINT_SOLVE_SHARE = 1 / 32
"""The share of the sequencing budget each of the joint search's solves gets. The solver
reaches its tour on these matrices in a fraction of a second; starts are worth more than
longer solves (measured on the example's horizontal arm, 8 runs each: 4 starts of 0.31 s
solves gave tours of 1,579-1,626 s in 11.2 s, 2 starts of 1.25 s solves 1,578-1,631 s in
12.6 s; bench/README.md). With 4 starts and 4 rounds the solves take 5/8 of the budget."""


def joint_sequence(tm: TimeMatrix, mps: MPSet, seq: Sequencing, candidates: Candidates,
                   config: PlanConfig, solver: str, seconds: float | StoppingCriterion,
                   seed: int, params: SolverParams | Mapping[str, object] | None,
                   report: Callable[[float], None] | None = None,
                   budget: float | None = None
                   ) -> tuple[TimeMatrix, Sequencing, list[float]]:
    """Orientations chosen with the order.

    A first tour is found on an optimistic matrix (every pair at its least rotation over
    the two MPs' candidates, :func:`least_rotation`), so MPs that can share an orientation
    come together (:data:`JOINT_STARTS` such tours). Then, from each, for
    ``config.orientation_rounds`` rounds or until nothing gets cheaper: every MP's
    orientation exactly for the current tour (:func:`assign_orientations`), a new tour on
    the matrix those give, and runs then single MPs moved to better places and orientations
    (:func:`move_runs`, :func:`reinsert`: moves the alternation cannot make), whose tour
    starts the next round. The objective is the tour's time plus its touches'
    :func:`touch_cost` and :func:`direction_cost`; when nothing beats the fixed rule's tour
    ``seq``, that tour is kept.

    Parameters
    ----------
    seconds : float or StoppingCriterion
        The solver's budget for each tour (the plan gives each :data:`JOINT_SOLVE_SHARE` of
        its own), or a criterion (not yet used) each tour's solve gets a fresh copy of (a
        plan stopped by iterations: its every solve is then as repeatable as the first).
    budget : float, optional
        Seconds the whole search may take (the plan gives it :data:`JOINT_BUDGET_SHARE` of
        its own): no round starts after it, and a local search running then stops where
        it is. None: no limit.

    Returns
    -------
    tm : TimeMatrix
        With the chosen orientations' angles and poses.
    seq : Sequencing
        The cheapest tour found, on ``tm``.
    history : list of float
        The objective of the fixed tour and of each kept improvement, s.
    """
    def objective(m: TimeMatrix, tour: list[int]) -> float:
        return tour_cost(tour, m.times) + pose_cost([m.poses[v - 1] for v in tour if v],
                                                    config)

    deadline = None if budget is None else time.monotonic() + budget

    def polish(poses: list[Pose], tour: list[int]) -> tuple[TimeMatrix, list[int]]:
        order, polished = improve(tour, poses, candidates.poses, tm.translation,
                                  config.home_angles, config, deadline)
        return with_poses(tm, polished, config), order

    def each() -> StoppingCriterion:
        if isinstance(seconds, (int, float)):
            return MaxRuntime(float(seconds))
        fresh: StoppingCriterion = copy.deepcopy(seconds)
        return fresh

    history = [objective(tm, seq.tour)]
    # the best tour's poses, not its matrix: at 5,000 MPs each matrix's times and rotations
    # are 400 MB, and with_poses gives the same matrix again (the translation is shared)
    best_poses: list[Pose] | None = None
    best = seq

    def keep(m: TimeMatrix, s: Sequencing, tour: list[int]) -> float:
        """Record ``tour`` on ``m`` when it beats the best so far; its objective."""
        nonlocal best_poses, best
        value = objective(m, tour)
        if value < history[-1] - tol.time:
            best_poses = m.poses
            best = replace(s, tour=tour, result=replace(s.result, cost=tour_cost(tour, m.times)))
            history.append(value)
        return value

    rounds = config.orientation_rounds
    least = least_rotation(candidates.poses, config.home_angles, config)

    for start in range(JOINT_STARTS):
        if passed(deadline):
            break
        # its rotation is the least one: a lazy matrix bounds and patches its legs with it
        # (its times are made for each start's solve alone: 200 MB at 5,000 MPs)
        optimistic = replace(tm, times=tm.translation + least, rotation=least)
        try:
            tour = sequence(optimistic, mps, solver, each(), seed + start, params,
                            bound=False)
        except NoFiniteTourError:  # this start found no tour of computed legs: the next
            continue
        finally:
            del optimistic
        current = np.inf
        for r in range(rounds):
            if passed(deadline):
                break
            poses = list(tm.poses)
            picks = assign_orientations(tour.tour, candidates.poses, config.home_angles, config)
            for v, k in zip([v for v in tour.tour if v != 0], picks, strict=True):
                poses[v - 1] = candidates.poses[v - 1][k]
            moved = with_poses(tm, poses, config)
            keep(moved, tour, tour.tour)
            try:
                again = sequence(moved, mps, solver, each(), seed + start, params,
                                 bound=False)
            except NoFiniteTourError:
                break
            del moved  # one round's matrix at a time
            polished, order = polish(poses, again.tour)
            value = keep(polished, again, order)
            del polished
            if report is not None:
                report((start * rounds + r + 1) / (JOINT_STARTS * rounds))
            if not value < current - tol.time:
                break
            current, tour = value, replace(again, tour=order)
    return (tm if best_poses is None else with_poses(tm, best_poses, config)), best, history


INSERT_TRIES = 60
"""Positions tried, cheapest first, when an MP is moved off an unsafe leg."""

FALLBACK_TRIES = 12
"""Places tried for a moved MP in its chosen orientation before it falls back to the fixed
rule's pose (an unsafe place is the dearest to try: every route of its legs is searched)."""

MOVES_PER_MP = 5
"""Times an MP is moved off unsafe legs before it is left out."""


def safe_sequence(tm: TimeMatrix, mps: MPSet, legs: LegPlanner, seq: Sequencing,
                  workers: int = 1, fallback: Sequence[Pose] | None = None,
                  progress: Callable[[float], None] | None = None
                  ) -> tuple[Sequencing, int]:
    """Realise every leg of the tour with the whole assembly and move MPs off unsafe ones.

    An MP at the end of a leg that no safe route realises is taken out and put back where
    both its new legs are safe, trying the :data:`INSERT_TRIES` cheapest places (by the
    matrix); an MP that fits nowhere is left out with that reason. The tour's cost is then
    the realised legs' time. With ``workers`` > 1 the tour's legs are realised side by
    side; the places tried for a moved MP one at a time.

    With ``fallback`` poses (the fixed rule's, when the orientations were chosen with the
    sequence), an MP about to be left out is first given its fallback pose and tried again;
    the matrix with it is then ``legs.tm``. ``progress`` gets the share of the tour's legs
    realised.

    Returns
    -------
    Sequencing
        The safe tour (its result's cost is the realised time, its left-outs include the
        MPs no safe leg reaches).
    moved : int
        MPs moved or left out.
    """
    realised: dict[tuple[int, int], float] = {}  # each leg's time as last realised (inf: unsafe)
    tour = list(seq.tour)
    legs.prefetch(itertools.pairwise([*tour, 0]), workers, progress)

    def can_repose(node: int) -> bool:
        """``node`` has a ``fallback`` pose other than the one it has."""
        return fallback is not None and fallback[node - 1].angles not in (
            None, tm.poses[node - 1].angles)

    def repose(node: int) -> bool:
        """Give ``node`` its ``fallback`` pose, when it has another one (the legs planner
        then holds the matrix with it: ``legs.tm``)."""
        nonlocal tm
        if fallback is None or not can_repose(node):
            return False
        poses = list(tm.poses)
        poses[node - 1] = fallback[node - 1]
        tm = with_poses(tm, poses, legs.config)
        legs.repose(tm)
        return True

    dropped: dict[str, str] = {}
    moved = 0
    tries: dict[int, int] = {}
    unsafe: dict[int, int] = {}  # unsafe legs met, per node

    def safe(i: int, j: int) -> bool:
        leg = legs.leg(i, j)
        realised[i, j] = np.inf if leg is None else leg.time
        return leg is not None

    def insert(node: int, places: int = INSERT_TRIES) -> bool:
        """Put ``node`` where both its legs are safe, the ``places`` cheapest first."""
        cycle = [*tour, 0]
        # (integer arrays even when the tour has emptied: [] would index as floats)
        before = np.array(cycle[:-1], dtype=np.intp)
        after = np.array(cycle[1:], dtype=np.intp)
        with np.errstate(invalid="ignore"):  # inf - inf where both legs are A_inf
            extra = tm.times[before, node] + tm.times[node, after] - tm.times[before, after]
        gaps = np.argsort(np.where(np.isfinite(extra), extra, np.inf), kind="stable").tolist()
        # one place at a time, in this process: a pool's start costs more than a few legs
        # (:data:`planner.paths.legs.POOL_MIN_LEGS`), and the second leg of a place whose
        # first is unsafe is never realised
        for p in gaps[:places]:
            if safe(cycle[p], node) and safe(node, cycle[p + 1]):
                tour.insert(p + 1, node)
                return True
        return False

    for _ in range(5 * len(tour) + 10):
        cycle = [*tour, 0]
        bad = next(((i, j) for i, j in itertools.pairwise(cycle) if not safe(i, j)), None)
        if bad is None:
            break
        # move the end that keeps meeting unsafe legs (an MP no leg leaves safely would
        # otherwise push every successor out in turn), else the leg's destination
        for end in bad:
            unsafe[end] = unsafe.get(end, 0) + 1
        node = bad[0] if bad[0] and (not bad[1] or unsafe[bad[0]] > unsafe[bad[1]]) else bad[1]
        tour.remove(node)
        moved += 1
        tries[node] = tries.get(node, 0) + 1
        if tries[node] > MOVES_PER_MP:  # it keeps landing next to unsafe legs
            dropped[mps[node - 1].id] = ("no safe place in the tour: the legs to and from "
                                         "it keep meeting unsafe neighbours")
            continue
        # with another pose to fall back on, a few places in this one, then all in that one
        if not insert(node, FALLBACK_TRIES if can_repose(node) else INSERT_TRIES) and not (
                repose(node) and insert(node)):
            dropped[mps[node - 1].id] = ("no safe place in the tour: every leg tried to or "
                                         "from it brings a part of the probe assembly "
                                         "closer to the body than its clearance")
    else:
        raise RuntimeError("the tour repair did not settle")  # pragma: no cover
    # a second chance for the MPs left out for their neighbours: those have changed since
    index = {mp.id: k + 1 for k, mp in enumerate(mps)}
    for mp_id, why in list(dropped.items()):
        if why.endswith("keep meeting unsafe neighbours") and insert(index[mp_id]):
            del dropped[mp_id]
    cost = float(sum(realised[i, j] for i, j in itertools.pairwise([*tour, 0])))
    result = replace(seq.result, cost=cost)
    return replace(seq, tour=tour, result=result,
                   inaccessible={**seq.inaccessible, **dropped}), moved


def _realised_translation(legs: LegPlanner) -> FloatArray:
    """The tip-only translation with every leg realised so far in the present poses in its
    place: its own time less the turn, A_inf when unsafe."""
    here = legs.tm
    translation = here.translation.copy()
    for i, j, leg in legs.realised():
        translation[i, j] = np.inf if leg is None else leg.time - here.rotation[i, j]
    return translation


POLISH_ROUNDS = 3
"""Rounds of :func:`polish_realised`: each searches on what the realised legs taught and
realises the tour it finds."""


def polish_realised(mps: MPSet, legs: LegPlanner, seq: Sequencing, candidates: Candidates,
                    config: PlanConfig, workers: int = 1,
                    fallback: Sequence[Pose] | None = None,
                    budget: float | None = None) -> tuple[Sequencing, int]:
    """Move runs and single MPs again once the legs are realised, and keep what is quicker.

    The repair (:func:`safe_sequence`) puts an MP moved off an unsafe leg in the first safe
    place it finds, often among MPs in other orientations (two turns where there were
    none). Each round searches (:func:`planner.probe.orientations.move_runs`, then
    :func:`~planner.probe.orientations.reinsert`) on the tip-only translation with every
    leg realised so far in its place (its own time, A_inf when unsafe), realises and
    repairs the tour it finds, and keeps it when it measures no fewer MPs in less time
    (plus touch cost); else the tour stays as it was and the rounds stop.

    Parameters
    ----------
    mps : MPSet
    legs : LegPlanner
        Holds the matrix of ``seq``'s poses (``legs.tm``) and the legs realised so far; on
        return it holds the kept tour's.
    seq : Sequencing
        A safe tour (:func:`safe_sequence`); its cost is the realised time.
    candidates : Candidates
    config : PlanConfig
    workers : int
    fallback : sequence of Pose, optional
        As for :func:`safe_sequence`.
    budget : float, optional
        Seconds the rounds may take: none starts after it, and its search stops where it
        is then (None: no limit).

    Returns
    -------
    seq : Sequencing
    moved : int
        MPs the kept rounds' repairs moved.
    """
    def objective(m: TimeMatrix, s: Sequencing) -> float:
        return s.result.cost + pose_cost([m.poses[v - 1] for v in s.tour if v], config)

    moved_total = 0
    deadline = None if budget is None else time.monotonic() + budget
    for _ in range(POLISH_ROUNDS):
        if passed(deadline) or not any(seq.tour):  # nothing left to measure: nothing to polish
            break
        here = legs.tm
        translation = _realised_translation(legs)
        order, poses = improve(seq.tour, list(here.poses), candidates.poses, translation,
                               config.home_angles, config, deadline)
        trial_tm = with_poses(here, poses, config)
        legs_at = np.array(order), np.roll(order, -1)  # leg by leg, without an (N, N) sum
        estimate = (float((translation[legs_at] + trial_tm.rotation[legs_at]).sum())
                    + pose_cost([poses[v - 1] for v in order if v], config))
        if not estimate < objective(here, seq) - tol.time:
            break
        legs.repose(trial_tm)
        trial, moved = safe_sequence(trial_tm, mps, legs, replace(seq, tour=order),
                                     workers, fallback)
        if (len(trial.inaccessible) > len(seq.inaccessible)
                or not objective(legs.tm, trial) < objective(here, seq) - tol.time):
            legs.repose(here)
            break
        seq, moved_total = trial, moved_total + moved
    return seq, moved_total


def run_direction(seq: Sequencing, legs: LegPlanner, workers: int = 1) -> Sequencing:
    """The tour run the way round its legs are safer and quicker.

    On a symmetric matrix a tour and its reverse cost the same, and the solver returns
    either; but the machine's legs are not symmetric (the head turns at the leg's start,
    lifted or not), so one way round can meet unsafe legs the other does not. The legs of
    both ways that turn are realised (side by side in ``workers``; a leg that does not turn
    is the same either way) and the way with fewer unsafe legs, then the shorter realised
    time, is kept; a tie keeps ``seq`` as it is.

    Returns
    -------
    Sequencing
    """
    forward = list(itertools.pairwise([*seq.tour, 0]))
    back = [(j, i) for i, j in reversed(forward)]
    turns = {(i, j) for i, j in back if legs.tm.rotation[i, j] > 0}
    known = set(forward) | turns
    legs.prefetch(forward + sorted(turns), workers)

    def rank(pairs: list[tuple[int, int]]) -> tuple[int, float]:
        # a leg without a turn runs the same path in the same orientation either way, so
        # the reverse's unsafe legs and time differ only on the legs that turn
        got = [legs.leg(i, j) if (i, j) in known else legs.leg(j, i) for i, j in pairs]
        return (sum(g is None for g in got), sum(g.time for g in got if g is not None))

    if rank(back) < rank(forward):
        return replace(seq, tour=[0, *seq.tour[1:][::-1]])
    return seq


VERIFY_ROUNDS = 8
"""Times the tour is repaired after the verifier finds a contact, before planning fails."""

MEASURING_KINDS = ("touch", "retract", "position")


def take_back_contacts(contacts: list[Contact], seq: Sequencing, mps: MPSet,
                       legs: LegPlanner) -> Sequencing:
    """Feed a verifier's contacts back into the tour before it is re-solved.

    A contact on an MP's measuring moves leaves the MP out (its one pose is unsafe there);
    a contact on a leg (travel, dummy point, turn) marks that leg of the verified tour
    unsafe, so :func:`safe_sequence` moves one of its ends.

    Parameters
    ----------
    contacts : list of Contact
    seq : Sequencing
        The tour the verified plan was assembled from.
    mps : MPSet
    legs : LegPlanner
        Its cache gets the unsafe legs.

    Returns
    -------
    Sequencing
        The tour without the MPs left out, with their reasons.
    """
    node_of = {mp.id: k + 1 for k, mp in enumerate(mps)}
    cycle = [*seq.tour, 0]
    previous = {j: i for i, j in itertools.pairwise(cycle)}  # in the verified tour
    tour = list(seq.tour)
    dropped: dict[str, str] = {}
    for c in contacts:
        node = node_of[c.mp] if c.mp is not None else 0
        if c.kind in MEASURING_KINDS and c.mp is not None:
            if node in tour:
                tour.remove(node)
                what = {"body": "body", "opening": "rims and wall of its opening",
                        "fixture": c.obstacle}.get(c.against, "keep-out's plane")
                dropped[c.mp] = (f"the verifier found the {c.part} {c.distance:.2f} mm from the "
                                 f"{what} (clearance {c.clearance:g} mm) on a {c.kind} move")
        elif node in previous:
            legs.forbid(previous[node], node)
    return replace(seq, tour=tour, inaccessible={**seq.inaccessible, **dropped})


def joint_lower_bound(tm: TimeMatrix, tour: Sequence[int], candidates: Candidates,
                      config: PlanConfig, seconds: float | None,
                      progress: Callable[[float], None] | None = None) -> dict[str, float]:
    """A lower bound on the tour cost over the MPs of ``tour`` in any of their candidate
    orientations: the Held-Karp bound of the tip-only translation (which no orientation
    changes) plus :func:`planner.probe.orientations.rotation_bound`.

    Returns
    -------
    dict
        ``joint_lower_bound`` and its parts ``joint_bound_translation`` and
        ``joint_bound_rotation``, s.
    """
    nodes = np.array(sorted(set(tour)))
    translation = tour_bound(TourProblem(tm.optimistic_translation(nodes)),
                             seconds=seconds, progress=progress).value
    rotation = rotation_bound([candidates.poses[v - 1] for v in nodes if v],
                              config.home_angles, config)
    return {"joint_lower_bound": translation + rotation,
            "joint_bound_translation": translation, "joint_bound_rotation": rotation}


class _Bounds:
    """Lower bounds of the tip-only matrix over sets of nodes, each computed once, each
    within ``seconds`` (the last one's :class:`Bound` is kept for the plan's statistics)."""

    def __init__(self, tm: TimeMatrix, seconds: float | None,
                 progress: Callable[[float], None] | None = None) -> None:
        self.tm, self.seconds, self.progress = tm, seconds, progress
        self._known: dict[tuple[int, ...], Bound] = {}
        self.last: Bound | None = None

    def over(self, nodes: Sequence[int], upper: float) -> float:
        """The bound over ``nodes`` (home among them), ``upper`` a tour cost on them."""
        key = tuple(sorted(nodes))
        if key not in self._known:
            index = np.array(key)
            self._known[key] = tour_bound(TourProblem(self.tm.optimistic(index)),
                                          upper=upper, seconds=self.seconds,
                                          progress=self.progress)
        self.last = self._known[key]
        return self.last.value

    def bounded(self, seq: Sequencing) -> Sequencing:
        """``seq`` with the bound over the MPs its tour visits.

        Realised legs cost at least as much as their tip-only entries but for the few a
        swung start shortens, so this is a close bound, not a certified one.
        """
        return replace(seq, bound=self.over(seq.tour, seq.result.cost))


@contextlib.contextmanager
def _time_progress(report: Callable[[float], None], stop: StoppingCriterion | None,
                   every: float = 0.5) -> Iterator[None]:
    """Reports the elapsed share of a time-limited solver's budget while it runs.

    The solvers' inner loops (fast-tsp's C loop among them) take no progress callback, but
    every one of them ends at its time budget: so the share of the budget gone is its
    progress. Reporting stops when the budget is spent, so a call that overruns it shows
    no further progress (and a job's liveness check sees it stall). A report that raises
    (a cancelled job) ends the reporting; the caller's own checks act on the cancel.
    """
    seconds = stop.seconds if isinstance(stop, MaxRuntime) else None
    done = threading.Event()

    def tick() -> None:
        start = time.monotonic()
        while seconds and not done.wait(every):
            share = (time.monotonic() - start) / seconds
            if share >= 1.0:
                return
            try:
                report(share)
            except Exception:
                return

    thread = threading.Thread(target=tick, daemon=True, name="probepath-sequence-progress")
    thread.start()
    try:
        yield
    finally:
        done.set()
        thread.join()


def _name(mps: MPSet, node: int) -> str:
    return "home" if node == 0 else mps[node - 1].id


def plan(body: Body | Scene, mps: MPSet, config: PlanConfig | None = None, solver: str = "default",
         stop: StoppingCriterion | None = None, seed: int = 0, workers: int | None = None,
         progress: Progress | None = None,
         checker: CollisionChecker | None = None,
         chunk_runner: ChunkRunner | None = None,
         compare_seconds: float | None = None,
         params: SolverParams | Mapping[str, object] | None = None,
         verify: bool = True, bound_seconds: float | None = 30.0) -> PlanResult:
    """Plan the inspection of ``mps`` on ``body``: matrix, sequence, path and baseline.

    Parameters
    ----------
    body : Body or Scene
        A scene's fixture and table are obstacles of every check and of the verifier.
    mps : MPSet
    config : PlanConfig, optional
    solver : str
        See :func:`planner.sequencing.solve`.
    stop : StoppingCriterion, optional
        For the sequencing stage (default 10 s).
    seed : int
    workers : int, optional
        Processes for the matrix, the poses, the legs and the verifier (default: all
        cores).
    progress : callable, optional
        Called with (stage name, fraction of that stage done).
    checker : CollisionChecker, optional
        The body already prepared with this configuration's node spacing, clearance and
        collision mode (skips the preparation stage).
    chunk_runner : callable, optional
        Computes the matrix's chunks elsewhere (see :func:`planner.paths.matrix.build_time_matrix`).
    compare_seconds : float, optional
        Also run every solver for this long on the same matrix (the paper's Table 3).
    params : SolverParams or mapping, optional
        The parameters of ``solver`` (see :func:`planner.sequencing.solve`); the
        comparison's runs keep their defaults.
    verify : bool
        Replay the optimised plan with the whole probe assembly (:func:`planner.verify.
        verify_plan`) and keep its report in the result.
    bound_seconds : float, optional
        Time budget of the lower bounds (None: until they converge); with orientations
        chosen with the sequence the tour's bound and the bound over every candidate
        orientation get half each. The statistics say whether the tour's bound converged
        (``lower_bound_complete``).

    Returns
    -------
    PlanResult
    """
    config = config or PlanConfig()
    workers = worker_count(workers)
    scene = as_scene(body)
    body = scene.body
    report = progress or (lambda stage, f: None)
    times: dict[str, float] = {}
    t = time.perf_counter()
    report("prepare", 0.0)
    checker = checker or prepare(scene, config, lambda f: report("prepare", f), workers)
    times["prepare"] = time.perf_counter() - t
    t = time.perf_counter()
    tm = build_time_matrix(checker, mps, config, workers=workers,
                           progress=lambda f: report("matrix", f), chunk_runner=chunk_runner)
    times["matrix"] = time.perf_counter() - t
    t = time.perf_counter()
    report("sequence", 0.0)
    stop = stop or MaxRuntime(10.0)
    unused = copy.deepcopy(stop)  # before its first use: what the joint search's solves get
    try:
        with _time_progress(lambda f: report("sequence", f), stop):
            seq = sequence(tm, mps, solver, stop, seed, params, bound=False)
    except NoFiniteTourError:  # pass other approach points on the way, and try again
        tm = with_via_points(tm, config)
        stop = MaxRuntime(stop.seconds) if isinstance(stop, MaxRuntime) else stop
        with _time_progress(lambda f: report("sequence", f), stop):
            seq = sequence(tm, mps, solver, stop, seed, params, bound=False)
    orientation_stats: dict[str, float] = {}
    # the fixed rule's poses (the hand-programmed baseline's tips), not its matrix: its
    # (N, N) times and rotations are 400 MB at 5,000 MPs, and only the poses are read later
    fixed_poses = tm.poses
    frame = head_frame(config.machine, mps.normals)
    if config.orientations == "joint":
        report("orientations", 0.0)
        candidates = orientation_candidates(tm.points[1:], mps, tm.poses, config,
                                            checker.bvh, frame, workers,
                                            lambda f: report("orientations", CANDIDATE_SHARE * f))
        seconds: float | StoppingCriterion = (
            stop.seconds * JOINT_SOLVE_SHARE if isinstance(stop, MaxRuntime) else unused)
        fixed_cost = seq.result.cost
        budget = (stop.seconds * JOINT_BUDGET_SHARE if isinstance(stop, MaxRuntime)
                  else None)
        tm, seq, history = joint_sequence(
            tm, mps, seq, candidates, config, solver, seconds, seed, params,
            lambda f: report("orientations", CANDIDATE_SHARE + (1 - CANDIDATE_SHARE) * f),
            budget)
        orientation_stats = {"orientation_palette": len(candidates.palette),
                             "orientation_candidates": int(sum(candidates.counts)),
                             "orientation_rounds_kept": len(history) - 1,
                             "tour_cost_fixed_orientations": fixed_cost,
                             "tour_cost_joint_orientations": seq.result.cost}
    legs = LegPlanner(tm, checker, config, frame)
    times["sequence"] = time.perf_counter() - t
    t = time.perf_counter()
    report("legs", 0.0)
    seq = run_direction(seq, legs, workers)
    fallback = fixed_poses if tm.poses is not fixed_poses else None
    seq, rounds = safe_sequence(tm, mps, legs, seq, workers, fallback,
                                progress=lambda f: report("legs", 0.9 * f))
    if not any(seq.tour):  # every MP left out: no program to polish, bound or verify
        why = next(iter(seq.inaccessible.items()), ("", "no MPs"))
        raise PlanningError(f"no MP can be measured safely ({len(seq.inaccessible)} left out; "
                            f"{why[0]}: {why[1]})")
    if config.orientations == "joint":
        polish = (stop.seconds * POLISH_BUDGET_SHARE if isinstance(stop, MaxRuntime)
                  else None)
        seq, moved = polish_realised(mps, legs, seq, candidates, config, workers, fallback,
                                     polish)
        rounds += moved
    tm = legs.tm
    times["legs"] = time.perf_counter() - t
    t = time.perf_counter()
    report("bound", 0.0)
    bounding = lambda f: report("bound", f)  # noqa: E731
    if config.orientations == "joint" and bound_seconds is not None:
        bound_seconds /= 2  # the other half for the joint bound
    bounds = _Bounds(tm, bound_seconds, bounding)
    seq = bounds.bounded(seq)
    times["bound"] = time.perf_counter() - t
    comparison = []
    if compare_seconds:
        t = time.perf_counter()
        report("compare", 0.0)
        runs = []
        for k, name in enumerate(("sa", "aco", "ga", "default")):
            runs.append((name, sequence(tm, mps, name, MaxRuntime(compare_seconds), seed,
                                        bound=False)))
            report("compare", (k + 1) / 4)
        # one bound for all four (the bound's step size depends on the upper cost it is
        # given, so a bound per run moved every gap against its own yardstick)
        common = bounds.over(runs[0][1].tour, min(r.result.cost for _, r in runs))
        for name, r in runs:
            comparison.append({"solver": name, "cost": r.result.cost,
                               "runtime": r.result.runtime, "iterations": r.result.iterations,
                               "bound": common,
                               "gap": (r.result.cost - common) / common if common else 0.0})
        times["compare"] = time.perf_counter() - t
    times["assemble"] = times["verify"] = 0.0
    verification: dict[str, Any] = {}
    repairs = 0
    while True:
        t = time.perf_counter()
        optimised = assemble(tm, mps, seq.tour, config, seq.inaccessible, legs=legs.leg)
        times["assemble"] += time.perf_counter() - t
        if not verify:
            break
        t = time.perf_counter()
        report("verify", 0.0)
        check = verify_plan(optimised, mps, scene, config, workers,
                            progress=lambda f: report("verify", f))
        times["verify"] += time.perf_counter() - t
        if not check.contacts:
            verification = {**check.to_dict(), "repairs": repairs}
            break
        if repairs == VERIFY_ROUNDS:
            first = check.contacts[0]
            raise PlanningError(
                f"the verifier still finds {len(check.contacts)} contacts after {repairs} "
                f"repairs (first: the {first.part} on move {first.move}, a {first.kind} "
                f"of {first.mp or 'home'})")
        repairs += 1
        t = time.perf_counter()
        seq = take_back_contacts(check.contacts, seq, mps, legs)
        seq, moved = safe_sequence(tm, mps, legs, seq, workers, fallback)
        tm = legs.tm
        rounds += moved
        times["legs"] += time.perf_counter() - t
    if repairs:  # the tour lost MPs: bound what it visits now
        t = time.perf_counter()
        if bounds.tm is not tm:  # an MP fell back to its fixed pose: other rotations
            bounds = _Bounds(tm, bound_seconds, bounding)
        seq = bounds.bounded(seq)
        times["bound"] += time.perf_counter() - t
    joint_bound: dict[str, float] = {}
    if config.orientations == "joint":
        t = time.perf_counter()
        joint_bound = joint_lower_bound(tm, seq.tour, candidates, config, bound_seconds,
                                        bounding)
        times["bound"] += time.perf_counter() - t
    t = time.perf_counter()
    # the baseline reads the nodes, the local paths and the poses alone: the present
    # matrix's (the same book and translation) with the fixed rule's poses
    # the programmer's clearance cube holds the fixture too, and stays above the table
    around = checker.body.bounds.copy()
    if scene.table is not None:
        around[0, 2] = max(around[0, 2], scene.table.z + config.clearance_margin)
    base = baseline_plan(replace(tm, poses=list(fixed_poses)), mps, checker, config,
                         around, seq.inaccessible, seq.tour)
    times["assemble"] += time.perf_counter() - t
    report("done", 1.0)
    stats = {k: v for k, v in vars(tm.stats).items()}
    stats["mps_moved_off_unsafe_legs"] = rounds
    stats.update(orientation_stats)
    stats.update(joint_bound)
    stats["verifier_repairs"] = repairs
    if bounds.last is not None:
        stats["lower_bound_complete"] = bounds.last.complete
        stats["lower_bound_seconds"] = bounds.last.seconds
    # what the tip-only matrix says the final tour costs, beside what its realised legs cost
    stats["tour_cost_on_matrix"] = tour_cost(seq.tour, tm.times)
    index = {mp.id: i for i, mp in enumerate(mps)}
    styli = {k: frame.stylus(np.asarray(tm.poses[index[k]].angles)) for k in optimised.sequence
             if mps[index[k]].type.is_feature}
    features = feature_report(mps, optimised.sequence, styli, config,
                              verification.get("rim_distance") if verification else None)
    return PlanResult(optimised, base, solver, seq.result.cost, seq.bound, times, stats,
                      comparison, verification, describe_machine(config, mps.normals),
                      features, scene.summary() if scene.has_fixture else {})
