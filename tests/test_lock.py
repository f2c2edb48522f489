"""The lock: every package `make test` installs is pinned in requirements.lock, at that version."""

from __future__ import annotations

from importlib import metadata
from pathlib import Path

import pytest
from packaging.markers import default_environment
from packaging.requirements import Requirement
from packaging.utils import canonicalize_name

ROOT = Path(__file__).resolve().parents[1]
LOCK = ROOT / "requirements.lock"


def _pins(text: str) -> dict[str, str]:
    """The lock's pins that apply to this interpreter and platform, by canonical name."""
    pins: dict[str, str] = {}
    for line in text.splitlines():
        line = line.split("#", 1)[0].strip()
        if not line:
            continue
        requirement = Requirement(line)
        if requirement.marker is not None and not requirement.marker.evaluate():
            continue
        (specifier,) = requirement.specifier
        assert specifier.operator == "==", f"{line!r}: a lock pins with =="
        pins[canonicalize_name(requirement.name)] = specifier.version
    return pins


def _closure(name: str, extras: set[str]) -> set[str]:
    """Canonical names of the installed distributions that `name[extras]` requires, itself
    excluded, following extras (a self-reference such as probepath[service] included)."""
    seen: set[tuple[str, frozenset[str]]] = set()
    found: set[str] = set()
    todo = [(canonicalize_name(name), frozenset(extras))]
    while todo:
        current, wanted = todo.pop()
        if (current, wanted) in seen:
            continue
        seen.add((current, wanted))
        for line in metadata.requires(current) or []:
            requirement = Requirement(line)
            marker = requirement.marker
            applies = marker is None or any(
                marker.evaluate({**default_environment(), "extra": extra})
                for extra in (wanted or {""}))
            if not applies:
                continue
            required = canonicalize_name(requirement.name)
            found.add(required)
            todo.append((required, frozenset(requirement.extras)))
    found.discard(canonicalize_name(name))
    return found


def test_the_lock_pins_every_package_the_test_environment_requires() -> None:
    """Every distribution that probepath[service,dev] requires, at any depth, is in the lock
    at the version installed here: a requirement added without `make lock`, or an install
    that did not apply the lock, fails here."""
    try:
        metadata.distribution("probepath")
    except metadata.PackageNotFoundError:
        pytest.skip("probepath is not installed in this environment (make test installs it)")
    pins = _pins(LOCK.read_text())
    required = _closure("probepath", {"service", "dev"})
    assert {"numpy", "scipy", "numba", "fastapi", "mypy", "ruff"} <= required
    unpinned = sorted(required - pins.keys())
    assert not unpinned, f"not in requirements.lock (run `make lock`): {unpinned}"
    drifted = {name: (metadata.version(name), pins[name]) for name in sorted(required)
               if metadata.version(name) != pins[name]}
    assert not drifted, f"installed, locked: {drifted} (make test reinstalls from the lock)"


def test_the_lock_pins_the_installer_and_the_build_backend() -> None:
    """pip and setuptools, which the Makefile installs before the editable build, are pinned."""
    pins = _pins(LOCK.read_text())
    assert {"pip", "setuptools"} <= pins.keys()


def test_a_pin_without_double_equals_is_refused() -> None:
    """A range where a pin belongs is an error naming the line."""
    with pytest.raises(AssertionError, match="numpy>=2"):
        _pins("numpy>=2\n")
    assert _pins("numpy==2.4.6 ; python_version < '3'\nscipy==1.17.1\n") == {"scipy": "1.17.1"}
