"""Package names imported on first use: a package's ``__getattr__`` and ``__dir__``.

A package ``__init__`` that imported its public names eagerly would load the whole library
(trimesh, numba, scipy: about 2.5 s) for any of its submodules, the command line's parser
among them. With :func:`lazy_exports` each name is imported from its module when first
used; the package's ``TYPE_CHECKING`` imports give type checkers the same names.
(``importlib.util.LazyLoader`` defers whole modules, not single names of a package.)
"""

from __future__ import annotations

import importlib
import sys
from collections.abc import Callable, Mapping
from typing import Any


def lazy_exports(package: str, exports: Mapping[str, str]
                 ) -> tuple[Callable[[str], Any], Callable[[], list[str]]]:
    """``__getattr__`` and ``__dir__`` for ``package``, whose public names live in modules.

    Parameters
    ----------
    package : str
        The package's ``__name__``.
    exports : mapping
        Each public name and the module it is imported from.

    Returns
    -------
    getattr : callable
        The name's value, imported on first use and then kept in the package's namespace.
    dir : callable
        The package's names, the lazy ones included.

    Raises
    ------
    ValueError
        When a name is that of the submodule it lives in (``planner.sequencing.solve`` was
        one): the import system sets the package's attribute to the submodule when it is
        imported, and the package's ``__getattr__`` is then never asked for the name.

    Examples
    --------
    >>> getattr_, _ = lazy_exports("planner", {"PlanConfig": "planner.config"})
    >>> getattr_("PlanConfig").__name__
    'PlanConfig'
    """
    shadowed = sorted(name for name, module in exports.items() if module == f"{package}.{name}")
    if shadowed:  # importing the submodule sets the package's attribute to the module
        raise ValueError(f"{package}: {', '.join(shadowed)} would be shadowed by the "
                         f"submodule of the same name once it is imported")

    def get(name: str) -> Any:
        module = exports.get(name)
        if module is None:
            raise AttributeError(f"module {package!r} has no attribute {name!r}")
        value = getattr(importlib.import_module(module), name)
        setattr(sys.modules[package], name, value)
        return value

    def names() -> list[str]:
        return sorted({*vars(sys.modules[package]), *exports})

    return get, names
