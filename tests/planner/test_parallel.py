"""The planner's worker processes start clean and report a broken start instead of hanging."""

from __future__ import annotations

import os
import pickle
import signal
import subprocess
import sys
import threading
import time
from collections.abc import Callable, Mapping
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from planner.config import PlanConfig
from planner.errors import InputError
from planner.geometry.body import body_from_arrays
from planner.geometry.bvh import BodyBVH
from planner.parallel import OWNER_POLL, map_in_workers, run_side_by_side

LOCK = threading.Lock()


def _what_the_worker_sees(state: Mapping[str, Any], item: int) -> dict[str, object]:
    got = LOCK.acquire(timeout=2)
    if got:
        LOCK.release()
    return {"item": item, "lock_free": got, "sigterm": signal.getsignal(signal.SIGTERM),
            "parent": os.getppid(), "pid": os.getpid(), "value": state["value"]}


def _within(seconds: float, run: Callable[[], list[Any]]) -> list[Any]:
    """``run()``, failing the test (not hanging it) when it does not end in time."""
    out: list[list[Any]] = []
    raised: list[BaseException] = []

    def target() -> None:
        try:
            out.append(run())
        except BaseException as exc:  # handed to the test's thread
            raised.append(exc)

    thread = threading.Thread(target=target, daemon=True)
    thread.start()
    thread.join(seconds)
    assert not thread.is_alive(), f"the workers hung for {seconds:g} s"
    if raised:
        raise raised[0]
    return out[0]


def test_workers_do_not_inherit_held_locks_or_signal_handlers() -> None:
    previous = signal.signal(signal.SIGTERM, lambda *_: None)
    LOCK.acquire()  # as a heartbeat thread holding a lock at the moment a pool starts
    try:
        seen = _within(60, lambda: list(map_in_workers(_what_the_worker_sees, [1, 2, 3],
                                                       {"value": 7}, workers=2)))
    finally:
        LOCK.release()
        signal.signal(signal.SIGTERM, previous)
    assert [s["item"] for s in seen] == [1, 2, 3]
    assert all(s["value"] == 7 for s in seen)
    assert all(s["lock_free"] for s in seen), "a worker found the caller's lock held: forked"
    assert all(s["sigterm"] == signal.SIG_DFL for s in seen)
    assert all(s["parent"] != os.getpid() for s in seen)


def _refuse() -> None:
    raise ValueError("cannot be loaded here")


class _Unloadable:
    def __reduce__(self) -> tuple[object, tuple[()]]:
        return _refuse, ()


def _identity(state: Mapping[str, Any], item: int) -> int:
    return item


def test_a_state_the_workers_cannot_load_raises_instead_of_hanging() -> None:
    with pytest.raises(RuntimeError, match="could not load the shared state"):
        _within(60, lambda: list(map_in_workers(_identity, [1, 2, 3], {"bad": _Unloadable()},
                                                workers=2)))


def test_a_pickled_body_bvh_is_rebuilt_and_answers_the_same() -> None:
    v = np.array([[0, 0, 0], [100, 0, 0], [0, 100, 0]], dtype=float)
    body = body_from_arrays(v, np.array([[0, 1, 2]]))
    bvh = BodyBVH(body, PlanConfig().clearance)
    copy = pickle.loads(pickle.dumps(bvh))
    for a, b in [((10, 10, 2), (20, 20, 2)), ((10, 10, 10), (20, 20, 10))]:
        pa, pb = np.array(a, float), np.array(b, float)
        assert copy.segment_is_free(pa, pb) == bvh.segment_is_free(pa, pb)
    assert not copy.segment_is_free(np.array([10.0, 10, 2]), np.array([20.0, 20, 2]))
    assert copy.segment_is_free(np.array([10.0, 10, 10]), np.array([20.0, 20, 10]))


def _array_view(state: Mapping[str, Any], k: int) -> tuple[str, bool, float, str]:
    a = state["big"]
    return (type(a).__name__, bool(a.flags.writeable), float(a[k].sum()),
            str(getattr(a, "filename", "")))


def test_large_state_arrays_are_mapped_from_one_file_not_copied_per_worker(tmp_path) -> None:
    """An array of the state above SHARED_BYTES reaches every worker as a read-only map of
    the same file (the body's nodes take their memory once); the values are the caller's,
    small arrays are plain copies, and the files are gone when the call ends."""
    from planner.parallel import SHARED_BYTES

    big = np.arange(SHARED_BYTES // 8 + 30, dtype=np.float64)
    got = list(map_in_workers(_array_view, [0, 1, 2, 3], {"big": big.reshape(-1, 2)}, 2))
    assert {g[0] for g in got} == {"memmap"} and not any(g[1] for g in got)
    assert [g[2] for g in got] == [float(big.reshape(-1, 2)[k].sum()) for k in range(4)]
    files = {g[3] for g in got}
    assert len(files) == 1
    assert not os.path.exists(files.pop())
    small = list(map_in_workers(_array_view, [0, 1], {"big": np.ones((4, 2))}, 2))
    assert {g[0] for g in small} == {"ndarray"}


def _note_pid_and_wait(state: Mapping[str, Any], item: int) -> int:
    with open(os.path.join(state["folder"], f"{os.getpid()}.pid"), "w"):
        pass
    time.sleep(120)
    return item


_KILLED_OWNER = """
from planner.parallel import OWNER_POLL, map_in_workers
from tests.planner.test_parallel import _note_pid_and_wait
list(map_in_workers(_note_pid_and_wait, [1, 2], {{"folder": {folder!r}}}, workers=2))
"""


def _running(pid: int) -> bool:
    try:
        with open(f"/proc/{pid}/stat") as f:
            return f.read().rsplit(")", 1)[1].split()[0] != "Z"
    except FileNotFoundError:
        return False


@pytest.mark.skipif(not os.path.isdir("/proc"), reason="reads process states from /proc")
def test_pool_workers_end_when_the_process_that_started_them_is_killed(tmp_path) -> None:
    """A job's worker killed (SIGKILL) in the middle of a pool leaves no worker behind:
    each ends within seconds (before, they waited for work for ever, each holding its fork
    server and the call's state)."""
    root = Path(__file__).resolve().parents[2]
    owner = subprocess.Popen([sys.executable, "-c", _KILLED_OWNER.format(folder=str(tmp_path))],
                             cwd=root, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    end = time.monotonic() + 60
    while len(list(tmp_path.glob("*.pid"))) < 2:
        assert owner.poll() is None, owner.stderr.read().decode()[-2000:] if owner.stderr else ""
        assert time.monotonic() < end, "the pool's workers did not start"
        time.sleep(0.1)
    workers = [int(p.stem) for p in tmp_path.glob("*.pid")]
    assert all(_running(pid) for pid in workers)
    owner.kill()
    owner.wait(10)
    end = time.monotonic() + 10 * OWNER_POLL
    while any(_running(pid) for pid in workers) and time.monotonic() < end:
        time.sleep(0.2)
    assert not any(_running(pid) for pid in workers), "a pool worker outlived its owner"


def _meet_the_other_side(state: Mapping[str, Any], k: int,
                         report: Callable[[str, float], None]) -> tuple[int, bool]:
    """Side ``k`` says it runs, then waits for the other: True when both ran at once."""
    folder = Path(state["folder"])
    (folder / f"side-{k}").touch()
    report(f"side {k}", 0.5)
    end = time.monotonic() + 30
    while not (folder / f"side-{1 - k}").exists():
        if time.monotonic() > end:
            return k, False
        time.sleep(0.05)
    return k, True


def test_sides_run_at_the_same_time_and_relay_their_progress(tmp_path) -> None:
    seen: list[tuple[str, float]] = []
    out = _within(60, lambda: run_side_by_side(_meet_the_other_side, [0, 1],
                                               {"folder": str(tmp_path)},
                                               lambda stage, f: seen.append((stage, f))))
    assert out == [(0, True), (1, True)]
    assert sorted(seen) == [("side 0", 0.5), ("side 1", 0.5)]


def _fail_or_die(state: Mapping[str, Any], k: int,
                 report: Callable[[str, float], None]) -> int:
    if k == 1 and state["how"] == "raise":
        raise InputError("config.cell", "side one's bad input")
    if k == 1:
        os._exit(7)  # as a side killed by the kernel's OOM killer
    time.sleep(0.5)
    return k


def test_a_side_error_reaches_the_caller_with_its_type_and_where_it_was() -> None:
    with pytest.raises(InputError) as err:
        _within(60, lambda: run_side_by_side(_fail_or_die, [0, 1], {"how": "raise"}))
    assert err.value.field == "config.cell"
    assert any("side 1" in note and "_fail_or_die" in note
               for note in getattr(err.value, "__notes__", []))


def test_a_side_that_dies_without_a_result_is_an_error_not_a_hang() -> None:
    with pytest.raises(RuntimeError, match="exit code 7"):
        _within(60, lambda: run_side_by_side(_fail_or_die, [0, 1], {"how": "die"}))


def _note_pid_and_sleep(state: Mapping[str, Any], k: int,
                        report: Callable[[str, float], None]) -> int:
    with open(os.path.join(state["folder"], f"{os.getpid()}.pid"), "w"):
        pass
    report("started", 0.0)
    time.sleep(120)
    return k


@pytest.mark.skipif(not os.path.isdir("/proc"), reason="reads process states from /proc")
def test_a_progress_callback_that_raises_ends_every_side(tmp_path) -> None:
    """A job cancelled while its arms run: the relay's exception stops both sides."""
    def cancel(stage: str, f: float) -> None:
        if len(list(tmp_path.glob("*.pid"))) == 2:
            raise KeyboardInterrupt("cancelled")

    with pytest.raises(KeyboardInterrupt):
        _within(60, lambda: run_side_by_side(_note_pid_and_sleep, [0, 1],
                                             {"folder": str(tmp_path)}, cancel))
    sides = [int(p.stem) for p in tmp_path.glob("*.pid")]
    assert len(sides) == 2 and not any(_running(pid) for pid in sides)


def test_the_first_item_can_run_here_beside_the_others(tmp_path) -> None:
    seen: list[tuple[str, float]] = []
    out = _within(60, lambda: run_side_by_side(_meet_the_other_side, [0, 1],
                                               {"folder": str(tmp_path)},
                                               lambda stage, f: seen.append((stage, f)),
                                               here=True))
    assert out == [(0, True), (1, True)]
    assert sorted(seen) == [("side 0", 0.5), ("side 1", 0.5)]


def _report_until_stopped(state: Mapping[str, Any], k: int,
                          report: Callable[[str, float], None]) -> int:
    if k == 1:
        raise InputError("config.cell", "the other side's bad input")
    end = time.monotonic() + 30
    while time.monotonic() < end:  # the first, here: reports until the other's error stops it
        report("here", 0.0)
        time.sleep(0.05)
    return k


def test_a_sides_error_stops_the_item_run_here_at_its_next_report() -> None:
    t = time.monotonic()
    with pytest.raises(InputError, match="the other side's bad input"):
        _within(60, lambda: run_side_by_side(_report_until_stopped, [0, 1], {}, here=True))
    assert time.monotonic() - t < 20
