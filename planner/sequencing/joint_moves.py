"""Tour local search over places and head orientations together.

The joint orientation search (:mod:`planner.pipeline.joint`) and the realised polish
(:mod:`planner.pipeline.polish`) move runs of MPs and single MPs to cheaper places in the
tour, each in whichever of its candidate orientations costs least there.

Written here, not taken from a library: the moves price a place by translation plus this
project's rotation model plus the touch and direction costs, which no packaged TSP local
search (2-opt, Or-opt on a fixed matrix) can express.
"""

from __future__ import annotations

import itertools
from collections import Counter
from collections.abc import Sequence

import numpy as np

from planner.arrays import FloatArray, IntArray
from planner.config import PlanConfig
from planner.probe.head import direction_of
from planner.probe.orientations import Turns, touch_cost
from planner.probe.pose import Pose
from planner.sequencing.stop import passed
from planner.tolerances import tol


def improve(tour: Sequence[int], chosen: Sequence[Pose], choices: Sequence[Sequence[Pose]],
            translation: FloatArray, home_angles: tuple[float, float],
            config: PlanConfig, deadline: float | None = None
            ) -> tuple[list[int], list[Pose]]:
    """:func:`move_runs`, then :func:`reinsert`: runs, then single MPs, moved to better
    places and orientations (parameters and returns as theirs)."""
    order, poses = move_runs(tour, chosen, choices, translation, home_angles, config,
                             deadline=deadline)
    return reinsert(order, poses, choices, translation, home_angles, config,
                    deadline=deadline)

NEAR_PLACES = 40
"""Nodes an MP is tried next to in :func:`reinsert`: its nearest on the tour."""


NEAR_BLOCK = 256
"""Rows of the tour's translation :func:`nearest_on_tour` takes at a time (at 5,000 nodes the
whole (n, n) sum and its partition took 0.6 GB at once)."""


def nearest_on_tour(translation: FloatArray, nodes: IntArray, places: int) -> IntArray:
    """Each node's nearest other nodes of ``nodes`` by translation both ways (there and
    back summed), in blocks of :data:`NEAR_BLOCK` rows.

    Parameters
    ----------
    translation : (N, N) float
        Translation time between nodes (inf where no local path).
    nodes : (n,) int
        The nodes, distinct.
    places : int
        How many each (``n`` when larger).

    Returns
    -------
    (n, min(places, n)) int
        Row k: nodes nearest ``nodes[k]``, in no particular order (a partition, not a
        sort). A node counts itself at inf, as far as the nodes it has no local path to or
        from: it is among its own nearest only when fewer than ``places`` others are finite.
    """
    places = min(places, len(nodes))
    nearest = np.empty((len(nodes), places), dtype=np.int64)
    for lo in range(0, len(nodes), NEAR_BLOCK):
        rows = nodes[lo:lo + NEAR_BLOCK]
        both = translation[np.ix_(rows, nodes)] + translation[np.ix_(nodes, rows)].T
        both[np.arange(len(rows)), np.arange(lo, lo + len(rows))] = np.inf  # not itself
        nearest[lo:lo + len(rows)] = nodes[np.argpartition(both, places - 1,
                                                           axis=1)[:, :places]]
    return nearest


def _table(choices: Sequence[Sequence[Pose]], poses: Sequence[Pose],
           home_angles: tuple[float, float], config: PlanConfig) -> tuple[Turns, IntArray]:
    """The rotation table of the candidates, home and ``poses``, and each node's index in
    it (home is node 0; an MP without angles keeps 0)."""
    turns = Turns(choices, [home_angles, *(p.angles for p in poses if p.angles is not None)],
                   config)
    at = np.zeros(len(poses) + 1, dtype=np.int64)
    at[0] = turns.index[home_angles]
    for i, p in enumerate(poses):
        if p.angles is not None:
            at[i + 1] = turns.index[p.angles]
    return turns, at


def _from_home(order: list[int]) -> list[int]:
    """The cyclic tour ``order`` started at home."""
    home = order.index(0)
    return order[home:] + order[:home]


class _Reinsertion:
    """The state of :func:`reinsert`: the tour as an array, each node's place and
    orientation, the directions in use, and per MP its candidates and near nodes."""

    def __init__(self, order: list[int], poses: list[Pose],
                 choices: Sequence[Sequence[Pose]], translation: FloatArray,
                 home_angles: tuple[float, float], config: PlanConfig) -> None:
        self.poses, self.choices, self.translation, self.config = (poses, choices,
                                                                   translation, config)
        self.turns, self.at = _table(choices, poses, home_angles, config)
        self.weight = config.direction_weight
        self.used = Counter(direction_of(poses[v - 1].angles) for v in order if v)
        mps = [v for v in order if v]
        # per MP on the tour: its candidates' table indices (k,), touch costs (k,), directions
        self.cands = {v: self.turns.of([c.angles for c in choices[v - 1]
                                        if c.angles is not None]) for v in mps}
        self.touches = {v: np.array([touch_cost(c, config) for c in choices[v - 1]])
                        for v in mps}
        self.directions = {v: [direction_of(c.angles) for c in choices[v - 1]] for v in mps}
        # per MP, its NEAR_PLACES nearest nodes on the tour: it is tried next to those only
        # (a place among far nodes costs more translation than any turn it saves)
        nodes = np.array(order)
        nearest = nearest_on_tour(translation, nodes, NEAR_PLACES)
        self.near = {int(v): nearest[k] for k, v in enumerate(nodes) if v}
        self.where = np.zeros(len(poses) + 1, dtype=np.int64)
        self.line = np.array(order, dtype=np.int64)  # no list copies per MP
        self.where[self.line] = np.arange(len(self.line))

    def here(self, v: int, k: int) -> float:
        """What MP ``v`` at place ``k`` adds to the tour now: the direction v alone uses
        goes with it."""
        line, t, rot, at = self.line, self.translation, self.turns.time, self.at
        a, b = int(line[k - 1]), int(line[(k + 1) % len(line)])
        pose = self.poses[v - 1]
        return float(t[a, v] + t[v, b] - t[a, b]
                     + rot[at[a], at[v]] + rot[at[v], at[b]] - rot[at[a], at[b]]
                     + touch_cost(pose, self.config)
                     + self.weight * (self.used[direction_of(pose.angles)] == 1))

    def gaps(self, v: int, k: int) -> tuple[IntArray, IntArray]:
        """The gaps beside each near node of ``v`` once v (at ``k``) is out: the places of
        the nodes before and after each gap (the place after v's skips it)."""
        size = len(self.line)
        mid = self.where[self.near[v]]
        mid = mid[mid != k]
        before = (mid - 1) % size
        before = np.where(before == k, (before - 1) % size, before)
        p_at = np.unique(np.concatenate([mid, before]))
        q_at = (p_at + 1) % size
        return p_at, np.where(q_at == k, (q_at + 1) % size, q_at)

    def best(self, v: int, k: int) -> tuple[float, int, int]:
        """The cheapest gap and candidate for ``v``: (what it adds, gap place, candidate)."""
        p_at, q_at = self.gaps(v, k)
        p_nodes, q_nodes = self.line[p_at], self.line[q_at]
        t, rot = self.translation, self.turns.time
        cand, lean = self.cands[v], self.touches[v]
        if self.weight:  # a direction no other MP uses comes with it
            mine = direction_of(self.poses[v - 1].angles)
            lean = lean + self.weight * np.array([self.used[d] - (d == mine) == 0
                                                  for d in self.directions[v]])
        ap, aq = self.at[p_nodes], self.at[q_nodes]
        cost = ((t[p_nodes, v] + t[v, q_nodes] - t[p_nodes, q_nodes] - rot[ap, aq])[:, None]
                + rot[ap[:, None], cand[None, :]] + rot[cand[:, None], aq[None, :]].T
                + lean[None])
        with np.errstate(invalid="ignore"):
            at_best = int(np.nanargmin(np.where(np.isfinite(cost), cost, np.inf)))
        row, pick = divmod(at_best, len(cand))
        return float(cost[row, pick]), int(p_at[row]), pick

    def move(self, v: int, k: int, place: int, pick: int) -> None:
        """Put ``v`` (at ``k``) after the node at ``place``, in candidate ``pick``."""
        gap = place - (place > k)  # the node before, in the tour without v
        rest = np.delete(self.line, k)
        self.line = np.concatenate([rest[:gap + 1], [v], rest[gap + 1:]])
        self.where[self.line] = np.arange(len(self.line))
        self.used[direction_of(self.poses[v - 1].angles)] -= 1
        self.poses[v - 1] = self.choices[v - 1][pick]
        self.at[v] = self.cands[v][pick]
        self.used[direction_of(self.poses[v - 1].angles)] += 1


def reinsert(tour: Sequence[int], chosen: Sequence[Pose],
             choices: Sequence[Sequence[Pose]], translation: FloatArray,
             home_angles: tuple[float, float], config: PlanConfig,
             passes: int = 10, deadline: float | None = None
             ) -> tuple[list[int], list[Pose]]:
    """A local search that moves MPs and changes their orientation in one step: each MP in
    turn is taken out of the tour and put back where, in whichever of its candidates, the
    tour's time (translation plus rotation) plus its touch cost grows least; it moves when
    that is cheaper than where it was. Passes repeat until none moves an MP.

    The alternation of exact assignment and re-sequencing cannot make this move: an MP
    measured among the wrong neighbours costs two turns, and neither its orientation alone
    nor its place alone removes them.

    Parameters
    ----------
    tour : sequence of int
        Matrix nodes from home (0).
    chosen : sequence of Pose
        Per MP, the pose it has now (those off the tour are left as they are).
    choices : sequence of sequences of Pose
        Per MP, its candidates.
    translation : (n + 1, n + 1) float
        Translation time between nodes (inf where no local path).
    home_angles : (A, B)
    config : PlanConfig
    passes : int
        Most passes.
    deadline : float, optional
        ``time.monotonic()`` at which the search stops where it is (its moves so far kept).

    Returns
    -------
    tour : list of int
    chosen : list of Pose
    """
    state = _Reinsertion([int(v) for v in tour], list(chosen), choices, translation,
                         home_angles, config)
    for _ in range(passes):
        moved = False
        for v in [int(w) for w in state.line if w != 0]:
            if passed(deadline):
                break
            k = int(state.where[v])
            cost, place, pick = state.best(v, k)
            if cost < state.here(v, k) - tol.time:
                state.move(v, k, place, pick)
                moved = True
        if not moved:
            break
    return _from_home(state.line.tolist()), state.poses


class _RunMoves:
    """The state of :func:`move_runs`: the tour, its poses, each node's orientation in the
    rotation table, the directions in use, and per MP its candidates by angles."""

    def __init__(self, order: list[int], poses: list[Pose],
                 choices: Sequence[Sequence[Pose]], translation: FloatArray,
                 home_angles: tuple[float, float], config: PlanConfig) -> None:
        self.order, self.poses, self.translation, self.config = (order, poses, translation,
                                                                 config)
        self.home_angles = home_angles
        self.turns, self.at = _table(choices, poses, home_angles, config)
        self.weight = config.direction_weight
        self.used = Counter(direction_of(self.angles_of(v)) for v in order if v)
        # per MP on the tour: its candidates by angles, and their touch costs
        self.by_angles = {v: {c.angles: c for c in choices[v - 1]} for v in order if v}
        self.lean_at = {v: {c.angles: touch_cost(c, config) for c in choices[v - 1]}
                        for v in order if v}

    def angles_of(self, v: int) -> tuple[float, float]:
        """Node ``v``'s head angles (home's for 0)."""
        if v == 0:
            return self.home_angles
        angles = self.poses[v - 1].angles
        assert angles is not None
        return angles

    def run_end(self, start: int) -> int:
        """The last place of the run (one orientation) that starts at ``start``."""
        end, order, at = start, self.order, self.at
        while end + 1 < len(order) and at[order[end + 1]] == at[order[start]]:
            end += 1
        return end

    def here(self, start: int, end: int) -> float:
        """What the run at places ``start`` to ``end`` adds to the tour where it is."""
        order, t, rot, at = self.order, self.translation, self.turns.time, self.at
        run = order[start:end + 1]
        a, b = order[start - 1], order[(end + 1) % len(order)]
        mine = direction_of(self.angles_of(run[0]))
        lean = (sum(touch_cost(self.poses[v - 1], self.config) for v in run)
                + self.weight * (self.used[mine] == len(run)))
        return float(t[a, run[0]] + t[run[-1], b] - t[a, b]
                     + rot[at[a], at[run[0]]] + rot[at[run[0]], at[b]] - rot[at[a], at[b]]
                     + lean)

    def best(self, run: list[int], rest: list[int]
             ) -> tuple[float, int, tuple[float, float], bool] | None:
        """The cheapest place in ``rest`` for ``run``, forwards or reversed, in an
        orientation all its MPs have: (what it adds, the place before, angles, reversed)."""
        t, rot, at = self.translation, self.turns.time, self.at
        mine = direction_of(self.angles_of(run[0]))
        inner = sum(t[u, w] for u, w in itertools.pairwise(run))
        flipped = sum(t[w, u] for u, w in itertools.pairwise(run)) - inner
        shared = set.intersection(*(set(self.by_angles[v]) for v in run))
        best: tuple[float, int, tuple[float, float], bool] | None = None
        p_nodes = np.array(rest)
        q_nodes = np.roll(p_nodes, -1)
        ap = at[p_nodes]
        aq = np.roll(ap, -1)
        base = t[p_nodes, q_nodes] + rot[ap, aq]
        for o in sorted(x for x in shared if x is not None):
            lean_o = (sum(self.lean_at[v][o] for v in run)
                      + self.weight * (self.used[direction_of(o)]
                                       - len(run) * (direction_of(o) == mine) == 0))
            oo = self.turns.index[o]
            for flip in (False, True):
                first, last = (run[-1], run[0]) if flip else (run[0], run[-1])
                with np.errstate(invalid="ignore"):  # inf - inf: no local path
                    cost = (t[p_nodes, first] + t[last, q_nodes] + rot[ap, oo] + rot[oo, aq]
                            - base + lean_o + (flipped if flip else 0.0))
                cost = np.where(np.isfinite(cost), cost, np.inf)
                k = int(np.argmin(cost))
                if best is None or cost[k] < best[0]:
                    best = (float(cost[k]), k, o, flip)
        return best

    def move(self, run: list[int], rest: list[int], k: int, o: tuple[float, float],
             flip: bool) -> None:
        """Put ``run`` after place ``k`` of ``rest``, reversed or not, in angles ``o``."""
        mine = direction_of(self.angles_of(run[0]))
        piece = run[::-1] if flip else run
        self.order = [*rest[:k + 1], *piece, *rest[k + 1:]]
        for v in run:
            self.poses[v - 1] = self.by_angles[v][o]
            self.at[v] = self.turns.index[o]
        self.used[mine] -= len(run)
        self.used[direction_of(o)] += len(run)


def move_runs(tour: Sequence[int], chosen: Sequence[Pose],
              choices: Sequence[Sequence[Pose]], translation: FloatArray,
              home_angles: tuple[float, float], config: PlanConfig,
              passes: int = 10, deadline: float | None = None
              ) -> tuple[list[int], list[Pose]]:
    """A local search over runs (maximal stretches of the tour measured in one
    orientation): each run in turn is taken out and put back, forwards or reversed, in
    whichever orientation every MP of the run has among its candidates, where the tour's
    time plus touch cost grows least; it moves when that is cheaper than where it was.

    This is the move the single-MP search (:func:`reinsert`) cannot make: a stretch measured
    away from the other MPs that share its orientation costs two turns, and moving one of
    its MPs at a time gains nothing until the last has moved.

    Parameters and returns as :func:`reinsert`.
    """
    state = _RunMoves([int(v) for v in tour], list(chosen), choices, translation,
                      home_angles, config)
    for _ in range(passes):
        moved = False
        start = 1
        while start < len(state.order):
            if passed(deadline):
                break
            end = state.run_end(start)
            order = state.order
            run, rest = order[start:end + 1], order[:start] + order[end + 1:]
            found = state.best(run, rest)
            if found is None or not found[0] < state.here(start, end) - tol.time:
                start = end + 1
                continue
            _, k, o, flip = found
            state.move(run, rest, k, o, flip)
            moved = True
            # the scan goes on where the run was (what came after it is there now, or
            # len(run) on when the run went in before it), from the start of the run
            # that holds that place; the next pass sees the runs before it again
            if k + 1 <= start:
                start += len(run)
            while (1 < start < len(state.order)
                   and state.at[state.order[start - 1]] == state.at[state.order[start]]):
                start -= 1
        if not moved:
            break
    return _from_home(state.order), state.poses
