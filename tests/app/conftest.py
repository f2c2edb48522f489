"""A service per test on SQLite (and on PostgreSQL when one answers), built by migrations."""

from __future__ import annotations

import io
from collections.abc import Iterator

import pytest
import trimesh
from fastapi.testclient import TestClient

from app.main import create_app
from app.settings import Settings
from tests.scenes import plate_with_wall
from tests.services import pg_url, postgres_up, reset_postgres

PG_URL = pg_url()  # this xdist worker's own database
_postgres_up = postgres_up
_reset_postgres = reset_postgres


@pytest.fixture(params=["sqlite", "postgresql"])
def settings(request: pytest.FixtureRequest, tmp_path) -> Settings:
    url = None
    if request.param == "postgresql":
        if not _postgres_up():
            pytest.skip("PostgreSQL is not reachable on 127.0.0.1:5432")
        _reset_postgres()
        url = PG_URL
    return Settings(data_dir=tmp_path / "data", database_url=url, workers=0,
                    seed_example=False, poll_seconds=0.05)


@pytest.fixture
def client(settings: Settings) -> Iterator[TestClient]:
    with TestClient(create_app(settings)) as c:
        yield c


def plate_stl() -> bytes:
    body = plate_with_wall(30.0)
    buf = io.BytesIO()
    trimesh.Trimesh(body.vertices, body.faces).export(buf, file_type="stl")
    return buf.getvalue()


MPS = [{"id": "A", "type": "surface", "x": 50, "y": 0, "z": 0, "i": 0, "j": 0, "k": 1},
       {"id": "B", "type": "surface", "x": 150, "y": 0, "z": 0, "i": 0, "j": 0, "k": 1},
       {"id": "H", "type": "hole", "x": 40, "y": -30, "z": 0, "i": 0, "j": 0, "k": 1,
        "diameter": 8}]


def upload_body(client: TestClient, name: str = "plate") -> str:
    r = client.post("/api/v1/bodies", files={"file": ("plate.stl", plate_stl())},
                    data={"name": name, "units": "mm"})
    assert r.status_code == 201, r.text
    return str(r.json()["id"])


def add_mps(client: TestClient, body_id: str) -> str:
    r = client.post(f"/api/v1/bodies/{body_id}/mp-sets", json={"name": "m", "points": MPS})
    assert r.status_code == 201, r.text
    return str(r.json()["id"])
