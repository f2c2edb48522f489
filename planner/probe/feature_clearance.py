"""What the probe keeps from a hole's or slot's rims and wall on the feature's measuring
moves, with the opening modelled exactly (:class:`~planner.geometry.opening.Opening`).

Inside a feature the tip and the stem keep the touch clearance from the material, the probe
body its own; the tip meets the wall only on its touches, which are exempt (they stop where
the ball meets it) with their retracts. The body's mesh need not model the opening: the
stem's first :func:`stem_zone` mm from the tip centre are left to this model, the rest of
it meets the mesh as on any move.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from planner.arrays import FloatArray
from planner.config import PlanConfig
from planner.geometry.opening import Opening
from planner.points import MeasuringPoint
from planner.probe.touches import (
    MeasuringPath,
    feature_depth,
    feature_name,
    measuring_path,
    sheet_thickness,
)
from planner.tolerances import tol

ZONE_MARGIN = 1.0
"""mm: how far above the surface's tangent plane at a feature the stem's grown surface is
where the mesh takes over (room for the mesh's uncut opening on a curved panel)."""

EXACT_BEYOND = 10.0
"""mm: a part's distance from an opening's material is exact up to this beyond the largest
radius plus clearance of the parts measured (farther, a lower bound at least that far)."""

FEATURE_PARTS = ("tip", "stem", "probe_body")
"""The parts measured against a feature's opening (the head and the ram stay far above it
and meet the mesh)."""


@dataclass(frozen=True)
class FeatureClearance:
    """How one orientation measures one hole or slot.

    Attributes
    ----------
    tilt : float
        The stylus's lean from the feature's axis (-n), deg.
    distance : dict
        Part name to the least distance of its surface from the material over the MP's
        measuring moves (the tip's touches and retracts excepted), mm: exact up to
        :data:`EXACT_BEYOND` beyond what any part must keep, a lower bound farther.
    margin : float
        The least of distance minus the part's clearance there (for stem and probe body
        also ``tol.opening_certificate``, which the verifier asks), mm.
    """

    tilt: float
    distance: dict[str, float]
    margin: float

    @property
    def clear(self) -> bool:
        """True when every part keeps its clearance."""
        return self.margin >= -tol.clearance


def opening_of(mp: MeasuringPoint, config: PlanConfig) -> Opening:
    """The opening of ``mp``'s hole or slot in its sheet."""
    return Opening.of(mp, sheet_thickness(mp, config))


def stem_zone(mp: MeasuringPoint, stylus: FloatArray, config: PlanConfig) -> float:
    """How much of the stylus, from the tip centre, the feature's model checks instead of
    the body's mesh on ``mp``'s measuring moves, mm.

    From the tip at :func:`~planner.probe.touches.feature_depth` the stem leaves the zone
    where its grown surface is :data:`ZONE_MARGIN` above the surface at the feature:
    ``(depth + stem radius + touch clearance + margin) / cos(tilt)``.
    """
    cos = max(float(-np.asarray(stylus) @ mp.normal), 1e-6)
    probe = config.probe
    rise = (feature_depth(mp, config) + probe.stylus_diameter / 2
            + config.machine.clearances.touch + ZONE_MARGIN)
    return rise / cos


def feature_clearance(mp: MeasuringPoint, stylus: FloatArray, config: PlanConfig,
                      path: MeasuringPath | None = None) -> FeatureClearance:
    """Tip, stem and probe body against ``mp``'s opening on every measuring move, the stylus
    along ``stylus`` (unit, head to tip).

    Each part is a segment (the tip's centre; the stem's and the probe body's axes) with a
    radius; a translation sweeps it over a parallelogram whose least distance from the
    material is exact (:meth:`~planner.geometry.opening.Opening.swept_distance`).

    Parameters
    ----------
    mp : MeasuringPoint
        A hole, thread or slot.
    stylus : (3,) float
    config : PlanConfig
    path : MeasuringPath, optional
        ``mp``'s measuring path, when the caller has it.

    Returns
    -------
    FeatureClearance
    """
    path = path or measuring_path(mp, config)
    opening = opening_of(mp, config)
    probe, c = config.probe, config.machine.clearances
    s = np.asarray(stylus, dtype=np.float64)
    radius = probe.tip_diameter / 2
    covered = float(np.sqrt(max(radius ** 2 - (probe.stylus_diameter / 2) ** 2, 0.0)))
    # (offset of the axis's ends behind the tip centre along -s, radius, clearance)
    axes = {"stem": (covered, probe.stylus_length, probe.stylus_diameter / 2, c.touch),
            "probe_body": (probe.stylus_length, probe.stylus_length + probe.body_length,
                           probe.body_diameter / 2, c.probe_body)}
    # the segments: the tip centre's path on the positioning moves; for stem and probe
    # body their axis in every pose the moves pass (a translation's parallelogram has two
    # of them as edges) and the paths of the axis's two ends
    starts: list[FloatArray] = []
    ends: list[FloatArray] = []
    owner: list[int] = []  # index in FEATURE_PARTS of each segment
    tips = [path.points[0]]
    for end, kind in zip(path.points[1:], path.kinds, strict=True):
        start = tips[-1]
        if kind == "touch":  # the machine stops where the ball meets the wall
            travel = end - start
            end = end - radius * travel / max(float(np.linalg.norm(travel)), radius)
        elif kind == "position":
            starts.append(start)
            ends.append(end)
            owner.append(0)
        tips.append(end)
    at = np.array(tips)
    for k, (near, far, _, _) in enumerate(axes.values(), start=1):
        low, high = at - near * s, at - far * s
        moved = np.flatnonzero(np.abs(np.diff(at, axis=0)).sum(axis=1) > 0)
        for segs in ((low, high), (low[moved], low[moved + 1]), (high[moved], high[moved + 1])):
            starts += list(segs[0])
            ends += list(segs[1])
            owner += [k] * len(segs[0])
    part = np.array(owner)
    radii = np.array([radius] + [v[2] for v in axes.values()])
    kept = np.array([c.touch] + [v[3] for v in axes.values()])
    # exact wherever a part could come within its clearance, and a little beyond
    exact = float((radii + kept).max()) + EXACT_BEYOND
    distance = opening.segment_distances(np.array(starts), np.array(ends), exact) - radii[part]
    least = np.full(len(FEATURE_PARTS), np.inf)
    np.minimum.at(least, part, distance)
    # stem and probe body: what the verifier's certificate needs on top (it asks their
    # clearance of a distance up to that much below the one it reached)
    extra = np.where(part > 0, tol.opening_certificate, 0.0)
    margin = float((distance - kept[part] - extra).min())
    tilt = float(np.degrees(np.arccos(np.clip(-s @ mp.normal, -1.0, 1.0))))
    return FeatureClearance(tilt, dict(zip(FEATURE_PARTS, least.tolist(), strict=True)), margin)


def feature_report(mps: Sequence[MeasuringPoint], measured: Sequence[str],
                   stylus: Mapping[str, FloatArray], config: PlanConfig,
                   verified: Mapping[str, float] | None = None) -> list[dict[str, Any]]:
    """One entry per measured hole, thread and slot, in measuring order: its size, sheet,
    the stylus's tilt from its axis and the least distance the stem keeps from its rims
    and wall (this module's, and the verifier's where given).

    Parameters
    ----------
    mps : sequence of MeasuringPoint
    measured : sequence of str
        MP ids in measuring order.
    stylus : mapping
        MP id to its unit stylus direction (3,).
    config : PlanConfig
    verified : mapping, optional
        MP id to the verifier's least stem-to-rim distance, mm.

    Returns
    -------
    list of dict
        Keys ``mp``, ``type``, ``size``, ``thickness``, ``tilt`` (deg), ``rim_distance``
        (mm) and, with ``verified``, ``verified_rim_distance``.
    """
    by_id = {mp.id: mp for mp in mps}
    out: list[dict[str, Any]] = []
    if config.openings != "modelled":
        return out
    for mp_id in measured:
        mp = by_id[mp_id]
        if not mp.type.is_feature:
            continue
        found = feature_clearance(mp, stylus[mp_id], config)
        entry: dict[str, Any] = {"mp": mp_id, "type": mp.type.value, "size": feature_name(mp),
                                 "thickness": sheet_thickness(mp, config),
                                 "tilt": round(found.tilt, 3),
                                 "rim_distance": round(found.distance["stem"], 4)}
        if verified is not None and mp_id in verified:
            entry["verified_rim_distance"] = round(float(verified[mp_id]), 4)
        out.append(entry)
    return out


def worst_features(features: Sequence[Mapping[str, Any]], count: int = 5) -> str:
    """The ``count`` features whose stem came nearest their rims, in a line (empty without
    features)."""
    if not features:
        return ""
    worst = sorted(features, key=lambda f: f["rim_distance"])[:count]
    tilts = [f["tilt"] for f in features]
    return (f"holes and slots: {len(features)} measured, stylus tilt from the axis "
            f"{np.mean(tilts):.1f} deg mean, {max(tilts):.1f} max; nearest their rims "
            "(stem, mm): " + ", ".join(f"{f['mp']} {f['rim_distance']:.2f} at {f['tilt']:.1f} "
                                        "deg" for f in worst))
