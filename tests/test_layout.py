"""Project layout rules and the docstring examples."""

from __future__ import annotations

import doctest
import importlib
import pkgutil

import pytest

import planner

MODULES = [m.name for m in pkgutil.walk_packages(planner.__path__, "planner.")]


@pytest.mark.parametrize("name", MODULES)
def test_docstring_examples_run(name: str) -> None:
    """Every example in a planner docstring runs and prints what it shows."""
    module = importlib.import_module(name)
    result = doctest.testmod(module, optionflags=doctest.NORMALIZE_WHITESPACE)
    assert result.failed == 0
