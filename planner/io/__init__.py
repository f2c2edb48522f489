"""Files in and out: MP files (CSV, JSON, QIF 3.0), the DMIS program, TSPLIB instances.

Each name is imported on first use (:mod:`planner.exports`): reading an MP file does not
load the DMIS writer's geometry.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from planner.exports import lazy_exports

if TYPE_CHECKING:
    from planner.io.dmis import DmisOptions, write_dmis
    from planner.io.mps import (
        CSV_COLUMNS,
        ImportProblem,
        ImportResult,
        read_mp_file,
        read_mps_csv,
        read_mps_file,
        write_mps_csv,
    )
    from planner.io.tsplib import read_tsplib

_EXPORTS = {
    "DmisOptions": "planner.io.dmis",
    "write_dmis": "planner.io.dmis",
    "CSV_COLUMNS": "planner.io.mps",
    "ImportProblem": "planner.io.mps",
    "ImportResult": "planner.io.mps",
    "read_mp_file": "planner.io.mps",
    "read_mps_csv": "planner.io.mps",
    "read_mps_file": "planner.io.mps",
    "write_mps_csv": "planner.io.mps",
    "read_tsplib": "planner.io.tsplib",
}
"""Each public name and the module it lives in."""

__all__ = [
    "CSV_COLUMNS",
    "DmisOptions",
    "ImportProblem",
    "ImportResult",
    "read_mp_file",
    "read_mps_csv",
    "read_mps_file",
    "read_tsplib",
    "write_dmis",
    "write_mps_csv",
]

__getattr__, __dir__ = lazy_exports(__name__, _EXPORTS)
