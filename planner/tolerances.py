"""Numerical tolerances shared by the whole planner, kept in one place."""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class Tolerances:
    """Small numbers that decide degenerate cases.

    Attributes
    ----------
    zero_length : float
        Vectors or segments shorter than this (mm) are treated as zero.
    unit_norm : float
        A normal whose length differs from 1 by more than this is re-normalised.
    opposite_cos : float
        Two normals whose cosine is below ``-opposite_cos`` are opposite
        (scenario 2 of the local-path search).
    degenerate_area : float
        Triangles with a smaller area (mm^2) are degenerate.
    angle_deg : float
        Angles (degrees) closer than this are equal.
    cosine : float
        Cosines (and other unit-free ratios) closer than this are equal: a direction at
        exactly the touch-angle limit is within it, a vector within this of -Z is -Z.
    time : float
        Times (s) closer than this are equal: an improvement of a tour must be larger.
    relative : float
        Relative change below which a value counts as unchanged (a lower bound that
        stopped improving, an angle just below a grid angle in grid steps).
    clearance : float
        mm: a part that keeps its clearance to within this keeps it (the pre-hit points of
        the smallest holes keep exactly ``min_approach`` from the wall).
    opening_certificate : float
        mm: the verifier certifies a stem's or probe body's distance from a hole's or slot's
        sheet to within this, and asks its clearance of the distance less this; the planner
        asks as much more of those parts, so that what it finds clear replays clear.
    fraction : float
        A position within this fraction of a size counts as on it: an angle within this
        fraction of the index step above a range's end is in the range, a point within
        this fraction of a box's largest side is on the box's face.
    """

    zero_length: float = 1e-9
    unit_norm: float = 1e-6
    opposite_cos: float = 0.995
    degenerate_area: float = 1e-12
    angle_deg: float = 1e-9
    cosine: float = 1e-12
    time: float = 1e-9
    relative: float = 1e-9
    fraction: float = 1e-6
    clearance: float = 1e-9
    opening_certificate: float = 1e-3


tol = Tolerances()
