"""What every plan's result offers, whatever made it: one machine or a cell."""

from __future__ import annotations

import json
from enum import StrEnum
from pathlib import Path
from typing import TYPE_CHECKING, Any, Protocol, Self

if TYPE_CHECKING:
    from planner.config import PlanConfig
    from planner.geometry.body import Body
    from planner.geometry.scene import Scene
    from planner.io.dmis import DmisOptions
    from planner.points import MPSet
    from planner.report.pictures import View


class ResultKind(StrEnum):
    """plan.json's ``kind``: which result type reads it back."""

    MACHINE = "machine"
    """One machine's :class:`planner.pipeline.result.PlanResult`."""
    CELL = "cell"
    """A cell's :class:`planner.cell.result.CellResult`."""


class Result(Protocol):
    """A plan's result: its figures, its JSON, its DMIS programs, its report and pictures.

    The CLI and the service write every output through these (see
    :func:`planner.io.outputs.write_outputs`); neither asks which kind of result it holds.
    """

    @property
    def kind(self) -> ResultKind:
        """Which type reads plan.json back."""

    @property
    def stage_seconds(self) -> dict[str, float]:
        """Wall time of each stage, s."""

    def summary(self) -> str:
        """The readable summary (summary.txt)."""

    def to_dict(self) -> dict[str, Any]:
        """Plain data for JSON (plan.json), with ``kind``."""

    def save(self, path: str | Path) -> None:
        """Write :meth:`to_dict` as JSON."""

    def program(self, mps: MPSet, config: PlanConfig, machine: str | None = None,
                options: DmisOptions | None = None) -> str:
        """One machine's DMIS program; a cell's needs the machine named.

        Raises
        ------
        InputError
            When ``machine`` is missing for a cell, or given for one machine (field
            ``machine``).
        KeyError
            When the cell has no machine of that name.
        planner.cell.IdleMachineError
            When that machine measures nothing.
        """

    def programs(self, mps: MPSet, config: PlanConfig,
                 options: DmisOptions | None = None) -> dict[str, str]:
        """Every program by its file name (``program.dms``, or ``<machine>.dms``)."""

    def report(self, body: Body | Scene, mps: MPSet, title: str = "probepath plan") -> str:
        """The HTML report."""

    def picture(self, body: Body | Scene, mps: MPSet, view: View = "side") -> bytes:
        """A picture from a standard view, as PNG."""

    def scene_data(self, body: Body | Scene, mps: MPSet) -> dict[str, Any]:
        """What the 3D view draws."""

    def figures(self) -> dict[str, Any]:
        """The figures of the service's summary (Table 4, gap or makespan, stage times)."""


class JsonFile:
    """:meth:`save` and :meth:`load` of a result, through its ``to_dict`` and
    ``from_dict`` (plan.json)."""

    def to_dict(self) -> dict[str, Any]:
        """Plain data for JSON."""
        raise NotImplementedError

    @classmethod
    def from_dict(cls, data: dict[str, Any]) -> Self:
        """The inverse of :meth:`to_dict`."""
        raise NotImplementedError

    def save(self, path: str | Path) -> None:
        """Write :meth:`to_dict` as indented JSON."""
        Path(path).write_text(json.dumps(self.to_dict(), indent=1), encoding="utf-8")

    @classmethod
    def load(cls, path: str | Path) -> Self:
        """Read a result written by :meth:`save`."""
        return cls.from_dict(json.loads(Path(path).read_text(encoding="utf-8")))
