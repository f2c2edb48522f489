"""Solver names and each solver's parameters: typed, validated, loadable from a file.

Every parameter object refuses an unknown key or an out-of-range value in its
constructor (a ``ValueError``); :meth:`SolverParams.from_dict` and
:meth:`SolverParams.from_file` report the same as an :class:`~planner.errors.InputError`
naming the field, e.g. ``solver.params.cooling``.
"""

from __future__ import annotations

import difflib
from collections.abc import Mapping
from enum import StrEnum
from pathlib import Path
from typing import Any, ClassVar, Self

from pydantic import BaseModel, ConfigDict, Field, ValidationError, model_validator
from pydantic_core import InitErrorDetails, PydanticCustomError

from planner.config import read_table
from planner.errors import InputError, first_error


class SolverName(StrEnum):
    """The sequencing methods, by the name :func:`planner.sequencing.solve` takes."""

    DEFAULT = "default"
    """Lin-Kernighan local search (fast-tsp)."""
    SA = "sa"
    """Simulated annealing (the paper's method)."""
    GA = "ga"
    """Genetic algorithm (the paper's method)."""
    ACO = "aco"
    """Ant colony optimisation (the paper's method)."""


def field_error(loc: tuple[str, ...], message: str, value: object) -> ValidationError:
    """A pydantic validation error at ``loc`` (relative to the model being validated).

    Raised inside a validator, its location is kept, so the error names the field.
    """
    kind = PydanticCustomError("solver_params", "{message}", {"message": message})
    return ValidationError.from_exception_data(
        "SolverParams", [InitErrorDetails(type=kind, loc=loc, input=value)])


class SolverParams(BaseModel):
    """The parameters of one solver (a base class: use the solver's own subclass).

    Examples
    --------
    >>> SAParams(cooling=0.9).cooling
    0.9
    >>> SAParams.from_dict({"cooling": 0.9}) == SAParams(cooling=0.9)
    True
    """

    model_config = ConfigDict(frozen=True, extra="forbid", allow_inf_nan=False)
    solver: ClassVar[SolverName]
    """The solver these parameters are for."""

    @model_validator(mode="before")
    @classmethod
    def _known_keys(cls, data: Any) -> Any:
        if isinstance(data, Mapping):
            for key in data:
                if key not in cls.model_fields:
                    raise field_error((str(key),), cls.unknown(str(key)), data[key])
        return data

    @classmethod
    def unknown(cls, key: str) -> str:
        """Why ``key`` is refused: the solver, a near miss, and the valid keys."""
        valid = sorted(cls.model_fields)
        near = difflib.get_close_matches(key, valid, n=1)
        hint = f" (did you mean {near[0]!r}?)" if near else ""
        return (f"{key!r} is not a parameter of solver {cls.solver.value!r}{hint}; "
                f"its parameters are {', '.join(valid)}")

    @classmethod
    def from_dict(cls, data: Mapping[str, object]) -> Self:
        """Validate parameters given as a mapping; missing keys keep their defaults.

        Raises
        ------
        InputError
            Naming the field (``solver.params.<key>``) and the reason.
        """
        try:
            return cls.model_validate(data)
        except ValidationError as exc:
            field, reason = first_error(exc.errors())
            raise InputError(".".join(filter(None, ["solver.params", field])), reason) from exc

    @classmethod
    def from_file(cls, path: str | Path) -> Self:
        """Load parameters from a JSON or TOML file holding one flat table of them.

        Raises
        ------
        InputError
            Naming the field and the reason.
        """
        return cls.from_dict(read_table(path, "solver.params"))


# Upper bounds keep one iteration (a stopping criterion is asked between iterations) and the
# population's memory within reason; they are far above the defaults.


class DefaultParams(SolverParams):
    """The default solver's parameters."""

    solver: ClassVar[SolverName] = SolverName.DEFAULT
    threads: int = Field(1, ge=1, le=256, description="threads of the Lin-Kernighan search")


class SAParams(SolverParams):
    """Simulated annealing: start temperature, moves per temperature and cooling."""

    solver: ClassVar[SolverName] = SolverName.SA
    t0_fraction: float = Field(1.0, gt=0, description="start temperature / mean leg cost")
    moves_per_temperature: int = Field(20, ge=1, le=1000,
                                       description="moves per node per temperature")
    cooling: float = Field(0.98, gt=0, lt=1, description="temperature factor per epoch")


class GAParams(SolverParams):
    """Genetic algorithm: population, mutation rate, tournament size and elite."""

    solver: ClassVar[SolverName] = SolverName.GA
    population: int = Field(100, ge=2, le=10_000, description="tours per generation")
    mutation: float = Field(0.3, ge=0, le=1, description="probability of an inversion")
    tournament: int = Field(3, ge=1, le=1000, description="tours drawn per parent selection")
    elite: int = Field(2, ge=0, description="best tours copied unchanged")

    @model_validator(mode="after")
    def _elite_below_population(self) -> Self:
        if self.elite >= self.population:
            raise field_error(("elite",), f"elite ({self.elite}) must be smaller than "
                                          f"population ({self.population})", self.elite)
        return self


class ACOParams(SolverParams):
    """Ant colony optimisation (Ant System): ants, pheromone and heuristic weights."""

    solver: ClassVar[SolverName] = SolverName.ACO
    ants: int = Field(20, ge=1, le=1000, description="tours built per iteration")
    alpha: float = Field(1.0, ge=0, description="weight of the pheromone")
    beta: float = Field(3.0, ge=0, description="weight of 1 / leg cost")
    evaporation: float = Field(0.1, gt=0, le=1, description="pheromone lost per iteration")


AnySolverParams = DefaultParams | SAParams | GAParams | ACOParams
"""The parameters of any solver (one class per :class:`SolverName`)."""
