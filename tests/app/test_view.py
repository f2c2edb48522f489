"""The 3D view in headless Chromium, against a live service with a finished job."""

from __future__ import annotations

import os
import re
import shutil
import socket
import subprocess
import sys
import time
from pathlib import Path

import httpx
import pytest
from fastapi.testclient import TestClient

from app.execution import work_loop
from app.main import create_app
from app.settings import Settings
from tests.app.conftest import add_mps, upload_body

CHROMIUM = shutil.which("chromium") or shutil.which("chromium-browser")
BUNDLE = Path(__file__).resolve().parents[2] / "app/static/view.js"


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])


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
    port = _free_port()
    env = {**os.environ, "PROBEPATH_DATA_DIR": str(tmp_path / "data"), "PROBEPATH_WORKERS": "0",
           "PROBEPATH_SEED_EXAMPLE": "0", "PROBEPATH_PORT": str(port)}
    server = subprocess.Popen([sys.executable, "-m", "app.cli", "serve"], env=env,
                              stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    url = f"http://127.0.0.1:{port}/api/v1/jobs/{job}/view"
    flags = ["--headless", "--no-sandbox", "--disable-gpu", "--use-angle=swiftshader",
             "--enable-unsafe-swiftshader", "--disable-quic", "--no-first-run",
             "--disable-background-networking", "--disable-component-update", "--disable-sync",
             f"--user-data-dir={tmp_path / 'chrome'}", "--virtual-time-budget=20000",
             "--window-size=1280,800"]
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
        subprocess.run([CHROMIUM, *flags, f"--screenshot={shot}", url], capture_output=True,
                       timeout=120)
    finally:
        server.terminate()
        server.wait(20)
    tag = re.search(r"<body[^>]*>", dom)
    assert tag is not None, dom[:500]
    attrs = dict(re.findall(r'data-(\w+)="([^"]*)"', tag.group(0)))
    assert attrs.get("ready") == "1", attrs
    assert int(attrs["mps"]) == len(scene["mps"]) == 3
    assert int(attrs["legs"]) == len(scene["legs"]) > 0
    assert shot.is_file() and shot.stat().st_size > 10_000
    from PIL import Image
    img = Image.open(shot).convert("L")
    assert max(img.getextrema()) - min(img.getextrema()) > 30
