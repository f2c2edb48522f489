"""The job's solver options: names from the planner's registry, parameters validated by field."""

from __future__ import annotations

from typing import Any

import pytest
from fastapi.testclient import TestClient

import planner.pipeline.tours
from app.jobs.execution import work_loop
from app.settings import Settings
from planner.sequencing import SolverName
from tests.app.conftest import add_mps, upload_body

PROBLEM = "application/problem+json"


def _post(client: TestClient, solver: dict[str, Any]) -> Any:
    body = upload_body(client)
    mps = add_mps(client, body)
    return client.post("/api/v1/jobs", json={"body_id": body, "mp_set_id": mps,
                                             "config": {"home": [100.0, 0.0, 300.0]},
                                             "solver": solver})


def test_an_unknown_solver_name_is_a_422_at_solver_name(client: TestClient) -> None:
    """``lkh`` is refused as problem+json naming solver.name and listing the four solvers."""
    r = _post(client, {"name": "lkh"})
    assert r.status_code == 422 and r.headers["content-type"] == PROBLEM
    assert r.json()["field"] == "solver.name"
    assert all(f"'{name}'" in r.json()["detail"] for name in ("default", "sa", "ga", "aco"))


def test_a_misspelt_parameter_is_a_422_naming_the_key_and_the_solver(client: TestClient) -> None:
    """``coolling`` for SA is refused at solver.params.coolling, with the valid keys."""
    r = _post(client, {"name": "sa", "params": {"coolling": 0.9}})
    assert r.status_code == 422 and r.headers["content-type"] == PROBLEM
    assert r.json()["field"] == "solver.params.coolling"
    assert "solver 'sa'" in r.json()["detail"]
    assert "cooling, moves_per_temperature, t0_fraction" in r.json()["detail"]


@pytest.mark.parametrize(("solver", "field"), [
    ({"name": "sa", "params": {"cooling": 1.5}}, "solver.params.cooling"),
    ({"name": "ga", "params": {"population": 3, "elite": 3}}, "solver.params.elite"),
    ({"params": {"cooling": 0.5}}, "solver.params.cooling"),
    ({"name": "aco", "params": "fast"}, "solver.params"),
])
def test_bad_parameters_are_a_422_at_their_field(client: TestClient, solver: dict[str, Any],
                                                 field: str) -> None:
    """An out-of-range value, an elite as large as the population, an SA key for the default
    solver, and params that are not an object are each refused at their own field."""
    r = _post(client, solver)
    assert r.status_code == 422 and r.json()["field"] == field, r.text


def test_openapi_lists_the_solver_names_and_each_solvers_parameters(client: TestClient) -> None:
    """solver.name is an enum of the registry's names; params offers each solver's class."""
    doc = client.get("/openapi.json").json()
    schemas = doc["components"]["schemas"]
    name = schemas["SolverOptions"]["properties"]["name"]
    enum = schemas[name["$ref"].rsplit("/", 1)[1]]["enum"] if "$ref" in name else name["enum"]
    assert enum == [n.value for n in SolverName] == ["default", "sa", "ga", "aco"]
    params = schemas["SolverOptions"]["properties"]["params"]
    refs = {option.get("$ref", "").rsplit("/", 1)[-1] for option in params["anyOf"]}
    assert {"DefaultParams", "SAParams", "GAParams", "ACOParams"} <= refs
    assert schemas["SAParams"]["additionalProperties"] is False


def test_valid_parameters_reach_the_solver(client: TestClient, settings: Settings,
                                           monkeypatch: pytest.MonkeyPatch) -> None:
    """A job with SA parameters runs to success, and the sequencing stage's solve() receives
    them, completed with the defaults."""
    seen: list[tuple[str, Any]] = []
    real = planner.pipeline.tours.solve

    def spy(problem: Any, solver: Any, stop: Any, seed: int, params: Any) -> Any:
        # the job's stored options are validated once: the solver gets its params object
        seen.append((solver, params if isinstance(params, dict) else params.model_dump()))
        return real(problem, solver, stop, seed, params)

    monkeypatch.setattr(planner.pipeline.tours, "solve", spy)
    r = _post(client, {"name": "sa", "time_limit": 1, "params": {"cooling": 0.5}})
    assert r.status_code == 202, r.text
    work_loop(settings, "test-worker", once=True)
    assert client.get(f"/api/v1/jobs/{r.json()['id']}").json()["status"] == "succeeded"
    # the fixed rule's tour and every tour of the joint orientation search
    want = ("sa", {"t0_fraction": 1.0, "moves_per_temperature": 20, "cooling": 0.5})
    assert seen and all(call == want for call in seen)
