"""Geometry: the body mesh, its refined nodes, and the two collision tests.

The DSV node test (:class:`NodeClearance` over a :class:`PointTree` of the nodes)
and the FCL swept-capsule test (:class:`BodyBVH`) meet in :class:`CollisionChecker`.
Each name is imported on first use (:mod:`planner.exports`): :mod:`planner.geometry.units`
loads without the mesh library.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from planner.exports import lazy_exports

if TYPE_CHECKING:
    from planner.geometry.body import Body, body_from_arrays, load_body
    from planner.geometry.bvh import BodyBVH
    from planner.geometry.collision import CollisionChecker, SegmentVerdicts
    from planner.geometry.dsv import NodeClearance
    from planner.geometry.nodes import refine_nodes
    from planner.geometry.nodetree import PointTree
    from planner.geometry.units import MESH_FORMATS, UNIT_SCALE

_EXPORTS = {
    "MESH_FORMATS": "planner.geometry.units",
    "UNIT_SCALE": "planner.geometry.units",
    "Body": "planner.geometry.body",
    "BodyBVH": "planner.geometry.bvh",
    "CollisionChecker": "planner.geometry.collision",
    "NodeClearance": "planner.geometry.dsv",
    "PointTree": "planner.geometry.nodetree",
    "SegmentVerdicts": "planner.geometry.collision",
    "body_from_arrays": "planner.geometry.body",
    "load_body": "planner.geometry.body",
    "refine_nodes": "planner.geometry.nodes",
}
"""Each public name and the module it lives in."""

__all__ = [
    "MESH_FORMATS",
    "UNIT_SCALE",
    "Body",
    "BodyBVH",
    "CollisionChecker",
    "NodeClearance",
    "PointTree",
    "SegmentVerdicts",
    "body_from_arrays",
    "load_body",
    "refine_nodes",
]

__getattr__, __dir__ = lazy_exports(__name__, _EXPORTS)
