"""Cells of two machines measuring one body at the same time (the paper's two arms)."""

from planner.cell.layout import keep_out, machine_config, place_machines
from planner.cell.outputs import COLOURS, cell_report_html, machine_program, programs_zip
from planner.cell.plan import CellResult, CellTrial, MachinePlan, next_offset, plan_cell

__all__ = ["COLOURS", "CellResult", "CellTrial", "MachinePlan", "cell_report_html", "keep_out",
           "machine_config", "machine_program", "next_offset", "place_machines", "plan_cell",
           "programs_zip"]
