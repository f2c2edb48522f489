"""The probe's settings: the indexing head with its probe, the builds of its rack (extension
bars, styli) and the rack itself, typed and validated."""

from __future__ import annotations

from typing import Self

from pydantic import BaseModel, ConfigDict, Field, model_validator


class FrozenModel(BaseModel):
    """Settings that are read, never changed, and refuse unknown keys."""

    model_config = ConfigDict(frozen=True, extra="forbid")


class ProbeConfig(FrozenModel):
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
    extension_length: float = Field(0.0, ge=0, description="extension bar between the head "
                                    "and the probe body (0: none)")
    extension_diameter: float = Field(13.5, gt=0, description="the extension bar's diameter")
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

    @property
    def reach(self) -> float:
        """The pivot's distance behind the tip centre along -s, mm: stylus, probe body and
        extension bar."""
        return self.stylus_length + self.body_length + self.extension_length


BUILD_NAME = r"^[A-Za-z][A-Za-z0-9_]{0,15}$"
"""A probe build's name: it is part of DMIS sensor labels, so letters, digits and _."""


class ProbeBuild(FrozenModel):
    """One probe build of the rack: an extension bar (or none), the probe body and the
    stylus, on the head every build shares (its index grid and housing stay ``probe``'s).

    A length or diameter left out is ``probe``'s. Renishaw's PAA extension bars for a
    PH10M head are 32, 144 and 300 mm long; the default second build's 200 mm stands for
    a bar of that order, and 13.5 mm is an estimate of a bar's diameter: set both to the
    bar you mount.
    """

    name: str = Field(pattern=BUILD_NAME)
    extension_length: float | None = Field(None, ge=0, description="extension bar, mm "
                                           "(0: none)")
    extension_diameter: float | None = Field(None, gt=0)
    stylus_length: float | None = Field(None, gt=0)
    tip_diameter: float | None = Field(None, gt=0)
    stylus_diameter: float | None = Field(None, gt=0)
    body_diameter: float | None = Field(None, gt=0)
    body_length: float | None = Field(None, gt=0)

    def on(self, probe: ProbeConfig) -> ProbeConfig:
        """``probe`` carrying this build.

        Raises
        ------
        ValueError
            When the build's stylus is wider than its tip.
        """
        given = {k: v for k, v in self.model_dump(exclude={"name"}).items() if v is not None}
        return ProbeConfig.model_validate({**probe.model_dump(), **given})


DEFAULT_BUILDS = (ProbeBuild(name="straight"),
                  ProbeBuild(name="ext200", extension_length=200.0))
"""The rack's builds by default: the probe as configured, and the same with a 200 mm
extension bar (it reaches past a pillar or into a pocket the straight build cannot)."""


class RackConfig(FrozenModel):
    """Where and how long a machine changes its probe build (an autochange rack, such as
    Renishaw's ACR1 or ACR3: no requalification after a change).

    The change is made with the head at the home angles and its pivot at ``position``: the
    tip of the build put away is there plus that build's reach along the stylus, and the
    tip of the build picked up is there plus its own.
    """

    position: tuple[float, float, float] | None = Field(
        None, description="the head's pivot at a change, mm; None: beside home, ``offset`` "
        "along the head frame's e1 from the pivot at home (along the car for a side arm)")
    offset: float = Field(300.0, description="None position: how far beside home, mm")
    change_time: float = Field(20.0, ge=0, description="one change, s: an estimate of a "
                               "rack's put-away and pick-up; time yours and set it")
