"""How short any plan of the example can be, whatever head orientations it chooses: a lower
bound over every orientation of the index grid (not only the planner's palette), set against
the fixed rule's plan.

For each machine kind: the fixed rule's plan (solver budget ``--time-limit``), then every
MP's free orientations over the whole index grid (the pose checks the planner makes for its
candidates: whole assembly at the approach point and on the measuring moves, pivot in
travel), and the bound: the Held-Karp bound of the tip-only translation over the MPs the
fixed plan measures (no orientation changes it) plus the A and B travel the head cannot avoid
(:func:`planner.probe.orientations.rotation_bound`) plus the measuring moves' time. No tour
of those MPs on the model's matrix (tip-only translation entries, the head's rotation times),
in any orientations, takes less; a realised leg can be a little shorter than its entry where a
turn swings the tip along its way (at most the chord the tip swings, under 2% of the turn's
time). Run:
``.venv/bin/python bench/bench_orientation_bound.py [--kinds bridge,horizontal_arm]``.
"""

from __future__ import annotations

import argparse
import time

import numpy as np

from planner.config import PlanConfig
from planner.example import example
from planner.machine import head_frame
from planner.paths.matrix import build_time_matrix, prepare
from planner.pipeline import Problem, plan
from planner.probe import orientations
from planner.probe.head import index_grid
from planner.sequencing import MaxRuntime, TourProblem, tour_bound


def _whole_grid(mps: object, fixed: object, config: PlanConfig, frame: object) -> object:
    """In place of :func:`planner.probe.orientations.orientation_palette`: every grid
    orientation."""
    return index_grid(config.probe)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--kinds", default="bridge,horizontal_arm")
    ap.add_argument("--time-limit", type=float, default=10.0)
    args = ap.parse_args()
    body, mps = example()
    for kind in args.kinds.split(","):
        config = PlanConfig(machine={"kind": kind}, home=(2300.0, -2500.0, 1900.0),
                            orientations="fixed")
        checker = prepare(body, config)
        fixed = plan(Problem(body, mps), config, stop=MaxRuntime(args.time_limit), checker=checker)
        matrix = build_time_matrix(checker, mps, config, workers=2)
        frame = head_frame(config.machine, mps.normals)
        t = time.perf_counter()
        # every grid orientation is a palette entry: the candidates are then all the free ones
        whole_grid = orientations.orientation_palette
        orientations.orientation_palette = _whole_grid  # type: ignore[assignment]
        try:
            cands = orientations.orientation_candidates(matrix.points[1:], mps, matrix.poses,
                                                        config, checker.bvh, frame, workers=2)
        finally:
            orientations.orientation_palette = whole_grid
        checked = time.perf_counter() - t
        index = {m.id: k + 1 for k, m in enumerate(mps)}
        nodes = np.array([0, *sorted(index[i] for i in fixed.plan.sequence)])
        translation = tour_bound(TourProblem(matrix.translation[np.ix_(nodes, nodes)])).value
        rotation = orientations.rotation_bound([cands.poses[v - 1] for v in nodes[1:]],
                                               config.home_angles, config)
        s = fixed.plan.summary
        bound = translation + rotation + s.measuring_time
        print(f"example, {len(mps)} MPs, {kind}: fixed plan {s.total_time:.1f} s "
              f"({s.measured} MPs); {sum(cands.counts)} free orientations over the whole grid "
              f"({checked:.1f} s); no tour of these MPs on the model's matrix takes less than "
              f"{bound:.1f} s "
              f"(translation {translation:.1f} + rotation {rotation:.1f} + measuring "
              f"{s.measuring_time:.1f}) = {bound / s.total_time:.3f}x the fixed plan",
              flush=True)


if __name__ == "__main__":
    main()
