"""API keys and tenants."""

from __future__ import annotations

import hashlib

from fastapi.testclient import TestClient

from app.main import create_app
from app.settings import Settings
from tests.app.conftest import MPS, plate_stl


def _digest(key: str) -> str:
    return hashlib.sha256(key.encode()).hexdigest()


def test_keys_are_required_and_each_tenant_sees_only_its_own(tmp_path) -> None:
    """With keys configured every route but the health checks needs one; a wrong key is
    401; a body of tenant A is invisible (404) to tenant B and absent from B's lists."""
    s = Settings(data_dir=tmp_path, workers=0, seed_example=False,
                 api_keys=f"acme:{_digest('key-a')},zeta:{_digest('key-b')}")
    a, b = {"X-API-Key": "key-a"}, {"X-API-Key": "key-b"}
    with TestClient(create_app(s)) as c:
        assert c.get("/healthz").status_code == 200 and c.get("/readyz").status_code == 200
        r = c.get("/api/v1/bodies")
        assert r.status_code == 401 and r.json()["field"] == "X-API-Key"
        assert c.get("/api/v1/bodies", headers={"X-API-Key": "nope"}).status_code == 401
        body = c.post("/api/v1/bodies", files={"file": ("p.stl", plate_stl())},
                      headers=a).json()["id"]
        assert c.get(f"/api/v1/bodies/{body}", headers=a).status_code == 200
        assert c.get(f"/api/v1/bodies/{body}", headers=b).status_code == 404
        assert c.get("/api/v1/bodies", headers=b).json()["total"] == 0
        r = c.post(f"/api/v1/bodies/{body}/mp-sets", json={"name": "m", "points": MPS},
                   headers=b)
        assert r.status_code == 404
        mps = c.post(f"/api/v1/bodies/{body}/mp-sets", json={"name": "m", "points": MPS},
                     headers=a).json()["id"]
        job = c.post("/api/v1/jobs", json={"body_id": body, "mp_set_id": mps}, headers=a)
        assert job.status_code == 202
        assert c.get(f"/api/v1/jobs/{job.json()['id']}", headers=b).status_code == 404
        assert c.post("/api/v1/jobs", json={"body_id": body, "mp_set_id": mps},
                      headers=b).status_code == 404
        assert c.delete(f"/api/v1/bodies/{body}", headers=b).status_code == 404


def test_idempotency_keys_are_per_tenant(tmp_path) -> None:
    """Two tenants using one Idempotency-Key get two jobs."""
    s = Settings(data_dir=tmp_path, workers=0, seed_example=False,
                 api_keys=f"acme:{_digest('key-a')},zeta:{_digest('key-b')}")
    with TestClient(create_app(s)) as c:
        ids = []
        for key in ("key-a", "key-b"):
            h = {"X-API-Key": key, "Idempotency-Key": "same"}
            body = c.post("/api/v1/bodies", files={"file": ("p.stl", plate_stl())},
                          headers=h).json()["id"]
            mps = c.post(f"/api/v1/bodies/{body}/mp-sets", json={"points": MPS},
                         headers=h).json()["id"]
            ids.append(c.post("/api/v1/jobs", json={"body_id": body, "mp_set_id": mps},
                              headers=h).json()["id"])
        assert ids[0] != ids[1]


def test_bad_key_setting_is_refused() -> None:
    """A malformed PROBEPATH_API_KEYS entry is an error naming it."""
    import pytest
    with pytest.raises(ValueError, match="tenant:sha256hex"):
        _ = Settings(api_keys="acme:short").key_tenants


def test_without_keys_the_service_listens_on_localhost_only(capsys) -> None:
    """No keys and a public host: serve binds 127.0.0.1 and says why; with keys it binds
    where asked."""
    from app.cli import main, serve_host
    assert serve_host(Settings(host="0.0.0.0")) == "127.0.0.1"
    assert "refusing to listen on 0.0.0.0" in capsys.readouterr().err
    keyed = Settings(host="0.0.0.0", api_keys=f"acme:{_digest('k')}")
    assert serve_host(keyed) == "0.0.0.0"
    assert main(["hash-key", "k"]) == 0
    assert capsys.readouterr().out.strip() == _digest("k")
