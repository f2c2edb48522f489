"""The built-in example body and its MPs."""

from __future__ import annotations

import collections

import numpy as np
import pytest

from planner.body import load_body
from planner.bvh import BodyBVH
from planner.config import PlanConfig
from planner.example import CAVITY_MPS, MP_MIX, example, write_example
from planner.matrix import approach_points
from planner.nodes import refine_nodes
from planner.points import read_mps_csv
from planner.pose import choose_poses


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


def test_about_a_million_nodes_at_l_4(example_side) -> None:
    """Refined to l = 4 mm the body has about one million nodes."""
    body, _ = example_side
    assert 0.9e6 <= len(refine_nodes(body, 4.0)) <= 1.1e6


def test_mps_lie_on_the_body_and_only_cavity_ones_are_unreachable(example_side) -> None:
    """Every MP is on a triangle; exactly the MPs in the closed sill and B-pillar have no
    probe pose, and every other approach point clears the body."""
    body, mps = example_side
    mesh = body.to_trimesh()
    _, dist, _ = mesh.nearest.on_surface(mps.positions)
    assert dist.max() < 1e-6
    cfg = PlanConfig()
    poses = choose_poses(approach_points(mps, cfg), mps.normals, cfg.probe,
                         BodyBVH(body, cfg.clearance))
    blocked = [p.id for p, pose in zip(mps, poses, strict=True) if not pose.accessible]
    assert len(blocked) == CAVITY_MPS
    assert all(mps[mps.ids.index(i)].type.value == "surface" for i in blocked)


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
