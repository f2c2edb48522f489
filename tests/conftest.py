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
    two workers here); otherwise in collected order (the sort is stable).

    ``make test`` passes ``--maxschedchunk 1``: xdist's load scheduler then hands each worker
    one or two tests at a time as it frees up, so the long tests spread over both workers and
    the short ones fill in at the end. (Without it the first round gives each worker a block
    of consecutive tests: one worker took every slow test and ran 110 s after the other had
    finished.)"""
    items.sort(key=_order)
