"""Measuring points (MPs): the features an engineer wants measured."""

from __future__ import annotations

from collections.abc import Iterable, Iterator, Sequence
from enum import StrEnum
from typing import Any, Self

import numpy as np
from pydantic import BaseModel, ConfigDict, Field, ValidationError, model_validator

from planner.arrays import FloatArray
from planner.errors import InputError, first_error
from planner.tolerances import tol


class MPType(StrEnum):
    """The feature types of the paper (section 2)."""

    SURFACE = "surface"
    TRIM = "trim"
    HOLE = "hole"
    THREAD = "thread"
    CIRCULAR_SLOT = "circular_slot"
    SQUARE_SLOT = "square_slot"

    @property
    def needs_diameter(self) -> bool:
        """Holes and threads are measured at a diameter."""
        return self in (MPType.HOLE, MPType.THREAD)

    @property
    def is_feature(self) -> bool:
        """Holes, threads and slots: the tip and stem go into them to measure (below the
        surface the mesh shows, which need not model the opening)."""
        return self.needs_diameter or self.is_slot

    @property
    def is_slot(self) -> bool:
        """Slots need a width, a length and an axis direction."""
        return self in (MPType.CIRCULAR_SLOT, MPType.SQUARE_SLOT)


class MeasuringPoint(BaseModel):
    """One MP: nominal position and surface normal, plus the size its type needs.

    The normal is normalised on input; a slot axis is made perpendicular to the
    normal and normalised.

    Examples
    --------
    >>> mp = MeasuringPoint(id="S1", type="surface", x=0, y=0, z=0, i=0, j=0, k=2)
    >>> mp.k
    1.0
    """

    model_config = ConfigDict(frozen=True, extra="forbid")

    id: str = Field(min_length=1, max_length=64)
    type: MPType
    x: float = Field(allow_inf_nan=False)
    y: float = Field(allow_inf_nan=False)
    z: float = Field(allow_inf_nan=False)
    i: float = Field(allow_inf_nan=False)
    j: float = Field(allow_inf_nan=False)
    k: float = Field(allow_inf_nan=False)
    diameter: float | None = Field(default=None, gt=0, allow_inf_nan=False)
    width: float | None = Field(default=None, gt=0, allow_inf_nan=False)
    length: float | None = Field(default=None, gt=0, allow_inf_nan=False)
    ax: float | None = Field(default=None, allow_inf_nan=False)
    ay: float | None = Field(default=None, allow_inf_nan=False)
    az: float | None = Field(default=None, allow_inf_nan=False)
    tolerance: float | None = Field(default=None, gt=0, allow_inf_nan=False,
                                    description="symmetric tolerance (mm) for the report")
    thickness: float | None = Field(default=None, gt=0, allow_inf_nan=False,
                                    description="the sheet a hole or slot is cut in (mm); "
                                                "default: the plan's sheet_thickness")

    @model_validator(mode="before")
    @classmethod
    def _normalise(cls, data: Any) -> Any:
        if not isinstance(data, dict):
            return data
        data = dict(data)
        name = data.get("id")
        n = _vector(data, ("i", "j", "k"))
        if n is not None:
            norm = float(np.linalg.norm(n))
            if norm <= tol.zero_length:
                raise ValueError(f"MP {name!r}: the normal (i, j, k) is zero")
            data.update(zip(("i", "j", "k"), (n / norm).tolist(), strict=True))
        a = _vector(data, ("ax", "ay", "az"))
        if a is not None and n is not None:
            n = n / np.linalg.norm(n)
            a = a - np.dot(a, n) * n
            norm = float(np.linalg.norm(a))
            if norm <= tol.unit_norm:
                raise ValueError(f"MP {name!r}: the slot axis (ax, ay, az) is zero or along "
                                 "the normal")
            data.update(zip(("ax", "ay", "az"), (a / norm).tolist(), strict=True))
        return data

    @model_validator(mode="after")
    def _check_sizes(self) -> Self:
        if self.type.needs_diameter and self.diameter is None:
            raise ValueError(f"MP {self.id!r}: a {self.type.value} needs a diameter")
        if self.type.is_slot:
            missing = [f for f in ("width", "length", "ax", "ay", "az") if getattr(self, f) is None]
            if missing:
                raise ValueError(f"MP {self.id!r}: a {self.type.value} needs {', '.join(missing)}")
            assert self.width is not None and self.length is not None
            if self.length < self.width:
                raise ValueError(f"MP {self.id!r}: slot length is smaller than its width")
        return self

    @property
    def position(self) -> FloatArray:
        """(3,) float: nominal point in mm."""
        return np.array([self.x, self.y, self.z])

    @property
    def normal(self) -> FloatArray:
        """(3,) float: unit surface normal, pointing away from the material."""
        return np.array([self.i, self.j, self.k])


def _vector(data: dict[str, Any], names: tuple[str, str, str]) -> FloatArray | None:
    values = [data.get(n) for n in names]
    if any(v is None or v == "" for v in values):
        return None
    try:
        vec = np.array([float(v) for v in values])  # type: ignore[arg-type]
    except (TypeError, ValueError):
        return None  # the field validators name the bad value
    return vec if np.isfinite(vec).all() else None


class MPSet(Sequence[MeasuringPoint]):
    """An ordered set of MPs with unique ids, with array views for the geometry.

    Parameters
    ----------
    points : iterable of MeasuringPoint or dict
        The MPs; dicts are validated as :class:`MeasuringPoint`.

    Raises
    ------
    InputError
        Naming the row (and MP id) and field of the first invalid MP, or a duplicate id.
    """

    def __init__(self, points: Iterable[MeasuringPoint | dict[str, Any]]) -> None:
        items: list[MeasuringPoint] = []
        seen: dict[str, int] = {}
        for row, p in enumerate(points):
            mp = p if isinstance(p, MeasuringPoint) else _validate_row(row, p)
            if mp.id in seen:
                raise InputError(f"mps[{row}].id",
                                 f"duplicate id {mp.id!r} (first used in row {seen[mp.id]})")
            seen[mp.id] = row
            items.append(mp)
        if not items:
            raise InputError("mps", "the MP set is empty")
        self._items = tuple(items)
        self.positions: FloatArray = np.array([p.position for p in items])
        self.normals: FloatArray = np.array([p.normal for p in items])
        self.positions.flags.writeable = False
        self.normals.flags.writeable = False

    def __len__(self) -> int:
        return len(self._items)

    def __getitem__(self, index: int) -> MeasuringPoint:  # type: ignore[override]
        return self._items[index]

    def __iter__(self) -> Iterator[MeasuringPoint]:
        return iter(self._items)

    @property
    def ids(self) -> list[str]:
        """The MP ids in order."""
        return [p.id for p in self._items]


def _validate_row(row: int, data: dict[str, Any]) -> MeasuringPoint:
    try:
        return MeasuringPoint.model_validate(data)
    except ValidationError as exc:
        loc, reason = first_error(exc.errors())
        name = data.get("id")
        where = f"mps[{row}]" + (f" (id {name!r})" if name else "")
        raise InputError(f"{where}.{loc}" if loc else where, reason) from exc
