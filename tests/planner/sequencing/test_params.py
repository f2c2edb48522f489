"""Solver parameters: defaults, refused keys and values, files, and the one solver registry."""

from __future__ import annotations

import json
from typing import get_args

import numpy as np
import pytest

from planner.errors import InputError
from planner.sequencing import (
    SOLVERS,
    ACOParams,
    AnySolverParams,
    DefaultParams,
    GAParams,
    MaxIterations,
    SAParams,
    SolverName,
    TourProblem,
    solve,
    solver_params,
)


def _problem(n: int = 8) -> TourProblem:
    rng = np.random.default_rng(0)
    xy = rng.random((n, 2)) * 100
    return TourProblem(np.linalg.norm(xy[:, None] - xy[None], axis=2))


def test_defaults_are_the_values_the_solvers_always_used() -> None:
    """Each class's defaults are the old per-solver default dicts, number for number."""
    assert DefaultParams().model_dump() == {"threads": 1}
    assert SAParams().model_dump() == {"t0_fraction": 1.0, "cooling": 0.98,
                                       "moves_per_temperature": 20}
    assert GAParams().model_dump() == {"population": 100, "mutation": 0.3, "tournament": 3,
                                       "elite": 2}
    assert ACOParams().model_dump() == {"ants": 20, "alpha": 1.0, "beta": 3.0,
                                        "evaporation": 0.1}


def test_no_params_and_an_empty_mapping_mean_the_defaults() -> None:
    """Leaving params out or passing {} gives the solver's default object."""
    assert solver_params("sa") == solver_params("sa", {}) == SAParams()
    assert solver_params(SolverName.ACO) == ACOParams()


def test_a_misspelt_key_is_refused_naming_the_key_the_solver_and_the_valid_keys() -> None:
    """``coolling`` for SA is an InputError at solver.params.coolling that names 'sa', suggests
    'cooling' and lists the three valid keys."""
    with pytest.raises(InputError) as info:
        solve(_problem(), "sa", MaxIterations(1), params={"coolling": 0.9})
    assert info.value.field == "solver.params.coolling"
    assert "solver 'sa'" in info.value.reason and "did you mean 'cooling'" in info.value.reason
    assert info.value.reason.endswith("cooling, moves_per_temperature, t0_fraction")


@pytest.mark.parametrize("name", sorted(SOLVERS))
def test_every_solver_refuses_a_key_it_does_not_take(name: str) -> None:
    """An unknown key is refused by every solver, with all its keys listed."""
    with pytest.raises(InputError, match=f"solver '{name}'") as info:
        solver_params(name, {"nope": 1})
    assert info.value.field == "solver.params.nope"
    assert all(key in info.value.reason for key in SOLVERS[SolverName(name)].params.model_fields)


def test_the_constructor_refuses_an_unknown_key_too() -> None:
    """Built directly, a parameter object fails with a ValueError naming the key."""
    with pytest.raises(ValueError, match="'coolling' is not a parameter of solver 'sa'"):
        SAParams(coolling=0.9)  # type: ignore[call-arg]


@pytest.mark.parametrize(("solver", "key", "value"), [
    ("default", "threads", 0),
    ("sa", "t0_fraction", 0.0),
    ("sa", "t0_fraction", float("inf")),
    ("sa", "moves_per_temperature", 0),
    ("sa", "cooling", 0.0),
    ("sa", "cooling", 1.0),
    ("sa", "cooling", float("nan")),
    ("ga", "population", 1),
    ("ga", "population", 2.5),
    ("ga", "mutation", 1.5),
    ("ga", "tournament", 0),
    ("ga", "elite", -1),
    ("aco", "ants", 0),
    ("aco", "alpha", -1.0),
    ("aco", "beta", -0.5),
    ("aco", "evaporation", 0.0),
    ("aco", "evaporation", 1.5),
])
def test_out_of_range_values_are_refused_by_field(solver: str, key: str, value: float) -> None:
    """A value outside its range (or not a finite number of the right kind) is an InputError
    at solver.params.<key>, and a ValueError from the constructor."""
    with pytest.raises(InputError) as info:
        solve(_problem(), solver, MaxIterations(1), params={key: value})
    assert info.value.field == f"solver.params.{key}"
    with pytest.raises(ValueError, match=key):
        SOLVERS[SolverName(solver)].params(**{key: value})


def test_elite_must_leave_room_for_children() -> None:
    """A GA elite as large as the population is refused at solver.params.elite."""
    with pytest.raises(InputError, match="smaller than population") as info:
        GAParams.from_dict({"population": 4, "elite": 4})
    assert info.value.field == "solver.params.elite"
    assert GAParams(population=4, elite=3).elite == 3


def test_params_of_another_solver_are_refused() -> None:
    """GA parameters given to SA are an error naming both classes."""
    with pytest.raises(InputError, match="GAParams.*'ga'.*SAParams") as info:
        solve(_problem(), "sa", MaxIterations(1), params=GAParams())
    assert info.value.field == "solver.params"


def test_params_are_checked_even_when_the_tour_is_trivial() -> None:
    """A three-node problem (solved without a search) still refuses a bad key."""
    with pytest.raises(InputError, match="solver.params.coolling"):
        solve(_problem(3), "sa", params={"coolling": 0.9})


def test_an_unknown_solver_is_refused_listing_the_solvers() -> None:
    """An unknown name is an InputError at solver.name listing the four solvers."""
    with pytest.raises(InputError, match="'lkh'; choose from aco, default, ga, sa") as info:
        solve(_problem(), "lkh")
    assert info.value.field == "solver.name"


def test_parameter_objects_are_frozen() -> None:
    """A parameter object cannot be changed after validation."""
    params = SAParams()
    with pytest.raises(ValueError, match="frozen"):
        params.cooling = 0.5  # type: ignore[misc]


def test_params_load_from_toml_and_json(tmp_path) -> None:
    """The same parameters from a TOML and a JSON file; a bad key in a file names its field."""
    (tmp_path / "ga.toml").write_text("population = 40\nelite = 1\n")
    (tmp_path / "ga.json").write_text(json.dumps({"population": 40, "elite": 1}))
    want = GAParams(population=40, elite=1)
    assert GAParams.from_file(tmp_path / "ga.toml") == want
    assert GAParams.from_file(tmp_path / "ga.json") == want
    (tmp_path / "bad.toml").write_text("populaton = 40\n")
    with pytest.raises(InputError, match="solver.params.populaton"):
        GAParams.from_file(tmp_path / "bad.toml")


def test_the_registry_has_one_entry_per_solver_name_with_its_own_params_class() -> None:
    """SOLVERS covers every SolverName, each with the class made for it, and AnySolverParams
    is exactly those classes."""
    assert list(SOLVERS) == list(SolverName) == ["default", "sa", "ga", "aco"]
    assert all(entry.params.solver == name for name, entry in SOLVERS.items())
    assert set(get_args(AnySolverParams)) == {entry.params for entry in SOLVERS.values()}
