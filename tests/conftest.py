"""The suite's order: tests marked ``slow`` first.

``make test`` runs the suite on two pytest-xdist workers; a long test started last would
keep one worker busy after the other has finished (tests/services.py gives each worker its
own databases).
"""

from __future__ import annotations

import pytest


def _order(item: pytest.Item) -> tuple[bool, float]:
    slow = item.get_closest_marker("slow")
    return slow is None, -float(slow.kwargs.get("seconds", 0)) if slow else 0.0


def pytest_collection_modifyitems(items: list[pytest.Item]) -> None:
    """Slow tests first, the longest first (``@pytest.mark.slow(seconds=S)``: about S s on
    two workers here), so that xdist's first round, which deals the tests out one by one in
    turn, gives each worker a share of the long ones; otherwise in collected order (the sort
    is stable)."""
    items.sort(key=_order)
