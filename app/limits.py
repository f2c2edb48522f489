"""A byte limit on every request body, counted as it arrives.

Starlette has no request-size limit of its own and a JSON body is read whole before a route
sees it, so this ASGI middleware refuses a body over ``limit`` bytes: at once when its
Content-Length says so, else at the chunk that passes the limit, the rest unread (the route's
read raises :class:`BodyTooLarge`, an HTTP exception FastAPI passes on, which
:mod:`app.problems` answers as a 413 problem). Routes that take uploads count again with
their own field names.
"""

from __future__ import annotations

import json
from typing import Any

from starlette.types import ASGIApp, Message, Receive, Scope, Send

from app.problems import PROBLEM, BodyTooLarge


class BodyLimit:
    """Refuse request bodies over their limit with 413 problem+json: ``limit`` bytes for
    uploads (multipart forms: meshes, MP files), ``json_limit`` for every other body (JSON
    MP sets and jobs: a JSON body is read whole and parsed in memory)."""

    def __init__(self, app: ASGIApp, limit: int, json_limit: int | None = None) -> None:
        self.app = app
        self.limit = limit
        self.json_limit = limit if json_limit is None else json_limit

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        if scope["type"] != "http":
            await self.app(scope, receive, send)
            return
        headers = dict(scope.get("headers") or [])
        upload = headers.get(b"content-type", b"").startswith(b"multipart/form-data")
        limit = self.limit if upload else self.json_limit
        what = "the body" if upload else "the JSON body"
        declared = headers.get(b"content-length", b"")
        if declared.isdigit() and int(declared) > limit:
            await self._refuse(scope, send, f"{what} of {int(declared)} bytes exceeds the limit of "
                                     f"{limit} bytes")
            return
        seen = 0

        async def counted() -> Message:
            nonlocal seen
            message = await receive()
            if message["type"] == "http.request":
                seen += len(message.get("body", b""))
                if seen > limit:
                    raise BodyTooLarge(limit)
            return message

        await self.app(scope, counted, send)

    @staticmethod
    async def _refuse(scope: Scope, send: Send, detail: str) -> None:
        body: dict[str, Any] = {"type": "about:blank", "title": "Payload too large", "status": 413,
                                "detail": detail, "field": "body"}
        rid = (scope.get("state") or {}).get("request_id")
        if rid:
            body["request_id"] = rid
        data = json.dumps(body).encode()
        await send({"type": "http.response.start", "status": 413,
                    "headers": [(b"content-type", PROBLEM.encode()),
                                (b"content-length", str(len(data)).encode())]})
        await send({"type": "http.response.body", "body": data})
