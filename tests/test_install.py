"""The wheel as users install it: alone it plans the example; with the service extra it serves."""

from __future__ import annotations

import json
import os
import shutil
import socket
import subprocess
import sys
import time
import venv
from pathlib import Path

import httpx
import pytest

ROOT = Path(__file__).resolve().parents[1]
# the versions CI tested: the wheel's own requirements are ranges, the environment is locked
LOCK = ROOT / "requirements.lock"
SUBSET = 6
"""MPs of the example planned from the installed wheel, by the CLI and by the service."""
CONFIG = {"node_spacing": 10.0}
"""The plans' configuration: the body's nodes 10 mm apart (4 by default: a million nodes
for the example, 5 s of the 16 s the CLI's plan took): what is tested is that the installed
wheel plans, not how it does on a fine mesh."""
UV = Path(sys.executable).with_name("uv")
"""The lock's uv, beside this interpreter: it installs the same files pip would, in seconds
where pip took minutes (the wheel and its locked dependencies are what is tested)."""


# Bytecode written as modules are first imported (where PYTHONDONTWRITEBYTECODE is set, as on
# this project's machines, each command would compile its imports anew): the CLI's plan, the
# server and its worker import a fraction of what is installed, and compiling all of it at
# install (uv's --compile-bytecode) took 15 s more CPU than the whole test saves.
BYTECODE = {"PYTHONDONTWRITEBYTECODE": ""}


def _run(*args: str | Path, cwd: Path) -> subprocess.CompletedProcess[str]:
    return subprocess.run([str(a) for a in args], capture_output=True, text=True, cwd=cwd,
                          timeout=900, env={**os.environ, **BYTECODE})


def _install(python: Path, requirement: str | Path, cwd: Path
             ) -> subprocess.CompletedProcess[str]:
    """``requirement`` installed into the venv of ``python``, constrained by the lock."""
    return _run(UV, "pip", "install", "-q", "--python", python, "-c", LOCK,
                requirement, cwd=cwd)


@pytest.mark.slow(seconds=40)
def test_the_wheel_without_extras_plans_the_example_and_has_no_service(tmp_path: Path) -> None:
    """The wheel installed without extras in a fresh venv: no fastapi, `probepath example` and
    `probepath plan` work, and `probepath serve` names the extra to install; with the service
    extra added the service migrates its database and is ready."""
    # built from a copy: setuptools' build/ folder in the tree could hold modules since removed
    source = tmp_path / "source"
    shutil.copytree(ROOT, source, ignore=shutil.ignore_patterns(
        ".venv", ".venv-lock", "build", "*.egg-info", "data", "node_modules", "__pycache__",
        ".*_cache", ".git"))
    # as the Dockerfile builds it: with the locked setuptools of this environment
    built = _run(sys.executable, "-m", "pip", "wheel", "-q", "--no-deps", "--no-build-isolation",
                 "-w", tmp_path / "whl", source, cwd=tmp_path)
    assert built.returncode == 0, built.stderr
    wheel = next((tmp_path / "whl").glob("probepath-*.whl"))
    venv.create(tmp_path / "venv")
    bin_dir = tmp_path / "venv" / "bin"
    installed = _install(bin_dir / "python", wheel, cwd=tmp_path)
    if installed.returncode != 0 and "Failed to fetch" in installed.stderr:
        pytest.skip(f"the package registry cannot be reached: {installed.stderr[-300:]}")
    assert installed.returncode == 0, installed.stderr
    for module in ("fastapi", "sqlalchemy", "celery", "uvicorn", "app.settings"):
        probe = _run(bin_dir / "python", "-c", f"import {module}", cwd=tmp_path)
        assert probe.returncode != 0, f"{module} is importable without the service extra"
    example = _run(bin_dir / "probepath", "example", "-o", tmp_path / "ex", cwd=tmp_path)
    assert example.returncode == 0, example.stderr
    # the example's body with its first MPs: what is tested is that the installed wheel
    # plans, not how long the whole set takes (SUBSET keeps the suite quick)
    rows = (tmp_path / "ex" / "example_mps.csv").read_text().splitlines()
    assert len(rows) == 544
    (tmp_path / "ex" / "few.csv").write_text("\n".join(rows[:SUBSET + 1]) + "\n")
    (tmp_path / "config.json").write_text(json.dumps(CONFIG))
    planned = _run(bin_dir / "probepath", "plan", tmp_path / "ex" / "example_body.stl",
                   tmp_path / "ex" / "few.csv", "--config", tmp_path / "config.json",
                   "--time-limit", "1", "--bound-time", "1",
                   "--workers", "1", "-o", tmp_path / "plan", cwd=tmp_path)
    assert planned.returncode == 0, planned.stderr[-2000:]
    assert "total inspection time" in (tmp_path / "plan" / "summary.txt").read_text()
    assert (tmp_path / "plan" / "program.dms").read_text().startswith("DMISMN/")
    serve = _run(bin_dir / "probepath", "serve", cwd=tmp_path)
    assert serve.returncode == 2
    assert "pip install 'probepath[service]'" in serve.stderr

    # the same wheel with the service extra runs the service from an empty folder: its
    # migrations and the view's bundle are inside it, and it plans the example
    extra = _install(bin_dir / "python", f"{wheel}[service]", cwd=tmp_path)
    assert extra.returncode == 0, extra.stderr
    port = _free_port()
    empty = tmp_path / "empty"  # nothing of the source tree beside it
    empty.mkdir()
    env = {**os.environ, **BYTECODE, "PROBEPATH_DATA_DIR": str(empty / "data"),
           "PROBEPATH_WORKERS": "1",
           "PROBEPATH_SEED_EXAMPLE": "1", "PYTHONPATH": ""}
    server = subprocess.Popen([bin_dir / "probepath", "serve", "--port", str(port)], env=env,
                              cwd=empty, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
                              text=True)
    base = f"http://127.0.0.1:{port}"
    try:
        status = _poll(f"{base}/readyz")
        assert status == 200
        bundle = httpx.get(f"{base}/static/view.js", timeout=10)
        assert bundle.status_code == 200 and len(bundle.content) > 100_000
        body = httpx.get(f"{base}/api/v1/bodies", timeout=10).json()["items"][0]["id"]
        seeded = httpx.get(f"{base}/api/v1/bodies/{body}/mp-sets", timeout=10).json()
        points = httpx.get(f"{base}/api/v1/mp-sets/{seeded['items'][0]['id']}",
                           timeout=10).json()["points"]
        assert len(points) == 543  # the seeded example, whole
        few = httpx.post(f"{base}/api/v1/bodies/{body}/mp-sets", timeout=30, json={
            "name": "few", "points": points[:SUBSET]}).json()["id"]
        job = httpx.post(f"{base}/api/v1/jobs", timeout=30, json={
            "body_id": body, "mp_set_id": few, "config": CONFIG,
            "solver": {"time_limit": 1, "bound_seconds": 1}}).json()["id"]
        end = time.monotonic() + 600
        while (got := httpx.get(f"{base}/api/v1/jobs/{job}", timeout=10).json())["status"] in (
                "queued", "running") and time.monotonic() < end:
            time.sleep(1)
        assert got["status"] == "succeeded", got
        assert got["config"]["node_spacing"] == CONFIG["node_spacing"]
        dmis = httpx.get(f"{base}/api/v1/jobs/{job}/program.dms", timeout=30)
        assert dmis.text.startswith("DMISMN/")
    finally:
        server.terminate()
        _, err = server.communicate(timeout=30)
    assert status == 200, err[-2000:]


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])


def _poll(url: str, seconds: float = 60) -> int | None:
    end = time.monotonic() + seconds
    while time.monotonic() < end:
        try:
            return httpx.get(url, timeout=1).status_code
        except httpx.HTTPError:
            time.sleep(0.3)
    return None
