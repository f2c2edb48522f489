"""A cell job's two arms on two Celery workers: one planned by the job's worker, the other
by a helper task on any worker, through Redis.

The job's worker (the coordinator) puts both arms on a Redis list and invites one helper.
Each side takes an arm from the list; the coordinator plans the one it takes, then waits
for the other's result, relaying the helper's progress to the job. An arm nobody took is
planned by the coordinator; so is one whose helper stops beating its heartbeat for
``lease`` seconds (a killed worker): a job never waits on a helper that does not come, nor
on one that died. A result that arrives twice is taken once.
"""

from __future__ import annotations

import json
import threading
import time
import uuid
from collections.abc import Callable, Sequence
from typing import Any

import redis

from app.jobs.distributed import worker_name
from planner.cell.arms import Arm, ArmPlan, ArmRunner, PlanHere
from planner.errors import InputError, PlanningError
from planner.pipeline.clock import Progress
from planner.pipeline.result import PlanResult

PREFIX = "probepath:arms:"
TTL = 24 * 3600
LEDGER = f"{PREFIX}ledger"
"""A hash: arms planned per worker process (host-pid) and tag, for operators and the test
that shows a job's two arms ran on two workers."""
BEAT = 1.0
"""s between a helper's heartbeats while it plans an arm."""

PlanElsewhere = Callable[[dict[str, Any], dict[str, Any], Progress], ArmPlan]
"""A helper's planning of an arm: from the job's context and the arm's data (name, config,
MP ids), its stages reported to the progress callback."""


def _keys(tag: str) -> tuple[str, str, str, str]:
    return (f"{PREFIX}{tag}:context", f"{PREFIX}{tag}:todo", f"{PREFIX}{tag}:done",
            f"{PREFIX}{tag}:beat")


def arm_data(k: int, arm: Arm) -> dict[str, Any]:
    """What a helper needs of arm ``k`` besides the job: its name, configuration (machine,
    home, keep-out) and MPs (by id, in the MP set's order)."""
    return {"k": k, "name": arm.name, "config": arm.config.model_dump(mode="json"),
            "mp_ids": [m.id for m in arm.mps]}


def distributed_arms(broker_url: str, context: dict[str, Any],
                     invite: Callable[[str], None], lease: float,
                     report: Progress | None = None) -> ArmRunner:
    """An arm runner that shares a split's arms with a helper task.

    Parameters
    ----------
    broker_url : str
        Redis URL.
    context : dict
        What a helper needs to load the job (its id).
    invite : callable
        Sends one helper task for a tag.
    lease : float
        s without a heartbeat after which a helper's arm is planned here.
    report : callable, optional
        Gets the helper's progress while this worker waits for it (the job's lease).
    """

    def run(arms: Sequence[Arm], plan_here: PlanHere) -> list[ArmPlan]:
        r = redis.Redis.from_url(broker_url)
        tag = uuid.uuid4().hex
        ctx, todo, done, beat = _keys(tag)
        r.set(ctx, json.dumps(context), ex=TTL)
        r.rpush(todo, *[json.dumps({"k": k}) for k in range(len(arms))])
        r.set(f"{PREFIX}{tag}:arms", json.dumps([arm_data(k, a) for k, a in enumerate(arms)]),
              ex=TTL)
        for key in (todo, done, beat):
            r.expire(key, TTL)
        for _ in range(len(arms) - 1):
            invite(tag)
        results: dict[int, ArmPlan] = {}
        relay = report or (lambda stage, f: None)
        heard: dict[int, tuple[str, float]] = {}
        missing: dict[int, float] = {}  # arms neither done nor beating, since when
        try:
            while len(results) < len(arms):
                item = r.lpop(todo)
                if item is not None:
                    k = int(json.loads(item)["k"])  # type: ignore[arg-type]
                    if k not in results:
                        results[k] = plan_here(arms[k], relay)
                        r.hincrby(LEDGER, f"{worker_name()}:{tag}", 1)
                    continue
                popped = r.blpop([done], timeout=1)
                if popped is not None:
                    data = json.loads(popped[1])
                    if int(data["k"]) not in results:
                        results[int(data["k"])] = _received(data)
                    continue
                beats = {int(k): json.loads(v) for k, v in r.hgetall(beat).items()}
                for k in [k for k in range(len(arms)) if k not in results]:
                    state = beats.get(k)
                    now = time.time()
                    if state is None:  # taken, and no heartbeat yet (or never)
                        if now - missing.setdefault(k, now) <= lease:
                            continue
                    elif now - float(state["t"]) <= lease:
                        said = (str(state["stage"]), float(state["f"]))
                        if heard.get(k) != said:  # only news: a stuck helper stalls the job
                            heard[k] = said
                            relay(*said)
                        continue
                    r.hdel(beat, str(k))  # the helper died: the arm is planned here
                    results[k] = plan_here(arms[k], relay)
        finally:
            r.delete(ctx, todo, done, beat, f"{PREFIX}{tag}:arms")
        return [results[k] for k in range(len(arms))]

    return run


def _received(data: dict[str, Any]) -> ArmPlan:
    """A helper's arm plan from its message, or its error raised as the planner's."""
    if "error" in data:
        if data.get("kind") == "InputError":
            raise InputError(data.get("field", "config.cell"), data["error"])
        raise PlanningError(data["error"])
    return ArmPlan(PlanResult.from_dict(data["result"]), float(data["started"]),
                   float(data["finished"]))


def help_with_arm(broker_url: str, tag: str, plan_elsewhere: PlanElsewhere) -> int:
    """Take an arm of the tagged split, if one is left, and plan it; returns how many (0
    or 1). A heartbeat thread tells the coordinator this worker lives."""
    r = redis.Redis.from_url(broker_url)
    ctx, todo, done, beat = _keys(tag)
    raw, arms = r.get(ctx), r.get(f"{PREFIX}{tag}:arms")
    item = r.lpop(todo) if raw is not None and arms is not None else None
    if item is None:
        return 0
    k = int(json.loads(item)["k"])  # type: ignore[arg-type]
    data = json.loads(arms)[k]  # type: ignore[arg-type]
    state = {"stage": f"{data['name']} starting", "f": 0.0, "worker": worker_name()}
    stop = threading.Event()

    def heartbeat() -> None:
        while True:
            r.hset(beat, str(k), json.dumps({**state, "t": time.time()}))
            if stop.wait(BEAT):
                return

    def progress(stage: str, fraction: float) -> None:
        state.update(stage=stage, f=fraction)

    thread = threading.Thread(target=heartbeat, daemon=True)
    thread.start()
    try:
        plan = plan_elsewhere(json.loads(raw), data, progress)  # type: ignore[arg-type]
        message: dict[str, Any] = {"k": k, "result": plan.result.to_dict(),
                                   "started": plan.started, "finished": plan.finished}
    except InputError as exc:
        message = {"k": k, "error": exc.reason, "field": exc.field, "kind": "InputError"}
    except PlanningError as exc:
        message = {"k": k, "error": str(exc), "kind": "PlanningError"}
    finally:
        stop.set()
        thread.join()
    r.rpush(done, json.dumps(message))
    r.hdel(beat, str(k))
    r.hincrby(LEDGER, f"{worker_name()}:{tag}", 1)
    return 1
