"""The 3D view in headless Chromium, against a live service with a finished job."""

from __future__ import annotations

import re
import shutil
import socket
import subprocess
import threading
import time
from pathlib import Path

import httpx
import pytest
import uvicorn
from fastapi.testclient import TestClient

from app.jobs.execution import work_loop
from app.main import create_app
from app.settings import Settings
from tests.app.conftest import add_mps, upload_body

CHROMIUM = shutil.which("chromium") or shutil.which("chromium-browser")
BUNDLE = Path(__file__).resolve().parents[2] / "app/static/view.js"


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])


def _view(tmp_path: Path, job: str, screenshot: bool = True
          ) -> tuple[dict[str, str], Path, str]:
    """The job's view page in headless Chromium: the body tag's data attributes, a
    screenshot (a second Chromium run, skipped when ``screenshot`` is False), and the
    page's DOM."""
    port = _free_port()
    # the service in a thread of this process (its own HTTP server on a port, as `probepath
    # serve` runs it; the served process itself is tested in test_cli and test_concurrency)
    settings = Settings(data_dir=tmp_path / "data", workers=0, seed_example=False)
    server = uvicorn.Server(uvicorn.Config(create_app(settings), host="127.0.0.1", port=port,
                                           log_level="warning"))
    serving = threading.Thread(target=server.run, daemon=True)
    serving.start()
    url = f"http://127.0.0.1:{port}/api/v1/jobs/{job}/view"
    flags = ["--headless", "--no-sandbox", "--disable-gpu", "--use-angle=swiftshader",
             "--enable-unsafe-swiftshader", "--disable-quic", "--no-first-run",
             "--disable-background-networking", "--disable-component-update", "--disable-sync",
             f"--user-data-dir={tmp_path / 'chrome'}", "--virtual-time-budget=20000",
             "--window-size=1280,800"]
    assert CHROMIUM is not None
    try:
        for _ in range(100):
            try:
                if httpx.get(f"http://127.0.0.1:{port}/healthz", timeout=1).status_code == 200:
                    break
            except httpx.HTTPError:
                time.sleep(0.2)
        dom = subprocess.run([CHROMIUM, *flags, "--dump-dom", url], capture_output=True,
                             text=True, timeout=120).stdout
        shot = tmp_path / "view.png"
        if screenshot:
            subprocess.run([CHROMIUM, *flags, f"--screenshot={shot}", url],
                           capture_output=True, timeout=120)
    finally:
        server.should_exit = True
        serving.join(20)
    tag = re.search(r"<body[^>]*>", dom)
    assert tag is not None, dom[:500]
    return dict(re.findall(r'data-(\w+)="([^"]*)"', tag.group(0))), shot, dom


@pytest.mark.skipif(CHROMIUM is None, reason="no Chromium installed")
@pytest.mark.skipif(not BUNDLE.is_file(), reason="the view bundle is not built (make web)")
def test_view_draws_every_mp_and_path_leg_and_saves_a_screenshot(tmp_path) -> None:
    """The page of a finished job loads its scene through the API; the numbers of drawn MPs
    and path legs match the plan; a screenshot is saved and is not blank."""
    s = Settings(data_dir=tmp_path / "data", workers=0, seed_example=False)
    with TestClient(create_app(s)) as c:
        body = upload_body(c)
        mps = add_mps(c, body)
        job = c.post("/api/v1/jobs", json={"body_id": body, "mp_set_id": mps,
                                           "config": {"home": [100.0, 0.0, 300.0]},
                                           "solver": {"time_limit": 1}}).json()["id"]
        work_loop(s, "w", once=True)
        scene = c.get(f"/api/v1/jobs/{job}/scene.json").json()
    attrs, shot, _ = _view(tmp_path, job)
    assert attrs.get("ready") == "1", attrs
    assert int(attrs["mps"]) == len(scene["mps"]) == 3
    assert int(attrs["legs"]) == len(scene["legs"]) > 0
    assert attrs["machines"] == ""
    # the canvas fills the scene's box, which is the window less the 360 px panel
    win_w, win_h = (int(v) for v in attrs["window"].split("x"))
    assert attrs["canvas"] == attrs["box"] == f"{win_w - 360}x{win_h}", attrs
    assert shot.is_file() and shot.stat().st_size > 10_000
    from PIL import Image
    img = Image.open(shot).convert("L")
    assert max(img.getextrema()) - min(img.getextrema()) > 30


@pytest.mark.skipif(CHROMIUM is None, reason="no Chromium installed")
@pytest.mark.skipif(not BUNDLE.is_file(), reason="the view bundle is not built (make web)")
def test_a_cells_view_draws_each_arms_path_in_its_colour(tmp_path) -> None:
    """A two-arm job's page draws both arms' legs, each machine named with its colour, and
    its panel shows the makespan."""
    from tests.app.test_cell_jobs import submit_cell_job
    s = Settings(data_dir=tmp_path / "data", workers=0, seed_example=False)
    with TestClient(create_app(s)) as c:
        job = submit_cell_job(c)
        work_loop(s, "w", once=True)
        scene = c.get(f"/api/v1/jobs/{job}/scene.json").json()
    attrs, _, dom = _view(tmp_path, job, screenshot=False)
    assert attrs.get("ready") == "1", attrs
    assert int(attrs["legs"]) == len(scene["legs"]) > 0
    assert attrs["machines"] == ",".join(f"{m['name']}:{m['colour']}"
                                         for m in scene["machines"])
    assert attrs["machines"].startswith("left:#") and ",right:#" in attrs["machines"]
    assert "Cell: makespan" in dom and "left:" in dom and "right:" in dom


NPM = shutil.which("npm")
WEB = Path(__file__).resolve().parents[2] / "web"


@pytest.mark.skipif(NPM is None, reason="npm is not installed")
def test_the_committed_view_bundle_is_what_web_src_builds(tmp_path) -> None:
    """app/static/view.js (committed, so the wheel carries it) equals a fresh build of web/
    with the locked versions: a change to web/src without a rebuild fails here."""
    work = tmp_path / "web"
    work.mkdir()
    for name in ("package.json", "package-lock.json"):
        shutil.copy(WEB / name, work / name)
    shutil.copytree(WEB / "src", work / "src")
    got = subprocess.run([str(NPM), "ci", "--no-audit", "--no-fund", "--loglevel=error"],
                         cwd=work, capture_output=True, text=True, timeout=300)
    if got.returncode != 0 and ("ENOTFOUND" in got.stderr or "EAI_AGAIN" in got.stderr):
        pytest.skip(f"the npm registry cannot be reached: {got.stderr[-300:]}")
    assert got.returncode == 0, got.stderr
    out = tmp_path / "view.js"
    built = subprocess.run([str(work / "node_modules/.bin/esbuild"), "src/view.js", "--bundle",
                            "--minify", "--format=iife", f"--outfile={out}"], cwd=work,
                           capture_output=True, text=True, timeout=120)
    assert built.returncode == 0, built.stderr
    assert out.read_bytes() == BUNDLE.read_bytes(), "app/static/view.js is stale: make web"


@pytest.mark.skipif(CHROMIUM is None, reason="no Chromium installed")
@pytest.mark.skipif(not BUNDLE.is_file(), reason="the view bundle is not built (make web)")
def test_the_view_draws_each_fixture_part_and_the_table_in_their_colours(tmp_path) -> None:
    """A job on a body with a clamp and a table: the page draws the clamp in the fixture's
    colour and the table's top in its own, beside the body."""
    from planner.report.scene import FIXTURE_COLOUR, TABLE_COLOUR
    from tests.app.test_fixtures_api import CLAMP

    s = Settings(data_dir=tmp_path / "data", workers=0, seed_example=False)
    with TestClient(create_app(s)) as c:
        body = upload_body(c)
        r = c.post(f"/api/v1/bodies/{body}/fixtures", files={"file": ("clamp.stl", CLAMP)},
                   data={"name": "clamp-1"})
        assert r.status_code == 201, r.text
        job = c.post("/api/v1/jobs", json={"body_id": body, "mp_set_id": add_mps(c, body),
                                           "config": {"home": [100.0, 0.0, 300.0]},
                                           "table": {"z": -40.0},
                                           "solver": {"time_limit": 1}}).json()["id"]
        work_loop(s, "w", once=True)
    attrs, shot, _ = _view(tmp_path, job)
    assert attrs.get("ready") == "1", attrs
    assert attrs["fixture"] == f"clamp-1:{FIXTURE_COLOUR},table:{TABLE_COLOUR}"
    assert shot.is_file() and shot.stat().st_size > 10_000
