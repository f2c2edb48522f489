"""One timer and progress reporter for every stage of a plan."""

from __future__ import annotations

import contextlib
import threading
import time
from collections.abc import Callable, Iterator

from planner.sequencing import MaxRuntime, StoppingCriterion

Progress = Callable[[str, float], None]
"""Called with (stage name, fraction of that stage done)."""

StageReport = Callable[[float], None]
"""One stage's progress: called with the fraction of it done."""


class StageClock:
    """Times the stages of a plan and forwards their progress.

    A stage may run more than once (the verifier's repairs go back to the legs): its
    seconds add up. :attr:`seconds` keeps the stages in the order they first ran.

    Parameters
    ----------
    progress : callable, optional
        Gets every report as (stage, fraction).
    """

    def __init__(self, progress: Progress | None = None) -> None:
        self.progress: Progress = progress or (lambda stage, f: None)
        self.seconds: dict[str, float] = {}

    def reporter(self, stage: str) -> StageReport:
        """``stage``'s progress reports."""
        return lambda f: self.progress(stage, f)

    @contextlib.contextmanager
    def stage(self, name: str, announce: bool = True,
              timed_as: str | None = None) -> Iterator[StageReport]:
        """Time the block as stage ``name`` (reported at 0 first, unless not ``announce``);
        yields its progress reporter. ``timed_as`` books the seconds under another stage
        (the orientations search counts as sequencing, as it always has)."""
        if announce:
            self.progress(name, 0.0)
        key = timed_as or name
        self.seconds.setdefault(key, 0.0)
        start = time.perf_counter()
        try:
            yield self.reporter(name)
        finally:
            self.seconds[key] += time.perf_counter() - start

    def done(self) -> None:
        """The plan's last report."""
        self.progress("done", 1.0)


@contextlib.contextmanager
def time_progress(report: StageReport, stop: StoppingCriterion | None,
                  every: float = 0.5) -> Iterator[None]:
    """Reports the elapsed share of a time-limited solver's budget while it runs.

    The solvers' inner loops (fast-tsp's C loop among them) take no progress callback, but
    every one of them ends at its time budget: so the share of the budget gone is its
    progress. Reporting stops when the budget is spent, so a call that overruns it shows
    no further progress (and a job's liveness check sees it stall). A report that raises
    (a cancelled job) ends the reporting; the caller's own checks act on the cancel.
    """
    seconds = stop.seconds if isinstance(stop, MaxRuntime) else None
    done = threading.Event()

    def tick() -> None:
        start = time.monotonic()
        while seconds and not done.wait(every):
            share = (time.monotonic() - start) / seconds
            if share >= 1.0:
                return
            try:
                report(share)
            except Exception:
                return

    thread = threading.Thread(target=tick, daemon=True, name="probepath-sequence-progress")
    thread.start()
    try:
        yield
    finally:
        done.set()
        thread.join()
