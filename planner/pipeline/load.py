"""Reading a stored result back as the type that wrote it."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

from planner.cell.result import CellResult
from planner.errors import InputError
from planner.pipeline.kinds import Result, ResultKind
from planner.pipeline.result import PlanResult


def load_result(data: dict[str, Any]) -> Result:
    """A result from its :meth:`Result.to_dict` (an old one-machine result has no kind).

    Raises
    ------
    InputError
        For an unknown ``kind``.
    """
    kind = data.get("kind", ResultKind.MACHINE.value)
    if kind == ResultKind.CELL:
        return CellResult.from_dict(data)
    if kind == ResultKind.MACHINE:
        return PlanResult.from_dict(data)
    raise InputError("kind", f"unknown result kind {kind!r} (known: "
                     f"{', '.join(k.value for k in ResultKind)})")


def read_result(path: str | Path) -> Result:
    """A result written by :meth:`Result.save`."""
    return load_result(json.loads(Path(path).read_text(encoding="utf-8")))
