"""The ``probepath`` console script as users run it: one command tree, usage errors, serve."""

from __future__ import annotations

import os
import socket
import subprocess
import sys
import time
from pathlib import Path

import httpx
import pytest

SCRIPT = Path(sys.executable).parent / "probepath"
COMMANDS = ("serve", "worker", "hash-key", "example", "plan", "matrix", "compare")

pytestmark = pytest.mark.skipif(not SCRIPT.exists(), reason="the console script is not installed")


def _run(*args: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run([str(SCRIPT), *args], capture_output=True, text=True, timeout=120)


def test_help_lists_all_seven_commands() -> None:
    """`probepath --help` exits 0 and names every command of the planner and the service."""
    done = _run("--help")
    assert done.returncode == 0
    listed = done.stdout.split("positional arguments:")[1]
    for name in COMMANDS:
        assert f"\n    {name} " in listed, name


@pytest.mark.parametrize("name", COMMANDS)
def test_every_command_has_its_own_help(name: str) -> None:
    """`probepath COMMAND --help` exits 0 with that command's usage line."""
    done = _run(name, "--help")
    assert done.returncode == 0
    assert done.stdout.startswith(f"usage: probepath {name} ")


def test_the_planners_module_runs_with_python_m() -> None:
    """`python -m planner.cli --help` exits 0 and lists the planner's commands."""
    done = subprocess.run([sys.executable, "-m", "planner.cli", "--help"], capture_output=True,
                          text=True, timeout=120)
    assert done.returncode == 0
    assert "plan" in done.stdout and "matrix" in done.stdout


@pytest.mark.parametrize("args", [("frobnicate",), ("plan",), ("hash-key",),
                                  ("plan", "a.stl", "b.csv", "-o", "x", "--bogus"),
                                  ("serve", "--port", "eighty")])
def test_usage_errors_go_to_stderr_with_status_2(args: tuple[str, ...]) -> None:
    """An unknown command, a missing or unknown argument, a bad value: exit 2, the usage on
    standard error, nothing on standard output."""
    done = _run(*args)
    assert done.returncode == 2
    assert done.stdout == ""
    assert "usage: probepath" in done.stderr and "error:" in done.stderr


def test_bad_input_names_the_file(tmp_path: Path) -> None:
    """A mesh that does not exist: exit 2 and the field on standard error."""
    done = _run("plan", str(tmp_path / "none.stl"), str(tmp_path / "none.csv"), "-o",
                str(tmp_path))
    assert done.returncode == 2
    assert "probepath: error: body: no such file" in done.stderr


@pytest.mark.slow
def test_a_missing_mp_file_names_the_mps(tmp_path: Path) -> None:
    """A mesh that exists and an MP file that does not: exit 2 naming the MP file."""
    assert _run("example", "-o", str(tmp_path)).returncode == 0
    done = _run("matrix", str(tmp_path / "example_body.stl"), str(tmp_path / "none.csv"))
    assert done.returncode == 2, done.stderr
    assert "probepath: error: mps: cannot read" in done.stderr and "none.csv" in done.stderr
    assert "Traceback" not in done.stderr


@pytest.mark.parametrize("transform", ['[[1,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,"a"]]',
                                       "[[1,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,NaN]]",
                                       "[[1,0,0],[0,1,0],[0,0,1]]"])
def test_a_transform_that_is_not_a_4x4_of_numbers_is_a_usage_error(tmp_path: Path,
                                                                   transform: str) -> None:
    """Text, NaN or a 3x3 in --transform: exit 2 with the option named, no traceback."""
    done = _run("plan", str(tmp_path / "b.stl"), str(tmp_path / "m.csv"), "--transform",
                transform, "-o", str(tmp_path))
    assert done.returncode == 2
    assert "argument --transform" in done.stderr and "Traceback" not in done.stderr


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])


def test_serve_listens_on_the_port_given(tmp_path: Path) -> None:
    """`probepath serve --host 127.0.0.1 --port N` answers /healthz on N, whatever
    PROBEPATH_PORT says."""
    port = _free_port()
    env = {**os.environ, "PROBEPATH_DATA_DIR": str(tmp_path), "PROBEPATH_WORKERS": "0",
           "PROBEPATH_SEED_EXAMPLE": "0", "PROBEPATH_PORT": str(_free_port())}
    server = subprocess.Popen([str(SCRIPT), "serve", "--host", "127.0.0.1", "--port", str(port)],
                              env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    try:
        status = None
        for _ in range(150):
            try:
                status = httpx.get(f"http://127.0.0.1:{port}/healthz", timeout=1).status_code
                break
            except httpx.HTTPError:
                time.sleep(0.2)
        assert status == 200
    finally:
        server.terminate()
        server.wait(timeout=30)


@pytest.mark.parametrize("command", ["serve", "worker"])
def test_a_malformed_api_key_setting_refuses_to_start_naming_it(tmp_path: Path,
                                                                 command: str) -> None:
    """PROBEPATH_API_KEYS with an entry that is not tenant:sha256hex stops serve and worker
    at once (status 2), naming the variable and the entry, instead of answering 500 to every
    request."""
    env = {**os.environ, "PROBEPATH_DATA_DIR": str(tmp_path), "PROBEPATH_WORKERS": "0",
           "PROBEPATH_API_KEYS": "acme:not-a-digest"}
    done = subprocess.run([str(SCRIPT), command], capture_output=True, text=True, timeout=60,
                          env=env)
    assert done.returncode == 2, done.stderr
    assert "PROBEPATH_API_KEYS" in done.stderr and "acme:not-a-digest" in done.stderr
    assert "Traceback" not in done.stderr


def test_a_pool_as_large_as_the_route_threads_refuses_to_start_naming_both(
        tmp_path: Path) -> None:
    """PROBEPATH_DB_POOL_SIZE not below PROBEPATH_ROUTE_THREADS could stall the service
    again (app/admission.py): `serve` exits with status 2 naming both, before it listens."""
    env = {**os.environ, "PROBEPATH_DATA_DIR": str(tmp_path), "PROBEPATH_WORKERS": "0",
           "PROBEPATH_DB_POOL_SIZE": "40", "PROBEPATH_ROUTE_THREADS": "40"}
    done = subprocess.run([str(SCRIPT), "serve"], capture_output=True, text=True, timeout=60,
                          env=env)
    assert done.returncode == 2, done.stderr
    assert "PROBEPATH_ROUTE_THREADS (40) must exceed PROBEPATH_DB_POOL_SIZE (40)" in done.stderr
    assert "Traceback" not in done.stderr


def test_api_keys_are_checked_when_the_settings_are_read() -> None:
    """A good entry gives its tenant; a digest that is not 64 hex digits is refused."""
    from pydantic import ValidationError

    from app.settings import Settings
    digest = "0f" * 32
    assert Settings(api_keys=f"acme:{digest}, beta:{digest.upper()}").key_tenants == {
        digest: "beta"}
    with pytest.raises(ValidationError, match="PROBEPATH_API_KEYS entry 'acme:xyz'"):
        Settings(api_keys="acme:xyz")
    with pytest.raises(ValidationError, match="tenant:sha256hex"):
        Settings(api_keys=":" + digest)


def test_migrate_brings_a_new_database_to_the_current_schema(tmp_path: Path) -> None:
    """`probepath migrate` (what docker-compose's one-shot service runs) creates the tables
    at the head revision, and a second run changes nothing."""
    import sqlite3

    env = {**os.environ, "PROBEPATH_DATA_DIR": str(tmp_path)}
    for _ in range(2):
        done = subprocess.run([str(SCRIPT), "migrate"], env=env, capture_output=True,
                              text=True, timeout=120)
        assert done.returncode == 0, done.stderr
    with sqlite3.connect(tmp_path / "probepath.db") as db:
        tables = {r[0] for r in db.execute("SELECT name FROM sqlite_master WHERE type='table'")}
        (revision,) = db.execute("SELECT version_num FROM alembic_version").fetchone()
    assert {"bodies", "mp_sets", "jobs"} <= tables
    from alembic.config import Config
    from alembic.script import ScriptDirectory

    from app.db import MIGRATIONS
    cfg = Config()
    cfg.set_main_option("script_location", str(MIGRATIONS))
    assert revision == ScriptDirectory.from_config(cfg).get_current_head()
