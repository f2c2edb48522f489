"""Mesh files stored once, by the SHA-256 of their content, under the data directory."""

from __future__ import annotations

import hashlib
import os
import tempfile
from pathlib import Path


class MeshStore:
    """Content-addressed files: ``meshes/ab/abcdef....<type>``.

    Writes go to a temporary file in the same folder and are renamed into place,
    so a failed write (a full disk) never leaves a half-written mesh behind.
    """

    def __init__(self, root: Path) -> None:
        self.root = Path(root) / "meshes"

    def path(self, sha256: str, file_type: str) -> Path:
        """Where the file with this digest lives."""
        if not (len(sha256) == 64 and all(c in "0123456789abcdef" for c in sha256)):
            raise ValueError("not a sha256 digest")
        safe_type = "".join(c for c in file_type if c.isalnum() or c == ".")
        return self.root / sha256[:2] / f"{sha256}.{safe_type}"

    def put(self, data: bytes, file_type: str) -> str:
        """Store the bytes (once) and return their digest."""
        digest = hashlib.sha256(data).hexdigest()
        target = self.path(digest, file_type)
        if target.exists():
            return digest
        target.parent.mkdir(parents=True, exist_ok=True)
        fd, tmp = tempfile.mkstemp(dir=target.parent, prefix=".incoming-")
        try:
            with os.fdopen(fd, "wb") as fh:
                fh.write(data)
                fh.flush()
                os.fsync(fh.fileno())
            os.replace(tmp, target)
        except BaseException:
            Path(tmp).unlink(missing_ok=True)
            raise
        return digest

    def get(self, sha256: str, file_type: str) -> bytes:
        """The stored bytes."""
        return self.path(sha256, file_type).read_bytes()
