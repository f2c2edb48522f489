"""Bounded load test on loopback: many clients poll job status and list resources while
planning jobs saturate the workers.

Starts the service (uvicorn, embedded runner, SQLite, the example body seeded) on a free
local port, measures requests per second and p50/p99 latency with no job running, then again
while a job on the 543-MP example runs, and prints both with the ratio. Everything stops by
itself. Run: ``.venv/bin/python bench/bench_load.py [--clients 16] [--seconds 15]``.
"""

from __future__ import annotations

import argparse
import os
import socket
import statistics
import subprocess
import sys
import tempfile
import threading
import time

import httpx


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])


def _hammer(base: str, paths: list[str], clients: int, seconds: float) -> tuple[float, list[float]]:
    latencies: list[float] = []
    lock = threading.Lock()
    end = time.monotonic() + seconds

    def client(k: int) -> None:
        with httpx.Client(base_url=base, timeout=10) as c:
            n = k
            while time.monotonic() < end:
                t = time.perf_counter()
                r = c.get(paths[n % len(paths)])
                dt = time.perf_counter() - t
                n += 1
                if r.status_code < 500:
                    with lock:
                        latencies.append(dt)

    threads = [threading.Thread(target=client, args=(k,)) for k in range(clients)]
    t0 = time.monotonic()
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    return len(latencies) / (time.monotonic() - t0), latencies


def _report(name: str, rps: float, lat: list[float]) -> None:
    q = statistics.quantiles(lat, n=100)
    print(f"{name:18s} {rps:8.0f} req/s   p50 {1000 * q[49]:6.1f} ms   p99 {1000 * q[98]:6.1f} ms"
          f"   ({len(lat)} requests)")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--clients", type=int, default=16)
    ap.add_argument("--seconds", type=float, default=15.0)
    args = ap.parse_args()
    port = _free_port()
    data = tempfile.mkdtemp(prefix="probepath-load-")
    env = {**os.environ, "PROBEPATH_DATA_DIR": data, "PROBEPATH_PORT": str(port),
           "PROBEPATH_WORKERS": "1"}
    server = subprocess.Popen([sys.executable, "-m", "app.cli", "serve"], env=env,
                              stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    base = f"http://127.0.0.1:{port}"
    try:
        for _ in range(120):
            try:
                if httpx.get(f"{base}/readyz", timeout=1).status_code == 200:
                    break
            except httpx.HTTPError:
                pass
            time.sleep(0.5)
        api = f"{base}/api/v1"
        body = httpx.get(f"{api}/bodies").json()["items"][0]["id"]
        mps = httpx.get(f"{api}/bodies/{body}/mp-sets").json()["items"][0]["id"]
        job = httpx.post(f"{api}/jobs", json={"body_id": body, "mp_set_id": mps,
                                              "config": {"home": [2300, -2500, 1900],
                                                         "machine": {"kind": "bridge"}},
                                              "solver": {"time_limit": 30}}).json()["id"]
        httpx.post(f"{api}/jobs/{job}/cancel")
        paths = [f"/api/v1/jobs/{job}", "/api/v1/jobs?limit=20", "/api/v1/bodies",
                 f"/api/v1/bodies/{body}/mp-sets", "/healthz"]
        rps0, lat0 = _hammer(base, paths, args.clients, args.seconds)
        _report("idle workers", rps0, lat0)
        job = httpx.post(f"{api}/jobs", json={"body_id": body, "mp_set_id": mps,
                                              "config": {"home": [2300, -2500, 1900],
                                                         "machine": {"kind": "bridge"}},
                                              "solver": {"time_limit": 30}}).json()["id"]
        while httpx.get(f"{api}/jobs/{job}").json()["status"] == "queued":
            time.sleep(0.2)
        paths[0] = f"/api/v1/jobs/{job}"
        rps1, lat1 = _hammer(base, paths, args.clients, args.seconds)
        status = httpx.get(f"{api}/jobs/{job}").json()
        _report("workers saturated", rps1, lat1)
        p99 = statistics.quantiles(lat1, n=100)[98] / statistics.quantiles(lat0, n=100)[98]
        print(f"job during the second run: {status['status']} at stage {status['stage']}; "
              f"throughput ratio saturated/idle {rps1 / rps0:.2f}, p99 ratio {p99:.2f}")
        httpx.post(f"{api}/jobs/{job}/cancel")
    finally:
        server.terminate()
        server.wait(30)


if __name__ == "__main__":
    main()
