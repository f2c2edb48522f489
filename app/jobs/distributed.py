"""Large jobs on Celery: the matrix's chunks of pairs shared out through Redis.

The job's worker (the coordinator) puts every chunk on a Redis list and invites helpers
(Celery tasks on any worker) to take chunks from it. The coordinator takes chunks too, so a
job never waits on a helper that does not come; a chunk a helper took but did not finish
within the lease goes back on the list. Results are merged by chunk number, each once.
"""

from __future__ import annotations

import json
import os
import socket
import time
import uuid
from collections.abc import Callable, Iterator
from typing import Any

import numpy as np
import redis

from planner.arrays import FloatArray
from planner.paths.chunks import ChunkResult, ChunkRunner, compute_chunk
from planner.paths.localpath import LocalPathSearch

PREFIX = "probepath:matrix:"
TTL = 24 * 3600
LEDGER = f"{PREFIX}ledger"
"""A hash: chunks computed per worker process (host-pid), over every job; for operators
and the scale-out test, which shows both workers did work."""


def worker_name() -> str:
    """This process as the ledger names it."""
    return f"{socket.gethostname()}-{os.getpid()}"


def _keys(tag: str) -> tuple[str, str, str, str]:
    return (f"{PREFIX}{tag}:context", f"{PREFIX}{tag}:todo", f"{PREFIX}{tag}:done",
            f"{PREFIX}{tag}:taken")


def distributed_runner(broker_url: str, context: dict[str, Any],
                       search: Callable[[], LocalPathSearch], invite: Callable[[str], None],
                       helpers: int, lease: float) -> ChunkRunner:
    """A chunk runner that shares chunks with up to ``helpers`` helper tasks.

    Parameters
    ----------
    broker_url : str
        Redis URL.
    context : dict
        What a helper needs to prepare the body (body id, configuration).
    search : callable
        Builds the coordinator's own local-path search (called once, lazily).
    invite : callable
        Sends one helper task for a tag.
    helpers : int
    lease : float
        Seconds after which a taken chunk without a result is handed out again.
    """

    def run(chunks: list[Any], points: FloatArray, normals: FloatArray) -> Iterator[ChunkResult]:
        if not chunks:  # nothing to hand out (Redis refuses an RPUSH of no values)
            return
        r = redis.Redis.from_url(broker_url)
        tag = uuid.uuid4().hex
        ctx, todo, done, taken = _keys(tag)
        r.set(ctx, json.dumps({**context, "points": np.asarray(points).tolist(),
                               "normals": np.asarray(normals).tolist()}), ex=TTL)
        r.rpush(todo, *[json.dumps({"i": k, "pairs": c.tolist()}) for k, c in enumerate(chunks)])
        for key in (todo, done, taken):
            r.expire(key, TTL)
        for _ in range(helpers):
            invite(tag)
        got: set[int] = set()
        own: LocalPathSearch | None = None
        quiet_since = time.monotonic()
        try:
            while len(got) < len(chunks):
                item = r.lpop(todo)
                if item is not None:
                    data = json.loads(item)  # type: ignore[arg-type]
                    if data["i"] in got:
                        continue
                    own = own or search()
                    pairs = np.asarray(data["pairs"], dtype=np.int64).reshape(-1, 2)
                    got.add(data["i"])
                    quiet_since = time.monotonic()
                    result = compute_chunk(own, np.asarray(points), np.asarray(normals), pairs)
                    r.hincrby(LEDGER, worker_name(), 1)
                    yield result
                    continue
                popped = r.blpop([done], timeout=1)
                if popped is not None:
                    data = json.loads(popped[1])
                    quiet_since = time.monotonic()
                    if data["i"] not in got:
                        got.add(data["i"])
                        yield ChunkResult.from_dict(data["result"])
                    continue
                if time.monotonic() - quiet_since > lease:  # a helper died holding chunks
                    stamps = {int(k): float(v) for k, v in r.hgetall(taken).items()}
                    for k in range(len(chunks)):
                        if k not in got and time.time() - stamps.get(k, 0.0) > lease:
                            r.hdel(taken, k)
                            r.rpush(todo, json.dumps({"i": k, "pairs": chunks[k].tolist()}))
                    quiet_since = time.monotonic()
        finally:
            r.delete(ctx, todo, done, taken)

    return run


def help_with(broker_url: str, tag: str,
              search_for: Callable[[dict[str, Any]], LocalPathSearch]) -> int:
    """Take chunks of the tagged matrix until none is left; returns how many."""
    r = redis.Redis.from_url(broker_url)
    ctx, todo, done, taken = _keys(tag)
    raw = r.get(ctx)
    if raw is None:
        return 0
    context = json.loads(raw)
    points = np.asarray(context["points"], dtype=np.float64)
    normals = np.asarray(context["normals"], dtype=np.float64)
    search: LocalPathSearch | None = None
    count = 0
    while (item := r.lpop(todo)) is not None:
        data = json.loads(item)  # type: ignore[arg-type]
        r.hset(taken, data["i"], time.time())
        search = search or search_for(context)
        pairs = np.asarray(data["pairs"], dtype=np.int64).reshape(-1, 2)
        result = compute_chunk(search, points, normals, pairs)
        r.rpush(done, json.dumps({"i": data["i"], "result": result.to_dict()}))
        r.hincrby(LEDGER, worker_name(), 1)
        count += 1
    return count
