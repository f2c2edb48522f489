"""Status polling under load while the README's cell job runs: pollers at 2 Hz, bursts.

Starts ``probepath serve`` as ``make serve`` does (the example seeded, one embedded worker)
on a free loopback port, on SQLite (the default) and on PostgreSQL, attaches the example's
fixture to the seeded body and, per database:

1. plans the README's first job (the example on the two-arm cell among its fixture, table at
   z = -400 mm, ``time_limit`` 10) with no load, as the reference plan;
2. submits the same job again and, while it runs, polls it: N clients (10, 50, 100, 200),
   each ``GET /api/v1/jobs/{id}`` every 0.5 s, for ``--seconds`` each, started at random
   phases (``spread``) and all at once, staying in step (``together``: a burst of N every
   0.5 s),
   with ``/healthz`` asked 10 times a second beside them; p50, p99 and the slowest answer,
   the answers that were not 200 by status (0: no answer within 10 s), ``/healthz``'s p99;
   a job that ends is replaced by another within a second, and each phase counts them;
3. bursts of 300 and 1,000 simultaneous requests, each on a new connection: the answers by
   status, how many 503s carried ``Retry-After``, the slowest answer, and ``/healthz``
   asked right after the burst's last answer;
4. the loaded job's plan against the reference: status, makespan and MPs measured per arm.

Every loop is bounded and the servers stop by themselves. The client is
:mod:`loopback_http` (httpx's own CPU made the client, not the service, the bottleneck).

Run: ``.venv/bin/python bench/bench_polling.py [--database sqlite|postgresql|both]
[--clients 10,50,100,200] [--seconds 60] [--start spread|together|both]
[--bursts 300,1000] [--skip-reference]``.
"""

from __future__ import annotations

import argparse
import asyncio
import os
import random
import socket
import statistics
import subprocess
import sys
import tempfile
import time
from collections import Counter
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import Any

import httpx
from loopback_http import Answer, Connection

ROOT = Path(__file__).resolve().parents[1]
PG_SERVER = "postgresql+psycopg://postgres@127.0.0.1:5432"
PG_DATABASE = "probepath_bench"
POLL_PERIOD = 0.5
HEALTH_PERIOD = 0.1
TIMEOUT = 10.0
CELL_JOB: dict[str, Any] = {"config": {"cell": "two-arms"}, "table": {"z": -400},
                            "solver": {"time_limit": 10}}


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])


def _pg_url() -> str:
    """A database of the bench's own on the local PostgreSQL, emptied."""
    from sqlalchemy import create_engine, text
    with create_engine(f"{PG_SERVER}/test", isolation_level="AUTOCOMMIT").connect() as c:
        c.execute(text(f'DROP DATABASE IF EXISTS "{PG_DATABASE}" WITH (FORCE)'))
        c.execute(text(f'CREATE DATABASE "{PG_DATABASE}"'))
    return f"{PG_SERVER}/{PG_DATABASE}"


@contextmanager
def served(database: str) -> Iterator[tuple[str, int]]:
    """(host, port) of a ``probepath serve`` as ``make serve`` runs it, on ``database``."""
    data = tempfile.mkdtemp(prefix="probepath-polling-")
    port = _free_port()
    env = {**os.environ, "PROBEPATH_DATA_DIR": data, "PROBEPATH_PORT": str(port),
           "PYTHONDONTWRITEBYTECODE": ""}
    if database == "postgresql":
        env["PROBEPATH_DATABASE_URL"] = _pg_url()
    log = open(Path(data) / "serve.log", "w")  # closed below
    server = subprocess.Popen([sys.executable, "-m", "app.cli", "serve"], env=env, cwd=ROOT,
                              stdout=log, stderr=subprocess.STDOUT)
    try:
        for _ in range(240):
            try:
                if httpx.get(f"http://127.0.0.1:{port}/readyz", timeout=2).status_code == 200:
                    break
            except httpx.HTTPError:
                pass
            time.sleep(0.5)
        else:
            raise RuntimeError(f"the service did not become ready; see {log.name}")
        yield "127.0.0.1", port
    finally:
        server.terminate()
        try:
            server.wait(60)
        except subprocess.TimeoutExpired:
            print("the service did not stop within 60 s of SIGTERM: killed")
            server.kill()
            server.wait(10)
        log.close()
        errors = [line for line in open(log.name) if " ERROR " in line]
        print(f"server log {log.name}: {len(errors)} ERROR lines")


def _cell_job(api: str) -> dict[str, Any]:
    """The README's first job on the seeded example, its fixture attached."""
    body = httpx.get(f"{api}/bodies", params={"limit": 1}).json()["items"][0]["id"]
    mps = httpx.get(f"{api}/bodies/{body}/mp-sets").json()["items"][0]["id"]
    out = Path(tempfile.mkdtemp(prefix="probepath-polling-example-"))
    subprocess.run([sys.executable, "-m", "app.cli", "example", "-o", str(out), "--fixture"],
                   check=True, capture_output=True, cwd=ROOT)
    for part in sorted((out / "fixture").glob("*.stl")):
        r = httpx.post(f"{api}/bodies/{body}/fixtures", timeout=60,
                       files={"file": (part.name, part.read_bytes())}, data={"name": part.stem})
        r.raise_for_status()
    return {"body_id": body, "mp_set_id": mps, **CELL_JOB}


def _submit(api: str, job: dict[str, Any]) -> str:
    """Submit ``job``; a 503 (the service busy) is tried again after its Retry-After."""
    for _ in range(60):
        r = httpx.post(f"{api}/jobs", json=job, timeout=30)
        if r.status_code != 503:
            break
        time.sleep(float(r.headers.get("retry-after", "1")))
    r.raise_for_status()
    return str(r.json()["id"])


def _wait(api: str, job_id: str, until: set[str], limit: float = 1800.0) -> dict[str, Any]:
    end = time.monotonic() + limit
    while time.monotonic() < end:
        try:
            row: dict[str, Any] = httpx.get(f"{api}/jobs/{job_id}", timeout=30).json()
        except (httpx.HTTPError, ValueError):
            time.sleep(1.0)  # an overloaded service: ask again
            continue
        if row.get("status") in until:
            return row
        time.sleep(1.0)
    raise RuntimeError(f"job {job_id} did not reach {until} in {limit:.0f} s")


def _plan_figures(api: str, job_id: str) -> dict[str, Any]:
    row = httpx.get(f"{api}/jobs/{job_id}", timeout=30).json()
    if row["status"] != "succeeded":
        return {"status": row["status"], "error": row["error"]}
    s = httpx.get(f"{api}/jobs/{job_id}/summary", timeout=60).json()
    return {"status": "succeeded", "makespan": round(s["makespan"], 1),
            "measured": {m["name"]: m["measured"] for m in s["machines"]},
            "left_out": {m["name"]: len(m["inaccessible"]) for m in s["machines"]},
            "left_out_ids": {m["name"]: sorted(m["inaccessible"]) for m in s["machines"]}}


def _shown(figures: dict[str, Any]) -> dict[str, Any]:
    return {k: v for k, v in figures.items() if k != "left_out_ids"}


def _quantile(values: list[float], q: int) -> float:
    if len(values) < 2:
        return values[0] if values else float("nan")
    return statistics.quantiles(values, n=100, method="inclusive")[q - 1]


async def _poller(host: str, port: int, path: str, end: float, out: list[Answer],
                  spread: bool) -> None:
    conn = Connection(host, port)
    if spread:  # each poller at its own phase, as independent dashboards are
        await asyncio.sleep(random.random() * POLL_PERIOD)
    tick = time.monotonic()
    while tick < end:
        out.append(await conn.get(path, TIMEOUT))
        tick = max(tick + POLL_PERIOD, time.monotonic())
        await asyncio.sleep(max(0.0, tick - time.monotonic()))
    conn.close()


async def _health(host: str, port: int, end: float, out: list[Answer]) -> None:
    conn = Connection(host, port)
    while time.monotonic() < end:
        out.append(await conn.get("/healthz", TIMEOUT))
        await asyncio.sleep(HEALTH_PERIOD)
    conn.close()


class JobKeeper:
    """Keeps a job running: when the current one ends, submits the same job again."""

    def __init__(self, api: str, job: dict[str, Any], first: str) -> None:
        self.api, self.job, self.current = api, job, first
        self.gaps = 0

    async def watch(self, end: float) -> None:
        while time.monotonic() < end:
            r = await asyncio.to_thread(httpx.get, f"{self.api}/jobs/{self.current}",
                                        timeout=30)
            if r.status_code != 200:  # busy: ask again in a second
                await asyncio.sleep(1.0)
                continue
            status = r.json()["status"]
            if status not in ("queued", "running"):
                self.gaps += 1
                self.current = await asyncio.to_thread(_submit, self.api, self.job)
            await asyncio.sleep(1.0)


async def _phase(host: str, port: int, keeper: JobKeeper, clients: int,
                 seconds: float, spread: bool) -> dict[str, Any]:
    end = time.monotonic() + seconds
    polls: list[Answer] = []
    health: list[Answer] = []
    gaps = keeper.gaps
    path = f"/api/v1/jobs/{keeper.current}"
    await asyncio.gather(*(_poller(host, port, path, end, polls, spread)
                           for _ in range(clients)),
                         _health(host, port, end, health), keeper.watch(end))
    ok = [a.seconds for a in polls if a.status == 200]
    return {"clients": clients, "start": "spread" if spread else "together",
            "requests": len(polls),
            "errors": dict(Counter(a.status for a in polls if a.status != 200)),
            "p50_ms": 1000 * _quantile(ok, 50), "p99_ms": 1000 * _quantile(ok, 99),
            "max_ms": 1000 * max((a.seconds for a in polls), default=float("nan")),
            "healthz_p99_ms": 1000 * _quantile([a.seconds for a in health], 99),
            "healthz_max_ms": 1000 * max(a.seconds for a in health),
            "jobs_ended": keeper.gaps - gaps}


async def _burst(host: str, port: int, path: str, size: int) -> dict[str, Any]:
    gate = asyncio.Event()

    async def one() -> Answer:
        conn = Connection(host, port)
        await gate.wait()
        answer = await conn.get(path, 60.0)
        conn.close()
        return answer

    tasks = [asyncio.create_task(one()) for _ in range(size)]
    await asyncio.sleep(0.2)
    gate.set()
    answers = await asyncio.gather(*tasks)
    after = await Connection(host, port).get("/healthz", TIMEOUT)
    return {"size": size, "statuses": dict(Counter(a.status for a in answers)),
            "503_with_retry_after": sum(1 for a in answers
                                        if a.status == 503 and a.retry_after),
            "slowest_s": max(a.seconds for a in answers),
            "healthz_after_ms": 1000 * after.seconds}


def _print_phases(rows: list[dict[str, Any]]) -> None:
    print("| clients | start | requests | not 200 | p50 | p99 | slowest | /healthz p99 | slowest "
          "/healthz | jobs that ended (each replaced within 1 s) |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for r in rows:
        print(f"| {r['clients']} | {r['start']} | {r['requests']:,} | {r['errors'] or 0} | "
              f"{r['p50_ms']:.0f} ms | {r['p99_ms']:.0f} ms | {r['max_ms']:.0f} ms | "
              f"{r['healthz_p99_ms']:.0f} ms | {r['healthz_max_ms']:.0f} ms | "
              f"{r['jobs_ended']} |")


def _print_bursts(rows: list[dict[str, Any]]) -> None:
    print("| burst | answers by status | 503 with Retry-After | slowest | /healthz right after |")
    print("|---|---|---|---|---|")
    for r in rows:
        print(f"| {r['size']:,} | {r['statuses']} | {r['503_with_retry_after']} | "
              f"{r['slowest_s']:.2f} s | {r['healthz_after_ms']:.0f} ms |")


def run(database: str, clients: list[int], seconds: float, bursts: list[int],
        reference: bool, starts: list[bool]) -> None:
    """One database's run, printed as Markdown tables."""
    print(f"\n## {database}")
    with served(database) as (host, port):
        api = f"http://{host}:{port}/api/v1"
        job = _cell_job(api)
        if reference:
            t0 = time.monotonic()
            quiet = _submit(api, job)
            _wait(api, quiet, {"succeeded", "failed", "cancelled"})
            ref = _plan_figures(api, quiet)
            print(f"reference job without load ({time.monotonic() - t0:.0f} s): {_shown(ref)}")
        loaded = _submit(api, job)
        _wait(api, loaded, {"running"})
        keeper = JobKeeper(api, job, loaded)
        phases = [asyncio.run(_phase(host, port, keeper, n, seconds, spread))
                  for n in clients for spread in starts]
        _print_phases(phases)
        path = f"/api/v1/jobs/{loaded}"
        burst_rows = [asyncio.run(_burst(host, port, path, size)) for size in bursts]
        _print_bursts(burst_rows)
        _wait(api, loaded, {"succeeded", "failed", "cancelled"})
        got = _plan_figures(api, loaded)
        print(f"the job under load: {_shown(got)}")
        if reference:
            same = (got.get("measured") == ref.get("measured")
                    and got.get("left_out_ids") == ref.get("left_out_ids"))
            ratio = (got["makespan"] / ref["makespan"] if "makespan" in got
                     and "makespan" in ref else float("nan"))
            print(f"same MPs measured and left out on each arm: {same}; makespan under load / "
                  f"without: {ratio:.4f}")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--database", choices=["sqlite", "postgresql", "both"], default="both")
    ap.add_argument("--clients", default="10,50,100,200")
    ap.add_argument("--seconds", type=float, default=60.0)
    ap.add_argument("--bursts", default="300,1000")
    ap.add_argument("--start", choices=["spread", "together", "both"], default="both",
                    help="pollers start at random phases, or all at once and stay in step "
                    "(a burst of N every 0.5 s)")
    ap.add_argument("--skip-reference", action="store_true",
                    help="no reference job without load (no plan comparison)")
    args = ap.parse_args()
    clients = [int(x) for x in args.clients.split(",") if x]
    bursts = [int(x) for x in args.bursts.split(",") if x]
    starts = {"spread": [True], "together": [False], "both": [True, False]}[args.start]
    for database in (["sqlite", "postgresql"] if args.database == "both" else [args.database]):
        run(database, clients, args.seconds, bursts, not args.skip_reference, starts)


if __name__ == "__main__":
    main()
