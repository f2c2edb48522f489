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


def test_every_package_is_in_the_wheels_package_list() -> None:
    """pyproject.toml lists its packages by hand (migrations/ ships as app.migrations): every
    folder of planner/ and app/ with an __init__.py must be in that list, or the installed
    wheel misses it."""
    import tomllib
    from pathlib import Path

    root = Path(__file__).resolve().parents[1]
    listed = set(tomllib.loads((root / "pyproject.toml").read_text())["tool"]["setuptools"]
                 ["packages"])
    found = {".".join(p.parent.relative_to(root).parts)
             for top in ("planner", "app") for p in (root / top).rglob("__init__.py")}
    assert found <= listed, sorted(found - listed)
