"""The suite's order and its grouping over pytest-xdist workers.

``make test`` runs the suite on three pytest-xdist workers with ``--dist loadgroup``: a long
test started last would keep one worker busy after the others have finished, and a
module-scoped fixture (a served process, a plan) is set up once in every worker that runs one
of its module's tests (tests/services.py gives each worker its own databases).
"""

from __future__ import annotations

import pytest


def _order(item: pytest.Item) -> tuple[bool, float]:
    slow = item.get_closest_marker("slow")
    return slow is None, -float(slow.kwargs.get("seconds", 0)) if slow else 0.0


def _module_fixture(item: pytest.Item) -> bool:
    """Whether ``item`` uses a fixture set up once per module."""
    info = getattr(item, "_fixtureinfo", None)
    return info is not None and any(
        defs and defs[-1].scope == "module" for defs in info.name2fixturedefs.values())


def pytest_collection_modifyitems(items: list[pytest.Item]) -> None:
    """Slow tests first, the longest first (``@pytest.mark.slow(seconds=S)``: about S s on
    the suite's workers here); otherwise in collected order (the sort is stable). The tests of a
    module that share a module-scoped fixture go to one worker (an ``xdist_group`` named
    after the module), which sets it up once.

    With ``--dist loadgroup`` every other test is its own unit: xdist hands a worker one or
    two at a time as it frees up, so the long tests spread over the workers and the short
    ones fill in at the end. (With ``--dist load``'s default chunks the first round gave each
    worker a block of consecutive tests: one worker took every slow test and ran 110 s after
    the other had finished.)"""
    for item in items:
        if _module_fixture(item):
            item.add_marker(pytest.mark.xdist_group(item.module.__name__))  # type: ignore[attr-defined]
    items.sort(key=_order)
