"""Scenes the benches share: the DrivAer body's -Y side on a horizontal arm."""

from __future__ import annotations

from pathlib import Path

from planner.body_mps import side_mps
from planner.config import PlanConfig
from planner.geometry.body import Body, load_body
from planner.points import MPSet

DRIVAER = Path(__file__).resolve().parents[2] / "shared/data/drivaer_fastback_openfoam9/body.obj.gz"


def drivaer_side(mps: int, kind: str = "horizontal_arm") -> tuple[Body, MPSet, PlanConfig]:
    """The DrivAer body (../shared/data), ``mps`` MPs on its -Y side, and a machine of
    ``kind`` whose home is 800 mm off that side and 300 mm above the roof, mid-length."""
    car = load_body(DRIVAER, units="m")
    side = side_mps(car, mps)
    lo, hi = car.bounds
    home = (float((lo[0] + hi[0]) / 2), float(lo[1] - 800), float(hi[2] + 300))
    return car, side, PlanConfig(machine={"kind": kind}, home=home)
