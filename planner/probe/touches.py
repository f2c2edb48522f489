"""The touch points each MP type needs, and the measuring moves between them."""

from __future__ import annotations

import numpy as np

from planner.arrays import FloatArray
from planner.config import PlanConfig
from planner.points import MeasuringPoint, MPType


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


def measuring_path(mp: MeasuringPoint, config: PlanConfig) -> tuple[FloatArray, list[str]]:
    """The probe's path from the approach point through the touches and back.

    Surface and trim points: one touch along -n. Holes and threads: down to the
    touch depth at the centre, then ``hole_touches`` touches on the wall at the
    diameter. Slots: two touches on each side and one on each end. Touch points are
    where the tip centre meets the material (the ball radius is compensated by the
    CMM when it probes).

    Parameters
    ----------
    mp : MeasuringPoint
    config : PlanConfig

    Returns
    -------
    points : (k, 3) float
        From the approach point back to it.
    kinds : list of str
        For each move (k - 1): ``"touch"`` (to the material), ``"retract"`` (back
        from it) or ``"position"`` (into or out of a hole or slot).
    """
    n = mp.normal
    q = mp.position + config.safety_distance * n
    if mp.type in (MPType.SURFACE, MPType.TRIM):
        return np.array([q, mp.position, q]), ["touch", "retract"]
    centre = mp.position - config.touch_depth * n
    if mp.type.needs_diameter:
        assert mp.diameter is not None
        u, v = surface_basis(n)
        angles = np.linspace(0, 2 * np.pi, config.hole_touches, endpoint=False)
        wall = [centre + 0.5 * mp.diameter * (np.cos(a) * u + np.sin(a) * v) for a in angles]
    else:
        assert mp.width is not None and mp.length is not None
        axis = np.array([mp.ax, mp.ay, mp.az], dtype=np.float64)
        across = np.cross(n, axis)
        half_w, half_l = 0.5 * mp.width, 0.5 * mp.length
        along = 0.5 * (half_l - half_w)
        wall = [centre + s * along * axis + side * half_w * across
                for s in (-1, 1) for side in (-1, 1)]
        wall += [centre - half_l * axis, centre + half_l * axis]
    points = [q, centre]
    kinds = ["position"]
    for w in wall:
        points += [w, centre]
        kinds += ["touch", "retract"]
    points.append(q)
    kinds.append("position")
    return np.array(points), kinds
