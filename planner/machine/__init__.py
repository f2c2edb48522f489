"""The machine that carries the probe: head frame and stylus directions for a bridge or a
horizontal arm, the pivot, and the solids of the probe assembly in a pose."""

from planner.machine.model import (
    MOVING_IN_ROTATION,
    PART_NAMES,
    HeadFrame,
    Part,
    describe_machine,
    head_frame,
    pivot,
    place_parts,
    ram_direction,
    reach_from_pivot,
)

__all__ = [
    "MOVING_IN_ROTATION",
    "PART_NAMES",
    "HeadFrame",
    "Part",
    "describe_machine",
    "head_frame",
    "pivot",
    "place_parts",
    "ram_direction",
    "reach_from_pivot",
]
