"""Progress hooks the worker tests install (``Settings.progress_hook``)."""

from __future__ import annotations

import time


def hang_in_matrix(job_id: str, attempt: int, stage: str, fraction: float) -> None:
    """The matrix stage makes no progress on a job's first attempt: its worker sleeps."""
    if stage == "matrix" and attempt <= 1:
        while True:
            time.sleep(3600)
