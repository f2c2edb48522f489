"""Scenes the benches share: the DrivAer body's -Y side on a horizontal arm, and the joint
search's instance (matrix, candidates, start tour) of a scene."""

from __future__ import annotations

from collections.abc import Iterator
from pathlib import Path

import numpy as np

from planner.body_mps import side_mps
from planner.config import PlanConfig
from planner.example import example
from planner.geometry.body import Body, load_body
from planner.machine import head_frame
from planner.paths.matrix import build_time_matrix, prepare
from planner.points import MPSet
from planner.probe.orientations import least_rotation, orientation_candidates
from planner.sequencing import MaxRuntime, TourProblem, solve

DRIVAER = Path(__file__).resolve().parents[2] / "shared/data/drivaer_fastback_openfoam9/body.obj.gz"


def drivaer_side(mps: int, kind: str = "horizontal_arm") -> tuple[Body, MPSet, PlanConfig]:
    """The DrivAer body (../shared/data), ``mps`` MPs on its -Y side, and a machine of
    ``kind`` whose home is 800 mm off that side and 300 mm above the roof, mid-length."""
    car = load_body(DRIVAER, units="m")
    side = side_mps(car, mps)
    lo, hi = car.bounds
    home = (float((lo[0] + hi[0]) / 2), float(lo[1] - 800), float(hi[2] + 300))
    return car, side, PlanConfig(machine={"kind": kind}, home=home)


def search_instance(body: Body, mps: MPSet, config: PlanConfig, seconds: float
                    ) -> tuple[list[int], list, np.ndarray]:
    """A start tour, every MP's candidates and the translation matrix, as a plan has them:
    the time matrix, the candidate orientations, and a tour of ``seconds`` on the translation
    plus each pair's least rotation (the joint search's first tour)."""
    checker = prepare(body, config, workers=2)
    tm = build_time_matrix(checker, mps, config, workers=2)
    frame = head_frame(config.machine, mps.normals)
    cands = orientation_candidates(tm.points[1:], mps, tm.poses, config, checker.bvh, frame,
                                   workers=2)
    least = least_rotation(cands.poses, config.home_angles, config)
    nodes = [0, *(v + 1 for v, c in enumerate(cands.poses) if c)]
    index = np.array(nodes)
    costs = (tm.translation + least)[np.ix_(index, index)]
    tour = solve(TourProblem(costs), stop=MaxRuntime(seconds)).tour
    return [nodes[int(k)] for k in tour], cands.poses, tm.translation


def search_instances(drivaer: bool, mps: int, seconds: float
                     ) -> Iterator[tuple[str, list[int], list, np.ndarray, PlanConfig]]:
    """(name, start tour, candidates, translation, config) of :func:`search_instance` for
    the example (543 MPs, the CLI's defaults) and, with ``drivaer``, ``mps`` MPs of
    :func:`drivaer_side`."""
    body, points = example()
    config = PlanConfig()
    yield (f"example, {len(points)} MPs, the CLI's defaults",
           *search_instance(body, points, config, seconds), config)
    if drivaer:
        car, side, config = drivaer_side(mps)
        yield (f"DrivAer -Y side, {len(side)} MPs, horizontal_arm",
               *search_instance(car, side, config, seconds), config)
