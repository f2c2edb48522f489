"""The machine model: the head frame, stylus directions, the pivot, and where each part of
the probe assembly sits in a pose.

Conventions (both kinds). The ram direction r is the unit vector from the head's pivot P
back along the ram (+Z for a bridge: the ram comes from above). The head frame is
(e1, e2, e3) with e3 = r, e2 = +Y for a bridge and +Z for a horizontal arm, e1 = e2 x e3.
Head angles (A, B) give the stylus direction s (head to tip)

    s = sin A sin B e1 - sin A cos B e2 - cos A e3,

so A0 points along -r (down for a bridge, away from the column for an arm) and B turns
about r. For a bridge this is ``(sin A sin B, -sin A cos B, -cos A)``: A90B0 points to -Y,
A90B90 to +X. For a horizontal arm A90B0 points down (-Z).

The parts, from the tip centre T: the tip (a sphere); the stylus stem, from where it
leaves the ball to ``stylus_length`` behind T along -s; the probe body continuing
``body_length`` along -s; an extension bar (when the build has one) ``extension_length``
further; the pivot P = T - (stylus_length + body_length + extension_length) s; the head
housing, a cylinder on the ram axis from
P back ``head_length`` along r; the ram, a square section ``ram_width`` wide for
``ram_length`` behind the housing (its sides along e1 and e2).
"""

from __future__ import annotations

from dataclasses import dataclass
from enum import StrEnum

import numpy as np
import numpy.typing as npt

from planner.arrays import FloatArray
from planner.config import MachineConfig, MachineKind, PlanConfig

PART_NAMES = ("tip", "stem", "probe_body", "extension", "head", "ram")
"""The parts of the assembly, from the tip back to the ram."""

MOVING_IN_ROTATION = ("tip", "stem", "probe_body", "extension")
"""The parts a head rotation moves (about P); the housing and the ram stand still."""


@dataclass(frozen=True)
class HeadFrame:
    """The head's axes in the machine frame (rows e1, e2, e3; e3 is the ram direction)."""

    axes: FloatArray

    @property
    def ram(self) -> FloatArray:
        """(3,) float: r, from the pivot back along the ram."""
        r: FloatArray = self.axes[2]
        return r

    def stylus(self, angles: npt.ArrayLike) -> FloatArray:
        """Unit stylus directions (head to tip) of head angles.

        Parameters
        ----------
        angles : (..., 2) float
            A and B in degrees.

        Returns
        -------
        (..., 3) float

        Examples
        --------
        >>> frame = HeadFrame(np.eye(3))
        >>> frame.stylus([90, 90]).round(6).tolist()
        [1.0, -0.0, -0.0]
        """
        ab = np.radians(np.asarray(angles, dtype=np.float64))
        a, b = ab[..., 0], ab[..., 1]
        local = np.stack([np.sin(a) * np.sin(b), -np.sin(a) * np.cos(b), -np.cos(a)], axis=-1)
        result: FloatArray = local @ self.axes
        return result


def ram_direction(machine: MachineConfig, normals: FloatArray | None = None) -> FloatArray:
    """The ram direction r: as configured, else +Z (bridge) or, for a horizontal arm, the
    horizontal axis (+-X or +-Y) the MPs' normals point along most.

    Parameters
    ----------
    machine : MachineConfig
    normals : (n, 3) float, optional
        The MP normals (needed only for a horizontal arm without a configured direction).

    Returns
    -------
    (3,) float
    """
    if machine.ram_direction is not None:
        r = np.asarray(machine.ram_direction, dtype=np.float64)
        result: FloatArray = r / np.linalg.norm(r)
        return result
    if machine.kind == MachineKind.BRIDGE:
        return np.array([0.0, 0.0, 1.0])
    mean = np.zeros(3) if normals is None or len(normals) == 0 else normals.mean(axis=0)
    k = int(np.argmax(np.abs(mean[:2])))
    r = np.zeros(3)
    r[k] = 1.0 if mean[k] >= 0 else -1.0
    return r


def head_frame(machine: MachineConfig, normals: FloatArray | None = None) -> HeadFrame:
    """The head frame of ``machine`` (see the module's conventions).

    Examples
    --------
    >>> from planner.config import MachineConfig
    >>> head_frame(MachineConfig(kind="bridge")).axes.tolist()
    [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]
    """
    e3 = ram_direction(machine, normals)
    e2 = np.array([0.0, 1.0, 0.0]) if machine.kind == MachineKind.BRIDGE else np.array(
        [0.0, 0.0, 1.0])
    e2 = e2 - (e2 @ e3) * e3
    e2 /= np.linalg.norm(e2)
    e1 = np.cross(e2, e3)
    return HeadFrame(np.array([e1, e2, e3]))


class PartShape(StrEnum):
    """The solid a part of the probe assembly is."""

    SPHERE = "sphere"
    """The tip's ball."""
    CYLINDER = "cylinder"
    """The stem, the probe body, the head."""
    BOX = "box"
    """The ram's square section."""


@dataclass(frozen=True)
class Part:
    """One solid of the assembly in a pose: a sphere, a cylinder or a square-section box.

    Attributes
    ----------
    name : str
        One of :data:`PART_NAMES`.
    shape : PartShape
    centre : (3,) float
    rotation : (3, 3) float
        Columns: the solid's local x, y and z (its axis) in the machine frame.
    radius : float
        Sphere or cylinder radius; half the side of a box.
    length : float
        Along the axis (0 for the sphere).
    clearance : float
        The distance its surface keeps from the body.
    """

    name: str
    shape: PartShape
    centre: FloatArray
    rotation: FloatArray
    radius: float
    length: float
    clearance: float


def _frame_along(axis: FloatArray, hint: FloatArray) -> FloatArray:
    """A rotation whose third column is ``axis`` and first lies along ``hint`` where it can."""
    x = hint - (hint @ axis) * axis
    if float(x @ x) < 1e-18:
        x = np.eye(3)[int(np.argmin(np.abs(axis)))]
        x = x - (x @ axis) * axis
    x /= float(np.sqrt(x @ x))
    # the cross product written out: np.cross on one pair of 3-vectors costs more than all
    # the rest of a placement, and the sweeps place parts hundreds of thousands of times
    y = np.array([axis[1] * x[2] - axis[2] * x[1], axis[2] * x[0] - axis[0] * x[2],
                  axis[0] * x[1] - axis[1] * x[0]])
    return np.array([x, y, axis]).T


def pivot(tip: FloatArray, stylus: FloatArray, config: PlanConfig) -> FloatArray:
    """(3,) float: the head's pivot P for the tip centre ``tip`` and stylus direction."""
    result: FloatArray = (np.asarray(tip, dtype=np.float64)
                          - config.probe.reach * np.asarray(stylus))
    return result


def place_parts(tip: FloatArray, stylus: FloatArray, frame: HeadFrame,
                config: PlanConfig) -> list[Part]:
    """Every part of the assembly with the tip centre at ``tip`` and stylus along ``stylus``.

    Parameters
    ----------
    tip : (3,) float
    stylus : (3,) float
        Unit vector, head to tip.
    frame : HeadFrame
    config : PlanConfig
        The probe's dimensions and the machine's ram and clearances.

    Returns
    -------
    list of Part
        In the order of :data:`PART_NAMES` (the housing and ram only when they have length).
    """
    probe, machine = config.probe, config.machine
    c = machine.clearances
    t = np.asarray(tip, dtype=np.float64)
    s = np.asarray(stylus, dtype=np.float64)
    r = frame.ram
    along_s = _frame_along(s, frame.axes[0])
    along_r = np.array([frame.axes[0], frame.axes[1], r]).T
    p = pivot(t, s, config)
    # the stem's first mm lie inside the ball: it starts where it leaves the ball's surface
    covered = float(np.sqrt(max((probe.tip_diameter / 2) ** 2 - (probe.stylus_diameter / 2) ** 2,
                                0.0)))
    stem_length = probe.stylus_length - covered
    parts = [
        Part("tip", PartShape.SPHERE, t, along_s, probe.tip_diameter / 2, 0.0,
             max(c.tip - probe.tip_diameter / 2, 0.0)),
        Part("stem", PartShape.CYLINDER, t - (covered + stem_length / 2) * s, along_s,
             probe.stylus_diameter / 2, stem_length, c.stem),
        Part("probe_body", PartShape.CYLINDER,
             t - (probe.stylus_length + probe.body_length / 2) * s, along_s,
             probe.body_diameter / 2, probe.body_length, c.probe_body),
    ]
    if probe.extension_length > 0:
        parts.append(Part("extension", PartShape.CYLINDER,
                          t - (probe.stylus_length + probe.body_length
                               + probe.extension_length / 2) * s, along_s,
                          probe.extension_diameter / 2, probe.extension_length, c.extension))
    if probe.head_length > 0:
        parts.append(Part("head", PartShape.CYLINDER, p + probe.head_length / 2 * r, along_r,
                          probe.head_diameter / 2, probe.head_length, c.head))
    if machine.ram > 0:
        parts.append(Part("ram", PartShape.BOX,
                          p + (probe.head_length + machine.ram / 2) * r, along_r,
                          machine.ram_width / 2, machine.ram, c.ram))
    return parts


def without_tip_end(part: Part, cut: float) -> Part | None:
    """A cylinder of the stylus (its axis towards the tip) less its first ``cut`` mm from
    the tip's end, or None when nothing of it is left."""
    if cut <= 0:
        return part
    if cut >= part.length:
        return None
    axis = part.rotation[:, 2]
    return Part(part.name, part.shape, part.centre - 0.5 * cut * axis, part.rotation,
                part.radius, part.length - cut, part.clearance)


def farthest_along(part: Part, n: FloatArray) -> float:
    """The largest ``n . x`` over the part's surface (n a unit vector), mm; its clearance
    not included."""
    axis = part.rotation[:, 2]
    along = abs(float(n @ axis))
    if part.shape == PartShape.SPHERE:
        reach = part.radius
    elif part.shape == PartShape.CYLINDER:
        reach = part.length / 2 * along + part.radius * float(np.sqrt(max(0.0, 1 - along ** 2)))
    else:
        reach = part.length / 2 * along + part.radius * (abs(float(n @ part.rotation[:, 0]))
                                                         + abs(float(n @ part.rotation[:, 1])))
    return float(n @ part.centre) + reach


def reach_from_pivot(part: str, config: PlanConfig) -> float:
    """The farthest a point of a part that turns with the stylus lies from the pivot, mm.

    A head rotation by angles dA, dB (radians) moves such a point by at most this times
    ``|dA| + |dB|``.
    """
    probe = config.probe
    reach = probe.reach
    if part == "tip":
        return reach + probe.tip_diameter / 2
    if part == "stem":
        return float(np.hypot(reach, probe.stylus_diameter / 2))
    if part == "probe_body":
        return float(np.hypot(probe.body_length + probe.extension_length,
                              probe.body_diameter / 2))
    if part == "extension":
        return float(np.hypot(probe.extension_length, probe.extension_diameter / 2))
    raise ValueError(f"{part!r} does not turn with the stylus")


def describe_machine(config: PlanConfig, normals: FloatArray | None = None) -> dict[str, object]:
    """The machine model as plain data (for plan.json): enough to rebuild the assembly at
    every move from the moves' tip positions and head angles alone.

    Parameters
    ----------
    config : PlanConfig
    normals : (n, 3) float, optional
        The MP normals (they decide a horizontal arm's default ram direction).

    Returns
    -------
    dict
        ``kind``, ``head_frame`` (rows e1, e2, e3 = ram direction), ``stylus_formula``,
        ``pivot_behind_tip`` (mm along -s), ``b_wraps``, ``travel`` and ``parts`` (each with
        shape, radius, length, clearance and where it sits).
    """
    frame = head_frame(config.machine, normals)
    machine = config.machine
    first = config.for_build(config.probes[0])
    probe = first.probe
    builds = [_build_parts(config.for_build(b), frame) for b in config.probes]
    return {
        "kind": machine.kind.value,
        "head_frame": frame.axes.tolist(),
        "stylus_formula": "s = sin A sin B e1 - sin A cos B e2 - cos A e3",
        "pivot_behind_tip": probe.reach,
        "b_range": [probe.b_min, probe.b_max], "a_range": [probe.a_min, probe.a_max],
        "b_wraps": machine.b_wraps,
        "travel": {axis: None if r is None else [r.min, r.max] for axis, r in
                   (("x", machine.travel_x), ("y", machine.travel_y), ("z", machine.travel_z))},
        "parts": builds[0]["parts"],
        "builds": builds,
        "rack": {"change_time": config.rack.change_time,
                 "pivot": None if config.rack.position is None else list(config.rack.position)},
    }


def _build_parts(config: PlanConfig, frame: HeadFrame) -> dict[str, object]:
    """One build's name, pivot and parts as plain data (``config`` carries it alone)."""
    probe = config.probe
    ends = "extension" if probe.extension_length > 0 else "probe_body"
    where = {"tip": "sphere at T", "stem": "from T back along -s",
             "probe_body": "after the stem along -s",
             "extension": "after the probe body along -s",
             "head": "from P back along the ram direction e3",
             "ram": "after the head along e3; square section, sides along e1 and e2"}
    where[ends] += ", ending at the pivot P"
    parts = place_parts(np.zeros(3), frame.stylus([0.0, 0.0]), frame, config)
    return {"name": config.probes[0].name, "pivot_behind_tip": probe.reach,
            "parts": [{"name": p.name, "shape": p.shape, "radius": p.radius,
                       "length": p.length, "clearance": p.clearance, "where": where[p.name]}
                      for p in parts]}
