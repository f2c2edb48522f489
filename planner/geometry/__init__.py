"""Geometry: the body mesh, its refined nodes, and the two collision tests.

The DSV node test (:class:`NodeClearance` over a :class:`PointTree` of the nodes)
and the FCL swept-capsule test (:class:`BodyBVH`) meet in :class:`CollisionChecker`.
"""

from planner.geometry.body import MESH_FORMATS, UNIT_SCALE, Body, body_from_arrays, load_body
from planner.geometry.bvh import BodyBVH
from planner.geometry.collision import CollisionChecker, SegmentVerdicts
from planner.geometry.dsv import NodeClearance
from planner.geometry.nodes import refine_nodes
from planner.geometry.nodetree import PointTree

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
