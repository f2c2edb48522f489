"""The indexing head: its grid of orientations, stylus directions and rotation times."""

from __future__ import annotations

import numpy as np
import numpy.typing as npt

from planner.arrays import FloatArray
from planner.config import PlanConfig, ProbeConfig
from planner.machine.model import HeadFrame
from planner.tolerances import tol


def index_grid(probe: ProbeConfig) -> FloatArray:
    """All head orientations the probe can index to.

    A = 0 points straight down whatever B is, so it appears once (with B = 0,
    or the B of the range closest to 0). B = -180 and B = 180 are the same
    orientation and appear once.

    Parameters
    ----------
    probe : ProbeConfig

    Returns
    -------
    (k, 2) float
        (A, B) pairs in degrees.
    """
    step = probe.index_step
    a_values = _range(probe.a_min, probe.a_max, step)
    b_values = _range(probe.b_min, probe.b_max, step)
    if probe.b_max - probe.b_min >= 360 - tol.angle_deg:
        b_values = b_values[b_values < probe.b_min + 360 - step / 2]
    pairs = []
    for a in a_values:
        if abs(a) <= tol.angle_deg:
            pairs.append((0.0, float(b_values[np.argmin(np.abs(b_values))])))
        else:
            pairs.extend((float(a), float(b)) for b in b_values)
    return np.array(pairs)


def _range(lo: float, hi: float, step: float) -> FloatArray:
    first = np.ceil(lo / step - tol.relative) * step
    return np.arange(first, hi + step * tol.fraction, step)


def stylus_direction(angles: npt.ArrayLike) -> FloatArray:
    """Unit vector from the head towards the tip for head angles (A, B), on a bridge (the
    head frame is the machine's axes; see :class:`planner.machine.HeadFrame` for others).

    Parameters
    ----------
    angles : (..., 2) float
        A and B in degrees.

    Returns
    -------
    (..., 3) float

    Examples
    --------
    >>> stylus_direction([0, 0]).round(6).tolist()
    [0.0, 0.0, -1.0]
    >>> stylus_direction([90, 90]).round(6).tolist()
    [1.0, -0.0, -0.0]
    """
    return HeadFrame(np.eye(3)).stylus(angles)


def direction_of(angles: tuple[float, float] | None) -> tuple[float, float] | None:
    """The probe direction of head angles (None: no pose): at A = 0 every B points the
    same way."""
    if angles is None or abs(angles[0]) > tol.angle_deg:
        return angles
    return (angles[0], 0.0)


def rotation_angle(from_angles: npt.ArrayLike, to_angles: npt.ArrayLike,
                   b_wraps: bool = True) -> FloatArray:
    """|dA| + |dB| in degrees; B takes the short way round only when it may wrap.

    Parameters
    ----------
    from_angles, to_angles : (..., 2) float
        Head angles (A, B) in degrees; broadcast against each other.
    b_wraps : bool
        True when B may turn through +-180 deg; else it moves within its range.

    Returns
    -------
    (...) float

    Examples
    --------
    >>> float(rotation_angle([30, 170], [30, -175]))
    15.0
    >>> float(rotation_angle([30, 170], [30, -175], b_wraps=False))
    345.0
    """
    f = np.asarray(from_angles, dtype=np.float64)
    t = np.asarray(to_angles, dtype=np.float64)
    da = np.abs(t[..., 0] - f[..., 0])
    db = t[..., 1] - f[..., 1]
    db = np.abs((db + 180.0) % 360.0 - 180.0) if b_wraps else np.abs(db)
    result: FloatArray = da + db
    return result


def rotation_time(from_angles: npt.ArrayLike, to_angles: npt.ArrayLike,
                  config: PlanConfig) -> FloatArray:
    """Time of a head rotation (paper eq. 7): angle / omega + t_s, zero when no rotation.

    Parameters
    ----------
    from_angles, to_angles : (..., 2) float
    config : PlanConfig

    Returns
    -------
    (...) float
        Seconds.
    """
    angle = rotation_angle(from_angles, to_angles, config.machine.b_wraps)
    moving = angle > tol.angle_deg
    result: FloatArray = np.where(moving, angle / config.angular_speed + config.rotation_pause, 0.0)
    return result


def rotation_matrix(angles: FloatArray, config: PlanConfig) -> FloatArray:
    """The :func:`rotation_time` between every two of ``angles``; 0 where either is NaN, as
    :func:`rotation_time` gives (a node without an orientation joins no tour: its
    translation is A_inf).

    Looked up in a table over the distinct angles (a few hundred at 5,000 MPs): the
    (N, N, 2) differences of the direct broadcast took over a gigabyte at 5,000 nodes.

    Parameters
    ----------
    angles : (N, 2) float
        (A, B) per node; NaN rows for nodes without an orientation.
    config : PlanConfig

    Returns
    -------
    (N, N) float
    """
    angles = np.asarray(angles, dtype=np.float64)
    known = ~np.isnan(angles).any(axis=1)
    keys, index = np.unique(angles[known], axis=0, return_inverse=True)
    keys = keys.reshape(-1, 2)
    table = np.zeros((len(keys) + 1, len(keys) + 1))  # the last row: no orientation
    table[:-1, :-1] = rotation_time(keys[:, None, :], keys[None, :, :], config)
    at = np.full(len(angles), len(keys), dtype=np.int64)
    at[known] = np.ravel(index)
    result: FloatArray = table[at[:, None], at[None, :]]
    return result
