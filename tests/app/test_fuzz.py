"""Fuzzing the service with schemathesis against its own OpenAPI document (bounded)."""

from __future__ import annotations

import tempfile
from pathlib import Path

import schemathesis
from fastapi.testclient import TestClient
from hypothesis import HealthCheck, settings
from schemathesis.specs.openapi.checks import positive_data_acceptance

from app.main import create_app
from app.settings import Settings

_DATA = Path(tempfile.mkdtemp(prefix="probepath-fuzz-"))
APP = create_app(Settings(data_dir=_DATA, workers=0, seed_example=False))
_client = TestClient(APP)
_client.__enter__()  # run the lifespan once: migrations, state
schema = schemathesis.openapi.from_asgi("/openapi.json", APP)


@schema.parametrize()
@settings(max_examples=25, deadline=None, derandomize=True,
          suppress_health_check=list(HealthCheck))
def test_no_5xx_and_every_response_matches_its_schema(case) -> None:
    """Generated requests never get a 5xx; status codes, content types and bodies are the
    ones the OpenAPI document declares. (Schema-valid requests may still be refused: a
    mesh file or an MP set is valid by its content, which no schema describes.)"""
    case.call_and_validate(excluded_checks=[positive_data_acceptance])
