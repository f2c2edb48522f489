"""The touch points each MP type needs, and the measuring moves between them."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from planner.arrays import FloatArray
from planner.config import PlanConfig
from planner.points import MeasuringPoint


def surface_basis(normal: FloatArray) -> tuple[FloatArray, FloatArray]:
    """Two unit vectors spanning the plane perpendicular to ``normal``.

    Examples
    --------
    >>> import numpy as np
    >>> u, v = surface_basis(np.array([0.0, 0, 1]))
    >>> float(abs(u @ [0, 0, 1]) + abs(v @ [0, 0, 1]))
    0.0
    """
    helper = np.eye(3)[int(np.argmin(np.abs(normal)))]
    u = np.cross(normal, helper)
    u /= np.linalg.norm(u)
    return u, np.cross(normal, u)


@dataclass(frozen=True)
class Touch:
    """One touch as DMIS writes it (``PTMEAS``) and as the tip centre moves.

    Attributes
    ----------
    point : (3,) float
        The nominal point on the material.
    vector : (3,) float
        The material's unit normal there, out of the material: the touch moves along
        ``-vector``.
    prehit : (3,) float
        The tip centre where the touch starts and its retract ends:
        ``point + (tip radius + approach) * vector``.
    """

    point: FloatArray
    vector: FloatArray
    prehit: FloatArray


@dataclass(frozen=True)
class MeasuringPath:
    """The probe's path from the approach point through an MP's touches and back.

    Attributes
    ----------
    points : (k, 3) float
        Tip-centre targets from the approach point back to it; a touch's target is the
        nominal point on the material (the machine stops when the ball meets it).
    kinds : list of str
        For each move (k - 1): ``"touch"``, ``"retract"`` (back to the pre-hit point) or
        ``"position"`` (into, within or out of a hole or slot).
    touches : list of Touch
    approach : float
        The approach and retract distance of this MP's touches (``SNSET/APPRCH`` and
        ``RETRCT``): from the ball's surface at contact to the pre-hit point, mm.
    depth : float
        How far below the surface the tip centre measures a hole or slot (0 for surface
        and trim MPs), mm.
    """

    points: FloatArray
    kinds: list[str]
    touches: list[Touch]
    approach: float
    depth: float


def sheet_thickness(mp: MeasuringPoint, config: PlanConfig) -> float:
    """The sheet ``mp``'s hole or slot is cut in: its own ``thickness``, else the plan's
    ``sheet_thickness``, mm."""
    return mp.thickness if mp.thickness is not None else config.sheet_thickness


def feature_depth(mp: MeasuringPoint, config: PlanConfig) -> float:
    """Tip-centre depth below the surface for a hole's or slot's touches: ``touch_depth``,
    never below the middle of the wall (the ball's equator meets the wall between the rims,
    as a programmer touches sheet metal)."""
    return min(config.touch_depth, 0.5 * sheet_thickness(mp, config))


def feature_name(mp: MeasuringPoint) -> str:
    """A hole's or slot's size and kind in words, as a reason names it.

    Examples
    --------
    >>> feature_name(MeasuringPoint(id="H", type="thread", x=0, y=0, z=0, i=0, j=0, k=1,
    ...                             diameter=8.5))
    '8.5 mm thread'
    """
    kind = mp.type.value.replace("_", " ")
    if mp.type.needs_diameter:
        return f"{mp.diameter:g} mm {kind}"
    return f"{mp.width:g} x {mp.length:g} mm {kind}"


def touch_cone(mp: MeasuringPoint, config: PlanConfig) -> float:
    """The most the stylus may lean from -n to measure ``mp``, deg: ``probe.max_touch_angle``,
    for holes and slots at most ``feature_max_tilt`` (what clears the rim is decided by
    :mod:`planner.probe.feature_clearance`)."""
    cone = config.probe.max_touch_angle
    if mp.type.is_feature and config.feature_max_tilt is not None:
        cone = min(cone, config.feature_max_tilt)
    return cone


def _half_opening(mp: MeasuringPoint) -> float | None:
    """Half the narrowest opening of a hole or slot (None for surface and trim MPs)."""
    if mp.type.needs_diameter:
        assert mp.diameter is not None
        return 0.5 * mp.diameter
    if mp.type.is_slot:
        assert mp.width is not None
        return 0.5 * mp.width
    return None


def touch_approach(mp: MeasuringPoint, config: PlanConfig) -> float:
    """The approach distance of ``mp``'s touches, mm.

    Surface and trim MPs: from the ball at contact to the approach point,
    ``safety_distance - tip radius``. Holes and slots: the same, but at most what fits
    inside the feature, ``half opening - tip radius - feature_margin``, so the pre-hit point
    stays ``feature_margin`` short of the axis (the centre line of a slot). Below
    ``min_approach`` (see :func:`feature_fit`) the MP cannot be measured.
    """
    radius = config.probe.tip_diameter / 2
    approach = config.safety_distance - radius
    half = _half_opening(mp)
    if half is not None:
        approach = min(approach, half - radius - config.feature_margin)
    return approach


def feature_fit(mp: MeasuringPoint, config: PlanConfig) -> str:
    """Why the tip cannot measure ``mp``'s hole or slot, or ``""`` when it can.

    A feature fits when the tip, ``feature_margin`` short of its axis, still has
    ``min_approach`` to go before it meets the wall.

    Examples
    --------
    >>> from planner.config import PlanConfig
    >>> hole = MeasuringPoint(id="H", type="hole", x=0, y=0, z=0, i=0, j=0, k=1, diameter=3)
    >>> feature_fit(hole, PlanConfig())
    'hole diameter 3 is too small for the 4 mm tip (needs at least 6 mm)'
    """
    half = _half_opening(mp)
    if half is None or touch_approach(mp, config) >= config.min_approach - 1e-9:
        return ""
    probe = config.probe
    need = probe.tip_diameter + 2 * (config.feature_margin + config.min_approach)
    size = "diameter" if mp.type.needs_diameter else "width"
    return (f"{mp.type.value.replace('_', ' ')} {size} {2 * half:g} is too small for the "
            f"{probe.tip_diameter:g} mm tip (needs at least {need:g} mm)")


def _wall_touches(mp: MeasuringPoint, config: PlanConfig, centre: FloatArray,
                  approach: float) -> list[Touch]:
    """Touches on a hole's or slot's wall at the tip-centre depth: each along the wall's
    normal (radial in a hole; across a slot on its sides, along its axis at its ends)."""
    n = mp.normal
    reach = config.probe.tip_diameter / 2 + approach
    out: list[tuple[FloatArray, FloatArray]] = []  # (point, vector out of the material)
    if mp.type.needs_diameter:
        assert mp.diameter is not None
        u, v = surface_basis(n)
        for a in np.linspace(0, 2 * np.pi, config.hole_touches, endpoint=False):
            radial = np.cos(a) * u + np.sin(a) * v
            out.append((centre + 0.5 * mp.diameter * radial, -radial))
    else:
        assert mp.width is not None and mp.length is not None
        axis = np.array([mp.ax, mp.ay, mp.az], dtype=np.float64)
        across = np.cross(n, axis)
        half_w, half_l = 0.5 * mp.width, 0.5 * mp.length
        along = 0.5 * (half_l - half_w)  # on the straight sides, even for round ends
        for s in (-1, 1):
            for side in (-1, 1):
                out.append((centre + s * along * axis + side * half_w * across, -side * across))
        out += [(centre - half_l * axis, axis), (centre + half_l * axis, -axis)]
    return [Touch(p, m, p + reach * m) for p, m in out]


def measuring_path(mp: MeasuringPoint, config: PlanConfig) -> MeasuringPath:
    """The probe's path from the approach point through the touches and back.

    Surface and trim points: one touch along -n from the approach point. Holes and threads:
    along the axis to :func:`feature_depth`, then ``hole_touches`` radial touches on the
    wall; slots: two touches across each side wall and one along the axis on each end. Each
    wall touch starts at its pre-hit point (:func:`touch_approach` from the wall), the moves
    between pre-hit points stay inside the feature, and the last goes back to the axis and
    up. Touch targets are the nominal points on the material (the CMM compensates the ball
    radius); pre-hit points are tip centres.

    Parameters
    ----------
    mp : MeasuringPoint
        A surface or trim MP, or a feature that fits the tip (:func:`feature_fit`).
    config : PlanConfig

    Returns
    -------
    MeasuringPath
    """
    n = mp.normal
    q = mp.position + config.safety_distance * n
    approach = touch_approach(mp, config)
    if not mp.type.is_feature:
        touch = Touch(mp.position, n, q)
        return MeasuringPath(np.array([q, mp.position, q]), ["touch", "retract"], [touch],
                             approach, 0.0)
    depth = feature_depth(mp, config)
    centre = mp.position - depth * n
    touches = _wall_touches(mp, config, centre, approach)
    points = [q, centre]
    kinds = ["position"]
    for t in touches:
        points += [t.prehit, t.point, t.prehit]
        kinds += ["position", "touch", "retract"]
    points += [centre, q]
    kinds += ["position", "position"]
    return MeasuringPath(np.array(points), kinds, touches, approach, depth)
