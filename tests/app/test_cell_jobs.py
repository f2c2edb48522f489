"""A cell's job through the service: both arms' programs, one by name or all in a zip,
and the summary, report, picture and 3D scene of both, on SQLite and PostgreSQL."""

from __future__ import annotations

import io
import zipfile

import pytest
import trimesh
from fastapi.testclient import TestClient

from app.jobs.execution import work_loop
from app.settings import Settings
from tests.services import fresh_redis_url

PROBLEM = "application/problem+json"
MPS = [{"id": "L1", "type": "surface", "x": -50, "y": -150, "z": 100, "i": 0, "j": -1, "k": 0},
       {"id": "L2", "type": "surface", "x": 50, "y": -150, "z": 100, "i": 0, "j": -1, "k": 0},
       {"id": "R1", "type": "surface", "x": 0, "y": 150, "z": 100, "i": 0, "j": 1, "k": 0}]


def _box_stl() -> bytes:
    box = trimesh.creation.box(extents=(400.0, 300.0, 200.0))
    box.apply_translation((0.0, 0.0, 100.0))
    buf = io.BytesIO()
    box.export(buf, file_type="stl")
    return buf.getvalue()


def submit_cell_job(client: TestClient) -> str:
    """The box, its three MPs and a two-arm job on them (the paper's split): the job's id."""
    r = client.post("/api/v1/bodies", files={"file": ("box.stl", _box_stl())},
                    data={"name": "box", "units": "mm"})
    assert r.status_code == 201, r.text
    body = r.json()["id"]
    r = client.post(f"/api/v1/bodies/{body}/mp-sets", json={"name": "m", "points": MPS})
    assert r.status_code == 201, r.text
    r = client.post("/api/v1/jobs", json={
        "body_id": body, "mp_set_id": r.json()["id"], "solver": {"time_limit": 0.5},
        "config": {"cell": {"preset": "two-arms", "standoff": 300.0, "split": "plane"}}})
    assert r.status_code == 202, r.text
    return str(r.json()["id"])


def test_a_cell_job_serves_both_arms_programs(client: TestClient, settings: Settings) -> None:
    job = submit_cell_job(client)
    work_loop(settings, "test-worker", once=True)
    got = client.get(f"/api/v1/jobs/{job}").json()
    assert got["status"] == "succeeded", got
    # each arm's own progress, planned at the same time, each to its end
    assert got["arms"] == {"left": {"stage": "done", "progress": 1.0},
                           "right": {"stage": "done", "progress": 1.0}}

    plan = client.get(f"/api/v1/jobs/{job}/plan").json()
    (a0, a1), (b0, b1) = (m["planned"] for m in plan["machines"])
    assert max(a0, b0) < min(a1, b1), "the embedded worker planned the arms one by one"
    machines = {m["name"]: m for m in plan["machines"]}
    assert sorted(machines) == ["left", "right"]
    # the longer of the two programs, as each program's own summary gives its time
    assert plan["makespan"] == max(m["result"]["plan"]["summary"]["total_time"]
                                   for m in plan["machines"]) > 0

    left = client.get(f"/api/v1/jobs/{job}/program.dms", params={"machine": "left"})
    right = client.get(f"/api/v1/jobs/{job}/program.dms", params={"machine": "right"})
    assert left.status_code == right.status_code == 200
    assert "L1" in left.text and "L2" in left.text and "R1" not in left.text
    assert "R1" in right.text and "L1" not in right.text
    assert left.headers["content-disposition"].endswith(f'filename="probepath-{job}-left.dms"')
    idle = client.get(f"/api/v1/jobs/{job}/program.dms", params={"machine": "right"})
    assert idle.status_code == 200  # both arms have MPs here; an idle arm's is a 409
    unnamed = client.get(f"/api/v1/jobs/{job}/program.dms")
    assert unnamed.status_code == 422 and unnamed.headers["content-type"] == PROBLEM
    assert "left, right" in unnamed.json()["detail"]
    assert client.get(f"/api/v1/jobs/{job}/program.dms",
                      params={"machine": "middle"}).status_code == 404

    z = client.get(f"/api/v1/jobs/{job}/programs.zip")
    assert z.status_code == 200 and z.headers["content-type"] == "application/zip"
    with zipfile.ZipFile(io.BytesIO(z.content)) as archive:
        assert sorted(archive.namelist()) == ["left.dms", "right.dms"]
        assert archive.read("left.dms").decode() == left.text

    summary = client.get(f"/api/v1/jobs/{job}/summary").json()
    assert summary["makespan"] == plan["makespan"]
    assert [m["name"] for m in summary["machines"]] == ["left", "right"]
    assert summary["machines"][0]["comparison"][-1]["metric"] == "total inspection time (s)"
    report = client.get(f"/api/v1/jobs/{job}/report.html")
    assert report.status_code == 200 and "Makespan" in report.text
    assert report.text.count("Table 4") == 2
    picture = client.get(f"/api/v1/jobs/{job}/picture.png", params={"view": "top"})
    assert picture.status_code == 200 and picture.content[:4] == b"\x89PNG"
    scene = client.get(f"/api/v1/jobs/{job}/scene.json").json()
    assert {leg["machine"] for leg in scene["legs"]} == {"left", "right"}
    assert len({leg["colour"] for leg in scene["legs"]}) == 2
    assert [m["name"] for m in scene["machines"]] == ["left", "right"]


def test_a_one_machine_job_has_its_program_in_the_zip_and_refuses_a_machine_name(
        client: TestClient, settings: Settings) -> None:
    from tests.app.conftest import add_mps, upload_body
    body = upload_body(client)
    r = client.post("/api/v1/jobs", json={"body_id": body, "mp_set_id": add_mps(client, body),
                                          "config": {"home": [100.0, 0.0, 300.0]},
                                          "solver": {"time_limit": 0.5}})
    job = r.json()["id"]
    work_loop(settings, "test-worker", once=True)
    z = client.get(f"/api/v1/jobs/{job}/programs.zip")
    with zipfile.ZipFile(io.BytesIO(z.content)) as archive:
        assert archive.namelist() == ["program.dms"]
        assert archive.read("program.dms").decode() == client.get(
            f"/api/v1/jobs/{job}/program.dms").text
    named = client.get(f"/api/v1/jobs/{job}/program.dms", params={"machine": "left"})
    assert named.status_code == 422 and "one machine" in named.json()["detail"]


def test_a_bad_cell_in_a_job_is_refused_naming_the_field(client: TestClient) -> None:
    from tests.app.conftest import add_mps, upload_body
    body = upload_body(client)
    r = client.post("/api/v1/jobs", json={"body_id": body, "mp_set_id": add_mps(client, body),
                                          "config": {"cell": "three-arms"}})
    assert r.status_code == 422 and "config.cell" in r.text and "unknown cell preset" in r.text


@pytest.mark.slow(seconds=13)
def test_a_cell_job_runs_on_a_celery_worker(tmp_path) -> None:
    """The same cell job through Redis and a real Celery worker process."""
    import os
    import subprocess
    import sys

    import pytest

    from app.main import create_app
    from tests.app.test_workers import _redis_up, _wait
    if not _redis_up():
        pytest.skip("Redis is not reachable")
    broker = fresh_redis_url(0)
    env = {**os.environ, "PROBEPATH_DATA_DIR": str(tmp_path), "PROBEPATH_RUNNER": "celery",
           "PROBEPATH_BROKER_URL": broker, "PROBEPATH_SEED_EXAMPLE": "0"}
    s = Settings(data_dir=tmp_path, runner="celery", broker_url=broker, seed_example=False)
    with TestClient(create_app(s)) as client:
        job = submit_cell_job(client)
        worker = subprocess.Popen([sys.executable, "-m", "app.cli", "worker", "--pool=solo",
                                   "--hostname=cell@%h"], env=env, stdout=subprocess.DEVNULL,
                                  stderr=subprocess.DEVNULL)
        try:
            got = _wait(client, job, {"succeeded", "failed"}, seconds=120)
        finally:
            worker.terminate()
            worker.wait(20)
        assert got["status"] == "succeeded", got
        z = client.get(f"/api/v1/jobs/{job}/programs.zip")
        with zipfile.ZipFile(io.BytesIO(z.content)) as archive:
            assert sorted(archive.namelist()) == ["left.dms", "right.dms"]
