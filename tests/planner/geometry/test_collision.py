"""The FCL swept-capsule test and how it combines with the DSV node test."""

from __future__ import annotations

import numpy as np
import pytest

from planner.config import PlanConfig
from planner.geometry.bvh import BodyBVH
from planner.geometry.collision import CollisionChecker
from planner.geometry.nodes import refine_nodes
from tests.scenes import sheet

D0 = 4.0


@pytest.mark.parametrize("height, free", [(D0 - 0.1, False), (D0 + 0.1, True)])
def test_capsule_against_a_triangle_face_at_d0_plus_minus_0_1(height: float, free: bool) -> None:
    """A segment parallel to a sheet at D0 - 0.1 mm collides, at D0 + 0.1 mm is free."""
    bvh = BodyBVH(sheet(100.0), D0)
    assert bvh.segment_is_free(np.array([20.0, 0, height]), np.array([80.0, 10, height])) is free


def test_capsule_handles_every_direction_including_anti_parallel_to_z() -> None:
    """Segments along -Z, +Z and sideways are tested along their true axis."""
    bvh = BodyBVH(sheet(100.0), D0)
    assert not bvh.segment_is_free(np.array([50.0, 0, 10]), np.array([50.0, 0, -10]))
    assert not bvh.segment_is_free(np.array([50.0, 0, -10]), np.array([50.0, 0, 10]))
    assert bvh.segment_is_free(np.array([50.0, 0, 30]), np.array([50.0, 0, 10]))
    assert bvh.segment_is_free(np.array([-10.0, 0, -30]), np.array([-10.0, 0, 30]))


def test_fcl_catches_a_sheet_between_sparse_nodes() -> None:
    """With nodes 100 mm apart, a move through the middle of a sheet passes the node test
    but not the capsule test; mode both blocks it and counts the disagreement."""
    body = sheet(100.0)
    cfg = PlanConfig(node_spacing=200.0)
    checker = CollisionChecker(body, cfg)
    a, b = np.array([[50.0, 0, 20]]), np.array([[50.0, 0, -20]])
    v = checker.verdicts(a, b)
    assert v.dsv_free is not None and v.fcl_free is not None
    assert v.dsv_free.tolist() == [True] and v.fcl_free.tolist() == [False]
    assert v.free.tolist() == [False] and v.fcl_only_blocked == 1 and v.dsv_only_blocked == 0


def test_dsv_and_fcl_agree_on_a_dense_mesh_away_from_the_d0_band() -> None:
    """On a sheet refined to 0.5 mm, the two tests agree on every segment whose exact
    distance to the sheet is not within one node spacing below D0."""
    spacing = 0.5
    body = sheet(60.0)
    checker = CollisionChecker(body, PlanConfig(node_spacing=spacing))
    rng = np.random.default_rng(7)
    a = rng.uniform([5, -25, -12], [55, 25, 12], size=(400, 3))
    b = rng.uniform([5, -25, -12], [55, 25, 12], size=(400, 3))
    crossing = np.sign(a[:, 2]) != np.sign(b[:, 2])
    exact = np.where(crossing, 0.0, np.minimum(np.abs(a[:, 2]), np.abs(b[:, 2])))
    v = checker.verdicts(a, b)
    assert v.dsv_free is not None and v.fcl_free is not None
    clear_band = (exact > D0 + 1e-6) | (exact < D0 - spacing)
    assert np.array_equal(v.dsv_free[clear_band], v.fcl_free[clear_band])
    assert np.array_equal(v.fcl_free, exact > D0)


def test_nodes_refined_from_the_body_never_block_what_the_capsule_frees() -> None:
    """Every node lies on a triangle, so the node test never blocks a move the capsule
    test frees; the capsule test alone catches moves between nodes."""
    body = sheet(60.0)
    checker = CollisionChecker(body, PlanConfig(node_spacing=2.0))
    rng = np.random.default_rng(8)
    a = rng.uniform([-10, -40, -8], [70, 40, 8], size=(1000, 3))
    b = rng.uniform([-10, -40, -8], [70, 40, 8], size=(1000, 3))
    v = checker.verdicts(a, b)
    assert v.dsv_only_blocked == 0
    assert v.fcl_only_blocked > 0


def test_refined_nodes_are_never_farther_apart_than_l() -> None:
    """After refinement no mesh edge is longer than l, so nodes are at most l apart."""
    nodes = refine_nodes(sheet(100.0), 4.0)
    xy = np.unique(np.round(nodes[:, :2], 6), axis=0)
    assert len(xy) == len(nodes)
    from scipy.spatial import cKDTree
    d, _ = cKDTree(nodes).query(nodes, k=2)
    assert d[:, 1].max() <= 4.0 + 1e-9


@pytest.mark.parametrize("mode", ["dsv", "fcl", "both"])
def test_each_mode_blocks_a_move_through_a_sheet(mode: str) -> None:
    """In every mode a move straight through a sheet is blocked and one beside it is free."""
    checker = CollisionChecker(sheet(100.0), PlanConfig(collision_mode=mode))
    assert not checker.segment_is_free(np.array([50.0, 0, 20]), np.array([50.0, 0, -20]))
    assert checker.segment_is_free(np.array([-10.0, 0, 20]), np.array([-10.0, 0, -20]))
    assert not checker.path_is_free(np.array([[-10.0, 0, 20], [50.0, 0, 20], [50.0, 0, -20]]))


def test_a_machines_checker_shares_the_prepared_body_and_holds_only_its_keep_out() -> None:
    config = PlanConfig(node_spacing=10.0)
    cell = CollisionChecker(sheet(), config)
    # a machine that may not go beyond x = 50 mm (a cell's plane)
    mine = PlanConfig.from_dict({"node_spacing": 10.0, "machine": {
        "keep_out": {"normal": [1, 0, 0], "offset": 50.0}}})
    arm = cell.for_machine(mine)
    assert arm.dsv is cell.dsv and arm.bvh.keep_out is not None and cell.bvh.keep_out is None
    across = (np.array([40.0, 0.0, 20.0]), np.array([60.0, 0.0, 20.0]))
    assert cell.segment_is_free(*across) and not arm.segment_is_free(*across)
    with pytest.raises(ValueError, match="clearance"):
        cell.for_machine(PlanConfig(node_spacing=10.0, clearance=8.0))
