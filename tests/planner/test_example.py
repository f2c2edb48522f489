"""The built-in example body and its MPs."""

from __future__ import annotations

import collections
import itertools

import numpy as np
import pytest

from planner.config import PlanConfig
from planner.example import CAVITY_MPS, MP_MIX, example, write_example
from planner.geometry.body import load_body
from planner.geometry.bvh import BodyBVH
from planner.geometry.nodes import refine_nodes
from planner.io.mps import read_mps_csv
from planner.paths.matrix import approach_points
from planner.probe.pose import choose_poses
from tests.scenes import point_triangle_distance


@pytest.fixture(scope="module")
def example_side():
    return example()


def test_mp_mix_is_the_papers(example_side) -> None:
    """543 MPs: 360 surface, 34 trim, 88 holes, 14 threads, 30 + 17 slots, unique ids."""
    _, mps = example_side
    assert len(mps) == 543
    assert collections.Counter(p.type for p in mps) == MP_MIX
    assert len(set(mps.ids)) == 543


def test_same_seed_same_example_and_another_seed_differs() -> None:
    """The generator is seeded."""
    _, a = example(seed=1)
    _, b = example(seed=1)
    _, c = example(seed=2)
    assert np.array_equal(a.positions, b.positions)
    assert not np.array_equal(a.positions, c.positions)


@pytest.mark.slow
def test_about_a_million_nodes_at_l_4(example_side) -> None:
    """Refined to l = 4 mm the body has about one million nodes."""
    body, _ = example_side
    assert 0.9e6 <= len(refine_nodes(body, 4.0)) <= 1.1e6


def test_mps_lie_on_the_body_and_the_ram_decides_what_a_bridge_reaches(example_side) -> None:
    """Every MP is on a triangle. With the probe and head alone (no ram), the MPs without a
    pose are the ones in the closed sill and B-pillar and one hole whose head housing meets
    a flange; the default bridge's vertical ram also blocks MPs with body above them (under
    the roof, the rail and the wheel arches)."""
    body, mps = example_side
    mesh = body.to_trimesh()
    _, dist, _ = mesh.nearest.on_surface(mps.positions)
    assert dist.max() < 1e-6

    def blocked(cfg: PlanConfig) -> list[int]:
        poses = choose_poses(approach_points(mps, cfg), mps.normals, cfg,
                             BodyBVH(body, cfg.clearance))
        return [i for i, pose in enumerate(poses) if not pose.accessible]

    no_ram = blocked(PlanConfig(machine={"kind": "bridge", "ram_length": 0}))
    cavity = [i for i in no_ram if mps[i].type.value == "surface"]
    assert len(cavity) == CAVITY_MPS and len(no_ram) == CAVITY_MPS + 1
    with_ram = blocked(PlanConfig(machine={"kind": "bridge"}))
    assert set(no_ram) < set(with_ram)
    for i in set(with_ram) - set(no_ram):  # something of the body stands above the MP
        near = np.abs(body.vertices[:, :2] - mps.positions[i, :2]).max(axis=1) < 250
        assert (body.vertices[near, 2] > mps.positions[i, 2] + 30).any(), mps[i].id


def test_written_files_load_back(tmp_path, example_side) -> None:
    """The STL and CSV the example writes read back as the same body and MPs."""
    mesh_path, csv_path = write_example(tmp_path)
    body, mps = example_side
    loaded = load_body(mesh_path)
    assert len(loaded.faces) == len(body.faces)
    np.testing.assert_allclose(loaded.bounds, body.bounds, atol=1e-3)
    back = read_mps_csv(csv_path)
    assert back.ids == mps.ids
    np.testing.assert_allclose(back.positions, mps.positions, atol=1e-5)


@pytest.mark.slow
def test_sampled_local_paths_on_the_example_clear_the_body_by_brute_force(example_side) -> None:
    """On a 40-MP slice of the example, the legs of sampled paths with dummy points keep
    every node (full scan) and the exact closest surface point farther than D0."""
    from planner.geometry.dsv import NaiveNodeScan, point_segment_distance
    from planner.paths.matrix import build_time_matrix, prepare
    from planner.points import MPSet

    body, mps = example_side
    cfg = PlanConfig(home=(2300.0, -2500.0, 1900.0))
    subset = MPSet(list(mps)[::13][:40])
    checker = prepare(body, cfg)
    tm = build_time_matrix(checker, subset, cfg, workers=1)
    with_dummies = [k for k, p in sorted(tm.paths.items()) if len(p.dummies)]
    assert len(with_dummies) > 30
    tris = body.vertices[body.faces]
    centroids = tris.mean(axis=1)
    reach = np.linalg.norm(tris - centroids[:, None], axis=2).max(axis=1) + cfg.clearance + 1
    nodes = checker.dsv.nodes  # type: ignore[union-attr]
    scan = NaiveNodeScan(nodes, cfg.clearance, cfg.search_margin)
    for i, j in with_dummies[:: max(1, len(with_dummies) // 15)]:
        poly = tm.polyline(i, j)
        assert poly is not None
        for p, q in itertools.pairwise(poly):
            assert scan.segment_is_free(p, q)
            near = point_segment_distance(centroids, p, q) <= reach
            n = max(2, int(np.linalg.norm(q - p) / 0.5) + 1)
            samples = p + np.linspace(0, 1, n)[:, None] * (q - p)
            if near.any():
                dist = point_triangle_distance(samples, tris[near])
                assert dist.min() > cfg.clearance - 0.25  # samples 0.5 mm apart
