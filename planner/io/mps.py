"""MP import from CSV, JSON and QIF 3.0 inspection plans, with a report of every rejected
row or element (where it is and why)."""

from __future__ import annotations

import csv
import io
import json
import math
import xml.etree.ElementTree as ET
from collections.abc import Iterable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from pydantic import ValidationError

from planner.errors import InputError, first_error
from planner.points import MeasuringPoint, MPSet, MPType

CSV_COLUMNS = ("id", "type", "x", "y", "z", "i", "j", "k",
               "diameter", "width", "length", "ax", "ay", "az")
OPTIONAL_COLUMNS = ("tolerance", "thickness")
"""Columns of the MP CSV file, in order; then the optional ones (a symmetric tolerance, a
hole's or slot's own sheet thickness), written when some MP has them."""

DES_CODES = {"S": MPType.SURFACE, "T": MPType.TRIM, "X": MPType.HOLE, "V": MPType.SQUARE_SLOT,
             "Q": MPType.SQUARE_SLOT}
"""GM DES-style label letters (the fifth character, e.g. W1RF*S*MRA05)."""

QIF_NS = {"q": "http://qifstandards.org/xsd/qif3"}


@dataclass(frozen=True)
class ImportProblem:
    """One rejected row or element."""

    where: str
    field: str
    reason: str

    def __str__(self) -> str:
        return f"{self.where}: {self.field}: {self.reason}"


@dataclass
class ImportResult:
    """The MPs that validated and the problems with the rest."""

    points: list[MeasuringPoint] = field(default_factory=list)
    problems: list[ImportProblem] = field(default_factory=list)

    def mpset(self, keep_valid: bool = False) -> MPSet:
        """The MPs as a set; with problems, an error listing them unless ``keep_valid``.

        Raises
        ------
        InputError
            Naming each rejected row (the first 20) and why.
        """
        if self.problems and not keep_valid:
            listed = "; ".join(str(p) for p in self.problems[:20])
            more = f" (and {len(self.problems) - 20} more)" if len(self.problems) > 20 else ""
            raise InputError("mps", f"{len(self.problems)} rejected: {listed}{more}")
        return MPSet(self.points)


def _validate(rows: list[tuple[str, dict[str, Any]]]) -> ImportResult:
    result = ImportResult()
    seen: dict[str, str] = {}
    for where, record in rows:
        try:
            point = MeasuringPoint.model_validate(record)
        except ValidationError as exc:
            field, reason = first_error(exc.errors())
            result.problems.append(ImportProblem(where, field or "row", reason))
            continue
        if point.id in seen:
            result.problems.append(ImportProblem(where, "id", f"duplicate id {point.id!r} "
                                                              f"(first at {seen[point.id]})"))
            continue
        seen[point.id] = where
        result.points.append(point)
    return result


def des_type(label: str, position: int = 4) -> MPType | None:
    """The MP type coded in a GM DES-style label, or None.

    Examples
    --------
    >>> des_type("W1RFSMRA05"), des_type("W1RXXMRA19")
    (<MPType.SURFACE: 'surface'>, <MPType.HOLE: 'hole'>)
    """
    return DES_CODES.get(label[position].upper()) if len(label) > position else None


def read_csv_text(text: str, type_from_label: bool = False) -> ImportResult:
    """MPs from CSV text with a header (``,`` or ``;`` separated, byte-order mark allowed).

    Parameters
    ----------
    text : str
    type_from_label : bool
        Take the type from a GM DES-style id where the ``type`` cell is empty or missing.

    Returns
    -------
    ImportResult

    Raises
    ------
    InputError
        When the header lacks a required column.
    """
    text = text.lstrip("\ufeff")
    first = text.splitlines()[0] if text else ""
    delimiter = ";" if first.count(";") > first.count(",") else ","
    # newline="": the csv module reads line breaks itself (a lone \r included)
    reader = csv.DictReader(io.StringIO(text, newline=""), delimiter=delimiter)
    try:
        return _read_rows(reader, type_from_label)
    except csv.Error as exc:  # a quote or line break the csv grammar does not allow
        # the error is met reading the line after the last one counted
        raise InputError(f"line {reader.line_num + 1}", f"not valid CSV: {exc}") from exc


def _read_rows(reader: csv.DictReader[str], type_from_label: bool) -> ImportResult:
    header = [h.strip().lower() for h in (reader.fieldnames or [])]
    required = [c for c in CSV_COLUMNS[:8] if not (c == "type" and type_from_label)]
    missing = [c for c in required if c not in header]
    if missing:
        raise InputError("csv header", f"missing column(s) {', '.join(missing)}")
    unknown = [h for h in header if h not in CSV_COLUMNS and h not in OPTIONAL_COLUMNS]
    rows = []
    for n, raw in enumerate(reader, start=2):
        record = {k.strip().lower(): v.strip() for k, v in raw.items()
                  if k and v is not None and v.strip() != "" and k.strip().lower() not in unknown}
        if type_from_label and not record.get("type") and record.get("id"):
            code = des_type(record["id"])
            if code is not None:
                record["type"] = code.value
        rows.append((f"line {n}", record))
    return _validate(rows)


def read_json_points(data: str | bytes) -> ImportResult:
    """MPs from JSON: a list of MP objects, or ``{"points": [...]}`` (the API's shape)."""
    try:
        value = json.loads(data)
    except ValueError as exc:
        raise InputError("json", f"not valid JSON: {exc}") from exc
    points = value.get("points") if isinstance(value, dict) else value
    if not isinstance(points, list):
        raise InputError("json", "expected a list of MPs or an object with 'points'")
    return _validate([(f"points[{k}]", p if isinstance(p, dict) else {"_": p})
                      for k, p in enumerate(points)])


def read_qif(data: str | bytes) -> ImportResult:
    """MPs from a QIF 3.0 plan: point features become surface MPs, edge points trim MPs,
    internal circles hole MPs with their diameter. Ids are the feature names."""
    try:
        root = ET.fromstring(data)
    except ET.ParseError as exc:
        raise InputError("qif", f"not valid XML: {exc}") from exc
    definitions = {d.get("id"): d for d in root.iterfind(".//q:FeatureDefinitions/*", QIF_NS)}
    names = {}
    for item in root.iterfind(".//q:FeatureItems/*", QIF_NS):
        nominal_id = item.findtext("q:FeatureNominalId", namespaces=QIF_NS)
        names[nominal_id] = (item.findtext("q:FeatureName", namespaces=QIF_NS)
                             or f"F{nominal_id}")
    kinds = {"PointFeatureNominal": MPType.SURFACE, "EdgePointFeatureNominal": MPType.TRIM,
             "CircleFeatureNominal": MPType.HOLE}
    rows: list[tuple[str, dict[str, Any]]] = []
    problems: list[ImportProblem] = []
    for nominal in root.iterfind(".//q:FeatureNominals/*", QIF_NS):
        tag = nominal.tag.split("}")[-1]
        where = f"{tag} id={nominal.get('id')}"
        if tag not in kinds:
            problems.append(ImportProblem(where, "type", "feature type not supported"))
            continue
        loc = (nominal.findtext("q:Location", namespaces=QIF_NS) or "").split()
        nrm = (nominal.findtext("q:Normal", namespaces=QIF_NS) or "").split()
        record: dict[str, Any] = {"id": names.get(nominal.get("id"), f"F{nominal.get('id')}"),
                                  "type": kinds[tag].value}
        record.update(zip(("x", "y", "z"), loc, strict=False))
        record.update(zip(("i", "j", "k"), nrm, strict=False))
        if tag == "CircleFeatureNominal":
            definition = definitions.get(nominal.findtext("q:FeatureDefinitionId",
                                                          namespaces=QIF_NS))
            if definition is not None:
                record["diameter"] = definition.findtext("q:Diameter", namespaces=QIF_NS)
                side = definition.findtext("q:InternalExternal", namespaces=QIF_NS)
                if side == "EXTERNAL":
                    problems.append(ImportProblem(where, "type", "external circles (bosses) "
                                                                 "are not an MP type"))
                    continue
        rows.append((where, record))
    result = _validate(rows)
    result.problems[:0] = problems
    return result


def read_mp_file(filename: str, data: bytes, type_from_label: bool = False) -> ImportResult:
    """MPs from a file's bytes, by its suffix: ``.qif``/``.xml`` QIF, ``.json`` JSON,
    anything else CSV (UTF-8, a byte-order mark allowed).

    Raises
    ------
    InputError
        When a CSV is not UTF-8 text, or on the reader's own errors.
    """
    suffix = filename.rsplit(".", 1)[-1].lower() if "." in filename else "csv"
    if suffix in ("qif", "xml"):
        return read_qif(data)
    if suffix == "json":
        return read_json_points(data)
    try:
        text = data.decode("utf-8-sig")
    except UnicodeDecodeError as exc:
        raise InputError("file", "the CSV is not UTF-8 text") from exc
    return read_csv_text(text, type_from_label=type_from_label)


def write_mps_csv(mps: Iterable[MeasuringPoint], path: str | Path) -> None:
    """Write MPs to a CSV file with the columns of :data:`CSV_COLUMNS` (and those of
    :data:`OPTIONAL_COLUMNS` that some MP has).

    Parameters
    ----------
    mps : iterable of MeasuringPoint
    path : str or Path
    """
    points = list(mps)
    columns = CSV_COLUMNS + tuple(c for c in OPTIONAL_COLUMNS
                                  if any(getattr(p, c) is not None for p in points))
    with open(path, "w", newline="", encoding="utf-8") as fh:
        writer = csv.writer(fh)
        writer.writerow(columns)
        for p in points:
            writer.writerow([_cell(getattr(p, c)) for c in columns])


def _cell(value: object) -> str:
    if value is None:
        return ""
    if isinstance(value, float):
        return repr(round(value, 6)) if math.isfinite(value) else str(value)
    return str(value)


def read_mps_csv(path: str | Path) -> MPSet:
    """Read MPs from a CSV file with a header naming the columns of :data:`CSV_COLUMNS`.

    Parameters
    ----------
    path : str or Path

    Returns
    -------
    MPSet

    Raises
    ------
    InputError
        On a missing required column or any invalid row (all are named).
    """
    return read_csv_text(Path(path).read_text(encoding="utf-8-sig")).mpset()


def read_mps_file(path: Path, type_from_label: bool = False) -> MPSet:
    """MPs from a CSV, JSON or QIF file, by its suffix; every rejected row is named.

    Raises
    ------
    InputError
        At ``mps`` when the file cannot be read; for a bad row, naming it.
    """
    try:
        data = path.read_bytes()
    except OSError as exc:
        raise InputError("mps", f"cannot read {path}: {exc.strerror or exc}") from exc
    return read_mp_file(path.name, data, type_from_label).mpset()
