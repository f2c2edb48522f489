"""Files in and out: MP files (CSV, JSON, QIF 3.0), the DMIS program, TSPLIB instances."""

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
