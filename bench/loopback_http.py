"""A minimal asyncio HTTP/1.1 client for load on loopback: GET only, keep-alive.

Written by hand because the load must cost the machine less than the service it measures:
httpx's async client spent about 2.4 ms of CPU per request here (93% of a core for 384
requests/s, more than the service's own 1.6 ms), so with 200 pollers on two cores the
client, not the service, set the latency. A request here is one write and two reads on an
asyncio stream. It understands only what uvicorn answers to a GET: a status line, headers
and a ``Content-Length`` body.
"""

from __future__ import annotations

import asyncio
import time
from dataclasses import dataclass


@dataclass
class Answer:
    """One request's outcome: status (0 for a timeout or a broken connection), the
    ``Retry-After`` header if any, and seconds from the request's start to its answer."""

    status: int
    retry_after: str | None
    seconds: float


class Connection:
    """One keep-alive connection to ``host:port``, opened on first use and again after the
    server closed it."""

    def __init__(self, host: str, port: int) -> None:
        self.host, self.port = host, port
        self._reader: asyncio.StreamReader | None = None
        self._writer: asyncio.StreamWriter | None = None

    async def get(self, path: str, timeout: float) -> Answer:
        """GET ``path``; a timeout or a failure is answered with status 0."""
        t0 = time.perf_counter()
        try:
            status, retry, _ = await asyncio.wait_for(self._get(path), timeout)
        except (TimeoutError, OSError, asyncio.IncompleteReadError, ValueError):
            self.close()
            status, retry = 0, None
        return Answer(status, retry, time.perf_counter() - t0)

    async def get_body(self, path: str, timeout: float) -> tuple[int, bytes]:
        """GET ``path``: status and body (raises on a timeout or failure)."""
        status, _, body = await asyncio.wait_for(self._get(path), timeout)
        return status, body

    async def _get(self, path: str) -> tuple[int, str | None, bytes]:
        if self._writer is None:
            self._reader, self._writer = await asyncio.open_connection(self.host, self.port)
        assert self._reader is not None
        self._writer.write(f"GET {path} HTTP/1.1\r\nHost: {self.host}\r\n\r\n".encode())
        head = (await self._reader.readuntil(b"\r\n\r\n")).decode("latin-1").split("\r\n")
        status = int(head[0].split(" ", 2)[1])
        headers = {k.strip().lower(): v.strip()
                   for k, _, v in (line.partition(":") for line in head[1:] if line)}
        if "content-length" not in headers:
            raise ValueError("no Content-Length (chunked answers are not understood)")
        body = await self._reader.readexactly(int(headers["content-length"]))
        if headers.get("connection", "").lower() == "close":
            self.close()
        return status, headers.get("retry-after"), body

    def close(self) -> None:
        """Drop the connection (the next request opens a new one)."""
        if self._writer is not None:
            self._writer.close()
        self._reader = self._writer = None
