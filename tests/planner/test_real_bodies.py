"""Real data: the DrivAer body and the OpenMATERIAL sedan from ../shared, when present."""

from __future__ import annotations

import csv
import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from planner.config import PlanConfig
from planner.geometry.body import load_body
from planner.paths.matrix import build_time_matrix, prepare
from planner.points import MPSet

DRIVAER = Path(__file__).resolve().parents[3] / "shared/data/drivaer_fastback_openfoam9/body.obj.gz"
SEDAN = (Path(__file__).resolve().parents[3]
         / "shared/data/openmaterial_vehicle_example/vehicle_example.gltf")
"""glTF (metres, Y up) whose geometry is in vehicle_example.bin beside it."""
needs_sedan = pytest.mark.skipif(not SEDAN.with_suffix(".bin").is_file(),
                                 reason="shared OpenMATERIAL sedan not present")


@pytest.mark.skipif(not DRIVAER.is_file(), reason="shared DrivAer data not present")
@pytest.mark.slow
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


@needs_sedan
def test_sedan_gltf_with_external_buffer_loads_at_car_size_z_up() -> None:
    """The OpenMATERIAL sedan (a .gltf with its .bin beside it, metres, Y up) loads by path
    into mm and Z up: 3.85 m long, 1.62 m wide and 1.30 m high, height the smallest."""
    body = load_body(SEDAN, units="m", up="y")
    size = body.bounds[1] - body.bounds[0]
    np.testing.assert_allclose(size, [3854.6, 1617.7, 1296.4], atol=1.0)
    assert size.argmin() == 2
    assert len(body.faces) > 40_000
    assert body.frame == "mm, Z up (as given: units m, up y, no transform)"


@needs_sedan
@pytest.mark.slow(seconds=12)
def test_sedan_plans_through_the_command_line(tmp_path) -> None:
    """`probepath plan --units m --up y` on the sedan with eight MPs on its flank, for a
    horizontal arm on that side, exits 0, measures all eight, the verifier finds no contact,
    and the report says the frame."""
    mesh = load_body(SEDAN, units="m", up="y").to_trimesh()
    xs, zs = np.meshgrid([500.0, 1100.0, 1700.0, 2300.0], [200.0, 400.0])
    origins = np.column_stack([xs.ravel(), np.full(xs.size, 3000.0), zs.ravel()])
    dirs = np.tile([0.0, -1.0, 0.0], (len(origins), 1))
    locs, ray_idx, tri = mesh.ray.intersects_location(origins, dirs, multiple_hits=False)
    assert len(locs) == 8
    mp_file = tmp_path / "mps.csv"
    with mp_file.open("w", newline="") as f:
        out = csv.writer(f)
        out.writerow(["id", "type", "x", "y", "z", "i", "j", "k"])
        for k, (p, t) in enumerate(zip(locs, tri, strict=True)):
            n = mesh.face_normals[t]
            n = n if n @ dirs[ray_idx[k]] < 0 else -n  # outward: towards the ray's origin
            out.writerow([f"S{k}", "surface", *p, *n])
    config = tmp_path / "config.json"
    config.write_text(json.dumps({"node_spacing": 50.0, "home": [1250.0, 2000.0, 1500.0],
                                  "machine": {"kind": "horizontal_arm"}}))
    probepath = Path(sys.executable).parent / "probepath"
    run = subprocess.run([str(probepath), "plan", str(SEDAN), str(mp_file), "--units", "m",
                          "--up", "y", "--config", str(config), "--time-limit", "1",
                          "--workers", "2", "-o", str(tmp_path / "out")],
                         capture_output=True, text=True, timeout=120)
    assert run.returncode == 0, run.stderr
    plan = json.loads((tmp_path / "out/plan.json").read_text())["plan"]
    assert sorted(plan["sequence"]) == [f"S{k}" for k in range(8)]
    assert plan["summary"]["measured"] == 8 and plan["summary"]["inaccessible"] == {}
    verified = json.loads((tmp_path / "out/plan.json").read_text())["verification"]
    assert verified["moves"] == len(plan["moves"]) and verified["contacts"] == []
    report = (tmp_path / "out/report.html").read_text()
    assert "Frame: machine coordinates, mm, Z up (as given: units m, up y, no transform)" in report


@pytest.mark.skipif(not DRIVAER.is_file(), reason="shared DrivAer data not present")
@pytest.mark.slow(seconds=16)
def test_drivaer_side_on_a_horizontal_arm_is_measured_and_replays_clean() -> None:
    """60 MPs sampled on the DrivAer body's -Y side (the paper's type mix), a horizontal arm
    on that side: at least 95% are measured and the verifier finds no contact. The body's
    nodes are refined to l = 10 mm, not 4 (its preparation 6 s rather than 15): the verifier,
    which uses no nodes, is the judge. (bench/bench_drivaer_side.py plans 300 MPs with the
    defaults and compares the bridge.)"""
    from planner.body_mps import side_mps
    from planner.pipeline import Problem, plan
    from planner.sequencing import MaxRuntime

    body = load_body(DRIVAER, units="m")
    mps = side_mps(body, 60)
    lo, hi = body.bounds
    config = PlanConfig(machine={"kind": "horizontal_arm"}, node_spacing=10.0,
                        home=(float((lo[0] + hi[0]) / 2), float(lo[1] - 800),
                              float(hi[2] + 300)))
    # one process: the pools' start-up (each imports the planner) costs more CPU than it
    # saves on 60 MPs, beside the suite's other workers (tests/planner/test_parallel.py
    # tests the pools)
    result = plan(Problem(body, mps), config, stop=MaxRuntime(1), workers=1)
    assert result.plan.summary.measured >= 0.95 * len(mps), result.plan.summary.inaccessible
    assert result.verification["contacts"] == []
    assert result.machine["kind"] == "horizontal_arm"
    # holes and slots: none taken back by the verifier (the pose check saw the same rims),
    # and every measured one keeps the stem off its rims in the verifier's own model
    features = {mp.id for mp in mps if mp.type.is_feature}
    taken_back = [k for k, why in result.plan.summary.inaccessible.items()
                  if k in features and why.startswith("the verifier")]
    assert taken_back == []
    measured = features & set(result.plan.sequence)
    rims = result.verification["rim_distance"]
    assert measured and set(rims) == measured
    assert min(rims.values()) >= config.machine.clearances.touch - 1e-3
    assert {f["mp"] for f in result.features} == measured
