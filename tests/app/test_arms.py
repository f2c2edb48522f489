"""A cell job's two arms on two Celery workers: planned at the same time by the job's
worker and a helper, a dead helper's arm planned again by the job's worker, a helper's
planning error raised in the job."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import threading
import time
from typing import Any

import pytest
import redis as redis_lib
from fastapi.testclient import TestClient

from app.jobs.arms import LEDGER, PREFIX, _keys, distributed_arms, help_with_arm
from app.main import create_app
from app.settings import Settings
from planner.cell.arms import Arm, ArmPlan, plan_arm
from planner.errors import PlanningError
from planner.geometry.collision import CollisionChecker
from planner.pipeline import PlanOptions
from planner.points import MPSet
from planner.sequencing import MaxRuntime
from tests.app.test_cell_jobs import _box_stl
from tests.app.test_workers import _redis_up, _wait
from tests.scenes import mp, plate_with_wall
from tests.services import fresh_redis_url

pytestmark = [pytest.mark.skipif(not _redis_up(), reason="Redis is not reachable"),
              pytest.mark.slow]

PLATE = plate_with_wall(30.0)


def _arms() -> list[Arm]:
    """Two arms of four MPs each: with home five nodes, so each plan's solver runs its 0.3 s
    (three MPs are solved at once, and the two plans might not overlap)."""
    from planner.config import PlanConfig
    config = PlanConfig(home=(100.0, 0.0, 300.0))
    return [Arm(name, config, MPSet([mp(f"{name}{k}", (20.0 + 25 * k, y, 0.0), (0, 0, 1))
                                     for k in range(4)]))
            for name, y in (("left", -20.0), ("right", 20.0))]


def _plan_here(arm: Arm, report: Any) -> ArmPlan:
    return plan_arm(arm, PLATE, CollisionChecker(PLATE, arm.config), MaxRuntime(0.3), 0,
                    PlanOptions(workers=1), report)


def test_a_helper_plans_one_arm_while_the_coordinator_plans_the_other() -> None:
    url = fresh_redis_url(0)
    arms = _arms()
    tags: list[str] = []
    helped: list[int] = []

    def helper() -> None:
        while not tags:
            time.sleep(0.01)
        helped.append(help_with_arm(url, tags[0], lambda ctx, data, report: _plan_here(
            arms[int(data["k"])], report)))

    thread = threading.Thread(target=helper)
    thread.start()
    got = distributed_arms(url, {"job_id": "j"}, tags.append, lease=5.0)(arms, _plan_here)
    thread.join(30)
    assert helped == [1]
    assert [sorted(p.result.plan.sequence) for p in got] == [
        ["left0", "left1", "left2", "left3"], ["right0", "right1", "right2", "right3"]]
    (a0, a1), (b0, b1) = ((p.started, p.finished) for p in got)
    assert max(a0, b0) < min(a1, b1), "the helper's arm did not run beside the coordinator's"
    assert not redis_lib.Redis.from_url(url).keys(f"{PREFIX}{tags[0]}:*")  # cleaned up


def test_an_arm_whose_helper_dies_is_planned_by_the_coordinator() -> None:
    url = fresh_redis_url(0)
    arms = _arms()
    tags: list[str] = []

    def dying_helper() -> None:  # takes an arm, beats for 3 s, and is never heard of again
        while not tags:
            time.sleep(0.01)
        r = redis_lib.Redis.from_url(url)
        _, todo, _, beat = _keys(tags[0])
        item = r.lpop(todo)
        assert item is not None
        end = time.monotonic() + 3.0
        while time.monotonic() < end:
            r.hset(beat, str(json.loads(item)["k"]),
                   json.dumps({"stage": "right matrix", "f": 0.1, "t": time.time()}))
            time.sleep(0.2)

    thread = threading.Thread(target=dying_helper)
    thread.start()
    t = time.monotonic()
    heard: list[str] = []
    got = distributed_arms(url, {"job_id": "j"}, tags.append, lease=1.0,
                           report=lambda stage, f: heard.append(stage))(arms, _plan_here)
    thread.join(10)
    assert "right matrix" in heard  # the helper's progress reached the job meanwhile
    assert [sorted(p.result.plan.sequence) for p in got] == [
        ["left0", "left1", "left2", "left3"], ["right0", "right1", "right2", "right3"]]
    assert time.monotonic() - t >= 4.0  # it waited for the helper while it beat, then a lease


def test_a_helpers_planning_error_fails_the_job_with_its_reason() -> None:
    url = fresh_redis_url(0)
    tags: list[str] = []

    def failing(ctx: dict[str, Any], data: dict[str, Any], report: Any) -> ArmPlan:
        raise PlanningError(f"no MP of {data['name']} can be measured safely")

    def helper() -> None:
        while not tags:
            time.sleep(0.01)
        help_with_arm(url, tags[0], failing)

    def slow_here(arm: Arm, report: Any) -> ArmPlan:
        time.sleep(1.0)  # leaves the second arm to the helper
        return _plan_here(arm, report)

    thread = threading.Thread(target=helper)
    thread.start()
    with pytest.raises(PlanningError, match="no MP of right"):
        distributed_arms(url, {"job_id": "j"}, tags.append, lease=5.0)(_arms(), slow_here)
    thread.join(10)


CELL_MPS = [mp(f"{s}{k}{z}", (x, sign * 150.0, z), (0, sign, 0))
            for s, sign in (("L", -1), ("R", 1))
            for k, x in enumerate((-120.0, -40.0, 40.0, 120.0)) for z in (60.0, 140.0)]


def _cell_job(client: TestClient) -> str:
    body = client.post("/api/v1/bodies", files={"file": ("box.stl", _box_stl())},
                       data={"name": "box", "units": "mm"}).json()["id"]
    mps = client.post(f"/api/v1/bodies/{body}/mp-sets",
                      json={"name": "m", "points": CELL_MPS}).json()["id"]
    r = client.post("/api/v1/jobs", json={
        "body_id": body, "mp_set_id": mps, "solver": {"time_limit": 1.0},
        "config": {"cell": {"preset": "two-arms", "standoff": 300.0, "split": "plane"}}})
    assert r.status_code == 202, r.text
    return str(r.json()["id"])


@pytest.mark.slow(seconds=40)
def test_a_cell_jobs_arms_run_on_two_celery_workers_and_a_killed_helpers_arm_is_replanned(
        tmp_path) -> None:
    broker = fresh_redis_url(0)
    env = {**os.environ, "PROBEPATH_DATA_DIR": str(tmp_path), "PROBEPATH_RUNNER": "celery",
           "PROBEPATH_BROKER_URL": broker, "PROBEPATH_SEED_EXAMPLE": "0",
           "PROBEPATH_JOB_LEASE_SECONDS": "4"}
    s = Settings(data_dir=tmp_path, runner="celery", broker_url=broker, seed_example=False,
                 job_lease_seconds=4)
    r = redis_lib.Redis.from_url(broker)
    workers = [subprocess.Popen([sys.executable, "-m", "app.cli", "worker", "--pool=solo",
                                 f"--hostname=arm{k}@%h"], env=env,
                                stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
               for k in range(2)]
    try:
        with TestClient(create_app(s)) as client:
            job = _cell_job(client)
            got = _wait(client, job, {"succeeded", "failed"}, seconds=120)
            assert got["status"] == "succeeded", got
            plan = client.get(f"/api/v1/jobs/{job}/plan").json()
            (a0, a1), (b0, b1) = (m["planned"] for m in plan["machines"])
            assert max(a0, b0) < min(a1, b1), "the two arms were not planned at once"
            planners = {k.decode().rsplit(":", 1)[0] for k in r.hkeys(LEDGER)}
            assert len(planners) == 2, planners  # two worker processes, one arm each
            assert all(m["measured"] == 8 for m in plan["machines"])

            # the second job: the helper is killed as soon as it beats; its arm is planned
            # again by the job's worker, and the job ends once, with both programs
            second = _cell_job(client)
            helper = _helper_pid(r, seconds=60)
            os.kill(helper, signal.SIGKILL)
            got = _wait(client, second, {"succeeded", "failed"}, seconds=120)
            assert got["status"] == "succeeded", got
            plan = client.get(f"/api/v1/jobs/{second}/plan").json()
            assert all(m["measured"] == 8 for m in plan["machines"])
    finally:
        for w in workers:
            if w.poll() is None:
                w.terminate()
        for w in workers:
            w.wait(20)


def _helper_pid(r: redis_lib.Redis, seconds: float) -> int:
    """The pid of the worker whose heartbeat first appears for an arm."""
    end = time.monotonic() + seconds
    while time.monotonic() < end:
        for key in r.scan_iter(f"{PREFIX}*:beat"):
            for raw in r.hvals(key):
                return int(json.loads(raw)["worker"].rsplit("-", 1)[1])
        time.sleep(0.02)
    raise AssertionError("no helper started an arm")
