"""Prepared geometry cached per body and configuration, so a second job on the same body
does not refine the mesh again: in memory within a worker, and the refined nodes on disk
for every worker."""

from __future__ import annotations

import hashlib
import json
from collections import OrderedDict
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np

from planner.config import CollisionMode, PlanConfig
from planner.geometry.body import Body
from planner.geometry.collision import CollisionChecker
from planner.geometry.nodes import refine_nodes
from planner.geometry.scene import Scene, as_scene
from planner.parallel import worker_count

GEOMETRY_VERSION = 2
"""Raised whenever the nodes made from one stored file change (2: coincident vertices are
merged on loading), so nodes cached on disk by an earlier version are not reused."""


def geometry_key(sha256: str, units: str, transform: object, config: PlanConfig,
                 scene: dict[str, Any] | None = None) -> str:
    """What the prepared geometry depends on, as one digest (a job's fixture parts and
    table too: their nodes and triangles are the body's for the checks)."""
    parts: list[object] = [GEOMETRY_VERSION, sha256, units, transform, config.node_spacing,
                           config.clearance, config.collision_mode.value]
    if scene and (scene.get("fixture") or scene.get("table")):
        parts.append([[p["sha256"], p["units"], p["transform"], p["name"]]
                      for p in scene.get("fixture", [])])
        parts.append(scene.get("table"))
    if config.machine.keep_out is not None:  # the checker's BVH holds it
        parts.append(config.machine.keep_out.model_dump(mode="json"))
    return hashlib.sha256(json.dumps(parts, sort_keys=True).encode()).hexdigest()[:32]


class GeometryCache:
    """At most ``size`` prepared bodies in memory; node arrays under ``root``."""

    def __init__(self, root: Path, size: int = 2) -> None:
        self.root = Path(root) / "geometry"
        self.size = size
        self._memory: OrderedDict[str, CollisionChecker] = OrderedDict()
        self.hits = 0

    def checker(self, key: str, body: Body | Scene, config: PlanConfig,
                progress: Callable[[float], None] | None = None) -> CollisionChecker:
        """The prepared body for this key, from memory, from disk, or built and kept
        (``progress`` gets the share of the preparation's steps done)."""
        if key in self._memory:
            self._memory.move_to_end(key)
            self.hits += 1
            return self._memory[key]
        nodes = None
        if config.collision_mode != CollisionMode.FCL:
            path = self.root / f"{key}.npy"
            if path.is_file():
                nodes = np.load(path)
            else:
                nodes = refine_nodes(as_scene(body).combined, config.node_spacing,
                                     workers=worker_count(None))
                self.root.mkdir(parents=True, exist_ok=True)
                tmp = path.with_suffix(".tmp.npy")
                np.save(tmp, nodes)
                tmp.replace(path)
        checker = CollisionChecker(body, config, nodes=nodes, progress=progress)
        self._memory[key] = checker
        while len(self._memory) > self.size:
            self._memory.popitem(last=False)
        return checker
