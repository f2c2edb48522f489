"""Reading TSPLIB instances (TSP and ATSP) into cost matrices."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from planner.arrays import FloatArray, IntArray


def read_tsplib(path: str | Path) -> tuple[str, IntArray]:
    """Read a TSPLIB ``.tsp`` or ``.atsp`` file.

    Supports EUC_2D, CEIL_2D, ATT, GEO and EXPLICIT weights (FULL_MATRIX,
    UPPER_ROW, LOWER_ROW, UPPER_DIAG_ROW, LOWER_DIAG_ROW), with TSPLIB's
    integer rounding rules.

    Parameters
    ----------
    path : str or Path

    Returns
    -------
    name : str
    costs : (n, n) int
    """
    header: dict[str, str] = {}
    sections: dict[str, list[str]] = {}
    current = None
    for raw in Path(path).read_text().splitlines():
        line = raw.strip()
        if not line or line == "EOF":
            continue
        if (":" in line and current is None) or line.split(":")[0].strip() in (
                "NAME", "TYPE", "DIMENSION", "EDGE_WEIGHT_TYPE", "EDGE_WEIGHT_FORMAT", "COMMENT"):
            key, _, value = line.partition(":")
            header[key.strip()] = value.strip()
            current = None
        elif line.endswith("_SECTION"):
            current = line
            sections[current] = []
        elif current is not None:
            sections[current].append(line)
    n = int(header["DIMENSION"])
    kind = header.get("EDGE_WEIGHT_TYPE", "EXPLICIT")
    if kind == "EXPLICIT":
        values = np.array(" ".join(sections["EDGE_WEIGHT_SECTION"]).split(), dtype=np.int64)
        return header.get("NAME", Path(path).stem), _explicit(values, n,
                                                              header["EDGE_WEIGHT_FORMAT"])
    rows = [r.split() for r in sections["NODE_COORD_SECTION"]][:n]
    xy = np.array([[float(r[1]), float(r[2])] for r in rows])
    return header.get("NAME", Path(path).stem), _coordinate_costs(xy, kind)


def _explicit(values: IntArray, n: int, fmt: str) -> IntArray:
    m = np.zeros((n, n), dtype=np.int64)
    if fmt == "FULL_MATRIX":
        full = values[: n * n].reshape(n, n).copy()
        np.fill_diagonal(full, 0)  # ATSP files put a large number on the diagonal
        return full
    iu = {"UPPER_ROW": np.triu_indices(n, 1), "UPPER_DIAG_ROW": np.triu_indices(n, 0),
          "LOWER_ROW": np.tril_indices(n, -1), "LOWER_DIAG_ROW": np.tril_indices(n, 0)}[fmt]
    if fmt.startswith("LOWER"):  # row-major lower triangle
        m[iu] = values[: len(iu[0])]
    else:
        m[iu] = values[: len(iu[0])]
    m = np.maximum(m, m.T)
    np.fill_diagonal(m, 0)
    return m


def _coordinate_costs(xy: FloatArray, kind: str) -> IntArray:
    dx = xy[:, None, 0] - xy[None, :, 0]
    dy = xy[:, None, 1] - xy[None, :, 1]
    if kind == "EUC_2D":
        return np.floor(np.sqrt(dx * dx + dy * dy) + 0.5).astype(np.int64)
    if kind == "CEIL_2D":
        return np.ceil(np.sqrt(dx * dx + dy * dy)).astype(np.int64)
    if kind == "ATT":
        r = np.sqrt((dx * dx + dy * dy) / 10.0)
        t = np.floor(r + 0.5)
        return np.where(t < r, t + 1, t).astype(np.int64)
    if kind == "GEO":
        def rad(v: FloatArray) -> FloatArray:
            deg = np.trunc(v)
            return math.pi * (deg + 5.0 * (v - deg) / 3.0) / 180.0
        lat, lon = rad(xy[:, 0]), rad(xy[:, 1])
        q1 = np.cos(lon[:, None] - lon[None, :])
        q2 = np.cos(lat[:, None] - lat[None, :])
        q3 = np.cos(lat[:, None] + lat[None, :])
        d = np.floor(6378.388 * np.arccos(0.5 * ((1 + q1) * q2 - (1 - q1) * q3)) + 1.0)
        np.fill_diagonal(d, 0)
        geo: IntArray = d.astype(np.int64)
        return geo
    raise ValueError(f"unsupported EDGE_WEIGHT_TYPE {kind}")
