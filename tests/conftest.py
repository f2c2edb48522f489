"""The suite's order: tests marked ``slow`` first.

``make test`` runs the suite on two pytest-xdist workers; a long test started last would
keep one worker busy after the other has finished (tests/services.py gives each worker its
own databases).
"""

from __future__ import annotations

import pytest


def pytest_collection_modifyitems(items: list[pytest.Item]) -> None:
    """Slow tests first, each group in its collected order (the sort is stable)."""
    items.sort(key=lambda item: item.get_closest_marker("slow") is None)
