"""Plan configuration: the paper's Table 1 parameters and the probe, typed and validated."""

from __future__ import annotations

import json
import tomllib
from enum import StrEnum
from pathlib import Path
from typing import Literal, Self

from pydantic import (
    Field,
    ValidationError,
    field_validator,
    model_validator,
)

from planner.errors import InputError, first_error
from planner.probe_config import DEFAULT_BUILDS, ProbeBuild, RackConfig
from planner.probe_config import FrozenModel as _Model
from planner.probe_config import ProbeConfig as ProbeConfig  # re-exported: its old home
from planner.region import Region


def read_table(path: str | Path, field: str) -> dict[str, object]:
    """The one table of settings in a JSON or TOML file (TOML by the ``.toml`` suffix).

    Parameters
    ----------
    path : str or Path
    field : str
        What the table configures, named in errors (``config``, ``solver.params``).

    Raises
    ------
    InputError
        When the file cannot be read or parsed, or holds something other than a table.
    """
    p = Path(path)
    try:
        text = p.read_text(encoding="utf-8")
        data = tomllib.loads(text) if p.suffix.lower() == ".toml" else json.loads(text)
    except (OSError, ValueError) as exc:  # the decode errors are ValueErrors
        raise InputError(field, f"cannot read {p}: {exc}") from exc
    if not isinstance(data, dict):
        raise InputError(field, f"{p} must hold one table of settings, not {type(data).__name__}")
    return data


class CollisionMode(StrEnum):
    """Which test decides whether a straight move is free."""

    DSV = "dsv"
    """Body nodes against the segment (the paper's dynamic searching volume)."""
    FCL = "fcl"
    """A swept capsule against the body's triangles (python-fcl)."""
    BOTH = "both"
    """Free only when both tests say so."""


class MachineKind(StrEnum):
    """How the indexing head is carried."""

    BRIDGE = "bridge"
    """A vertical ram from above; the ram axis is +Z and A0 points down (-Z)."""
    HORIZONTAL_ARM = "horizontal_arm"
    """A horizontal cantilever arm from the body's side (the paper's cell); A0 points along
    the arm, away from its column."""


HORIZONTAL_RAM = 2500.0
"""mm: a horizontal arm's ram behind its head housing by default, the whole beam."""

BRIDGE_QUILL = 800.0
"""mm: a bridge's quill behind its head housing by default, without a Z travel."""


class PartClearances(_Model):
    """The gap each part of the probe assembly keeps from the body, mm.

    ``tip`` is measured from the tip centre (the paper's D0 on the tip path); the others
    from the part's surface.
    """

    tip: float = Field(4.0, ge=0, description="tip centre to the body (D0)")
    stem: float = Field(2.0, ge=0)
    probe_body: float = Field(3.0, ge=0)
    extension: float = Field(3.0, ge=0)
    head: float = Field(5.0, ge=0)
    ram: float = Field(10.0, ge=0)
    touch: float = Field(0.5, ge=0, description="parts entering a feature during its touches")


class AxisRange(_Model):
    """A closed interval, mm."""

    min: float
    max: float

    @model_validator(mode="after")
    def _ordered(self) -> Self:
        if self.max < self.min:
            raise ValueError("max is smaller than min")
        return self


class KeepOut(_Model):
    """A half-space no part of the machine may enter: the points x with
    ``normal . x > offset`` (``normal`` need not be unit length; the offset is along the
    unit normal). Each part keeps its clearance from the plane as from the body. A cell sets
    one per machine: the other machine's side of the separating plane."""

    normal: tuple[float, float, float]
    offset: float = Field(0.0, description="the plane's distance from the origin along the "
                          "unit normal, mm")

    @model_validator(mode="after")
    def _nonzero(self) -> Self:
        if sum(c * c for c in self.normal) == 0:
            raise ValueError("normal is zero")
        return self

    @property
    def unit(self) -> tuple[float, float, float]:
        """The unit normal."""
        n = sum(c * c for c in self.normal) ** .5
        return (self.normal[0] / n, self.normal[1] / n, self.normal[2] / n)


class MachineConfig(_Model):
    """The machine that carries the head: its kind, ram, travel and clearances.

    The kinematic chain from the tip: the tip centre T; the stylus stem and the probe body
    along -s (s = stylus direction, head to tip, see :mod:`planner.machine`); the head's
    pivot P at ``probe.stylus_length + probe.body_length`` behind T; the head housing
    (``probe.head_diameter`` x ``probe.head_length``) on the ram axis from P back along the
    ram; the ram, a square ``ram_width`` section, ``ram_length`` behind the housing.
    """

    kind: MachineKind = MachineKind.HORIZONTAL_ARM
    ram_direction: tuple[float, float, float] | None = Field(
        None, description="unit vector from the head back along the ram; default +Z for a "
        "bridge, for a horizontal arm the horizontal axis the MPs face most")
    ram_width: float = Field(100.0, gt=0, description="side of the ram's square section")
    ram_length: float | None = Field(
        None, ge=0, description="the ram behind the housing, mm; None: a horizontal arm's "
        "whole ram, 2,500 mm (one beam that slides through its column's carriage: drawn in, "
        "its tail stands out behind the column), a bridge's quill its Z travel (800 mm "
        "without one)")
    b_wraps: bool = Field(False, description="B may turn through +-180 deg (else it moves "
                          "within [b_min, b_max] only)")
    travel_x: AxisRange | None = Field(None, description="pivot X travel; None: unlimited")
    travel_y: AxisRange | None = None
    travel_z: AxisRange | None = None
    clearances: PartClearances = PartClearances()
    keep_out: KeepOut | Region | None = Field(
        None, description="a half-space (or a region of pieces) no part may enter (in a "
        "cell: the other machine's side of the plane)")

    @property
    def ram(self) -> float:
        """The ram's modelled length behind the housing, mm (see ``ram_length``)."""
        if self.ram_length is not None:
            return self.ram_length
        if self.kind == MachineKind.HORIZONTAL_ARM:
            return HORIZONTAL_RAM
        if self.travel_z is not None:
            return self.travel_z.max - self.travel_z.min
        return BRIDGE_QUILL

    @model_validator(mode="after")
    def _check_ram(self) -> Self:
        if self.ram_direction is not None:
            r = self.ram_direction
            if sum(c * c for c in r) == 0:
                raise ValueError("ram_direction is zero")
            if self.kind == MachineKind.BRIDGE and abs(r[2]) < 0.999 * sum(c * c for c in r) ** .5:
                raise ValueError("a bridge's ram is vertical: ram_direction must be +-Z")
            if (self.kind == MachineKind.HORIZONTAL_ARM
                    and abs(r[2]) > 1e-6 * sum(c * c for c in r) ** .5):
                raise ValueError("a horizontal arm's ram_direction must be horizontal (z = 0)")
        return self


MACHINE_NAME = r"^[A-Za-z0-9][A-Za-z0-9_-]{0,31}$"
"""A cell machine's name: it names its DMIS program's file, so letters, digits, - and _."""


class CellMachine(_Model):
    """One machine of a cell: its name, the machine, and where it rests."""

    name: str = Field(pattern=MACHINE_NAME)
    machine: MachineConfig = MachineConfig(kind=MachineKind.HORIZONTAL_ARM)
    home: tuple[float, float, float] = Field(description="home point, mm")
    home_angles: tuple[float, float] = Field((0.0, 0.0), description="head (A, B) at home")
    rack_position: tuple[float, float, float] | None = Field(
        None, description="the head's pivot at a change at this machine's rack, mm (None: "
        "beside its home, as rack.offset says)")

    @model_validator(mode="after")
    def _no_keep_out(self) -> Self:
        if self.machine.keep_out is not None:
            raise ValueError("machine.keep_out is set by the cell's separating plane")
        return self


class CellConfig(_Model):
    """Two machines measuring one body at the same time, each on its own side of a
    separating plane (the paper's cell: two horizontal arms, the XOZ plane between them).

    The machines are given, or placed by a ``preset`` from the body's box (without
    machines, ``two-arms``): ``two-arms`` puts two horizontal arms facing each other across
    the plane, their homes ``standoff`` out from the body's sides and 300 mm above its top.

    The plane is the points x with ``plane_normal . x = plane_offset`` (unit normal); the
    first machine works on the side the normal points away from, the second on the other.
    No part of either comes within ``plane_gap / 2`` plus its clearance of the plane, so
    the two machines' swept volumes never meet, whatever their timing.
    """

    preset: Literal["two-arms"] | None = Field(None, description="place the machines from "
                                                "the body's box")
    machines: tuple[CellMachine, CellMachine] | None = None
    standoff: float = Field(800.0, gt=0, description="preset: homes this far out from the "
                            "body's sides, mm")
    travel_margin: float | None = Field(None, gt=0, description="preset: each arm's pivot "
                                        "travel is the body's box grown by this, mm (None: "
                                        "unlimited)")
    plane_normal: tuple[float, float, float] = Field(
        (0.0, 1.0, 0.0), description="from the first machine's side to the second's")
    plane_offset: float = Field(0.0, description="the plane's offset along its unit normal, "
                                "mm (the paper's split: 0, the XOZ plane)")
    plane_gap: float = Field(20.0, ge=0, description="room kept free about the plane, mm")
    split: Literal["assigned", "balanced", "plane"] = Field(
        "assigned", description="assigned: each MP to the machine that can measure it, the "
        "far one reaching across the body where only it can (its claims), the plane "
        "elsewhere; balanced: the plane moved so the longer program is as short as it gets "
        "(the makespan); plane: the MPs split at plane_offset (the paper's rule)")
    zone_margin: float = Field(10.0, ge=0, description="assigned: how far the far arm's "
                               "claimed boxes reach beyond its parts along the car and in "
                               "height, mm (room for the moves in them)")
    balance_rounds: int = Field(2, ge=0, le=10, description="balanced: plane moves tried")
    balance_tolerance: float = Field(0.02, ge=0, lt=1, description="balanced: programs "
                                     "within this share of the makespan count as balanced")
    arm_gap: float = Field(10.0, ge=0, description="the least distance, mm, every part of "
                           "one machine keeps from every part of the other at every pair "
                           "of their poses (whatever the programs' timing): the verifier "
                           "measures it, and a plan that comes closer is refused")

    @model_validator(mode="before")
    @classmethod
    def _default_preset(cls, data: object) -> object:
        """Without machines, the cell is placed by the two-arms preset."""
        if isinstance(data, dict) and data.get("machines") is None and not data.get("preset"):
            return {**data, "preset": "two-arms"}
        return data

    @model_validator(mode="after")
    def _check(self) -> Self:
        if sum(c * c for c in self.plane_normal) == 0:
            raise ValueError("plane_normal is zero")
        if self.preset is not None and self.machines is not None:
            raise ValueError("give machines or a preset, not both")
        if self.machines and self.machines[0].name == self.machines[1].name:
            raise ValueError(f"the machines' names must differ (both {self.machines[0].name!r})")
        return self

    @property
    def unit_normal(self) -> tuple[float, float, float]:
        """The plane's unit normal."""
        return KeepOut(normal=self.plane_normal).unit


CELL_PRESETS = ("two-arms",)
"""Cells placed from the body's box (see :mod:`planner.cell`)."""


class PlanConfig(_Model):
    """Everything the planner needs besides the body and the MPs.

    Defaults are the paper's Table 1 (lengths mm, times s, angles degrees).
    """

    node_spacing: float = Field(4.0, gt=0, description="l: largest edge between body nodes")
    clearance: float = Field(4.0, gt=0, description="D0: smallest node-to-path distance")
    safety_distance: float = Field(5.0, gt=0, description="d: approach point offset")
    dummy_step: float = Field(10.0, gt=0, description="h: dummy-point step")
    max_steps: int = Field(10, ge=1, le=1000, description="k0: most dummy-point steps")
    angular_speed: float = Field(1.0, gt=0, description="omega: head rotation, deg/s")
    rotation_pause: float = Field(0.3, ge=0, description="t_s: pause per rotation, s")
    speed: float = Field(85.0, gt=0, description="v: probe translation, mm/s")
    max_local_time: float = Field(200.0, gt=0, description="local path cap, s (else A_inf)")
    search_margin: float = Field(4.0, gt=0, description="epsilon: growth of the DSV box, mm")
    matrix: Literal["auto", "full", "lazy"] = Field(
        "auto", description="full: every pair's local path; lazy: a candidate graph (each "
        "MP's candidate_neighbours nearest), the rest only when a tour would use it; auto: "
        "full up to full_matrix_mps MPs, lazy above")
    full_matrix_mps: int = Field(1000, ge=0, description="auto: the most MPs planned on a "
                                 "full matrix")
    candidate_neighbours: int = Field(10, ge=1, le=200, description="lazy: each MP's nearest "
                                      "in straight-line time plus rotation whose local paths "
                                      "are computed first")
    home: tuple[float, float, float] = Field((0.0, 0.0, 2000.0), description="home point, mm")
    home_normal: tuple[float, float, float] = Field(
        (0.0, 0.0, 1.0), description="direction treated as the home point's normal")
    home_angles: tuple[float, float] = Field((0.0, 0.0), description="head (A, B) at home")
    collision_mode: CollisionMode = CollisionMode.BOTH
    touch_depth: float = Field(2.0, ge=0, description="tip centre below the surface for "
                               "hole/slot touches, at most half the sheet (mid-wall)")
    sheet_thickness: float = Field(1.0, gt=0, description="the sheet holes and slots are cut "
                                   "in, mm (an MP's own thickness wins): its rims and wall "
                                   "are modelled, touches are at mid-wall at most")
    feature_max_tilt: float | None = Field(
        None, gt=0, le=90, description="holes and slots: the most the stylus may lean from "
        "the feature's axis, deg (beyond what clears the rim; default: probe.max_touch_angle)")
    openings: Literal["modelled", "ignored"] = Field(
        "modelled", description="modelled: tip and stem keep the touch clearance, the probe "
        "body its own, from the rims and walls of holes and slots; ignored: tip and stem are "
        "not checked inside them, as before the openings were modelled (touches at today's "
        "depth; sheet_thickness 4 gives the old 2 mm), kept only to measure what the model "
        "changes: its touches can strike a rim")
    feature_margin: float = Field(0.5, ge=0, description="pre-hit points stay this far short "
                                  "of a hole's axis or a slot's centre line")
    min_approach: float = Field(0.5, gt=0, description="shortest approach distance inside a "
                                "feature; smaller features are inaccessible")
    hole_touches: int = Field(4, ge=3, le=64, description="touches around a hole or thread")
    clearance_margin: float = Field(100.0, gt=0, description="baseline clearance cube margin")
    exit_routes: bool = Field(False, description="a pair no dummy point joins may go out of "
                              "the body back along the ram and in again (sideways first where "
                              "a leaning stylus needs it): how a far arm reaches into the "
                              "body; a cell's assigned split turns it on")
    orientations: Literal["fixed", "joint"] = Field(
        "joint", description="joint: each MP's head orientation chosen with the sequence "
                             "from its free candidates; fixed: each MP's closest free "
                             "orientation (the rule before, kept for comparison)")
    orientation_rounds: int = Field(4, ge=1, le=50, description="joint: rounds of exact "
                                    "orientation assignment and re-sequencing")
    orientation_palette_size: int = Field(
        96, ge=1, le=10000, description="joint: most orientations the candidates are drawn "
                                        "from: the touch-cone covers', then those the fixed "
                                        "rule gives most MPs")
    touch_angle_weight: float = Field(
        0.01, ge=0, description="joint: seconds charged per degree a touch leans from -n "
                                "beyond preferred_touch_angle (trades touch quality for time)")
    preferred_touch_angle: float = Field(
        0.0, ge=0, lt=90, description="joint: touch lean from -n, deg, that costs nothing")
    direction_weight: float = Field(
        5.0, ge=0, description="joint: seconds charged per probe direction the program uses "
                               "(A0 at any B is one direction, though each (A, B) is its own "
                               "SNSDEF; raise it for fewer directions at some time)")
    probe: ProbeConfig = ProbeConfig()
    probes: tuple[ProbeBuild, ...] = Field(
        DEFAULT_BUILDS, min_length=1, max_length=8, description="the probe builds of the "
        "rack, on probe's head; the first is on at home and measures every MP it can, each "
        "next one what those before it could not (one build: the single probe of the paper)")
    rack: RackConfig = RackConfig()
    machine: MachineConfig = MachineConfig()
    cell: CellConfig | None = Field(
        None, description="two machines measuring together: their list or a preset, and "
        "the separating plane (\"two-arms\" alone: two horizontal arms facing each other "
        "across the body's XOZ plane, placed from its box); machine and home are then each "
        "machine's own")

    @field_validator("cell", mode="before")
    @classmethod
    def _known_preset(cls, value: object) -> object:
        if isinstance(value, str):
            if value not in CELL_PRESETS:
                raise ValueError(f"unknown cell preset {value!r}: give a cell table "
                                 f"(machines or preset, plane) or one of "
                                 f"{', '.join(CELL_PRESETS)}")
            return {"preset": value}
        return value

    def for_build(self, build: ProbeBuild | str) -> PlanConfig:
        """This configuration with one build on: ``probe`` carries it, ``probes`` holds it
        alone (what one stretch of a program is planned with).

        Raises
        ------
        KeyError
            When no build has that name.
        """
        if isinstance(build, str):
            build = self.build_named(build)
        return self.model_copy(update={"probe": build.on(self.probe), "probes": (build,)})

    def build_named(self, name: str | None) -> ProbeBuild:
        """The build called ``name`` (None: the first, on at home).

        Raises
        ------
        KeyError
        """
        if name is None:
            return self.probes[0]
        for build in self.probes:
            if build.name == name:
                return build
        raise KeyError(f"no probe build {name!r} (the builds: "
                       f"{', '.join(b.name for b in self.probes)})")

    @property
    def max_local_length(self) -> float:
        """Longest local path, mm: a path longer than ``max_local_time * speed`` is A_inf."""
        return self.max_local_time * self.speed

    @model_validator(mode="after")
    def _check(self) -> Self:
        if self.search_margin < self.clearance:
            raise ValueError("search_margin (epsilon) must be at least clearance (D0), or the "
                             "DSV box misses nodes that are within D0 of the segment")
        if self.preferred_touch_angle > self.probe.max_touch_angle:
            raise ValueError("preferred_touch_angle must be at most probe.max_touch_angle: no "
                             "orientation leaning more may measure")
        if sum(c * c for c in self.home_normal) == 0:
            raise ValueError("home_normal is zero")
        if self.cell is not None and self.rack.position is not None:
            raise ValueError("rack.position is one machine's: in a cell give each machine's "
                             "rack_position")
        names = [b.name for b in self.probes]
        if len({n.casefold() for n in names}) < len(names):  # DMIS labels are upper case
            raise ValueError(f"the probe builds' names must differ ({', '.join(names)})")
        for k, build in enumerate(self.probes):
            try:
                build.on(self.probe)
            except ValidationError as exc:
                raise ValueError(f"probes.{k} ({build.name}): "
                                 f"{exc.errors()[0]['msg']}") from exc
        if self.safety_distance - self.probe.tip_diameter / 2 < self.min_approach:
            raise ValueError("safety_distance (d) minus the tip radius must be at least "
                             "min_approach: the ball needs that much room to touch from the "
                             "approach point")
        return self

    @classmethod
    def from_file(cls, path: str | Path) -> PlanConfig:
        """Load a configuration from a JSON or TOML file; missing fields keep their defaults.

        Raises
        ------
        InputError
            Naming the field and the reason.
        """
        return cls.from_dict(read_table(path, "config"))

    @classmethod
    def from_dict(cls, data: dict[str, object]) -> PlanConfig:
        """Validate a configuration given as a mapping (unknown keys are refused).

        Raises
        ------
        InputError
            Naming the field and the reason.
        """
        try:
            return cls.model_validate(data)
        except ValidationError as exc:
            field, reason = first_error(exc.errors())
            raise InputError(f"config.{field}" if field else "config", reason) from exc
