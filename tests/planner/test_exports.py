"""The packages' names imported on first use (planner.exports)."""

from __future__ import annotations

import subprocess
import sys

import pytest

from planner.exports import lazy_exports

LAZY_PACKAGES = ("planner", "planner.pipeline", "planner.sequencing", "planner.geometry",
                 "planner.io")

_EVERY_NAME_AFTER_EVERY_SUBMODULE = """
import importlib, pkgutil, sys
packages = {packages!r}
for name in packages:  # every submodule imported first: none may shadow an exported name
    package = importlib.import_module(name)
    for info in pkgutil.iter_modules(package.__path__, name + "."):
        importlib.import_module(info.name)
wrong = []
for name in packages:
    package = importlib.import_module(name)
    for export, module in package._EXPORTS.items():
        if getattr(package, export) is not getattr(importlib.import_module(module), export):
            wrong.append(f"{{name}}.{{export}}")
    if sorted(package.__all__) != sorted(package._EXPORTS):
        wrong.append(f"{{name}}.__all__")
print(" ".join(wrong))
"""


def test_every_exported_name_is_its_modules_object_after_every_submodule_is_imported() -> None:
    """In a new interpreter, with every submodule of the lazy packages imported first, each
    exported name is the object of the module it lives in (not a submodule of the same
    name), and ``__all__`` lists exactly the exported names."""
    code = _EVERY_NAME_AFTER_EVERY_SUBMODULE.format(packages=LAZY_PACKAGES)
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                          timeout=120)
    assert done.returncode == 0, done.stderr[-2000:]
    assert done.stdout.split() == []


def test_a_name_shadowed_by_its_own_submodule_is_refused() -> None:
    """``solve`` living in ``pkg.solve`` would be the submodule once that is imported."""
    with pytest.raises(ValueError, match="solve would be shadowed"):
        lazy_exports("pkg", {"solve": "pkg.solve", "Solver": "pkg.solve"})


def test_an_unknown_name_is_an_attribute_error() -> None:
    import planner.io

    with pytest.raises(AttributeError, match="'planner.io' has no attribute 'nothing'"):
        planner.io.nothing  # noqa: B018


def test_the_command_line_parser_loads_no_mesh_or_compiled_code() -> None:
    """``probepath --help`` imports neither trimesh, numba nor scipy (it starts in a fraction
    of a second; the commands import what they run)."""
    code = ("import sys; from app.cli import main\n"
            "try:\n    main(['--help'])\nexcept SystemExit:\n    pass\n"
            "print(sorted(m for m in ('trimesh', 'numba', 'scipy', 'fcl') if m in sys.modules))")
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                          timeout=120)
    assert done.returncode == 0, done.stderr[-2000:]
    assert done.stdout.strip().splitlines()[-1] == "[]"
