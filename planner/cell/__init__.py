"""Cells of two machines measuring one body at the same time (the paper's two arms)."""

from planner.cell.balance import next_offset
from planner.cell.layout import keep_out, machine_config, place_machines
from planner.cell.result import (
    COLOURS,
    CellResult,
    CellTrial,
    IdleMachineError,
    MachinePlan,
    cell_report_html,
)
from planner.cell.strategy import plan_cell

__all__ = ["COLOURS", "CellResult", "CellTrial", "IdleMachineError", "MachinePlan",
           "cell_report_html", "keep_out", "machine_config", "next_offset", "place_machines",
           "plan_cell"]
