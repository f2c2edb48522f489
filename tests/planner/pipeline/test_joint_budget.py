"""The joint orientation search within its budget: where its ruin and recreate runs, and
the progress it reports meanwhile."""

from __future__ import annotations

import time

import numpy as np
import pytest

import planner.pipeline.joint as joint
from planner.pipeline import Problem, plan
from planner.points import MPSet
from planner.sequencing import MaxRuntime
from tests.scenes import bridge_config, mp, sheet

CONFIG = bridge_config(home=(200.0, 100.0, 400.0))


def _problem() -> Problem:
    """Eight MPs leaning 25 deg to alternate sides: the joint search has work to do."""
    s, c = np.sin(np.radians(25)), np.cos(np.radians(25))
    mps = MPSet([mp(f"M{k}", (40.0 + 40 * k, 40.0 + 30 * (k % 2), 0.0),
                    (0.0, s if k % 2 else -s, c)) for k in range(8)])
    return Problem(sheet(400.0), mps)


def _ruins_side_by_side(monkeypatch: pytest.MonkeyPatch, seconds: float) -> int:
    """How many times a plan of ``seconds`` with two workers ran ruin and recreate once per
    worker (a process pool's start), its searches done in this process instead."""
    calls = []

    def in_this_process(tour, chosen, choices, translation, home, config, deadline, seeds,
                        workers, temperature, hot):
        calls.append(deadline - time.monotonic())
        return joint.ruin_and_recreate(tour, chosen, choices, translation, home, config,
                                       deadline, seeds[0], temperature, hot=hot)

    monkeypatch.setattr(joint, "ruin_side_by_side", in_this_process)
    plan(_problem(), CONFIG, stop=MaxRuntime(seconds), workers=2)
    return len(calls)


def test_a_search_with_little_time_left_runs_its_ruin_in_this_process(monkeypatch) -> None:
    """A plan of 0.5 s leaves its ruin and recreate under a second, much less than a pool's
    start (SIDE_BY_SIDE_MIN_SECONDS): it runs here; with the limit lowered under what is left
    the same plan would start the pool."""
    assert joint.SIDE_BY_SIDE_MIN_SECONDS > 1.0
    assert _ruins_side_by_side(monkeypatch, 0.5) == 0
    monkeypatch.setattr(joint, "SIDE_BY_SIDE_MIN_SECONDS", 0.0)
    assert _ruins_side_by_side(monkeypatch, 0.5) == 1


def test_the_joint_search_reports_its_progress_while_its_ruin_and_recreate_runs() -> None:
    """Given 3 s (twice a 1.5 s plan), the search on eight MPs ends its starts at once and
    then ruins and recreates to its budget's end: it reports the share of the budget spent
    at least every 1.5 s meanwhile (a job's liveness check reads these), up to 1."""
    heard: list[tuple[float, float]] = []

    def progress(stage: str, fraction: float) -> None:
        if stage == "orientations":
            heard.append((time.monotonic(), fraction))

    result = plan(_problem(), CONFIG, stop=MaxRuntime(1.5), workers=1, progress=progress)
    stats = result.matrix_stats
    assert stats["joint_search_budget"] == pytest.approx(3.0)
    times = np.array([t for t, _ in heard])
    fractions = np.array([f for _, f in heard])
    assert times[-1] - times[0] > 2.0, "the search did not run to its budget"
    assert np.diff(times).max() < 1.5, "a stretch of the search reported nothing"
    assert fractions.max() <= 1.0
    assert fractions[-1] > 0.6


def test_the_legs_stage_reports_its_progress_while_the_realised_polish_runs(
        monkeypatch) -> None:
    """A realised polish that takes its whole budget (2 s here: it is made to wait out what
    its rounds leave) is reported on at least every 1.5 s: the share of its budget spent."""
    import planner.pipeline.machine as machine
    from planner.pipeline import SearchBudget

    real = machine.polish_realised
    ran: list[float] = []

    def slow_polish(*args, **kwargs):
        ran.append(time.monotonic())
        got = real(*args, **kwargs)
        time.sleep(max(0.0, args[7] - (time.monotonic() - ran[0])))  # its budget, s
        ran.append(time.monotonic())
        return got

    monkeypatch.setattr(machine, "polish_realised", slow_polish)
    heard: list[float] = []

    def progress(stage: str, fraction: float) -> None:
        if stage == "legs":
            heard.append(time.monotonic())

    budget = SearchBudget(polish_budget_share=2.0, joint_budget_share=0.2)
    plan(_problem(), CONFIG, stop=MaxRuntime(1.0), workers=1, progress=progress,
         budget=budget)
    began, ended = ran
    assert ended - began > 1.9
    marks = np.array([began, *(t for t in heard if began < t < ended), ended])
    assert np.diff(marks).max() < 1.5, "the polish reported nothing for 1.5 s"
