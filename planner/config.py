"""Plan configuration: the paper's Table 1 parameters and the probe, typed and validated."""

from __future__ import annotations

import json
import tomllib
from enum import StrEnum
from pathlib import Path
from typing import Literal, Self

from pydantic import BaseModel, ConfigDict, Field, ValidationError, model_validator

from planner.errors import InputError, first_error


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


class _Model(BaseModel):
    model_config = ConfigDict(frozen=True, extra="forbid")


class ProbeConfig(_Model):
    """An indexing head (PH10M-like) carrying a touch probe and a straight stylus.

    Lengths in mm, angles in degrees. The stylus direction of head angles (A, B)
    is ``(sin A sin B, -sin A cos B, -cos A)``: A0 points down (-Z), A90B0 points
    to -Y, A90B90 to +X.
    """

    a_min: float = Field(0.0, ge=0, le=180)
    a_max: float = Field(105.0, ge=0, le=180)
    b_min: float = Field(-180.0, ge=-180, le=180)
    b_max: float = Field(180.0, ge=-180, le=180)
    index_step: float = Field(7.5, gt=0, le=90)
    stylus_length: float = Field(50.0, gt=0, description="tip centre to probe body")
    tip_diameter: float = Field(4.0, gt=0)
    stylus_diameter: float = Field(2.5, gt=0, description="stem diameter")
    body_diameter: float = Field(13.5, gt=0, description="probe body (e.g. TP20)")
    body_length: float = Field(40.0, gt=0)
    head_diameter: float = Field(48.0, gt=0, description="indexing head housing")
    head_length: float = Field(60.0, ge=0)
    max_touch_angle: float = Field(45.0, ge=0, lt=90,
                                   description="largest angle between stylus and -normal")

    @model_validator(mode="after")
    def _check_ranges(self) -> Self:
        if self.a_max < self.a_min:
            raise ValueError("a_max is smaller than a_min")
        if self.b_max < self.b_min:
            raise ValueError("b_max is smaller than b_min")
        if self.stylus_diameter > self.tip_diameter:
            raise ValueError("stylus_diameter is larger than tip_diameter")
        return self


class MachineKind(StrEnum):
    """How the indexing head is carried."""

    BRIDGE = "bridge"
    """A vertical ram from above; the ram axis is +Z and A0 points down (-Z)."""
    HORIZONTAL_ARM = "horizontal_arm"
    """A horizontal cantilever arm from the body's side (the paper's cell); A0 points along
    the arm, away from its column."""


class PartClearances(_Model):
    """The gap each part of the probe assembly keeps from the body, mm.

    ``tip`` is measured from the tip centre (the paper's D0 on the tip path); the others
    from the part's surface.
    """

    tip: float = Field(4.0, ge=0, description="tip centre to the body (D0)")
    stem: float = Field(2.0, ge=0)
    probe_body: float = Field(3.0, ge=0)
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


class MachineConfig(_Model):
    """The machine that carries the head: its kind, ram, travel and clearances.

    The kinematic chain from the tip: the tip centre T; the stylus stem and the probe body
    along -s (s = stylus direction, head to tip, see :mod:`planner.machine`); the head's
    pivot P at ``probe.stylus_length + probe.body_length`` behind T; the head housing
    (``probe.head_diameter`` x ``probe.head_length``) on the ram axis from P back along the
    ram; the ram, a square ``ram_width`` section, ``ram_length`` behind the housing.
    """

    kind: MachineKind = MachineKind.BRIDGE
    ram_direction: tuple[float, float, float] | None = Field(
        None, description="unit vector from the head back along the ram; default +Z for a "
        "bridge, for a horizontal arm the horizontal axis the MPs face most")
    ram_width: float = Field(100.0, gt=0, description="side of the ram's square section")
    ram_length: float = Field(800.0, ge=0, description="ram modelled behind the housing")
    b_wraps: bool = Field(False, description="B may turn through +-180 deg (else it moves "
                          "within [b_min, b_max] only)")
    travel_x: AxisRange | None = Field(None, description="pivot X travel; None: unlimited")
    travel_y: AxisRange | None = None
    travel_z: AxisRange | None = None
    clearances: PartClearances = PartClearances()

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
    home: tuple[float, float, float] = Field((0.0, 0.0, 2000.0), description="home point, mm")
    home_normal: tuple[float, float, float] = Field(
        (0.0, 0.0, 1.0), description="direction treated as the home point's normal")
    home_angles: tuple[float, float] = Field((0.0, 0.0), description="head (A, B) at home")
    collision_mode: CollisionMode = CollisionMode.BOTH
    touch_depth: float = Field(2.0, ge=0, description="tip centre below the surface for "
                               "hole/slot touches, at most sheet_thickness")
    sheet_thickness: float = Field(2.0, gt=0, description="material at holes and slots: "
                                   "touches go no deeper")
    feature_margin: float = Field(0.5, ge=0, description="pre-hit points stay this far short "
                                  "of a hole's axis or a slot's centre line")
    min_approach: float = Field(0.5, gt=0, description="shortest approach distance inside a "
                                "feature; smaller features are inaccessible")
    hole_touches: int = Field(4, ge=3, le=64, description="touches around a hole or thread")
    clearance_margin: float = Field(100.0, gt=0, description="baseline clearance cube margin")
    orientations: Literal["fixed", "joint"] = Field(
        "joint", description="joint: each MP's head orientation chosen with the sequence "
                             "from its free candidates; fixed: each MP's closest free "
                             "orientation (the rule before, kept for comparison)")
    orientation_rounds: int = Field(4, ge=1, le=50, description="joint: rounds of exact "
                                    "orientation assignment and re-sequencing")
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
    machine: MachineConfig = MachineConfig()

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
