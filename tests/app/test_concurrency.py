"""Real concurrency against a served process: parallel clients, parallel claimers."""

from __future__ import annotations

import multiprocessing as mp
import os
import socket
import subprocess
import sys
import threading
import time
from collections.abc import Iterator
from concurrent.futures import ThreadPoolExecutor

import httpx
import pytest

from tests.app.claimers import claim_all
from tests.app.conftest import MPS, PG_URL, _postgres_up, _reset_postgres, plate_stl

pytestmark = pytest.mark.slow  # all first, together: one server per database for the module

JOB = {"config": {"home": [100.0, 0.0, 300.0]}, "solver": {"time_limit": 1}}


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])


@pytest.fixture(scope="module", params=["sqlite", "postgresql"])
def served(request: pytest.FixtureRequest,
           tmp_path_factory: pytest.TempPathFactory) -> Iterator[tuple[str, str]]:
    """(API base URL, database URL) of a `probepath serve` process with no workers, one per
    database for the module's tests (each test makes its own body; a process takes seconds
    to start)."""
    tmp_path = tmp_path_factory.mktemp("served")
    url = f"sqlite:///{tmp_path / 'probepath.db'}"
    if request.param == "postgresql":
        if not _postgres_up():
            pytest.skip("PostgreSQL is not reachable on 127.0.0.1:5432")
        _reset_postgres()
        url = PG_URL
    port = _free_port()
    env = {**os.environ, "PROBEPATH_DATA_DIR": str(tmp_path), "PROBEPATH_WORKERS": "0",
           "PROBEPATH_SEED_EXAMPLE": "0", "PROBEPATH_PORT": str(port),
           "PROBEPATH_DATABASE_URL": url,
           # these tests pin idempotency and visibility, not overload (tests/app/
           # test_overload.py): a request may wait for a connection as long as it takes
           "PROBEPATH_QUEUE_SECONDS": "30"}
    server = subprocess.Popen([sys.executable, "-m", "app.cli", "serve"], env=env,
                              stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    base = f"http://127.0.0.1:{port}"
    try:
        for _ in range(200):
            try:
                if httpx.get(f"{base}/readyz", timeout=1).status_code == 200:
                    break
            except httpx.HTTPError:
                pass
            time.sleep(0.1)
        yield f"{base}/api/v1", url
    finally:
        server.terminate()
        server.wait(timeout=30)


def _body_and_mps(api: str) -> dict[str, str]:
    body = httpx.post(f"{api}/bodies", files={"file": ("plate.stl", plate_stl())},
                      data={"units": "mm"}, timeout=30).json()["id"]
    mps = httpx.post(f"{api}/bodies/{body}/mp-sets", json={"name": "m", "points": MPS},
                     timeout=30).json()["id"]
    return {"body_id": body, "mp_set_id": mps}


def _together(n: int, call) -> list:  # type: ignore[no-untyped-def]
    """``call()`` from n threads released at the same moment, each on its own connection."""
    gate = threading.Barrier(n)

    def one(_: int):  # type: ignore[no-untyped-def]
        with httpx.Client(timeout=60) as client:
            gate.wait()
            return call(client)

    with ThreadPoolExecutor(n) as pool:
        return list(pool.map(one, range(n)))


def test_concurrent_posts_with_one_idempotency_key_get_one_job_and_no_5xx(served) -> None:
    api, _ = served
    ids = _body_and_mps(api)
    before = httpx.get(f"{api}/jobs", timeout=30).json()["total"]
    replies = _together(20, lambda c: c.post(f"{api}/jobs", json={**ids, **JOB},
                                             headers={"Idempotency-Key": "same-key"}))
    assert [r.status_code for r in replies if r.status_code >= 500] == []
    assert {r.status_code for r in replies} <= {200, 202}
    assert len({r.json()["id"] for r in replies}) == 1
    listed = httpx.get(f"{api}/jobs", timeout=30).json()
    assert listed["total"] == before + 1


def test_a_job_is_visible_on_another_connection_when_its_202_arrives(served) -> None:
    api, _ = served
    ids = _body_and_mps(api)

    def post_then_look(client: httpx.Client) -> tuple[int, int]:
        r = client.post(f"{api}/jobs", json={**ids, **JOB})
        with httpx.Client(timeout=60) as other:  # a new connection, not the poster's
            seen = other.get(f"{api}/jobs/{r.json()['id']}")
        return r.status_code, seen.status_code

    assert _together(10, post_then_look) == [(202, 200)] * 10


def test_parallel_claimer_processes_never_claim_one_job_twice(served) -> None:
    api, db_url = served
    ids = _body_and_mps(api)
    jobs = {httpx.post(f"{api}/jobs", json={**ids, **JOB}, timeout=30).json()["id"]
            for _ in range(24)}
    ctx = mp.get_context("spawn")
    gate, out = ctx.Barrier(4), ctx.Queue()
    claimers = [ctx.Process(target=claim_all, args=(db_url, f"w{k}", gate, out))
                for k in range(4)]
    for claimer in claimers:
        claimer.start()
    per_worker = [out.get(timeout=300)[1] for _ in claimers]
    for claimer in claimers:
        claimer.join(timeout=30)
    claimed = [j for got in per_worker for j in got]  # with the module's earlier jobs
    assert len(claimed) == len(set(claimed)), "a job was claimed twice"
    assert jobs <= set(claimed), "a job was not claimed"
    assert sum(1 for got in per_worker if got) >= 2, "the claimers did not overlap"


def _big_stl(triangles: int = 250_000) -> bytes:
    """A wavy sheet of about ``triangles`` triangles, as binary STL."""
    import io

    import numpy as np
    import trimesh
    side = int((triangles / 2) ** 0.5) + 2
    u, v = np.meshgrid(np.linspace(0, 2000, side), np.linspace(0, 1000, side))
    verts = np.column_stack([u.ravel(), v.ravel(), (20 * np.sin(u / 90) * np.cos(v / 70)).ravel()])
    k = np.arange(side * side).reshape(side, side)[:-1, :-1].ravel()
    faces = np.vstack([np.column_stack([k, k + 1, k + side]),
                       np.column_stack([k + 1, k + side + 1, k + side])])
    buf = io.BytesIO()
    trimesh.Trimesh(verts, faces, process=False).export(buf, file_type="stl")
    return buf.getvalue()


def _slowest_healthz_during_upload(api: str, data: bytes, name: str) -> tuple[float, int]:
    """(slowest /healthz answer in seconds, polls) while ``data`` is uploaded as a body."""
    done: list[httpx.Response] = []
    upload = threading.Thread(target=lambda: done.append(httpx.post(
        f"{api}/bodies", files={"file": (f"{name}.stl", data)},
        data={"units": "mm", "name": name}, timeout=300)))
    health = api.removesuffix("/api/v1") + "/healthz"
    slowest, polls = 0.0, 0
    upload.start()
    with httpx.Client(timeout=10) as client:
        while upload.is_alive():
            t = time.monotonic()
            assert client.get(health).status_code == 200
            slowest, polls = max(slowest, time.monotonic() - t), polls + 1
            time.sleep(0.02)
    upload.join()
    assert done[0].status_code == 201, done[0].text
    assert done[0].json()["triangles"] >= 250_000
    assert polls >= 10, "the upload ended before /healthz was asked often enough"
    return slowest, polls


def test_healthz_answers_within_a_quarter_second_while_a_big_body_is_parsed(served) -> None:
    """Parsing a 250k-triangle upload runs out of the service's interpreter: /healthz keeps
    answering. Parsed in a thread of the service instead, one GIL-holding stretch of the
    parse stalls /healthz for 0.45-0.85 s on this machine (measured by swapping the parser
    for ``load_body``), so the bound is 0.25 s; on two shared cores one stall of the
    scheduler can exceed it, so a second upload gets the same chance, and a parse that
    blocks fails both."""
    api, db_url = served
    if not db_url.startswith("sqlite"):
        pytest.skip("one database is enough: the event loop is the same")
    data = _big_stl()
    tries = []
    for k in range(2):
        slowest, polls = _slowest_healthz_during_upload(api, data, f"big-{k}")
        print(f"upload {k}: slowest /healthz {slowest:.3f} s over {polls} polls")
        tries.append(round(slowest, 3))
        if slowest < 0.25:
            break
    assert min(tries) < 0.25, f"/healthz took {tries} s (slowest per upload) during the uploads"


def test_parallel_uploads_of_one_fixture_name_store_one_part(served: tuple[str, str]) -> None:
    """Eight clients attach a part of one name to one body at once: one is stored (201),
    the others get 409 naming the field, and the body lists one part."""
    from tests.app.test_fixtures_api import CLAMP

    api, _ = served
    body = httpx.post(f"{api}/bodies", files={"file": ("plate.stl", plate_stl())},
                      data={"name": "plate"}, timeout=60).json()["id"]

    def attach(_: int) -> httpx.Response:
        return httpx.post(f"{api}/bodies/{body}/fixtures", files={"file": ("c.stl", CLAMP)},
                          data={"name": "clamp-1"}, timeout=120)

    with ThreadPoolExecutor(8) as pool:
        answers = list(pool.map(attach, range(8)))
    codes = sorted(r.status_code for r in answers)
    assert codes == [201] + [409] * 7, [r.text for r in answers]
    assert all(r.json()["field"] == "name" for r in answers if r.status_code == 409)
    listed = httpx.get(f"{api}/bodies/{body}/fixtures", timeout=30).json()
    assert [p["name"] for p in listed["items"]] == ["clamp-1"]


def test_a_hundred_simultaneous_status_reads_with_the_default_pool_never_stall_or_500(
        served: tuple[str, str]) -> None:
    """A hundred clients read one job's status at once, with the default pool and threads:
    each is answered within 5 s, 200 or 503 with Retry-After, and /healthz right after
    within half a second. (Before the admission, more waiting readers than route
    threads stood the service still until the pool's timeout: 30 s, then 500s.)"""
    api, _ = served
    ids = _body_and_mps(api)
    job = httpx.post(f"{api}/jobs", json={**ids, **JOB}, timeout=30).json()["id"]

    def read(client: httpx.Client) -> tuple[int, str | None, float]:
        t0 = time.monotonic()
        try:
            r = client.get(f"{api}/jobs/{job}", timeout=10)
        except httpx.TimeoutException:
            return 0, None, time.monotonic() - t0
        return r.status_code, r.headers.get("retry-after"), time.monotonic() - t0

    for _ in range(2):
        answers = _together(100, read)
        t0 = time.monotonic()
        assert httpx.get(api.removesuffix("/api/v1") + "/healthz", timeout=5).status_code == 200
        healthz = time.monotonic() - t0
        assert {s for s, _, _ in answers} <= {200, 503}, sorted(answers)[:5]
        assert all(retry for s, retry, _ in answers if s == 503)
        assert any(s == 200 for s, _, _ in answers)
        assert max(t for _, _, t in answers) < 5.0
        assert healthz < 0.5
