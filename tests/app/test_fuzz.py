"""Fuzzing the service with schemathesis against its own OpenAPI document (bounded)."""

from __future__ import annotations

import functools
import tempfile
from pathlib import Path

import pytest
import schemathesis
from fastapi.testclient import TestClient
from hypothesis import HealthCheck, settings
from hypothesis.stateful import run_state_machine_as_test
from schemathesis.specs.openapi.checks import positive_data_acceptance

from app.jobs.execution import work_loop
from app.main import create_app
from app.settings import Settings
from tests.app.conftest import MPS, plate_stl

pytestmark = pytest.mark.slow

_DATA = Path(tempfile.mkdtemp(prefix="probepath-fuzz-"))
SETTINGS = Settings(data_dir=_DATA, workers=0, seed_example=False)
APP = create_app(SETTINGS)
_client = TestClient(APP)
_client.__enter__()  # run the lifespan once: migrations, state
schema = schemathesis.openapi.from_asgi("/openapi.json", APP)


@pytest.fixture
def app_schema(request: pytest.FixtureRequest) -> schemathesis.BaseSchema:
    """The service's OpenAPI document, for the lazy loader below."""
    # schemathesis's lazy loader reads and renames the item's `_nodeid` (for its subtests'
    # reports), an attribute pytest 9 no longer has (it keeps the id in `_id`, as the
    # `nodeid` property): the loader gets one holding the same id, and pytest's reports
    # still read the property
    request.node._nodeid = request.node.nodeid
    return schema


# Loaded when the test runs, not when the suite is collected: parametrizing the schema itself
# builds every operation's coverage-phase cases at collection, about 6 s in each xdist worker
# (all collect the whole suite; one runs the test).
lazy_schema = schemathesis.pytest.from_fixture("app_schema")


@functools.cache
def seeded() -> dict[str, str]:
    """A stored plate with real MPs (made on first use, not while the suite is collected:
    its upload starts the parser process)."""
    plate = _client.post("/api/v1/bodies", files={"file": ("plate.stl", plate_stl())},
                         data={"units": "mm"}).json()["id"]
    return {"body_id": plate, "mp_set_id": _client.post(
        f"/api/v1/bodies/{plate}/mp-sets", json={"name": "m", "points": MPS}).json()["id"]}


@settings(max_examples=25, deadline=None, derandomize=True,
          suppress_health_check=list(HealthCheck))  # outside: the lazy loader reads it there
@lazy_schema.parametrize()
def test_no_5xx_and_every_response_matches_its_schema(case) -> None:
    """Generated requests never get a 5xx; status codes, content types and bodies are the
    ones the OpenAPI document declares. (Schema-valid requests may still be refused: a
    mesh file or an MP set is valid by its content, which no schema describes.)"""
    case.call_and_validate(excluded_checks=[positive_data_acceptance])


class _Workflow(schema.as_state_machine()):  # type: ignore[misc]
    """Stateful phase: chains calls along the OpenAPI links (MP set -> job -> its status,
    results, cancel). A mesh and MPs are valid by their content, which no schema describes,
    so MP sets are added to a stored plate with real MPs and jobs planned on them; a job is
    run at once, so the linked result routes answer for a finished job."""

    def before_call(self, case) -> None:  # type: ignore[no-untyped-def]
        name = case.operation.definition.raw.get("operationId")
        if name == "create_mp_set":
            case.path_parameters = {**(case.path_parameters or {}),
                                    "body_id": seeded()["body_id"]}
            case.body = {"name": "m", "points": MPS}
            case.media_type = "application/json"
        elif name == "delete_body" and (case.path_parameters or {}).get(
                "body_id") == seeded()["body_id"]:
            # the seeded plate stays: deleting it changed what later examples' links found
            # (GET /bodies then listed nothing), and hypothesis called the replays flaky
            case.path_parameters = {**case.path_parameters, "body_id": "kept-seeded-plate"}
        elif name == "create_job":
            # the fixed rule: this phase tests the HTTP surface, and the joint orientation
            # search's extra solves made the job's end (and so the links followed) vary
            case.body = {**seeded(), "config": {"home": [100.0, 0.0, 300.0],
                                              "orientations": "fixed"},
                         "solver": {"time_limit": 0.5}}
            case.media_type = "application/json"

    def after_call(self, response, case) -> None:  # type: ignore[no-untyped-def]
        super().after_call(response, case)
        if case.operation.definition.raw.get("operationId") == "create_job" and \
                response.status_code == 202:
            work_loop(SETTINGS, "fuzz", once=True)
            REACHED.add("job")
        elif case.operation.path.startswith("/api/v1/jobs/{job_id}") and \
                response.status_code == 200:
            REACHED.add(str(case.operation.definition.raw.get("operationId")))

    def validate_response(self, response, case, additional_checks=None,  # type: ignore[no-untyped-def]
                          **kwargs) -> None:
        case.validate_response(response, excluded_checks=[positive_data_acceptance],
                               additional_checks=additional_checks)


REACHED: set[str] = set()


def test_the_stateful_phase_reaches_a_finished_jobs_results() -> None:
    """The state machine runs (links from a new job to its results), and its links took it
    from a job to a 200 of a route that answers only for a succeeded job. (One test: the
    check reads what the runs reached, in the same process whatever the workers.)"""
    REACHED.clear()
    run_state_machine_as_test(_Workflow, settings=settings(
        max_examples=15, stateful_step_count=6, deadline=None, derandomize=True,
        suppress_health_check=list(HealthCheck)))
    assert "job" in REACHED and REACHED & {"get_job_plan", "get_job_program", "get_job_summary",
                                           "get_job_report", "get_job_scene", "get_job_picture",
                                           "get_job_view", "get_job_programs"}, REACHED
