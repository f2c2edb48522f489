"""Request and response shapes of the API."""

from __future__ import annotations

from datetime import datetime
from typing import Any, Generic, Literal, TypeVar

from pydantic import BaseModel, ConfigDict, Field, model_validator

from planner.config import PlanConfig
from planner.errors import InputError
from planner.points import MeasuringPoint
from planner.sequencing import SOLVERS, AnySolverParams, SolverName, solver_params
from planner.sequencing.params import field_error


class BodyRead(BaseModel):
    """A stored body."""

    model_config = ConfigDict(from_attributes=True)
    id: str
    name: str
    units: str
    file_type: str
    sha256: str
    triangles: int
    bounds: list[list[float]] = Field(description="[[xmin, ymin, zmin], [xmax, ymax, zmax]], mm")
    area: float = Field(description="mm^2")
    created_at: datetime


class FixtureRead(BaseModel):
    """A fixture part attached to a body."""

    model_config = ConfigDict(from_attributes=True)
    id: str
    body_id: str
    name: str
    units: str
    file_type: str
    sha256: str
    triangles: int
    bounds: list[list[float]] = Field(description="[[xmin, ymin, zmin], [xmax, ymax, zmax]], mm")
    closed: bool = Field(description="watertight: the body's overlap with it was checked")
    created_at: datetime


class TableSpec(BaseModel):
    """The top of the table or floor plate the body stands over, in the machine frame."""

    model_config = ConfigDict(extra="forbid")
    z: float = Field(description="height of the top, mm", allow_inf_nan=False)
    x: tuple[float, float] | None = Field(None, description="extent in x, mm (none: a floor "
                                          "plate reaching everywhere)")
    y: tuple[float, float] | None = Field(None, description="extent in y, mm")


class MPSetCreate(BaseModel):
    """MPs as JSON."""

    name: str = Field("mps", min_length=1, max_length=200)
    points: list[dict[str, Any]] = Field(min_length=1,
                                         description="MPs, each as planner.MeasuringPoint")


class MPSetSummary(BaseModel):
    """An MP set without its points."""

    model_config = ConfigDict(from_attributes=True)
    id: str
    body_id: str
    name: str
    count: int
    created_at: datetime


class MPSetRead(MPSetSummary):
    """An MP set with its points, as stored."""

    points: list[MeasuringPoint]


class SolverOptions(BaseModel):
    """How to sequence."""

    model_config = ConfigDict(extra="forbid")
    name: SolverName = SolverName.DEFAULT
    time_limit: float = Field(10.0, gt=0, le=3600, description=(
        "seconds for sequencing; with joint orientations their search gets twice this and "
        "the polish half; a job whose stages' budgets add up to more than "
        "PROBEPATH_JOB_TIME_LIMIT is refused"))
    seed: int = Field(0, ge=0, le=2**31 - 1)
    compare_seconds: float | None = Field(None, gt=0, le=600, description="also run every "
                                          "solver this long (Table 3 in the report)")
    bound_seconds: float = Field(30.0, gt=0, le=3600, description="time budget of the lower "
                                 "bounds, half each for the tour's and the joint "
                                 "orientations' (the plan's statistics say whether the "
                                 "tour's converged)")
    params: AnySolverParams | None = Field(None, description="the named solver's parameters; "
                                           "missing ones default, unknown ones are refused")

    @model_validator(mode="before")
    @classmethod
    def _params_of_the_named_solver(cls, data: Any) -> Any:
        """Validate ``params`` against the named solver's class; an error names the key."""
        if not isinstance(data, dict) or data.get("params") is None:
            return data
        name = data.get("name", SolverName.DEFAULT)
        if not isinstance(name, str) or name not in SOLVERS:
            return data  # the name's own error is the one reported
        try:
            return {**data, "params": solver_params(name, data["params"])}
        except InputError as exc:
            raise field_error(tuple(exc.field.split(".")[1:]), exc.reason,
                              data["params"]) from exc


class JobCreate(BaseModel):
    """A planning job."""

    model_config = ConfigDict(extra="forbid")
    body_id: str
    mp_set_id: str
    config: PlanConfig = Field(default_factory=PlanConfig,
                               description="the plan's configuration; missing fields default "
                               "(the job stores every field as resolved at submission)")
    solver: SolverOptions = SolverOptions()
    table: TableSpec | None = Field(None, description="the table the body stands over; the "
                                    "job also plans among every fixture part of its body")


JobStatus = Literal["queued", "running", "succeeded", "failed", "cancelled"]


class ArmProgress(BaseModel):
    """One machine of a cell job: its last stage and the share of it done."""

    stage: str
    progress: float


class JobRead(BaseModel):
    """A job's state."""

    model_config = ConfigDict(from_attributes=True)
    id: str
    body_id: str
    mp_set_id: str
    status: JobStatus
    stage: str
    progress: float
    arms: dict[str, ArmProgress] | None = Field(None, description="a cell job's machines "
                                               "while they are planned (at the same time): "
                                               "each one's last stage and its progress")
    attempts: int
    error: str | None
    config: PlanConfig = Field(description="the configuration as stored: every field as "
                               "resolved when the job was made")
    solver: SolverOptions
    scene: dict[str, Any] | None = Field(None, description="the fixture parts and the table "
                                         "the job plans among, as they were when it was made")
    created_at: datetime
    started_at: datetime | None
    finished_at: datetime | None


T = TypeVar("T")


class Page(BaseModel, Generic[T]):
    """One page of a list."""

    items: list[T]
    total: int
    limit: int
    offset: int
