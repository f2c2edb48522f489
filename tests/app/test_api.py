"""The REST API through HTTP, on SQLite and PostgreSQL."""

from __future__ import annotations

import json

import pytest
from fastapi.testclient import TestClient

from app.jobs.execution import work_loop
from app.main import create_app
from app.settings import Settings
from tests.app.conftest import MPS, add_mps, plate_stl, upload_body

PROBLEM = "application/problem+json"
JOB = {"config": {"home": [100.0, 0.0, 300.0]}, "solver": {"time_limit": 1}}


def _job(client: TestClient, body: str, mps: str, key: str | None = None) -> dict:
    headers = {"Idempotency-Key": key} if key else {}
    r = client.post("/api/v1/jobs", json={"body_id": body, "mp_set_id": mps, **JOB},
                    headers=headers)
    assert r.status_code == 202, r.text
    assert r.headers["location"] == f"/api/v1/jobs/{r.json()['id']}"
    return r.json()


def test_health_and_readiness(client: TestClient) -> None:
    """/healthz answers; /readyz reports the database and the runner as up."""
    assert client.get("/healthz").json() == {"status": "ok"}
    r = client.get("/readyz")
    assert r.status_code == 200 and r.json()["database"] is True


def test_body_upload_reports_triangles_bounds_and_area(client: TestClient) -> None:
    """A mesh upload answers 201 with its id, triangle count, bounds and area."""
    body_id = upload_body(client)
    got = client.get(f"/api/v1/bodies/{body_id}").json()
    assert got["triangles"] == 4 and got["area"] == 200 * 100 + 100 * 30
    assert got["bounds"] == [[0, -50, 0], [200, 50, 30]]
    listed = client.get("/api/v1/bodies").json()
    assert listed["total"] == 1 and listed["items"][0]["id"] == body_id


def test_bad_meshes_are_refused_with_problem_json_and_nothing_stored(client: TestClient) -> None:
    """Random bytes, an unknown suffix and a bad unit are 422 problems naming the field."""
    cases = [({"file": ("x.stl", b"\x00garbage" * 20)}, {}, None),
             ({"file": ("x.step", plate_stl())}, {}, "file"),
             ({"file": ("x.stl", plate_stl())}, {"units": "furlong"}, "units"),
             ({"file": ("x.stl", plate_stl())}, {"transform": "[[1,0],[0,1]]"}, "transform")]
    for files, data, field in cases:
        r = client.post("/api/v1/bodies", files=files, data=data)
        assert r.status_code == 422, r.text
        assert r.headers["content-type"] == PROBLEM
        if field:
            assert r.json()["field"] == field
    assert client.get("/api/v1/bodies").json()["total"] == 0


def test_gltf_with_external_buffers_is_refused_and_glb_or_embedded_gltf_is_stored(
        client: TestClient) -> None:
    """A .gltf upload whose buffers are separate .bin files is a 422 naming them and
    stores nothing; the same mesh as .glb or as a .gltf with embedded buffers is stored."""
    import trimesh
    from trimesh.exchange.gltf import export_gltf

    from tests.scenes import plate_with_wall
    plate = plate_with_wall(30.0)
    mesh = trimesh.Trimesh(plate.vertices, plate.faces)
    split = mesh.export(file_type="gltf")
    r = client.post("/api/v1/bodies", files={"file": ("plate.gltf", split["model.gltf"])})
    assert r.status_code == 422 and r.headers["content-type"] == PROBLEM
    assert r.json()["field"] == "file"
    assert "references external buffers ('gltf_buffer_0.bin', 'gltf_buffer_1.bin')" in (
        r.json()["detail"])
    assert "upload a .glb or a .gltf with embedded buffers" in r.json()["detail"]
    assert client.get("/api/v1/bodies").json()["total"] == 0
    embedded = export_gltf(trimesh.Scene(mesh), embed_buffers=True)["model.gltf"]
    for name, data in [("plate.glb", mesh.export(file_type="glb")), ("plate.gltf", embedded)]:
        r = client.post("/api/v1/bodies", files={"file": (name, data)})
        assert r.status_code == 201, r.text
        assert r.json()["triangles"] == 4 and r.json()["bounds"] == [[0, -50, 0], [200, 50, 30]]
    assert client.get("/api/v1/bodies").json()["total"] == 2


def test_upload_over_the_limit_is_413(tmp_path) -> None:
    """The size limit is counted on the stream and answered with 413."""
    from app.main import create_app
    s = Settings(data_dir=tmp_path, workers=0, seed_example=False, max_upload_bytes=100)
    with TestClient(create_app(s)) as c:
        r = c.post("/api/v1/bodies", files={"file": ("x.stl", plate_stl())})
        assert r.status_code == 413 and "limit" in r.json()["detail"]


def test_mp_set_errors_name_the_row_and_field_and_store_nothing(client: TestClient) -> None:
    """A zero normal in row 1 is a 422 naming mps[1] and the MP; no set is stored."""
    body = upload_body(client)
    bad = [MPS[0], {**MPS[1], "i": 0, "j": 0, "k": 0}]
    r = client.post(f"/api/v1/bodies/{body}/mp-sets", json={"name": "m", "points": bad})
    assert r.status_code == 422 and "mps[1]" in r.json()["field"] and "'B'" in r.json()["detail"]
    assert client.get(f"/api/v1/bodies/{body}/mp-sets").json()["total"] == 0


def test_timestamps_are_rfc3339_in_utc_on_every_database(client: TestClient) -> None:
    """created_at carries its offset (UTC) in the POST answer and in a later GET alike, and
    both name the same instant (SQLite keeps no offset; the model puts it back)."""
    from datetime import UTC, datetime

    r = client.post("/api/v1/bodies", files={"file": ("p.stl", plate_stl())})
    posted = r.json()["created_at"]
    got = client.get(f"/api/v1/bodies/{r.json()['id']}").json()["created_at"]
    for text in (posted, got):
        stamp = datetime.fromisoformat(text)
        assert stamp.utcoffset() is not None and stamp.utcoffset().total_seconds() == 0, text
    assert datetime.fromisoformat(posted) == datetime.fromisoformat(got)
    assert abs((datetime.now(UTC) - datetime.fromisoformat(got)).total_seconds()) < 60


def test_an_empty_mp_list_is_refused_as_the_schema_says(client: TestClient) -> None:
    """The OpenAPI schema says points has at least one item, and an empty list is a 422
    naming points; nothing is stored."""
    post = client.get("/openapi.json").json()["paths"]["/api/v1/bodies/{body_id}/mp-sets"]
    schema = post["post"]["requestBody"]["content"]["application/json"]["schema"]
    assert schema["properties"]["points"]["minItems"] == 1
    body = upload_body(client)
    r = client.post(f"/api/v1/bodies/{body}/mp-sets", json={"name": "m", "points": []})
    assert r.status_code == 422 and "points" in r.json()["field"]
    assert client.get(f"/api/v1/bodies/{body}/mp-sets").json()["total"] == 0


def test_a_json_mp_set_over_the_byte_limit_is_413_without_being_read_whole(
        settings: Settings) -> None:
    """With a 2 kB limit, a JSON MP set of 10 kB is refused with 413 naming the body, whether
    Content-Length says so or the body is streamed without one."""
    s = settings.model_copy(update={"max_json_bytes": 2048})
    with TestClient(create_app(s)) as c:
        big = json.dumps({"name": "m", "points": [MPS[0]] * 60}).encode()
        assert len(big) > 2048
        r = c.post("/api/v1/bodies/any/mp-sets", content=big,
                   headers={"content-type": "application/json"})
        assert r.status_code == 413 and r.json()["field"] == "body"

        def chunks():
            for k in range(0, len(big), 512):
                yield big[k:k + 512]
        r = c.post("/api/v1/bodies/any/mp-sets", content=chunks(),
                   headers={"content-type": "application/json"})
        assert r.status_code == 413 and "limit of 2048 bytes" in r.json()["detail"]


def test_mp_set_from_json_and_csv_is_returned_as_stored(client: TestClient) -> None:
    """MPs posted as JSON or uploaded as CSV come back as stored (normals normalised)."""
    body = upload_body(client)
    mps = add_mps(client, body)
    got = client.get(f"/api/v1/mp-sets/{mps}").json()
    assert [p["id"] for p in got["points"]] == ["A", "B", "H"]
    assert got["points"][2]["diameter"] == 8
    csv = "id,type,x,y,z,i,j,k,diameter\nS1,surface,10,0,0,0,0,2,\nH1,hole,20,0,0,0,0,1,6\n"
    r = client.post(f"/api/v1/bodies/{body}/mp-sets", files={"file": ("m.csv", csv.encode())},
                    data={"name": "from csv"})
    assert r.status_code == 201, r.text
    got = client.get(f"/api/v1/mp-sets/{r.json()['id']}").json()
    assert got["points"][0]["k"] == 1.0 and got["name"] == "from csv"


@pytest.mark.slow
def test_job_runs_to_success_with_plan_and_summary(client: TestClient,
                                                   settings: Settings) -> None:
    """A job is queued (202), run by a worker, and then serves its plan and summary."""
    body, mps = upload_body(client), None
    mps = add_mps(client, body)
    job = _job(client, body, mps)
    assert job["status"] == "queued"
    assert client.get(f"/api/v1/jobs/{job['id']}/plan").status_code == 409
    work_loop(settings, "test-worker", once=True)
    got = client.get(f"/api/v1/jobs/{job['id']}").json()
    assert got["status"] == "succeeded" and got["progress"] == 1.0, got
    plan = client.get(f"/api/v1/jobs/{job['id']}/plan").json()
    assert sorted(plan["plan"]["sequence"]) == ["A", "B", "H"]
    summary = client.get(f"/api/v1/jobs/{job['id']}/summary").json()
    assert summary["comparison"][-1]["metric"] == "total inspection time (s)"
    r = client.get(f"/api/v1/jobs/{job['id']}/program.dms")
    assert r.status_code == 200 and r.text.startswith("DMISMN/")
    assert r.headers["content-type"].startswith("text/plain")
    assert "filename=" in r.headers["content-disposition"]
    r = client.get(f"/api/v1/jobs/{job['id']}/report.html")
    assert r.status_code == 200 and "Table 4" in r.text
    r = client.get(f"/api/v1/jobs/{job['id']}/picture.png", params={"view": "top"})
    assert r.status_code == 200 and r.content[:8] == b"\x89PNG\r\n\x1a\n"


def test_a_report_is_rendered_once_and_deleted_with_its_body(client: TestClient,
                                                             settings: Settings,
                                                             monkeypatch) -> None:
    """report.html and the pictures of a finished job are rendered on the first request and
    served from the data folder afterwards (the renderer is not called again); deleting the
    body removes them."""
    import planner.report.html as html

    body = upload_body(client)
    job = _job(client, body, add_mps(client, body))["id"]
    work_loop(settings, "test-worker", once=True)
    calls: list[str] = []
    real = html.report_html
    monkeypatch.setattr(html, "report_html", lambda *a, **k: calls.append("r") or real(*a, **k))
    first = client.get(f"/api/v1/jobs/{job}/report.html")
    second = client.get(f"/api/v1/jobs/{job}/report.html")
    assert first.status_code == second.status_code == 200 and first.text == second.text
    assert calls == ["r"]
    client.get(f"/api/v1/jobs/{job}/picture.png", params={"view": "iso"})
    folder = settings.data_dir / "artifacts" / job
    assert sorted(p.name for p in folder.iterdir()) == ["iso.png", "report.html"]
    assert client.delete(f"/api/v1/bodies/{body}").status_code == 204
    assert not folder.exists()


def test_idempotency_key_returns_the_same_job(client: TestClient) -> None:
    """Resubmitting with one Idempotency-Key gives the same job, not a new one."""
    body = upload_body(client)
    mps = add_mps(client, body)
    a = _job(client, body, mps, key="abc")
    b = _job(client, body, mps, key="abc")
    assert a["id"] == b["id"]
    assert client.get("/api/v1/jobs").json()["total"] == 1


def test_bad_job_requests_name_the_field(client: TestClient) -> None:
    """A negative speed, an unknown body and an unknown solver are refused by field."""
    body = upload_body(client)
    mps = add_mps(client, body)
    r = client.post("/api/v1/jobs", json={"body_id": body, "mp_set_id": mps,
                                          "config": {"speed": -1}})
    assert r.status_code == 422 and r.json()["field"] == "config.speed"
    r = client.post("/api/v1/jobs", json={"body_id": "nope", "mp_set_id": mps})
    assert r.status_code == 404 and r.json()["field"] == "body_id"
    r = client.post("/api/v1/jobs", json={"body_id": body, "mp_set_id": mps,
                                          "solver": {"name": "lkh"}})
    assert r.status_code == 422 and "solver" in r.json()["field"]


def test_a_job_whose_budgets_outlast_the_wall_clock_limit_is_refused_naming_time_limit(
        client: TestClient) -> None:
    """Under the default one-hour limit of a job: joint orientations give 3.5 times the
    time limit (the solve, twice that for the joint search, half for the polish) plus 30 s
    of bounds, so 1,021 s is refused naming solver.time_limit and saying 1,020 s, and no
    job is stored; 1,020 s is queued, and 3,570 s with fixed orientations. A balanced
    cell's three splits (the default, assigned cell plans one) and a comparison of four
    solvers count too, and the most the refusal names is itself accepted."""
    body = upload_body(client)
    mps = add_mps(client, body)

    def post(time_limit: float, config: dict | None = None, **solver: float):
        return client.post("/api/v1/jobs", json={
            "body_id": body, "mp_set_id": mps, "config": config or {},
            "solver": {"time_limit": time_limit, **solver}})

    r = post(1021)
    assert r.status_code == 422 and r.json()["field"] == "solver.time_limit"
    assert "give at most 1020 s" in r.json()["detail"]
    assert "PROBEPATH_JOB_TIME_LIMIT" in r.json()["detail"]
    assert client.get("/api/v1/jobs").json()["total"] == 0
    assert post(1020).status_code == 202
    assert post(3570, {"orientations": "fixed"}).status_code == 202
    assert post(3571, {"orientations": "fixed"}).status_code == 422
    # (3600 - 3 * 30) / (3 * 3.5) = 334.2857... s for the balanced cell's three splits
    balanced = {"cell": {"preset": "two-arms", "split": "balanced"}}
    r = post(335, balanced)
    assert r.status_code == 422 and "give at most 334.28 s" in r.json()["detail"]
    assert post(334.28, balanced).status_code == 202
    assert post(1021, {"cell": "two-arms"}).status_code == 422  # assigned: one split
    # (3600 - 30 - 4 * 600) / 3.5 = 334.2857... s beside a comparison of 600 s a solver
    r = post(335, compare_seconds=600)
    assert r.status_code == 422 and "give at most 334.28 s" in r.json()["detail"]
    assert post(334.28, compare_seconds=600).status_code == 202
    assert client.get("/api/v1/jobs").json()["total"] == 4


def test_cancel_a_queued_job_and_filter_by_status(client: TestClient) -> None:
    """Cancelling a queued job ends it at once; the list filters by status."""
    body = upload_body(client)
    mps = add_mps(client, body)
    job = _job(client, body, mps)
    r = client.post(f"/api/v1/jobs/{job['id']}/cancel")
    assert r.json()["status"] == "cancelled"
    assert client.get("/api/v1/jobs", params={"status": "cancelled"}).json()["total"] == 1
    assert client.get("/api/v1/jobs", params={"status": "queued"}).json()["total"] == 0
    assert client.get("/api/v1/jobs", params={"limit": 500}).status_code == 422


def test_body_in_use_cannot_be_deleted(client: TestClient, settings: Settings) -> None:
    """DELETE answers 409 while a job is queued on the body, 204 once it has ended."""
    body = upload_body(client)
    mps = add_mps(client, body)
    _job(client, body, mps)
    r = client.delete(f"/api/v1/bodies/{body}")
    assert r.status_code == 409 and r.headers["content-type"] == PROBLEM
    work_loop(settings, "w", once=True)
    assert client.delete(f"/api/v1/bodies/{body}").status_code == 204
    assert client.get(f"/api/v1/bodies/{body}").status_code == 404


def test_openapi_lists_every_route_with_stable_ids_and_problems(client: TestClient) -> None:
    """The OpenAPI document has the operation ids and declares the problem responses."""
    doc = client.get("/openapi.json").json()
    ids = {op["operationId"] for path in doc["paths"].values() for op in path.values()}
    assert {"create_body", "list_bodies", "get_body", "delete_body", "create_mp_set",
            "list_mp_sets", "get_mp_set", "create_job", "list_jobs", "get_job", "cancel_job",
            "get_job_plan", "get_job_summary", "healthz", "readyz"} <= ids
    assert "409" in doc["paths"]["/api/v1/bodies/{body_id}"]["delete"]["responses"]


def test_readyz_is_503_when_the_database_is_unreachable(client: TestClient) -> None:
    """With the database gone, /readyz answers 503 (and /healthz still 200)."""
    from app.db import Database
    app = client.app
    saved = app.state.db  # type: ignore[attr-defined]
    app.state.db = Database("postgresql+psycopg://nobody@127.0.0.1:1/none"  # type: ignore[attr-defined]
                            "?connect_timeout=1")
    try:
        r = client.get("/readyz")
        assert r.status_code == 503 and r.json()["database"] is False
        assert client.get("/healthz").status_code == 200
    finally:
        app.state.db = saved  # type: ignore[attr-defined]


def test_mp_uploads_report_rows_keep_valid_and_read_qif(client: TestClient) -> None:
    """A CSV with a bad row is refused naming the line unless keep_valid; the template
    downloads and imports (on a body where its MPs lie); a QIF plan of another part is read
    and refused because its MPs lie far outside this body."""
    body = upload_body(client)
    csv = "id,type,x,y,z,i,j,k\nS1,surface,0,0,0,0,0,1\nS2,surface,x,0,0,0,0,1\n"
    url = f"/api/v1/bodies/{body}/mp-sets"
    r = client.post(url, files={"file": ("m.csv", csv.encode())})
    assert r.status_code == 422 and "line 3" in r.json()["detail"]
    r = client.post(url, params={"keep_valid": "true"}, files={"file": ("m.csv", csv.encode())})
    assert r.status_code == 201 and r.json()["count"] == 1
    template = client.get("/api/v1/mp-sets/template.csv")
    assert template.headers["content-type"].startswith("text/csv")
    from planner.example import example_body
    big = client.post("/api/v1/bodies", files={"file": ("side.stl", _stl(example_body()[0]))})
    r = client.post(f"/api/v1/bodies/{big.json()['id']}/mp-sets",
                    files={"file": ("t.csv", template.content)})
    assert r.status_code == 201 and r.json()["count"] == 6
    from tests.planner.io.test_mpimport import QIF
    if QIF.is_file():
        r = client.post(url, files={"file": ("plan.QIF", QIF.read_bytes())})
        assert r.status_code == 422 and "outside the body" in r.json()["detail"]


def _stl(body) -> bytes:
    import io

    import trimesh
    buf = io.BytesIO()
    trimesh.Trimesh(body.vertices, body.faces).export(buf, file_type="stl")
    return buf.getvalue()


def test_hostile_meshes_and_limits_are_4xx_and_change_nothing(tmp_path) -> None:
    """Truncated and huge-coordinate meshes are 422; triangle and MP count limits are 413
    naming the limit; a file name with a path never reaches the file system; nothing
    already stored changes."""
    import io

    import numpy as np
    import trimesh

    from app.main import create_app
    from app.settings import Settings
    s = Settings(data_dir=tmp_path / "d", workers=0, seed_example=False, max_triangles=3,
                 max_mps=2)
    with TestClient(create_app(s)) as c:
        stl = plate_stl()
        r = c.post("/api/v1/bodies", files={"file": ("x.stl", stl[:100])})
        assert r.status_code == 422
        buf = io.BytesIO()
        trimesh.Trimesh(np.array([[0, 0, 0], [1e9, 0, 0], [0, 1, 0]]), [[0, 1, 2]]).export(
            buf, file_type="stl")
        r = c.post("/api/v1/bodies", files={"file": ("x.stl", buf.getvalue())})
        assert r.status_code == 422 and "units" in r.json()["detail"]
        r = c.post("/api/v1/bodies", files={"file": ("../../evil.stl", stl)})
        assert r.status_code == 413 and "limit is 3" in r.json()["detail"]
        assert not (tmp_path / "evil.stl").exists()
        assert c.get("/api/v1/bodies").json()["total"] == 0
    s = s.model_copy(update={"max_triangles": 100})
    with TestClient(create_app(s)) as c:
        r = c.post("/api/v1/bodies", files={"file": ("../../evil.stl", plate_stl())})
        assert r.status_code == 201
        assert not (tmp_path / "evil.stl").exists() and not (tmp_path / "d" / "evil.stl").exists()
        body = r.json()["id"]
        r = c.post(f"/api/v1/bodies/{body}/mp-sets", json={"points": MPS})
        assert r.status_code == 413 and "limit is 2" in r.json()["detail"]
        assert c.get(f"/api/v1/bodies/{body}").json()["triangles"] == 4


def test_a_job_whose_commit_fails_gets_a_5xx_problem_and_is_never_enqueued(
        client: TestClient, monkeypatch) -> None:
    """The route commits before it tells the runner: a refused commit answers 500
    problem+json, no job row remains and the runner heard nothing."""
    from sqlalchemy.exc import InternalError
    from sqlalchemy.orm import Session

    body = upload_body(client)
    mps = add_mps(client, body)
    told: list[str] = []
    monkeypatch.setattr(client.app.state.runner, "submit", told.append)  # type: ignore[attr-defined]

    def refuse(self: Session) -> None:
        raise InternalError("COMMIT", {}, Exception("could not serialize access"))

    monkeypatch.setattr(Session, "commit", refuse)
    r = client.post("/api/v1/jobs", json={"body_id": body, "mp_set_id": mps,
                                          "config": {"home": [100.0, 0.0, 300.0]}})
    monkeypatch.undo()
    assert r.status_code == 500 and r.headers["content-type"] == "application/problem+json"
    assert "nothing was stored" in r.json()["detail"]
    assert told == []
    assert client.get("/api/v1/jobs").json()["total"] == 0


def test_every_request_body_has_a_byte_limit(tmp_path) -> None:
    """A job request over PROBEPATH_MAX_JSON_BYTES gets 413 naming the body, whether its
    Content-Length says so or it arrives chunked without one (counted as it comes); one
    under the limit is read as usual."""
    s = Settings(data_dir=tmp_path, workers=0, seed_example=False, max_json_bytes=2000)
    big = json.dumps({"body_id": "b", "mp_set_id": "m", "config": {"pad": "x" * 5000}})
    with TestClient(create_app(s)) as client:
        r = client.post("/api/v1/jobs", content=big, headers={"content-type": "application/json"})
        assert r.status_code == 413 and r.headers["content-type"] == "application/problem+json"
        assert r.json()["field"] == "body" and "2000 bytes" in r.json()["detail"]

        def chunks():  # type: ignore[no-untyped-def]
            for k in range(0, len(big), 500):
                yield big[k:k + 500].encode()

        r = client.post("/api/v1/jobs", content=chunks(),
                        headers={"content-type": "application/json"})
        assert r.status_code == 413 and r.json()["field"] == "body"
        r = client.post("/api/v1/jobs", json={"body_id": "b", "mp_set_id": "m"})
        assert r.status_code == 404  # read, then refused for what it says


def test_a_job_keeps_its_whole_configuration_as_resolved_when_it_was_made(
        client: TestClient, settings: Settings) -> None:
    """The stored job holds every field of the plan configuration, not only those the request
    gave (home), so a later release's defaults cannot change its program or plan: the sheet,
    the openings model and the touch depth are there with today's values, and they load back
    to the same configuration."""
    from sqlalchemy import create_engine, text

    from planner.config import PlanConfig

    body = upload_body(client)
    job = _job(client, body, add_mps(client, body))
    engine = create_engine(settings.sqlalchemy_url)
    try:
        with engine.connect() as c:
            raw = c.execute(text("SELECT config FROM jobs WHERE id = :id"),
                            {"id": job["id"]}).scalar_one()
    finally:
        engine.dispose()
    stored = json.loads(raw) if isinstance(raw, str) else raw
    assert stored["home"] == [100.0, 0.0, 300.0]
    assert (stored["sheet_thickness"], stored["openings"], stored["touch_depth"]) == (
        1.0, "modelled", 2.0)
    assert PlanConfig.from_dict(stored) == PlanConfig(home=(100.0, 0.0, 300.0))


def test_a_30_mb_json_mp_set_is_413_with_default_settings_and_uploads_keep_their_limit(
        client: TestClient) -> None:
    """JSON bodies have their own limit (8 MiB by default), far below the mesh uploads'
    200 MB: a 30 MB JSON MP set is refused unread, naming the JSON body; nothing is stored."""
    body = upload_body(client)
    points = [{**MPS[0], "id": f"P{k:07d}", "note": "x" * 200} for k in range(130_000)]
    big = json.dumps({"name": "big", "points": points})
    assert len(big) > 30_000_000
    r = client.post(f"/api/v1/bodies/{body}/mp-sets", content=big,
                    headers={"content-type": "application/json"})
    assert r.status_code == 413 and r.headers["content-type"] == PROBLEM, r.text
    assert "the JSON body" in r.json()["detail"] and "8388608 bytes" in r.json()["detail"]
    assert client.get(f"/api/v1/bodies/{body}/mp-sets").json()["total"] == 0


def test_an_mp_file_with_a_stray_carriage_return_is_a_4xx_naming_the_field(
        client: TestClient) -> None:
    """The fuzzer's `w\\r*` upload (a 500 before: csv.Error escaped) is refused with 422
    naming the CSV header; nothing is stored."""
    body = upload_body(client)
    r = client.post(f"/api/v1/bodies/{body}/mp-sets", files={"file": ("m.csv", b"w\r*")},
                    data={"name": "m"})
    assert r.status_code == 422 and r.headers["content-type"] == PROBLEM, r.text
    assert "missing column" in r.json()["detail"]
    assert client.get(f"/api/v1/bodies/{body}/mp-sets").json()["total"] == 0


def test_a_jobs_config_is_a_typed_plan_config_in_the_openapi_and_stored_whole(
        client: TestClient) -> None:
    """The OpenAPI document shows PlanConfig's fields under the job's config; a job made with
    two of them stores and shows every field as resolved then, and a wrong type is a 422
    naming the field."""
    doc = client.get("/openapi.json").json()
    ref = doc["components"]["schemas"]["JobCreate"]["properties"]["config"]
    name = (ref.get("$ref") or ref["allOf"][0]["$ref"]).rsplit("/", 1)[1]
    fields = doc["components"]["schemas"][name]["properties"]
    assert {"clearance", "speed", "home", "orientations", "cell"} <= set(fields)
    body = upload_body(client)
    mps = add_mps(client, body)
    job = _job(client, body, mps)
    stored = client.get(f"/api/v1/jobs/{job['id']}").json()
    assert stored["config"]["home"] == [100.0, 0.0, 300.0]
    assert stored["config"]["clearance"] == 4.0 and stored["config"]["node_spacing"] == 4.0
    assert stored["solver"]["time_limit"] == 1
    r = client.post("/api/v1/jobs", json={"body_id": body, "mp_set_id": mps,
                                          "config": {"clearance": "wide"}})
    assert r.status_code == 422 and r.json()["field"] == "config.clearance", r.text
