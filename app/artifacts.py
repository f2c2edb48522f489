"""What a finished job's results render to (report, pictures, 3D scene), made once and kept.

A succeeded job's result never changes, so its renderings are files under
``data_dir/artifacts/<job id>/``: the first request renders (matplotlib, seconds), later ones
read the file. Written to a temporary file and renamed into place, so two requests rendering
at once both end with one whole file.
"""

from __future__ import annotations

import os
import re
import shutil
import tempfile
from collections.abc import Callable
from pathlib import Path

_NAME = re.compile(r"^[A-Za-z0-9_.-]{1,64}$")


class Artifacts:
    """Rendered results per job under ``root/artifacts``."""

    def __init__(self, root: Path) -> None:
        self.root = Path(root) / "artifacts"

    def _path(self, job_id: str, name: str) -> Path:
        if not (_NAME.match(job_id) and _NAME.match(name)):
            raise ValueError("job ids and artifact names are plain file names")
        return self.root / job_id / name

    def get_or_make(self, job_id: str, name: str, make: Callable[[], bytes]) -> bytes:
        """The stored artifact, or ``make()`` stored first."""
        path = self._path(job_id, name)
        if path.is_file():
            return path.read_bytes()
        data = make()
        path.parent.mkdir(parents=True, exist_ok=True)
        fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=".rendering-")
        try:
            with os.fdopen(fd, "wb") as fh:
                fh.write(data)
            os.replace(tmp, path)
        except BaseException:
            Path(tmp).unlink(missing_ok=True)
            raise
        return data

    def kept(self, job_id: str, name: str) -> bytes | None:
        """The stored artifact's bytes, or None when it has not been made."""
        path = self._path(job_id, name)
        try:
            return path.read_bytes()
        except FileNotFoundError:
            return None

    def forget(self, job_id: str) -> None:
        """Remove a deleted job's artifacts."""
        folder = self._path(job_id, "x").parent
        if folder.is_dir():
            shutil.rmtree(folder, ignore_errors=True)

    def made(self, job_id: str) -> list[str]:
        """Names of the artifacts kept for a job."""
        folder = self.root / job_id
        return sorted(p.name for p in folder.iterdir()) if folder.is_dir() else []
