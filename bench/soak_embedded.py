"""Soak: consecutive real jobs on the DrivAer body through the embedded runner; none may hang.

Starts the service as users do (``probepath serve``, one embedded worker, a fresh data
folder, SQLite), uploads the DrivAer body (../shared/data) and ``--mps`` MPs on its -Y side
(``planner.example.side_mps``), then submits ``--jobs`` jobs one after the other for a
horizontal arm on that side, each waiting for the previous one. Prints each job's status,
wall time, attempts and stage; exits 1 when a job fails or does not end within
``--job-limit`` seconds. Run:
``.venv/bin/python bench/soak_embedded.py [--jobs 30] [--mps 60] [--time-limit 2]``.
"""

from __future__ import annotations

import argparse
import os
import socket
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import httpx

from planner.body_mps import side_mps
from planner.geometry.body import load_body

DRIVAER = Path(__file__).resolve().parents[2] / "shared/data/drivaer_fastback_openfoam9/body.obj.gz"
SERVE = Path(sys.executable).with_name("probepath")


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])


def _wait_ready(base: str, seconds: float = 60) -> None:
    end = time.monotonic() + seconds
    while time.monotonic() < end:
        try:
            if httpx.get(f"{base}/readyz", timeout=2).status_code == 200:
                return
        except httpx.HTTPError:
            pass
        time.sleep(0.3)
    raise SystemExit("the service did not become ready")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--jobs", type=int, default=30)
    ap.add_argument("--mps", type=int, default=60)
    ap.add_argument("--time-limit", type=float, default=2.0)
    ap.add_argument("--job-limit", type=float, default=600.0)
    args = ap.parse_args()
    if not DRIVAER.is_file():
        raise SystemExit(f"{DRIVAER} is missing (../shared/data)")
    body = load_body(DRIVAER, units="m")
    points = [mp.model_dump(exclude_none=True) for mp in side_mps(body, args.mps)]
    lo, hi = body.bounds
    home = [float((lo[0] + hi[0]) / 2), float(lo[1] - 800), float(hi[2] + 300)]
    port = _free_port()
    base = f"http://127.0.0.1:{port}"
    with tempfile.TemporaryDirectory() as data:
        env = {**os.environ, "PROBEPATH_DATA_DIR": data, "PROBEPATH_WORKERS": "1",
               "PROBEPATH_SEED_EXAMPLE": "false", "PROBEPATH_PORT": str(port)}
        server = subprocess.Popen([str(SERVE), "serve"], env=env, stdout=subprocess.DEVNULL,
                                  stderr=subprocess.DEVNULL)
        try:
            _wait_ready(base)
            api = httpx.Client(base_url=f"{base}/api/v1", timeout=120)
            r = api.post("/bodies", files={"file": ("body.obj.gz", DRIVAER.read_bytes())},
                         data={"name": "DrivAer", "units": "m"})
            r.raise_for_status()
            body_id = r.json()["id"]
            r = api.post(f"/bodies/{body_id}/mp-sets", json={"name": "side", "points": points})
            r.raise_for_status()
            mp_set = r.json()["id"]
            print(f"service on {base}; DrivAer body {body_id}, {len(points)} MPs; "
                  f"{args.jobs} jobs, solver budget {args.time_limit:g} s each")
            bad = 0
            for k in range(args.jobs):
                t = time.monotonic()
                job = api.post("/jobs", json={
                    "body_id": body_id, "mp_set_id": mp_set,
                    "config": {"machine": {"kind": "horizontal_arm"}, "home": home},
                    "solver": {"time_limit": args.time_limit}}).json()
                while True:
                    got = api.get(f"/jobs/{job['id']}").json()
                    if got["status"] in ("succeeded", "failed", "cancelled"):
                        break
                    if time.monotonic() - t > args.job_limit:
                        break
                    time.sleep(0.5)
                wall = time.monotonic() - t
                ok = got["status"] == "succeeded"
                bad += not ok
                print(f"job {k + 1:2d}/{args.jobs}: {got['status']:9s} {wall:6.1f} s, "
                      f"attempts {got['attempts']}, stage {got['stage']}"
                      + ("" if ok else f", error: {got.get('error')}"), flush=True)
            print(f"{args.jobs - bad} of {args.jobs} jobs succeeded; "
                  f"{bad} failed or did not end within {args.job_limit:g} s")
        finally:
            server.terminate()
            server.wait(30)
    sys.exit(1 if bad else 0)


if __name__ == "__main__":
    main()
