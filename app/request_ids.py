"""Each request's id: the caller's ``X-Request-ID`` when it is a sane token, else a new one.

The id is answered in the ``X-Request-ID`` header, carried in every problem+json body
(:mod:`app.problems`) and named in the log line of every 5xx, so a user's report of an error
can be found in the server's log. A pure ASGI middleware (Starlette's ``BaseHTTPMiddleware``
would run every response through a task and a stream of its own).
"""

from __future__ import annotations

import re
import uuid

from starlette.requests import HTTPConnection
from starlette.types import ASGIApp, Message, Receive, Scope, Send

REQUEST_ID_HEADER = "X-Request-ID"
_SANE = re.compile(r"[A-Za-z0-9._:-]{1,64}")


def request_id_of(request: HTTPConnection) -> str | None:
    """The id :class:`RequestIds` gave the request (None outside it)."""
    state = request.scope.get("state") or {}
    rid = state.get("request_id")
    return str(rid) if rid else None


class RequestIds:
    """Give each HTTP request an id (``scope["state"]["request_id"]``) and answer it in the
    ``X-Request-ID`` header."""

    def __init__(self, app: ASGIApp) -> None:
        self.app = app

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        if scope["type"] != "http":
            await self.app(scope, receive, send)
            return
        given = dict(scope.get("headers") or []).get(b"x-request-id", b"").decode("latin-1")
        rid = given if _SANE.fullmatch(given) else uuid.uuid4().hex
        scope.setdefault("state", {})["request_id"] = rid
        header = (b"x-request-id", rid.encode())

        async def send_with_id(message: Message) -> None:
            if message["type"] == "http.response.start":
                headers = [h for h in message.get("headers", []) if h[0].lower() != header[0]]
                message = {**message, "headers": [*headers, header]}
            await send(message)

        await self.app(scope, receive, send_with_id)
