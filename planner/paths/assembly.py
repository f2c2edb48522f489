"""The assembled probe path: every move from home through the MPs and back, and its summary
in the shape of the paper's Table 4."""

from __future__ import annotations

import itertools
import json
from collections.abc import Callable, Sequence
from dataclasses import asdict, dataclass, field
from enum import StrEnum
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from planner.arrays import FloatArray
from planner.config import PlanConfig
from planner.paths.matrix import TimeMatrix
from planner.points import MPSet
from planner.probe.head import direction_of, rotation_angle, rotation_time
from planner.probe.touches import measuring_path
from planner.tolerances import tol

if TYPE_CHECKING:
    from planner.paths.legs import Leg

TOUCH_BANDS = (0.0, 5.0, 15.0, 30.0, 45.0, 90.0)
"""Edges of the touch-angle bands the summary counts MPs in, deg."""

class MoveKind(StrEnum):
    """What a move of the probe does (plan.json's ``kind``)."""

    ROTATE = "rotate"
    """The head turns in place (from ``from_angles`` to ``angles``)."""
    TRANSITION = "transition"
    """Travel that ends at an approach point or home."""
    DUMMY = "dummy"
    """Travel that ends at a dummy point."""
    POSITION = "position"
    """From the approach point to a feature's pre-hit position."""
    TOUCH = "touch"
    """The measuring move onto the surface."""
    RETRACT = "retract"
    """Back off the surface after a touch."""
    CHANGE = "change"
    """The probe build changes at the rack (to ``build``), the head standing still: the
    tip jumps from the old build's reach to the new one's along the stylus."""


MOVE_KINDS = tuple(k.value for k in MoveKind)
"""Every :class:`MoveKind`'s value."""

TRAVEL = (MoveKind.TRANSITION, MoveKind.DUMMY)
"""The moves between MPs."""

MEASURING = (MoveKind.POSITION, MoveKind.TOUCH, MoveKind.RETRACT)
"""The moves at an MP, exempt from its clearance to the measured surface."""


@dataclass(frozen=True)
class Move:
    """One step of the probe.

    Attributes
    ----------
    kind : MoveKind
        (a string is taken as its value)
    end : (x, y, z)
        Where the tip centre is after the move (mm).
    length : float
        mm (0 for a rotation).
    time : float
        s.
    mp : str or None
        The MP the move belongs to (the one being measured, or approached).
    angles : (A, B) or None
        Head angles after the move; for a rotation ``from_angles`` holds the start.
    from_angles : (A, B) or None
    """

    kind: MoveKind
    end: tuple[float, float, float]
    length: float
    time: float
    mp: str | None = None
    angles: tuple[float, float] | None = None
    from_angles: tuple[float, float] | None = None
    build: str | None = None
    """The probe build on during the move (None: the configuration's first)."""


@dataclass(frozen=True)
class Summary:
    """The paper's Table 4 rows for one path, plus what else an engineer asks."""

    transition_time: float
    measuring_time: float
    rotation_time: float
    rotations: int
    dummy_points: int
    probe_directions: int
    translation_segments: int
    total_time: float
    measured: int
    inaccessible: dict[str, str] = field(default_factory=dict)
    touch_angle_mean: float = 0.0
    """Mean angle between the stylus and -n over the measured MPs, deg."""
    touch_angle_max: float = 0.0
    touch_angles: dict[str, int] = field(default_factory=dict)
    """MPs per band of that angle (:data:`TOUCH_BANDS`), e.g. ``{"0-5": 120, ...}``."""
    changes: int = 0
    """Probe build changes at the rack."""
    change_time: float = 0.0
    """Their time, s, the travel to and from the rack included."""
    builds: dict[str, str] = field(default_factory=dict)
    """MP id to the probe build that measures it (empty: the only build measures all)."""

    @staticmethod
    def format_value(label: str, value: float, thousands: bool = False) -> str:
        """A Table 4 value as it is shown: counts as integers, times to 0.1 s.

        Examples
        --------
        >>> Summary.format_value("number of rotations", 51.0)
        '51'
        >>> Summary.format_value("rotation time (s)", 1488.94, thousands=True)
        '1,488.9'
        """
        if label.startswith("number of"):
            return f"{round(value):,d}" if thousands else f"{round(value):d}"
        return f"{value:,.1f}" if thousands else f"{value:.1f}"

    def rows(self) -> list[tuple[str, float]]:
        """(label, value) rows in Table 4's order."""
        return [("probe transition time (s)", self.transition_time),
                ("measuring moves time (s)", self.measuring_time),
                ("rotation time (s)", self.rotation_time),
                ("number of rotations", self.rotations),
                ("number of dummy points", self.dummy_points),
                ("number of probe directions", self.probe_directions),
                ("number of translation segments", self.translation_segments),
                ("mean touch angle (deg)", self.touch_angle_mean),
                ("total inspection time (s)", self.total_time)]

    def build_line(self) -> str:
        """The MPs each probe build measures and the changes, in one line (empty when one
        build measures every MP).

        Examples
        --------
        >>> Summary(0, 0, 0, 0, 0, 0, 0, 0, 2, changes=2, change_time=55.5,
        ...         builds={"a": "straight", "b": "ext200"}).build_line()
        'probe builds: straight 1 MPs, ext200 1 MPs; 2 changes at the rack, 55.5 s'
        """
        counts: dict[str, int] = {}
        for build in self.builds.values():
            counts[build] = counts.get(build, 0) + 1
        if len(counts) < 2 and not self.changes:
            return ""
        each = ", ".join(f"{name} {n} MPs" for name, n in counts.items())
        return f"probe builds: {each}; {self.changes} changes at the rack, {self.change_time:.1f} s"

    def touch_line(self) -> str:
        """The touch-angle distribution in one line.

        Examples
        --------
        >>> Summary(0, 0, 0, 0, 0, 0, 0, 0, 2, touch_angle_mean=8.0, touch_angle_max=12.0,
        ...         touch_angles={"0-5": 1, "5-15": 1}).touch_line()
        'touch angle from -n: 0-5 deg 1, 5-15 deg 1; mean 8.0 deg, max 12.0 deg'
        """
        bands = ", ".join(f"{band} deg {count}" for band, count in self.touch_angles.items())
        return (f"touch angle from -n: {bands or 'none'}; mean {self.touch_angle_mean:.1f} "
                f"deg, max {self.touch_angle_max:.1f} deg")


@dataclass(frozen=True)
class Plan:
    """A complete probe path.

    Attributes
    ----------
    name : str
        ``optimised`` or ``baseline``.
    sequence : list of str
        MP ids in measuring order.
    moves : list of Move
    summary : Summary
    """

    name: str
    sequence: list[str]
    moves: list[Move]
    summary: Summary

    def to_dict(self) -> dict[str, Any]:
        """Plain data for JSON."""
        return asdict(self)

    @classmethod
    def from_dict(cls, data: dict[str, Any]) -> Plan:
        """The inverse of :meth:`to_dict`."""
        moves = [Move(**{**m, "kind": MoveKind(m["kind"]), "end": tuple(m["end"]),
                         "angles": _pair(m["angles"]), "from_angles": _pair(m["from_angles"])})
                 for m in data["moves"]]
        return cls(data["name"], list(data["sequence"]), moves, Summary(**data["summary"]))


def _pair(v: Any) -> tuple[float, float] | None:
    return None if v is None else (float(v[0]), float(v[1]))


def _pt(p: FloatArray) -> tuple[float, float, float]:
    return (float(p[0]), float(p[1]), float(p[2]))


class PathBuilder:
    """Collects moves, counting as the paper's Table 4 does."""

    def __init__(self, config: PlanConfig, start: FloatArray, angles: tuple[float, float]):
        self.config = config
        self.moves: list[Move] = []
        self.position = np.asarray(start, dtype=np.float64)
        self.angles = angles
        self.directions: set[tuple[float, float] | None] = set()

    def rotate_to(self, angles: tuple[float, float], mp: str | None,
                  tip_after: FloatArray | None = None) -> None:
        """Turn the head (nothing when already there). ``tip_after`` is where the tip is
        after the turn (it swings about the pivot); the move's end records it."""
        if rotation_angle(self.angles, angles, self.config.machine.b_wraps) <= tol.angle_deg:
            return
        t = float(rotation_time(self.angles, angles, self.config))
        if tip_after is not None:
            self.position = np.asarray(tip_after, dtype=np.float64)
        self.moves.append(Move(MoveKind.ROTATE, _pt(self.position), 0.0, t, mp, angles,
                               self.angles))
        self.angles = angles

    def go(self, kind: MoveKind | str, point: FloatArray, mp: str | None) -> None:
        """A straight move to ``point``."""
        length = float(np.linalg.norm(point - self.position))
        self.moves.append(Move(MoveKind(kind), _pt(point), length, length / self.config.speed, mp,
                               self.angles))
        self.position = np.asarray(point, dtype=np.float64)

    def measure(self, mps: MPSet, index: int) -> None:
        """The measuring moves of MP ``index`` (the probe is at its approach point)."""
        mp = mps[index]
        path = measuring_path(mp, self.config)
        self.directions.add(direction_of(self.angles))  # A0 at any B: one direction
        for p, kind in zip(path.points[1:], path.kinds, strict=True):
            self.go(kind, p, mp.id)

    def summary(self, measured: int, inaccessible: dict[str, str],
                touch_angles: Sequence[float] = ()) -> Summary:
        """Table 4 of the moves so far; ``touch_angles`` are the measured MPs' angles between
        stylus and -n, deg."""
        leans = np.asarray(touch_angles, dtype=np.float64)
        # a band holds lo < angle <= hi (the first also 0): a touch at the 45 deg limit
        # belongs with those inside it
        band = np.digitize(leans, TOUCH_BANDS[1:-1], right=True)
        counts = np.bincount(band, minlength=len(TOUCH_BANDS) - 1)
        bands = {f"{lo:g}-{hi:g}": int(c)
                 for lo, hi, c in zip(TOUCH_BANDS[:-1], TOUCH_BANDS[1:], counts, strict=True)
                 if c}
        def total(*kinds: str) -> float:
            return float(sum(m.time for m in self.moves if m.kind in kinds))
        rot = [m for m in self.moves if m.kind == MoveKind.ROTATE]
        trans = [m for m in self.moves if m.kind in TRAVEL]
        return Summary(
            transition_time=total("transition", "dummy"),
            measuring_time=total("touch", "retract", "position"),
            rotation_time=total("rotate"), rotations=len(rot),
            dummy_points=sum(m.kind == MoveKind.DUMMY for m in self.moves),
            probe_directions=len(self.directions), translation_segments=len(trans),
            total_time=float(sum(m.time for m in self.moves)), measured=measured,
            inaccessible=inaccessible,
            touch_angle_mean=float(leans.mean()) if len(leans) else 0.0,
            touch_angle_max=float(leans.max()) if len(leans) else 0.0, touch_angles=bands)


def assemble(tm: TimeMatrix, mps: MPSet, tour: list[int], config: PlanConfig,
             inaccessible: dict[str, str], name: str = "optimised",
             legs: Callable[[int, int], Leg | None] | None = None) -> Plan:
    """The full path for a tour over matrix nodes (0 = home, i = MP i - 1).

    Parameters
    ----------
    tm : TimeMatrix
    mps : MPSet
    tour : list of int
        Starts at 0; the return home is added.
    config : PlanConfig
    inaccessible : dict
        MP id to the reason it is left out.
    name : str
    legs : callable, optional
        The leg from node i to node j as the machine runs it (see
        :class:`planner.paths.legs.LegPlanner`): lift, turn about the pivot, travel. Without
        it the head turns at the start point with the tip held still (the tip-only model).

    Returns
    -------
    Plan

    Raises
    ------
    ValueError
        When a leg of the tour has no local path (A_inf).
    """
    home = tm.points[0]
    b = PathBuilder(config, home, config.home_angles)
    nodes = [*tour, 0]
    for i, j in itertools.pairwise(nodes):
        if legs is not None:
            _run_leg(b, legs(i, j), tm, mps, config, i, j)
            continue
        path = tm.local_path(i, j)
        if path is None:
            raise ValueError(f"no local path between nodes {i} and {j} (A_inf)")
        mp_id = mps[j - 1].id if j else None
        target = config.home_angles if j == 0 else tm.poses[j - 1].angles
        assert target is not None
        b.rotate_to(target, mp_id)
        for d in path.dummies:
            b.go("dummy", d, mp_id)
        b.go("transition", tm.points[j], mp_id)
        if j:
            b.measure(mps, j - 1)
    sequence = [mps[j - 1].id for j in tour if j]
    return Plan(name, sequence, b.moves, b.summary(len(sequence), inaccessible,
                                                   touch_angles(tm, tour)))


def touch_angles(tm: TimeMatrix, tour: Sequence[int]) -> list[float]:
    """The angle between stylus and -n of every MP on ``tour`` (matrix nodes), deg."""
    return [tm.poses[j - 1].angle_to_normal for j in tour if j]


def _run_leg(b: PathBuilder, leg: Leg | None, tm: TimeMatrix, mps: MPSet, config: PlanConfig,
             i: int, j: int) -> None:
    if leg is None:
        raise ValueError(f"no safe leg between nodes {i} and {j}")
    mp_id = mps[j - 1].id if j else None
    target = config.home_angles if j == 0 else tm.poses[j - 1].angles
    assert target is not None
    for p in leg.lift:
        b.go("dummy", p, mp_id)
    if leg.rotates:
        b.rotate_to(target, mp_id, leg.after_turn)
    for p in leg.path[:-1]:
        b.go("dummy", p, mp_id)
    b.go("transition", leg.path[-1], mp_id)
    if j:
        b.measure(mps, j - 1)


def save_json(data: dict[str, Any], path: str | Path) -> None:
    """Write plain data as indented JSON."""
    Path(path).write_text(json.dumps(data, indent=1), encoding="utf-8")
