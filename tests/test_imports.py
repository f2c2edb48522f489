"""The import graph of planner/ and app/: no circles, lazy imports included."""

from __future__ import annotations

import ast
import graphlib
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]


def module_names(package: str, root: Path = ROOT) -> dict[str, Path]:
    """Every module of a package under ``root``, by dotted name (a package by its
    ``__init__``)."""
    names = {}
    for path in sorted((root / package).rglob("*.py")):
        parts = list(path.relative_to(root).with_suffix("").parts)
        if parts[-1] == "__init__":
            parts.pop()
        names[".".join(parts)] = path
    return names


def imported_modules(name: str, path: Path, known: set[str]) -> set[str]:
    """The known modules that ``name`` imports anywhere in its file (at module level, in
    functions, under ``TYPE_CHECKING``): ``from a import b`` counts as ``a.b`` when that is a
    module, else as ``a``."""
    package = name if path.name == "__init__.py" else name.rpartition(".")[0]
    found = set()
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
        if isinstance(node, ast.Import):
            found.update(alias.name for alias in node.names)
        elif isinstance(node, ast.ImportFrom):
            base = node.module or ""
            if node.level:
                anchor = package.rsplit(".", node.level - 1)[0] if node.level > 1 else package
                base = f"{anchor}.{base}" if base else anchor
            for alias in node.names:
                found.add(f"{base}.{alias.name}" if f"{base}.{alias.name}" in known else base)
    return {m for m in found if m in known and m != name}


def import_graph(*packages: str, root: Path = ROOT) -> dict[str, set[str]]:
    """Module -> the modules it imports, within ``packages``."""
    modules = {n: p for pkg in packages for n, p in module_names(pkg, root).items()}
    return {n: imported_modules(n, p, set(modules)) for n, p in modules.items()}


def find_cycle(graph: dict[str, set[str]]) -> list[str] | None:
    """One circle of the graph, or None."""
    try:
        tuple(graphlib.TopologicalSorter(graph).static_order())
    except graphlib.CycleError as exc:
        return list(exc.args[1])
    return None


@pytest.mark.parametrize("package", ["planner", "app"])
def test_no_import_circles(package: str) -> None:
    """No chain of imports, lazy ones included, leads from a module back to itself."""
    graph = import_graph("planner", "app")
    assert find_cycle({m: d for m, d in graph.items() if m.split(".")[0] == package}) is None


def test_the_checker_finds_a_lazy_circle(tmp_path: Path) -> None:
    """The check sees a circle closed by an import inside a function (as points <-> mpimport
    was), and a relative one."""
    pkg = tmp_path / "pkg"
    pkg.mkdir()
    (pkg / "__init__.py").write_text("")
    (pkg / "a.py").write_text("from pkg.b import f\n")
    (pkg / "b.py").write_text("def f():\n    from . import a\n")
    names = module_names("pkg", tmp_path)
    graph = {n: imported_modules(n, p, set(names)) for n, p in names.items()}
    assert graph["pkg.b"] == {"pkg.a"}
    assert sorted(set(find_cycle(graph) or [])) == ["pkg.a", "pkg.b"]


def test_planner_never_imports_the_service() -> None:
    """planner/ is the pure library: no module of it imports app, lazily or not."""
    modules = module_names("planner")
    for name, path in modules.items():
        tree = ast.parse(path.read_text(encoding="utf-8"))
        for node in ast.walk(tree):
            names = ([a.name for a in node.names] if isinstance(node, ast.Import)
                     else [node.module or ""] if isinstance(node, ast.ImportFrom) else [])
            assert not any(n == "app" or n.startswith("app.") for n in names), name



QUERY_MODULES = {"app.repository", "app.jobs.queue"}
"""Where the service's tables are queried: the repository, and the job queue's claims."""


def test_only_the_repository_and_the_job_queue_query_the_tables() -> None:
    """Routers translate HTTP, the service holds the rules: neither builds a query
    (select/update/delete/insert from SQLAlchemy, or Session.get/scalar/execute)."""
    offenders = []
    for name, path in module_names("app").items():
        if name in QUERY_MODULES or name.startswith("app.migrations"):
            continue
        tree = ast.parse(path.read_text())
        for node in ast.walk(tree):
            if isinstance(node, ast.ImportFrom) and node.module and \
                    node.module.startswith("sqlalchemy") and \
                    {a.name for a in node.names} & {"select", "update", "delete", "insert"}:
                offenders.append(f"{name}: imports {node.module}")
            if isinstance(node, ast.Call) and isinstance(node.func, ast.Attribute) and \
                    node.func.attr in {"scalar", "scalars", "execute"} and \
                    isinstance(node.func.value, ast.Name) and \
                    node.func.value.id in {"s", "session"}:
                offenders.append(f"{name}:{node.lineno}: session.{node.func.attr}")
    assert offenders == []



def _module_level(tree: ast.Module) -> list[ast.stmt]:
    """The statements run when the module is imported: its body, into ``if`` and ``try``
    blocks but not under ``if TYPE_CHECKING:`` (nor into functions or classes)."""
    found: list[ast.stmt] = []
    todo = list(tree.body)
    while todo:
        node = todo.pop(0)
        if isinstance(node, ast.If):
            if "TYPE_CHECKING" in ast.unparse(node.test):
                todo[:0] = node.orelse
            else:
                todo[:0] = [*node.body, *node.orelse]
        elif isinstance(node, ast.Try):
            todo[:0] = [*node.body, *node.orelse, *node.finalbody,
                        *(s for h in node.handlers for s in h.body)]
        else:
            found.append(node)
    return found


def runtime_graph(*packages: str, root: Path = ROOT) -> dict[str, set[str]]:
    """Module -> what importing it runs first: the modules it imports at module level, and
    the packages around them it is not inside itself (importing ``a.b.c`` runs ``a.b``'s
    __init__ first unless the importer is inside ``a.b``, whose __init__ then already
    runs)."""
    modules = {n: p for pkg in packages for n, p in module_names(pkg, root).items()}
    known = set(modules)
    graph: dict[str, set[str]] = {}
    for name, path in modules.items():
        package = name if path.name == "__init__.py" else name.rpartition(".")[0]
        inside = {".".join(name.split(".")[:k]) for k in range(1, name.count(".") + 2)}
        edges = set()
        for node in _module_level(ast.parse(path.read_text(encoding="utf-8"))):
            targets: list[str] = []
            if isinstance(node, ast.Import):
                targets = [alias.name for alias in node.names]
            elif isinstance(node, ast.ImportFrom):
                base = node.module or ""
                if node.level:
                    anchor = (package.rsplit(".", node.level - 1)[0] if node.level > 1
                              else package)
                    base = f"{anchor}.{base}" if base else anchor
                targets = [f"{base}.{a.name}" if f"{base}.{a.name}" in known else base
                           for a in node.names]
            for target in targets:
                parts = target.split(".")
                edges.update(".".join(parts[:k]) for k in range(1, len(parts) + 1))
        graph[name] = {m for m in edges if m in known and m != name and m not in inside}
    return graph


def test_no_circle_when_any_module_is_imported_first() -> None:
    """At import time (module-level imports, the packages around them run first) no chain
    leads back to a module still being imported: so each module imports as the first of
    its package in a new interpreter (``import planner.cell`` once failed that way: its
    result imported planner.pipeline.kinds, whose package's __init__ imported the cell's
    result back)."""
    assert find_cycle(runtime_graph("planner", "app")) is None


def test_the_import_time_check_finds_a_package_init_that_imports_back(tmp_path: Path) -> None:
    """The check above can fail: ``a.cell.result`` imports ``a.pipe.kinds``, and ``a.pipe``'s
    __init__ imports ``a.cell.result`` back."""
    for folder, files in {"a": {"__init__.py": ""},
                          "a/cell": {"__init__.py": "",
                                     "result.py": "from a.pipe.kinds import K\n"},
                          "a/pipe": {"__init__.py": "from a.cell.result import R\n",
                                     "kinds.py": "K = 1\n"}}.items():
        (tmp_path / folder).mkdir(parents=True)
        for file, text in files.items():
            (tmp_path / folder / file).write_text(text)
    cycle = find_cycle(runtime_graph("a", root=tmp_path))
    assert cycle is not None and "a.cell.result" in cycle and "a.pipe" in cycle
