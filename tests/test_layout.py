"""Project layout rules and the docstring examples."""

from __future__ import annotations

import ast
import doctest
import importlib
import pkgutil
from pathlib import Path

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


MAX_MODULE_LINES = 500
MAX_FUNCTION_LINES = 80


def sizes(root: Path) -> tuple[dict[str, int], dict[str, int]]:
    """Lines of every module of planner/ and app/ (the bundle is no module), and of every
    function or method in them (decorators left out, docstring in), by dotted name."""
    modules, functions = {}, {}
    for path in sorted(p for top in ("planner", "app") for p in (root / top).rglob("*.py")):
        text = path.read_text(encoding="utf-8")
        name = ".".join(path.relative_to(root).with_suffix("").parts)
        modules[name] = len(text.splitlines())
        for node in ast.walk(ast.parse(text)):
            if isinstance(node, ast.FunctionDef | ast.AsyncFunctionDef):
                assert node.end_lineno is not None
                functions[f"{name}:{node.name}:{node.lineno}"] = (node.end_lineno
                                                                  - node.lineno + 1)
    return modules, functions


def test_no_module_over_500_lines_and_no_function_over_80() -> None:
    """The sizes a newcomer can read: each module one job, each function one screen."""
    modules, functions = sizes(Path(__file__).resolve().parents[1])
    assert {m: n for m, n in modules.items() if n > MAX_MODULE_LINES} == {}
    assert {f: n for f, n in functions.items() if n > MAX_FUNCTION_LINES} == {}


def test_the_size_check_finds_a_long_function_and_a_long_module(tmp_path: Path) -> None:
    """The check above can fail: a module of 501 lines and a function of 81 are found."""
    (tmp_path / "planner").mkdir()
    (tmp_path / "app").mkdir()
    body = "\n".join(f"    x{k} = {k}" for k in range(80))
    (tmp_path / "planner" / "long.py").write_text(f"def long():\n{body}\n" + "\n" * 420)
    modules, functions = sizes(tmp_path)
    assert modules["planner.long"] == 501
    assert functions["planner.long:long:1"] == 81
