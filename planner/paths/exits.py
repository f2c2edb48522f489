"""Ways out of the body along the ram: the route a probe reaching deep into the body (a
far arm across the cabin) takes when no dummy point joins its approach point to another.

From the approach point Q: out along the MP's normal by m h (m = 1, then k0), sideways
across the ram by s (none first, then along the car or in height, step by step up to the
probe's reach: a stylus leaning into an opening has its head beside the tip), then back
along the ram to a plane beyond the whole body and the probe, where nothing is in the way.
Two points join through their ways out and the move between their ends. Each point's way
out is found once (the tip's test only: the legs then check the whole assembly,
:mod:`planner.paths.legs`).

Written here, not taken from a library: it is the hand programmer's "out, back, over" in
this project's collision tests.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from planner.arrays import FloatArray
from planner.config import MachineKind, PlanConfig
from planner.geometry.collision import CollisionChecker
from planner.machine.model import ram_direction

SIDE_STEP = 50.0
"""mm: the step of the sideways move."""

__all__ = ["SIDE_STEP", "WaysOut"]


@dataclass
class WaysOut:
    """Each point's way out, found when first asked (None: the machine's ram direction is
    not fixed by its configuration, so there is no "back along the ram" to go).

    Parameters
    ----------
    checker : CollisionChecker
    config : PlanConfig
    """

    checker: CollisionChecker
    config: PlanConfig
    _known: dict[int, FloatArray | None] = field(default_factory=dict, repr=False)

    @property
    def ram(self) -> FloatArray | None:
        """(3,) float: the unit direction from the head back along the ram (fixed by the
        configuration), or None."""
        machine = self.config.machine
        if machine.ram_direction is None and machine.kind == MachineKind.HORIZONTAL_ARM:
            return None  # its ram comes from the MPs' normals, which a pair does not know
        return ram_direction(machine)

    def level(self, ram: FloatArray) -> float:
        """How far along the ram the body and the probe lie behind (beyond it nothing is)."""
        if not hasattr(self, "_level"):
            probe = self.config.probe
            self._level = (float((self.checker.body.vertices @ ram).max()) + probe.reach
                           + probe.head_length + self.config.clearance_margin)
        return self._level

    def way_out(self, key: int, q: FloatArray, n: FloatArray) -> FloatArray | None:
        """(k, 3) float: the polyline from ``q`` (first) to its end beyond the body (last),
        or None when none is free; remembered under ``key`` (-1: not remembered)."""
        if key >= 0 and key in self._known:
            return self._known[key]
        found = self._search(q, n)
        if key >= 0:
            self._known[key] = found
        return found

    def _search(self, q: FloatArray, n: FloatArray) -> FloatArray | None:
        ram = self.ram
        if ram is None:
            return None
        h, k0 = self.config.dummy_step, self.config.max_steps
        level = self.level(ram)
        across = [a for a in (np.cross(ram, [0.0, 0.0, 1.0]), np.array([0.0, 0.0, 1.0]))
                  if np.linalg.norm(a) > 0.5]
        most = int(self.config.probe.reach // SIDE_STEP)
        shifts = [np.zeros(3)] + [sign * k * SIDE_STEP * a / np.linalg.norm(a)
                                  for k in range(1, most + 1) for a in across
                                  for sign in (1.0, -1.0)]
        for m in (1, k0):
            out = q + m * h * n
            for shift in shifts:
                side = out + shift
                end = side + max(level - float(side @ ram), 0.0) * ram
                route = np.array([q, out, side, end]) if shift.any() else np.array(
                    [q, out, end])
                if self.checker.path_is_free(route):
                    return route
        return None

    def join(self, a: tuple[int, FloatArray, FloatArray], b: tuple[int, FloatArray, FloatArray]
             ) -> FloatArray | None:
        """(k, 3) float: the dummy points from a to b through their ways out (each end given
        as key, point, normal), or None."""
        out_a = self.way_out(*a)
        out_b = self.way_out(*b)
        if out_a is None or out_b is None:
            return None
        if not self.checker.segment_is_free(out_a[-1], out_b[-1]):
            return None
        out: FloatArray = np.vstack([out_a[1:], out_b[1:][::-1]])
        return out
