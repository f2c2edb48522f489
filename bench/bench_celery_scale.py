"""Scale-out: one whole-body job through the service on Celery, with 1 and then 2 workers.

For each worker count, a fresh service (its data folder of its own, SQLite, Celery on the
Redis broker) takes the DrivAer body and ``--mps`` whole-body MPs
(:func:`planner.example.whole_body_mps`) over its HTTP API, and a job with ``PlanConfig``'s
defaults (bridge, orientations chosen with the sequence, the verifier on) and the home
above the body. That many real ``probepath worker`` processes (``python -m app.cli worker
--pool=solo``) then run it: one runs the job, the others take the matrix's candidate legs
it shares (``probepath.matrix_help``), and the job's worker computes legs too. Prints the
wall from submission to the job's end, its stages, the legs each worker process computed
(the ledger in Redis) and the speed-up of 2 workers over 1.

On a 2-core machine the job's worker already uses both cores for its own pools, so a
second worker process can only take its share of the candidate legs.

Run: ``.venv/bin/python bench/bench_celery_scale.py [--mps 5000] [--time-limit 30]
[--workers 1,2]`` (needs Redis at 127.0.0.1:6379 and the shared DrivAer body).
"""

from __future__ import annotations

import argparse
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

DRIVAER = Path(__file__).resolve().parents[2] / "shared/data/drivaer_fastback_openfoam9/body.obj.gz"
HOME = (1490.0, 0.0, 2300.0)
BROKER = "redis://127.0.0.1:6379/12"


def run(workers: int, count: int, time_limit: float) -> dict[str, object]:
    """One job of ``count`` MPs on ``workers`` Celery worker processes; its figures."""
    import redis
    from fastapi.testclient import TestClient

    from app.main import create_app
    from app.settings import Settings
    from planner.body_mps import whole_body_mps
    from planner.geometry.body import load_body

    ledger = "probepath:matrix:ledger"
    r = redis.Redis.from_url(BROKER)
    r.flushdb()
    data = tempfile.mkdtemp(prefix="probepath-celery-")
    env = {**os.environ, "PROBEPATH_DATA_DIR": data, "PROBEPATH_RUNNER": "celery",
           "PROBEPATH_BROKER_URL": BROKER, "PROBEPATH_SEED_EXAMPLE": "0"}
    settings = Settings(data_dir=data, runner="celery", broker_url=BROKER, seed_example=False)
    points = [p.model_dump() for p in whole_body_mps(load_body(DRIVAER, units="m"), count)]
    with TestClient(create_app(settings)) as client:
        up = client.post("/api/v1/bodies", files={"file": (DRIVAER.name, DRIVAER.read_bytes())},
                         data={"name": "DrivAer", "units": "m"})
        up.raise_for_status()
        body = up.json()["id"]
        made = client.post(f"/api/v1/bodies/{body}/mp-sets",
                           json={"name": "whole body", "points": points})
        made.raise_for_status()
        t = time.perf_counter()
        job = client.post("/api/v1/jobs", json={
            "body_id": body, "mp_set_id": made.json()["id"],
            "config": {"home": list(HOME), "machine": {"kind": "bridge"}},
            "solver": {"time_limit": time_limit}}).json()["id"]
        procs = [subprocess.Popen([sys.executable, "-m", "app.cli", "worker", "--pool=solo",
                                   f"--hostname=bench{k}@%h"], env=env,
                                  stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
                 for k in range(workers)]
        try:
            stage = ""
            while True:
                got = client.get(f"/api/v1/jobs/{job}").json()
                if got.get("stage") != stage:
                    stage = got.get("stage") or ""
                    print(f"  [{workers} workers] {time.perf_counter() - t:7.1f} s: {stage}",
                          file=sys.stderr, flush=True)
                if got["status"] in ("succeeded", "failed", "cancelled"):
                    break
                time.sleep(1.0)
            wall = time.perf_counter() - t
        finally:
            for p in procs:
                p.terminate()
            for p in procs:
                p.wait(30)
        if got["status"] != "succeeded":
            raise SystemExit(f"the job on {workers} workers ended {got['status']}: "
                             f"{got.get('error')}")
        result = client.get(f"/api/v1/jobs/{job}/plan").json()
    pids = {str(p.pid): k for k, p in enumerate(procs)}
    chunks: dict[str, int] = {}
    for key, value in r.hgetall(ledger).items():
        pid = (key.decode() if isinstance(key, bytes) else str(key)).rsplit("-", 1)[-1]
        if pid in pids:
            chunks[f"worker {pids[pid]}"] = chunks.get(f"worker {pids[pid]}", 0) + int(value)
    stats = result["matrix_stats"]
    return {"workers": workers, "wall": wall, "stages": result["stage_seconds"],
            "pairs": stats["pairs"], "all_pairs": stats["all_pairs"], "chunks_by_worker": chunks,
            "measured": result["plan"]["summary"]["measured"],
            "contacts": len(result["verification"]["contacts"]),
            "total_time": result["plan"]["summary"]["total_time"]}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--mps", type=int, default=5000)
    ap.add_argument("--time-limit", type=float, default=30.0)
    ap.add_argument("--workers", default="1,2", help="worker counts, comma separated")
    args = ap.parse_args()
    if not DRIVAER.exists():
        raise SystemExit(f"{DRIVAER} is not here: the bench needs the shared data")
    print(f"DrivAer whole body, {args.mps} MPs requested, through the service on Celery "
          f"(SQLite, Redis {BROKER}), bridge, joint orientations, home {HOME}, time_limit "
          f"{args.time_limit:g} s, {os.cpu_count()} cores", flush=True)
    walls = {}
    for n in [int(w) for w in args.workers.split(",") if w]:
        r = run(n, args.mps, args.time_limit)
        walls[n] = float(r["wall"])  # type: ignore[arg-type]
        stages = ", ".join(f"{k} {v:.1f} s" for k, v in r["stages"].items())  # type: ignore[attr-defined]
        print(f"{n} worker process(es): wall {r['wall']:.1f} s ({stages}); pairs computed "
              f"{r['pairs']} of {r['all_pairs']}; chunks of legs each worker process computed "
              f"{r['chunks_by_worker']}; measured {r['measured']}, program "
              f"{r['total_time']:.1f} s; verifier {r['contacts']} contacts", flush=True)
    if 1 in walls and len(walls) > 1:
        for n, w in sorted(walls.items()):
            if n != 1:
                print(f"speed-up of {n} workers over 1: {walls[1] / w:.2f}x", flush=True)


if __name__ == "__main__":
    main()
