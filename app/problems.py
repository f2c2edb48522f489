"""Errors as RFC 9457 problem details (``application/problem+json``)."""

from __future__ import annotations

import errno
from typing import Any

from fastapi import FastAPI, Request
from fastapi.exceptions import RequestValidationError
from fastapi.responses import JSONResponse
from pydantic import BaseModel
from sqlalchemy.exc import IntegrityError, OperationalError, SQLAlchemyError
from starlette.exceptions import HTTPException as StarletteHTTPException
from starlette.routing import Match

from planner.errors import InputError, first_error

PROBLEM = "application/problem+json"


class Problem(BaseModel):
    """The problem+json body of every error."""

    type: str = "about:blank"
    title: str
    status: int
    detail: str
    field: str | None = None


class ProblemError(Exception):
    """An error that becomes a problem+json response with its own status."""

    status = 400
    title = "Bad request"

    def __init__(self, detail: str, field: str | None = None) -> None:
        super().__init__(detail)
        self.detail = detail
        self.field = field


class Unauthorized(ProblemError):
    """401: no or a wrong API key."""

    status, title = 401, "Unauthorized"


class NotFound(ProblemError):
    """404."""

    status, title = 404, "Not found"


class Conflict(ProblemError):
    """409."""

    status, title = 409, "Conflict"


class Invalid(ProblemError):
    """422: the input was understood but cannot be used."""

    status, title = 422, "Invalid input"


class TooLarge(ProblemError):
    """413."""

    status, title = 413, "Payload too large"


class Unavailable(ProblemError):
    """503: the database cannot be reached (raised for SQLAlchemy's OperationalError)."""

    status, title = 503, "Service unavailable"


class FullDisk(ProblemError):
    """507: no room to store an upload."""

    status, title = 507, "Insufficient storage"


class BodyTooLarge(StarletteHTTPException):
    """A request body counted past the limit (:mod:`app.limits`): an HTTP exception, so
    FastAPI passes it on from a body read rather than calling it a parse error."""

    def __init__(self, limit: int) -> None:
        super().__init__(413, f"the body exceeds the limit of {limit} bytes")


def responses(*errors: type[ProblemError]) -> dict[int | str, dict[str, Any]]:
    """The ``responses=`` entry that declares these errors in the OpenAPI document."""
    ref = {"schema": {"$ref": "#/components/schemas/Problem"}}
    return {e.status: {"model": Problem, "description": e.title, "content": {PROBLEM: ref}}
            for e in errors}


def links(status: int, param: str, *operations: str) -> dict[int | str, dict[str, Any]]:
    """OpenAPI links from a ``status`` answer to the operations that take its ``id`` as
    ``param`` (clients and fuzzers follow them to the resource just made)."""
    return {status: {"links": {
        "".join(w.capitalize() for w in op.split("_")): {
            "operationId": op, "parameters": {param: "$response.body#/id"}}
        for op in operations}}}


def _reply(status: int, title: str, detail: str, field: str | None = None,
           headers: dict[str, str] | None = None) -> JSONResponse:
    body = Problem(title=title, status=status, detail=detail, field=field)
    return JSONResponse(body.model_dump(exclude_none=True), status_code=status, media_type=PROBLEM,
                        headers=headers)


def install(app: FastAPI) -> None:
    """Register the handlers that turn errors into problem+json."""

    @app.exception_handler(ProblemError)
    async def _problem(_: Request, exc: ProblemError) -> JSONResponse:
        return _reply(exc.status, exc.title, exc.detail, exc.field)

    @app.exception_handler(InputError)
    async def _input(_: Request, exc: InputError) -> JSONResponse:
        return _reply(422, "Invalid input", str(exc), exc.field)

    @app.exception_handler(RequestValidationError)
    async def _validation(_: Request, exc: RequestValidationError) -> JSONResponse:
        field, reason = first_error(exc.errors(), skip={"body"})
        return _reply(422, "Invalid input", f"{field}: {reason}", field)

    @app.exception_handler(OperationalError)
    async def _database(request: Request, exc: OperationalError) -> JSONResponse:
        return await _problem(request, Unavailable("the database cannot be reached; try again "
                                                   "later"))

    @app.exception_handler(IntegrityError)
    async def _integrity(request: Request, exc: IntegrityError) -> JSONResponse:
        return await _problem(request, Conflict("the change conflicts with what is stored (a "
                                                "unique key or a missing reference); nothing "
                                                "was stored"))

    @app.exception_handler(SQLAlchemyError)
    async def _refused(_: Request, exc: SQLAlchemyError) -> JSONResponse:
        return _reply(500, "Internal error", f"the database refused the change "
                      f"({type(exc).__name__}); nothing was stored")

    @app.exception_handler(OSError)
    async def _disk(request: Request, exc: OSError) -> JSONResponse:
        if exc.errno == errno.ENOSPC:
            return await _problem(request, FullDisk("the disk is full; nothing was stored"))
        return _reply(500, "Internal error", f"storage failed: {exc.strerror or exc}")

    @app.exception_handler(BodyTooLarge)
    async def _too_large(_: Request, exc: BodyTooLarge) -> JSONResponse:
        return _reply(413, "Payload too large", str(exc.detail), "body")

    @app.exception_handler(StarletteHTTPException)
    async def _http(request: Request, exc: StarletteHTTPException) -> JSONResponse:
        headers = dict(exc.headers or {})
        if exc.status_code == 405:  # every route of the path, not just the first that matched
            headers["Allow"] = ", ".join(sorted(_allowed(request)))
        return _reply(exc.status_code, str(exc.detail), str(exc.detail), headers=headers)


def _allowed(request: Request) -> set[str]:
    methods: set[str] = set()
    for route in request.app.routes:
        match, _ = route.matches({**request.scope, "method": "GET"})
        if match != Match.NONE and getattr(route, "methods", None):
            methods |= set(route.methods)
    for route in request.app.routes:  # a route that is not GET matches only partially
        match, _ = route.matches(request.scope)
        if match == Match.PARTIAL and getattr(route, "methods", None):
            methods |= set(route.methods)
    return methods - {"HEAD"} | ({"HEAD"} if "GET" in methods else set())
