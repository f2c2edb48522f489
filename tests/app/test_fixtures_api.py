"""Fixture parts through the API: attached to a body, checked against it, planned among by
every job made afterwards, and refused (nothing stored) when they cannot be right."""

from __future__ import annotations

import io

import trimesh
from fastapi.testclient import TestClient
from sqlalchemy import create_engine, func, select

from app.jobs.execution import work_loop
from app.models import FixtureRow
from app.settings import Settings
from tests.app.conftest import add_mps, upload_body
from tests.step_files import plate_with_hole_step

PROBLEM = "application/problem+json"
JOB = {"config": {"home": [100.0, 0.0, 300.0]}, "solver": {"time_limit": 1}}


def box_stl(lo: tuple[float, float, float], hi: tuple[float, float, float]) -> bytes:
    """A closed box as STL bytes."""
    buf = io.BytesIO()
    trimesh.creation.box(bounds=[lo, hi]).export(buf, file_type="stl")
    return buf.getvalue()


# beside the plate (x 0..200, |y| <= 50, z = 0): a clamp over its edge at y = -50 and a base
# plate with a hole under it
CLAMP = box_stl((120, -70, -30), (135, -52, 25))


def _attach(client: TestClient, body: str, name: str, filename: str, data: bytes,
            **form: str) -> dict:
    r = client.post(f"/api/v1/bodies/{body}/fixtures", files={"file": (filename, data)},
                    data={"name": name, **form})
    assert r.status_code == 201, r.text
    assert r.headers["location"] == f"/api/v1/bodies/{body}/fixtures/{r.json()['id']}"
    return dict(r.json())


def _names(client: TestClient, body: str) -> list[str]:
    r = client.get(f"/api/v1/bodies/{body}/fixtures")
    assert r.status_code == 200, r.text
    return sorted(item["name"] for item in r.json()["items"])


def test_a_job_plans_among_its_bodys_fixture_and_table_and_shows_them(
        client: TestClient, settings: Settings) -> None:
    """A clamp (STL) and a base plate (STEP) attached to the plate, and a table under it:
    the job's plan replays with no contact against body or fixture, and its plan, program,
    report and view name every part."""
    body = upload_body(client)
    clamp = _attach(client, body, "clamp-1", "clamp.stl", CLAMP)
    assert clamp["triangles"] == 12 and clamp["closed"] is True
    base = _attach(client, body, "base-plate", "base.step",
                   plate_with_hole_step(100, 60, 18, 10).encode(),
                   transform='[[1,0,0,20],[0,1,0,-30],[0,0,1,-20],[0,0,0,1]]')
    assert base["closed"] is True and abs(base["bounds"][1][2] - (18.0 - 20.0)) < 1e-3
    assert _names(client, body) == ["base-plate", "clamp-1"]
    r = client.post("/api/v1/jobs", json={"body_id": body, "mp_set_id": add_mps(client, body),
                                          "table": {"z": -40.0}, **JOB})
    assert r.status_code == 202, r.text
    job = r.json()
    assert [p["name"] for p in job["scene"]["fixture"]] == ["base-plate", "clamp-1"]
    work_loop(settings, "test-worker", once=True)
    got = client.get(f"/api/v1/jobs/{job['id']}").json()
    assert got["status"] == "succeeded", got
    plan = client.get(f"/api/v1/jobs/{job['id']}/plan").json()
    assert plan["verification"]["contacts"] == []
    assert set(plan["verification"]["fixture_distance"]) == {"tip", "stem", "probe_body",
                                                             "head", "ram"}
    assert [p["digest"] for p in plan["scene"]["fixture"]] == [base["sha256"], clamp["sha256"]]
    program = client.get(f"/api/v1/jobs/{job['id']}/program.dms").text
    assert "$$ fixture part clamp-1, 12 triangles" in program
    assert f"$$   sha256 {clamp['sha256']}" in program
    assert "$$ table top z -40 mm" in program
    report = client.get(f"/api/v1/jobs/{job['id']}/report.html").text
    assert "Fixture and table" in report and "base-plate" in report
    scene = client.get(f"/api/v1/jobs/{job['id']}/scene.json").json()
    assert [f["name"] for f in scene["fixture"]] == ["base-plate", "clamp-1", "table"]
    # detaching a part leaves the finished job's scene as it was made
    assert client.delete(f"/api/v1/bodies/{body}/fixtures/{clamp['id']}").status_code == 204
    assert _names(client, body) == ["base-plate"]
    assert len(client.get(f"/api/v1/jobs/{job['id']}").json()["scene"]["fixture"]) == 2


def test_bad_fixture_parts_are_refused_naming_the_file_and_nothing_is_stored(
        client: TestClient) -> None:
    """Garbage, a part 5 m away, a part the plate runs through, a second part of one name
    and a bad unit are each a 4xx problem naming the reason; the body keeps only the one
    good part."""
    body = upload_body(client)
    _attach(client, body, "clamp-1", "clamp.stl", CLAMP)
    cases = [
        ("bad-1", "bad.stl", b"solid x\nnot a facet\n", {}, 422, "fixture bad-1"),
        ("far-1", "far.stl", box_stl((5000, 0, 0), (5010, 10, 10)), {}, 422,
         "mm from the body's box"),
        ("deep-1", "deep.stl", box_stl((40, -10, -10), (60, 10, 10)), {}, 422,
         "the body reaches"),
        ("clamp-1", "again.stl", CLAMP, {}, 409, "named 'clamp-1' already"),
        ("unit-1", "u.stl", CLAMP, {"units": "furlong"}, 422, "unknown unit"),
        ("step-1", "x.step", b"not step", {}, 422, "cannot read the STEP file"),
    ]
    for name, filename, data, form, status, reason in cases:
        r = client.post(f"/api/v1/bodies/{body}/fixtures", files={"file": (filename, data)},
                        data={"name": name, **form})
        assert r.status_code == status, (name, r.text)
        assert r.headers["content-type"] == PROBLEM and reason in r.json()["detail"], r.text
    assert _names(client, body) == ["clamp-1"]
    r = client.post("/api/v1/bodies/nope/fixtures", files={"file": ("c.stl", CLAMP)},
                    data={"name": "c"})
    assert r.status_code == 404


def test_a_table_above_the_bodys_lowest_point_is_refused_naming_the_field(
        client: TestClient) -> None:
    """The plate lies at z = 0: a table top at z = 5 would hold it inside the table."""
    body = upload_body(client)
    r = client.post("/api/v1/jobs", json={"body_id": body, "mp_set_id": add_mps(client, body),
                                          "table": {"z": 5.0}, **JOB})
    assert r.status_code == 422 and r.json()["field"] == "table.z", r.text
    r = client.post("/api/v1/jobs", json={"body_id": body, "mp_set_id": add_mps(client, body),
                                          "table": {"z": -5.0, "x": [10, 0], "y": [0, 1]},
                                          **JOB})
    assert r.status_code == 422 and r.json()["field"] == "table.x", r.text


def test_deleting_a_body_deletes_its_fixture_parts(client: TestClient,
                                                   settings: Settings) -> None:
    """The body's parts go with it; another body's stay."""
    body, other = upload_body(client), upload_body(client, "other")
    _attach(client, body, "clamp-1", "clamp.stl", CLAMP)
    _attach(client, other, "clamp-1", "clamp.stl", CLAMP)
    assert client.delete(f"/api/v1/bodies/{body}").status_code == 204
    assert client.get(f"/api/v1/bodies/{body}/fixtures").status_code == 404
    engine = create_engine(settings.sqlalchemy_url)
    with engine.connect() as c:
        left = c.scalar(select(func.count()).select_from(FixtureRow).where(
            FixtureRow.body_id == body))
    engine.dispose()
    assert left == 0 and _names(client, other) == ["clamp-1"]


def test_openapi_documents_the_fixture_routes_and_links_them_from_a_body(
        client: TestClient) -> None:
    """create, list and delete have stable ids; a new body links to them."""
    doc = client.get("/openapi.json").json()
    ids = {op["operationId"] for path in doc["paths"].values() for op in path.values()}
    assert {"create_fixture", "list_fixtures", "delete_fixture"} <= ids
    made = doc["paths"]["/api/v1/bodies"]["post"]["responses"]["201"]["links"]
    assert {"CreateFixture", "ListFixtures"} <= set(made)
    job = doc["components"]["schemas"]["JobCreate"]["properties"]
    assert "table" in job
