"""Real data: the DrivAer body from ../shared, when present."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from planner.body import load_body
from planner.config import PlanConfig
from planner.matrix import build_time_matrix, prepare
from planner.points import MPSet

DRIVAER = Path(__file__).resolve().parents[2] / "shared/data/drivaer_fastback_openfoam9/body.obj.gz"


@pytest.mark.skipif(not DRIVAER.is_file(), reason="shared DrivAer data not present")
def test_drivaer_body_loads_in_metres_and_gives_a_sane_matrix() -> None:
    """The DrivAer body (metres) loads at car size; MPs on its roof and flank give a
    symmetric matrix with zero diagonal and finite entries between neighbouring roof MPs."""
    body = load_body(DRIVAER, units="m")
    size = body.bounds[1] - body.bounds[0]
    assert 4000 < size[0] < 5000 and 1500 < size[2] + 1000
    mesh = body.to_trimesh()
    rng = np.random.default_rng(0)
    # cast rays down onto the roof and sideways onto the left flank
    roof_origins = np.column_stack([rng.uniform(1000, 2000, 6), rng.uniform(-200, 200, 6),
                                    np.full(6, 3000.0)])
    side_origins = np.column_stack([rng.uniform(500, 3000, 4), np.full(4, -3000.0),
                                    rng.uniform(300, 700, 4)])
    origins = np.vstack([roof_origins, side_origins])
    dirs = np.vstack([np.tile([0, 0, -1.0], (6, 1)), np.tile([0, 1.0, 0], (4, 1))])
    locs, ray_idx, tri = mesh.ray.intersects_location(origins, dirs, multiple_hits=False)
    rows = []
    for k, (p, t) in enumerate(zip(locs, tri, strict=True)):
        n = mesh.face_normals[t]
        n = n if n @ dirs[ray_idx[k]] < 0 else -n
        rows.append({"id": f"S{k}", "type": "surface", "x": p[0], "y": p[1], "z": p[2],
                     "i": n[0], "j": n[1], "k": n[2]})
    mps = MPSet(rows)
    cfg = PlanConfig(node_spacing=25.0, home=(1500.0, -2500.0, 2500.0))
    tm = build_time_matrix(prepare(body, cfg), mps, cfg, workers=2)
    assert np.allclose(tm.times, tm.times.T)
    assert np.all(np.diag(tm.times) == 0)
    assert tm.accessible.sum() >= len(mps) - 2
    assert np.isfinite(tm.times).mean() > 0.3
