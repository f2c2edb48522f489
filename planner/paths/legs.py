"""Legs as the machine runs them: where the head turns, and a tip path the whole assembly
clears.

A leg from node i to node j turns the head from i's orientation to j's, the machine
standing still (so the tip swings about the pivot), then travels in j's orientation to
Q_j. The turn is made at Q_i when its sweep is free; else the probe first lifts along n_i
or back along the ram (up, for a bridge) by steps of h (up to k0), turns there, and travels
on: through the local path's dummy points, back past the lift point, or across at a height
m h off both normals or back along the ram (the hand programmer's clearance move, m up to
k0). When no turn near Q_i is free, the probe travels in i's orientation and turns near Q_j
instead (at Q_j, or lifted off it; a leg home turns at home). A leg that none of these makes
safe is A_inf.
"""

from __future__ import annotations

import copy
from collections.abc import Callable, Iterable, Iterator, Mapping
from dataclasses import dataclass, replace
from functools import cached_property
from typing import Any

import numpy as np

from planner.arrays import FloatArray
from planner.config import PlanConfig
from planner.geometry.collision import CollisionChecker
from planner.machine.model import HeadFrame
from planner.machine.sweep import AssemblySweep
from planner.parallel import map_in_workers
from planner.paths.matrix import TimeMatrix
from planner.probe.head import rotation_angle, rotation_time
from planner.tolerances import tol


@dataclass(frozen=True)
class Leg:
    """How the probe goes from one node to the next.

    Attributes
    ----------
    lift : (k, 3) float
        Tip points visited in the start orientation before the turn (empty: the head
        turns at the start point, or does not turn).
    rotates : bool
    after_turn : (3,) float
        Where the tip is after the turn (the start point when there is none).
    path : (m, 3) float
        Tip points after the turn, in the end orientation; the last is the end node.
    time : float
        Lift, turn and travel, s.
    """

    lift: FloatArray
    rotates: bool
    after_turn: FloatArray
    path: FloatArray
    time: float


_LegKey = tuple[int, int, float, float, float, float]

POOL_MIN_LEGS = 64
"""Fewer legs than this are realised in this process: a pool's start (the planner pickled,
the body's BVH rebuilt in each worker) costs about a second, a leg some 10 to 30 ms."""


class LegPlanner:
    """Realises the legs of a tour with the whole assembly (see the module's docstring).

    Parameters
    ----------
    tm : TimeMatrix
    checker : CollisionChecker
        The tip path's tests (node test and swept capsule, D0).
    config : PlanConfig
    frame : HeadFrame
    """

    def __init__(self, tm: TimeMatrix, checker: CollisionChecker, config: PlanConfig,
                 frame: HeadFrame) -> None:
        self.tm = tm
        self.checker = checker
        self.config = config
        self.frame = frame
        self.sweep = AssemblySweep(checker.bvh, config, frame)
        # keyed by the two nodes and their poses' angles: a leg depends on the poses (where
        # the head turns, what the assembly sweeps), so a leg realised in one pose is kept
        # when a node changes pose and comes back
        self._cache: dict[_LegKey, Leg | None] = {}

    def _key(self, i: int, j: int) -> _LegKey:
        a = self.tm.angles
        return (i, j, float(a[i, 0]), float(a[i, 1]), float(a[j, 0]), float(a[j, 1]))

    def leg(self, i: int, j: int) -> Leg | None:
        """The leg from node i to node j in their present poses, or None when none is safe
        (cached)."""
        key = self._key(i, j)
        if key not in self._cache:
            self._cache[key] = self._realise(i, j)
        return self._cache[key]

    def prefetch(self, pairs: Iterable[tuple[int, int]], workers: int,
                 progress: Callable[[float], None] | None = None) -> None:
        """Realise the legs of ``pairs`` not cached yet, in ``workers`` processes;
        ``progress`` gets the share of them done as they come in."""
        todo = [p for p in dict.fromkeys(pairs) if self._key(*p) not in self._cache]
        if not todo:
            return
        self.tm.ensure(todo)  # a lazy matrix's local paths first, all at once
        if workers <= 1 or len(todo) < POOL_MIN_LEGS:
            for k, (i, j) in enumerate(todo):
                self.leg(i, j)
                if progress is not None:
                    progress((k + 1) / len(todo))
            return
        pieces = min(len(todo), 8 * workers) if workers > 1 else 1
        chunks = [todo[k::pieces] for k in range(pieces)]  # interleaved: mixes hard and easy
        done = 0
        for chunk, legs in zip(chunks, map_in_workers(_realise_chunk, chunks,
                                                      {"planner": self._for_workers()},
                                                      workers), strict=True):
            self._cache.update(zip([self._key(*p) for p in chunk], legs, strict=True))
            done += len(chunk)
            if progress is not None:
                progress(done / len(todo))

    def _for_workers(self) -> LegPlanner:
        """This planner without the matrix's (N, N) arrays and book (a leg reads the
        nodes, their poses and the local paths; at 5,000 MPs the arrays are 600 MB that
        every worker would load) and without the legs realised so far."""
        empty = np.empty((0, 0))
        slim = copy.copy(self)
        slim.tm = replace(self.tm, times=empty, translation=empty, rotation=empty, book=None)
        slim._cache = {}
        return slim

    def repose(self, tm: TimeMatrix) -> None:
        """Use ``tm`` from now on (the same nodes, some in other poses): legs are realised
        in the poses ``tm`` gives."""
        self.tm = tm

    def forbid(self, i: int, j: int) -> None:
        """Mark the leg from node i to node j unsafe in their present poses (a check outside
        found a contact on it)."""
        self._cache[self._key(i, j)] = None

    def realised(self) -> Iterator[tuple[int, int, Leg | None]]:
        """The legs realised so far between nodes in their present poses: (i, j, leg or
        None when unsafe)."""
        for (i, j, *angles), leg in list(self._cache.items()):
            if self._key(i, j)[2:] == tuple(angles):
                yield i, j, leg

    def _time(self, lift: FloatArray, start: FloatArray, rotates: bool, i: int, j: int,
              after: FloatArray, path: FloatArray) -> float:
        lifted = np.vstack([start, lift]) if len(lift) else start[None]
        moves = np.vstack([after, path])
        length = (float(np.linalg.norm(np.diff(lifted, axis=0), axis=1).sum())
                  + float(np.linalg.norm(np.diff(moves, axis=0), axis=1).sum()))
        turn = float(rotation_time(self.tm.angles[i], self.tm.angles[j], self.config)) \
            if rotates else 0.0
        return length / self.config.speed + turn

    def _realise(self, i: int, j: int) -> Leg | None:
        tm, config = self.tm, self.config
        base = tm.local_path(i, j)
        if base is None:
            return None
        q_i, q_j, n_i = tm.points[i], tm.points[j], tm.normals[i]
        a_i, a_j = tm.angles[i], tm.angles[j]
        s_i, s_j = self.frame.stylus(a_i), self.frame.stylus(a_j)
        dummies = base.dummies
        empty = np.empty((0, 3))
        rotates = float(rotation_angle(a_i, a_j, config.machine.b_wraps)) > tol.angle_deg
        if not rotates:
            path = np.vstack([dummies, q_j[None]])
            if self.sweep.path_is_free(np.vstack([q_i, path]), s_j):
                return Leg(empty, False, q_i, path, self._time(empty, q_i, False, i, j, q_i,
                                                                path))
            return self._lifted(i, j, s_j)
        turned = False  # whether any turn near Q_i was free
        for k, up in self._lifts(n_i):
            lift_point = q_i + k * config.dummy_step * up
            lift = lift_point[None] if k else empty
            if k and not (self.checker.segment_is_free(q_i, lift_point)
                          and self.sweep.translation_is_free(q_i, lift_point, s_i)):
                continue
            free, swung = self.sweep.rotation(lift_point, a_i, a_j)
            if not free:
                continue
            turned = True
            tails = [np.vstack([dummies, q_j[None]])]
            tails.append(np.vstack([lift_point[None], q_i[None], dummies, q_j[None]]) if k
                         else np.vstack([q_i[None], dummies, q_j[None]]))
            tails += [route[1:] for route in
                      self._crossings(q_i, n_i, q_j, tm.normals[j], first=max(k, 1))]
            tails += [route[1:] for route in self._over_the_top(i, j, s_j)]
            for tail in tails:
                route = np.vstack([swung, tail])
                if self.checker.path_is_free(route) and self.sweep.path_is_free(route, s_j):
                    return Leg(lift, True, swung, tail,
                               self._time(lift, q_i, True, i, j, swung, tail))
        # turning near Q_j instead: for the way home (turning at home costs one check), and
        # where no turn near Q_i is free (not where a turn was free but every route on from it
        # was blocked); failing that, outside the envelope (a few checks more, made only for
        # a leg that would otherwise be unsafe)
        leg = self._move_then_turn(i, j) if j == 0 or not turned else None
        return leg if leg is not None else self._turn_outside(i, j)

    def _turn_outside(self, i: int, j: int) -> Leg | None:
        """Out of the body's envelope (:meth:`_envelope_routes`: off n_i, back along the
        ram beyond the body and the probe), turn there, and in again: the hand
        programmer's move for a turn the assembly can make nowhere near the body (a B turn
        with the stylus across the ram sweeps the probe round a disc as wide as it is
        long)."""
        tm = self.tm
        q_i, q_j = tm.points[i], tm.points[j]
        s_i, s_j = self.frame.stylus(tm.angles[i]), self.frame.stylus(tm.angles[j])
        n_i = np.zeros(3) if i == 0 else tm.normals[i]
        n_j = np.zeros(3) if j == 0 else tm.normals[j]
        for route in self._envelope_routes(q_i, n_i, q_j, n_j, s_i, s_j):
            half = len(route) // 2
            out, tail = route[:half], route[half:]  # Q_i, off n_i, .., outside | outside, .., Q_j
            if not (self.checker.path_is_free(out) and self.sweep.path_is_free(out, s_i)):
                continue
            free, swung = self.sweep.rotation(out[-1], tm.angles[i], tm.angles[j])
            if not free:
                continue
            back = np.vstack([swung, tail])
            if self.checker.path_is_free(back) and self.sweep.path_is_free(back, s_j):
                lift = out[1:]
                return Leg(lift, True, swung, tail,
                           self._time(lift, q_i, True, i, j, swung, tail))
        return None

    def _move_then_turn(self, i: int, j: int) -> Leg | None:
        """Travel in the start orientation, turn where the end's orientation is free, go in:
        the turn at q_j, or k h off it along n_j or the ram (at home: at home). The tip
        swings in the turn, so the travel ends where the turn brings it to that point."""
        tm, config = self.tm, self.config
        q_i, q_j = tm.points[i], tm.points[j]
        a_i, a_j = tm.angles[i], tm.angles[j]
        s_i, s_j = self.frame.stylus(a_i), self.frame.stylus(a_j)
        reach = config.probe.reach
        lifts = [(0, tm.normals[j])] if j == 0 else self._lifts(tm.normals[j])
        for k, up in lifts:
            after = q_j + k * config.dummy_step * up
            if k and not (self.checker.segment_is_free(after, q_j)
                          and self.sweep.translation_is_free(after, q_j, s_j)):
                continue
            before = after + reach * (s_i - s_j)  # the same pivot in both orientations
            free, swung = self.sweep.rotation(before, a_i, a_j)
            if not free:
                continue
            path = q_j[None]  # the turn leaves the tip at ``after``
            for route in self._routes(q_i, tm.normals[i], before, up, s_i):
                if self.checker.path_is_free(route) and self.sweep.path_is_free(route, s_i):
                    lift = route[1:]
                    return Leg(lift, True, swung, path,
                               self._time(lift, q_i, True, i, j, swung, path))
        return None

    def _routes(self, a: FloatArray, n_a: FloatArray, b: FloatArray,
                n_b: FloatArray, stylus: FloatArray | None = None) -> list[FloatArray]:
        """Polylines from a to b: straight, then :meth:`_crossings`, then
        :meth:`_envelope_routes` (``stylus``: the orientation they are travelled in)."""
        return [np.array([a, b]), *self._crossings(a, n_a, b, n_b),
                *self._envelope_routes(a, n_a, b, n_b, stylus, stylus)]

    def _crossings(self, a: FloatArray, n_a: FloatArray, b: FloatArray, n_b: FloatArray,
                   first: int = 1) -> list[FloatArray]:
        """a, out by m h, across, in by m h, b (m from ``first`` to k0): off both normals,
        and back along the ram (away from the body for an arm, up for a bridge)."""
        h, ram = self.config.dummy_step, self.frame.ram
        return [np.array([a, a + m * h * off_a, b + m * h * off_b, b])
                for m in range(first, self.config.max_steps + 1)
                for off_a, off_b in ((n_a, n_b), (ram, ram))]

    def _envelope_routes(self, a: FloatArray, n_a: FloatArray, b: FloatArray,
                         n_b: FloatArray, s_a: FloatArray | None = None,
                         s_b: FloatArray | None = None) -> list[FloatArray]:
        """Routes that leave the body's envelope: off the normal by m h (m = 1 and k0), back
        along the ram to a plane beyond the whole body (and the probe), across, and in
        again (how a hand program goes home: out, up, over). With ``exit_routes`` and the
        stylus at each end, the same with the tip first moved sideways under its pivot (a
        stylus leaning into an opening: the tip then follows its head out)."""
        h, ram = self.config.dummy_step, self.frame.ram
        routes = []
        shifts = [(np.zeros(3), np.zeros(3))]
        if self.config.exit_routes and s_a is not None and s_b is not None:
            shifts += list(zip(self._leans(s_a), self._leans(s_b), strict=True))
        for lean_a, lean_b in shifts:
            for m in (1, self.config.max_steps):
                out_a, out_b = a + m * h * n_a + lean_a, b + m * h * n_b + lean_b
                top_a = out_a + max(self._level - float(out_a @ ram), 0.0) * ram
                top_b = out_b + max(self._level - float(out_b @ ram), 0.0) * ram
                if lean_a.any() or lean_b.any():
                    routes.append(np.array([a, out_a - lean_a, out_a, top_a, top_b, out_b,
                                            out_b - lean_b, b]))
                else:
                    routes.append(np.array([a, out_a, top_a, top_b, out_b, b]))
        return routes

    def _leans(self, stylus: FloatArray) -> list[FloatArray]:
        """(3,) float each: sideways moves that bring the tip towards the line its pivot
        runs out on: all the way across the ram, its share along the car or in height
        alone, half of it (an opening's edge may be in the way of the others)."""
        ram = self.frame.ram
        back = -self.config.probe.reach * np.asarray(stylus, dtype=np.float64)
        lean = back - float(back @ ram) * ram
        height = np.array([0.0, 0.0, lean[2]])
        return [lean, lean - height, height, lean / 2]

    @cached_property
    def _level(self) -> float:
        """How far along the ram the whole body and the probe lie behind: beyond it nothing
        is in the way (computed once: it reads every body vertex)."""
        probe = self.config.probe
        reach = probe.reach + probe.head_length
        return (float((self.checker.body.vertices @ self.frame.ram).max()) + reach
                + self.config.clearance_margin)

    def _lifts(self, normal: FloatArray) -> list[tuple[int, FloatArray]]:
        """(k, direction) of the places to turn: the start point, then k h along the normal
        and, where it differs, along the ram (up, for a bridge: a turn that swings the tip
        down needs height, not distance from a wall)."""
        ram = self.frame.ram
        ways = [normal] + ([ram] if float(normal @ ram) < 1 - tol.cosine else [])
        return [(0, normal)] + [(k, way) for k in range(1, self.config.max_steps + 1)
                                for way in ways]

    def _lifted(self, i: int, j: int, stylus: FloatArray) -> Leg | None:
        """Lift along n_i, cross, and lower along n_j by the same k h (k up to k0): the hand
        programmer's clearance move, for a leg whose straight path the probe cannot follow."""
        tm = self.tm
        q_i, q_j = tm.points[i], tm.points[j]
        empty = np.empty((0, 3))
        for route in (self._crossings(q_i, tm.normals[i], q_j, tm.normals[j])
                      + self._over_the_top(i, j, stylus)):
            if self.checker.path_is_free(route) and self.sweep.path_is_free(route, stylus):
                path = route[1:]
                return Leg(empty, False, q_i, path, self._time(empty, q_i, False, i, j, q_i,
                                                               path))
        return None

    def _over_the_top(self, i: int, j: int, stylus: FloatArray | None = None
                      ) -> list[FloatArray]:
        """:meth:`_envelope_routes` from Q_i to Q_j (straight up from home: no offset),
        travelled with ``stylus``."""
        tm = self.tm
        n_i = np.zeros(3) if i == 0 else tm.normals[i]
        n_j = np.zeros(3) if j == 0 else tm.normals[j]
        return self._envelope_routes(tm.points[i], n_i, tm.points[j], n_j, stylus, stylus)


def _realise_chunk(state: Mapping[str, Any], pairs: list[tuple[int, int]]) -> list[Leg | None]:
    planner: LegPlanner = state["planner"]
    return [planner._realise(i, j) for i, j in pairs]
