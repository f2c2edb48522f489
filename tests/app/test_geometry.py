"""Prepared geometry is reused across jobs on one body."""

from __future__ import annotations

import planner.geometry.nodes
from app.jobs import geometry
from app.jobs.geometry import GeometryCache, geometry_key
from planner.config import PlanConfig
from tests.scenes import plate_with_wall


def test_second_job_on_a_body_reuses_memory_and_a_new_worker_reuses_the_disk(
        tmp_path, monkeypatch) -> None:
    """The same key gives the same prepared body; another process (a new cache) loads the
    refined nodes from disk instead of refining again; another spacing is another key."""
    calls = []
    real = planner.geometry.nodes.refine_nodes

    def counting(body, spacing, **options):  # type: ignore[no-untyped-def]
        calls.append(spacing)
        return real(body, spacing, **options)

    monkeypatch.setattr(geometry, "refine_nodes", counting)
    body, cfg = plate_with_wall(), PlanConfig()
    key = geometry_key("ab" * 32, "mm", None, cfg)
    first = GeometryCache(tmp_path)
    a = first.checker(key, body, cfg)
    assert first.checker(key, body, cfg) is a and first.hits == 1
    other = GeometryCache(tmp_path).checker(key, body, cfg)
    assert calls == [4.0] and other.node_count == a.node_count
    cfg2 = PlanConfig(node_spacing=2.0)
    assert geometry_key("ab" * 32, "mm", None, cfg2) != key
