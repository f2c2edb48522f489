"""The plan as a DMIS 5.x program the CMM runs (see shared/reference/DMIS.md).

Every planned move, dummy points included, is an explicit ``GOTO``; every head orientation
used is an ``SNSDEF`` and each rotation an ``SNSLCT``; each MP is a feature definition with
its measurement block.
"""

from __future__ import annotations

import re
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from typing import Any, Literal

import numpy as np

from planner.config import PlanConfig
from planner.machine.model import HeadFrame, head_frame, place_parts
from planner.paths.assembly import TRAVEL, MoveKind, Plan
from planner.points import MeasuringPoint, MPSet, MPType
from planner.probe.feature_clearance import ZONE_MARGIN
from planner.probe.touches import measuring_path, sheet_thickness

MAX_LINE = 80


@dataclass(frozen=True)
class DmisOptions:
    """What DMIS consumers disagree on, and the number format.

    Attributes
    ----------
    precision : int
        Decimals of coordinates (vectors get two more).
    angle_convention : {"native", "b_negated"}
        ``b_negated`` writes -B in SNSDEF, for wrists whose reader flips B.
    feedrate : {"speed", "percent"}
        FEDRAT as mm/s from the configuration, or as a percentage.
    feedrate_percent : float
    touches : {"ptmeas", "goto"}
        ``goto`` also writes a GOTO to each touch's pre-hit point (which the CMM otherwise
        derives from the PTMEAS vector and APPRCH).
    program_name : str
    change_macro : str or None
        A probe change also writes ``CALL/M(<change_macro>),'FROM','TO'`` before its
        ``SNSLCT`` (the cell's own macro that puts a build away and picks another up).
    """

    precision: int = 3
    angle_convention: Literal["native", "b_negated"] = "native"
    feedrate: Literal["speed", "percent"] = "speed"
    feedrate_percent: float = 50.0
    touches: Literal["ptmeas", "goto"] = "ptmeas"
    program_name: str = "PROBEPATH"
    change_macro: str | None = None


def labels_for(ids: list[str]) -> dict[str, str]:
    """DMIS labels for MP ids: upper case, letters, digits and underscores, unique.

    Examples
    --------
    >>> labels_for(["h-1", "H_1", "7a"])
    {'h-1': 'H_1', 'H_1': 'H_1_2', '7a': 'P7A'}
    """
    out: dict[str, str] = {}
    used: set[str] = set()
    for mp_id in ids:
        base = re.sub(r"[^A-Z0-9_]", "_", mp_id.upper())[:20] or "P"
        if not base[0].isalpha():
            base = "P" + base
        label, n = base, 1
        while label in used:
            n += 1
            label = f"{base}_{n}"
        used.add(label)
        out[mp_id] = label
    return out


def sensor_label(angles: tuple[float, float], build: str | None = None) -> str:
    """``A7P5BM90`` style label of a head orientation (as the S(...) name), after its
    build's name when given.

    Examples
    --------
    >>> sensor_label((7.5, -90.0)), sensor_label((90.0, 0.0), "ext200")
    ('A7P5BM90', 'EXT200_A90B0')
    """
    def fmt(v: float) -> str:
        return (f"{v:.1f}".rstrip("0").rstrip(".")).replace("-", "M").replace(".", "P")
    label = f"A{fmt(angles[0])}B{fmt(angles[1])}"
    return label if build is None else f"{build.upper()}_{label}"


class _Writer:
    def __init__(self, options: DmisOptions) -> None:
        self.lines: list[str] = []
        self.p = options.precision
        self.approach = float("nan")  # the SNSET/APPRCH and RETRCT in force

    def approach_distance(self, distance: float) -> None:
        """Set APPRCH and RETRCT where they change."""
        if not abs(distance - self.approach) <= 10.0 ** -self.p / 2:
            self.add(f"SNSET/APPRCH,{self.num(distance)}")
            self.add(f"SNSET/RETRCT,{self.num(distance)}")
            self.approach = distance

    def num(self, v: float, extra: int = 0) -> str:
        text = f"{v:.{self.p + extra}f}"
        return "0." + "0" * (self.p + extra) if float(text) == 0 else text

    def vec(self, v: np.ndarray, extra: int = 0) -> str:
        return ",".join(self.num(float(x), extra) for x in v)

    def add(self, statement: str) -> None:
        """Write a statement, continuing with '$' so no line exceeds 80 characters."""
        while len(statement) > MAX_LINE:
            cut = statement.rfind(",", 0, MAX_LINE - 1)
            if cut <= 0:
                raise ValueError(f"cannot wrap: {statement}")
            self.lines.append(statement[: cut + 1] + "$")
            statement = statement[cut + 1:]
        self.lines.append(statement)


def write_dmis(plan: Plan, mps: MPSet, config: PlanConfig,
               options: DmisOptions | None = None,
               scene: Mapping[str, Any] | None = None) -> str:
    """The DMIS program of a plan.

    Parameters
    ----------
    plan : Plan
    mps : MPSet
        The MPs the plan measures (looked up by id).
    config : PlanConfig
        For the probe (stylus length, tip), the speed and the safety distance.
    options : DmisOptions, optional
    scene : mapping, optional
        The plan's fixture and table (:attr:`planner.pipeline.PlanResult.scene`): the
        ``$$`` header names each fixture part with its file's digest, and the table.

    Returns
    -------
    str
    """
    opt = options or DmisOptions()
    w = _Writer(opt)
    by_id = {p.id: p for p in mps}
    labels = labels_for([p.id for p in mps])
    first = config.probes[0].name
    builds = {b.name: config.for_build(b) for b in config.probes}
    on = builds[first]
    name = re.sub(r"[^A-Z0-9_]", "_", opt.program_name.upper())
    w.add(f"DMISMN/'{name}',05.2")
    w.add("UNITS/MM,ANGDEC,MMPS")
    w.add("MODE/PROG,MAN")
    if opt.feedrate == "speed":
        w.add(f"FEDRAT/POSVEL,MMPS,{w.num(config.speed)}")
    else:
        w.add(f"FEDRAT/POSVEL,PCENT,{w.num(opt.feedrate_percent)}")
    frame = head_frame(config.machine, mps.normals)
    _machine_lines(w, on, frame)
    for build in builds.values():
        _build_lines(w, build, frame)
    _scene_lines(w, scene or {})
    w.approach_distance(on.safety_distance - on.probe.tip_diameter / 2)
    home = (float(config.home_angles[0]), float(config.home_angles[1]))
    label = _sensors(w, plan, builds, first, home, frame, opt)
    w.add(f"SNSLCT/S({label(first, home)})")
    w.add(f"GOTO/CART,{w.vec(np.asarray(config.home, dtype=np.float64))}")  # start at home
    measured: set[str] = set()
    current = first
    for m in plan.moves:
        if m.kind == MoveKind.ROTATE:
            assert m.angles is not None
            w.add(f"SNSLCT/S({label(current, m.angles)})")
        elif m.kind == MoveKind.CHANGE:
            assert m.angles is not None and m.build is not None
            w.lines.append(f"$$ probe change {current} -> {m.build}")
            if opt.change_macro:
                w.add(f"CALL/M({opt.change_macro.upper()}),'{current}','{m.build}'")
            current = m.build
            on = builds[current]
            w.add(f"SNSLCT/S({label(current, m.angles)})")
        elif m.kind in TRAVEL:
            w.add(f"GOTO/CART,{w.vec(np.array(m.end))}")
        elif m.mp is not None and m.mp not in measured:
            measured.add(m.mp)
            _feature(w, by_id[m.mp], labels[m.mp], on, opt)
    w.add("ENDFIL")
    return "\n".join(w.lines) + "\n"


def _sensors(w: _Writer, plan: Plan, builds: Mapping[str, PlanConfig], first: str,
             home: tuple[float, float], frame: HeadFrame, opt: DmisOptions
             ) -> Callable[[str, tuple[float, float]], str]:
    """One ``SNSDEF`` per (build, A, B) the plan uses, the home sensor first, each followed
    by its stylus direction and its build; returns the labeller of (build, angles)."""
    sensors: list[tuple[str, tuple[float, float]]] = [(first, home)]
    for m in plan.moves:
        if m.angles is not None and (m.build or first, m.angles) not in sensors:
            sensors.append((m.build or first, m.angles))
    # one build: today's labels; several: each label names its build
    named = len({b for b, _ in sensors}) > 1

    def label(build: str, angles: tuple[float, float]) -> str:
        return sensor_label(angles, build if named else None)

    for build_name, (a, b) in sensors:
        probe = builds[build_name].probe
        b_out = -b if opt.angle_convention == "b_negated" else b
        w.add(f"S({label(build_name, (a, b))})=SNSDEF/PROBE,INDEX,POL,{w.num(a)},"
              f"{w.num(b_out)},0,0,1,{w.num(probe.stylus_length + probe.extension_length)},"
              f"{w.num(probe.tip_diameter)}")
        w.lines.append("$$ stylus direction " + ",".join(
            f"{x:.6f}" for x in frame.stylus([a, b]) + 0.0))
        w.lines.append(f"$$ build {build_name}")
    return label


def _build_lines(w: _Writer, config: PlanConfig, frame: HeadFrame) -> None:
    """One build's block of the ``$$`` header: its name, its pivot and its parts, in the
    forms of the lines before it (``config`` carries that build alone)."""
    w.lines.append(f"$$ build {config.probes[0].name}")
    w.lines.append(f"$$ pivot {config.probe.reach:.6g} mm behind the tip centre along -s")
    for part in place_parts(np.zeros(3), frame.stylus([0.0, 0.0]), frame, config):
        w.lines.append(f"$$ part {part.name}: {part.shape}, radius {part.radius:.6g}, "
                       f"length {part.length:.6g}, clearance {part.clearance:.6g}")


def _machine_lines(w: _Writer, config: PlanConfig, frame: HeadFrame) -> None:
    """The machine, head frame, probe parts and opening model in the ``$$`` header: what
    an independent replay rebuilds every pose from (README, "The program's `$$` header")."""
    probe = config.probe
    parts = place_parts(np.zeros(3), frame.stylus([0.0, 0.0]), frame, config)
    w.lines.append(f"$$ machine {config.machine.kind.value}, ram direction e3")
    w.lines.append("$$ stylus s = sinA sinB e1 - sinA cosB e2 - cosA e3")
    for k, axis in enumerate(frame.axes):
        w.lines.append(f"$$ e{k + 1} {w.vec(axis, 2)}")
    w.lines.append(f"$$ pivot {probe.reach:.6g} mm behind the tip centre along -s")
    for part in parts:
        w.lines.append(f"$$ part {part.name}: {part.shape}, radius {part.radius:.6g}, "
                       f"length {part.length:.6g}, clearance {part.clearance:.6g}")
    w.lines.append("$$ APPRCH, RETRCT: from the ball at contact to the pre-hit point")
    c = config.machine.clearances
    w.lines.append(f"$$ openings {config.openings}, sheet {config.sheet_thickness:.6g} mm "
                   "below the surface along -n")
    w.lines.append("$$ a hole's or slot's own sheet and touch depth: $$ sheet before its FEAT")
    if config.openings == "modelled":
        w.lines.append(f"$$ in a feature tip and stem keep {c.touch:.4g} mm from rims and wall")
        w.lines.append(f"$$   the probe body {c.probe_body:.4g} mm")
        w.lines.append(f"$$ stem zone (depth + {probe.stylus_diameter / 2:.4g} + {c.touch:.4g} + "
                       f"{ZONE_MARGIN:.4g}) / cos(tilt) mm from the tip")
        w.lines.append("$$   checked against the opening there, against the mesh beyond")


def _scene_lines(w: _Writer, scene: Mapping[str, Any]) -> None:
    """The fixture and table the plan keeps clear of, in the ``$$`` header."""
    parts = scene.get("fixture") or []
    table = scene.get("table")
    if not parts and table is None:
        w.lines.append("$$ fixture none, table none: planned against the body alone")
        return
    w.lines.append(f"$$ fixture {len(parts)} parts: every part keeps its clearance from them")
    for part in parts:
        w.lines.append(f"$$ fixture part {part['name'][:40]}, {part['triangles']} triangles")
        if part.get("digest"):
            w.lines.append(f"$$   sha256 {part['digest']}")
    if table is None:
        w.lines.append("$$ table none")
    elif table.get("x") is None:
        w.lines.append(f"$$ table top z {_mm(table['z'])} mm, a floor plate (no extent)")
    else:
        x, y = table["x"], table["y"]
        w.lines.append(f"$$ table top z {_mm(table['z'])} mm, x {_mm(x[0])} to {_mm(x[1])}, "
                       f"y {_mm(y[0])} to {_mm(y[1])}")


def _mm(value: float) -> str:
    """A length in mm for the header: at most three decimals, no exponent (a coordinate is
    within 1e6 mm: the line stays within 80 columns).

    Examples
    --------
    >>> _mm(-456.3914), _mm(-400.0), _mm(0.0)
    ('-456.391', '-400', '0')
    """
    text = f"{value:.3f}".rstrip("0").rstrip(".")
    return "0" if text in ("-0", "") else text


def _feature(w: _Writer, mp: MeasuringPoint, label: str, config: PlanConfig,
             opt: DmisOptions) -> None:
    """Definition, measurement block and output of one MP (the probe is at its approach
    point); the retract back to it closes the block."""
    path = measuring_path(mp, config)
    w.approach_distance(path.approach)
    n = mp.normal
    if mp.type.is_feature:
        w.lines.append(f"$$ sheet {sheet_thickness(mp, config):.6g} mm, touch depth "
                       f"{path.depth:.6g} mm")
    pos = mp.position
    if mp.type in (MPType.SURFACE, MPType.TRIM):
        w.add(f"F({label})=FEAT/POINT,CART,{w.vec(pos)},{w.vec(n, 2)}")
        kind = "POINT"
    elif mp.type.needs_diameter:
        assert mp.diameter is not None
        if mp.type == MPType.THREAD:
            w.add(f"TEXT/OPER,'{label}: thread, tap hole measured as a circle'")
        w.add(f"F({label})=FEAT/CIRCLE,INNER,CART,{w.vec(pos)},{w.vec(n, 2)},"
              f"{w.num(mp.diameter)}")
        kind = "CIRCLE"
    else:
        assert mp.width is not None and mp.length is not None
        ends = "ROUND" if mp.type == MPType.CIRCULAR_SLOT else "FLAT"
        axis = np.array([mp.ax, mp.ay, mp.az], dtype=np.float64)
        w.add(f"F({label})=FEAT/CPARLN,INNER,{ends},CART,{w.vec(pos)},{w.vec(axis, 2)},"
              f"{w.vec(n, 2)},{w.num(mp.length)},{w.num(mp.width)}")
        kind = "CPARLN"
    if mp.type.is_feature:  # down the axis first: the CMM goes on from there to each pre-hit
        w.add(f"GOTO/CART,{w.vec(path.points[1])}")
    w.add(f"MEAS/{kind},F({label}),{len(path.touches)}")
    for t in path.touches:
        if opt.touches == "goto":
            w.add(f"GOTO/CART,{w.vec(t.prehit)}")
        w.add(f"PTMEAS/CART,{w.vec(t.point)},{w.vec(t.vector, 2)}")
    w.add("ENDMES")
    if mp.tolerance is not None:
        tol = "DIAM" if kind == "CIRCLE" else ("WIDTH" if kind == "CPARLN" else "PROFP")
        w.add(f"T({label})=TOL/{tol},{w.num(-mp.tolerance)},{w.num(mp.tolerance)}")
        w.add(f"OUTPUT/FA({label}),TA({label})")
    if mp.type.is_feature:  # back to the axis, then up
        w.add(f"GOTO/CART,{w.vec(path.points[-2])}")
    w.add(f"GOTO/CART,{w.vec(path.points[-1])}")
