"""Project layout rules and the docstring examples."""

from __future__ import annotations

import doctest
import importlib
import pkgutil
import re
from pathlib import Path

import pytest

import planner

PLANNER = Path(planner.__file__).parent


def test_planner_never_imports_the_service() -> None:
    """planner/ is the pure library: no module of it imports app."""
    pattern = re.compile(r"^\s*(from|import)\s+app(\.|\s|$)", re.MULTILINE)
    offenders = [p.name for p in PLANNER.rglob("*.py") if pattern.search(p.read_text())]
    assert offenders == []


@pytest.mark.parametrize("name", [m.name for m in pkgutil.iter_modules(planner.__path__)])
def test_docstring_examples_run(name: str) -> None:
    """Every example in a planner docstring runs and prints what it shows."""
    module = importlib.import_module(f"planner.{name}")
    result = doctest.testmod(module, optionflags=doctest.NORMALIZE_WHITESPACE)
    assert result.failed == 0
