"""Errors as RFC 9457 problem details (``application/problem+json``)."""

from __future__ import annotations

import errno
import logging
from typing import Any

from fastapi import FastAPI, Request
from fastapi.exceptions import RequestValidationError
from fastapi.responses import JSONResponse
from pydantic import BaseModel, Field
from sqlalchemy.exc import IntegrityError, OperationalError, SQLAlchemyError
from sqlalchemy.exc import TimeoutError as PoolTimeout
from starlette.exceptions import HTTPException as StarletteHTTPException
from starlette.routing import Match

from app.request_ids import REQUEST_ID_HEADER, request_id_of
from planner.errors import InputError, first_error

PROBLEM = "application/problem+json"
log = logging.getLogger("probepath.service")


class Problem(BaseModel):
    """The problem+json body of every error."""

    type: str = "about:blank"
    title: str
    status: int
    detail: str
    field: str | None = None
    request_id: str | None = Field(None, description="the request's id, as the service "
                                   "logged it (the X-Request-ID header)")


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
    """503: the database cannot be reached (raised for SQLAlchemy's OperationalError), or
    the service is busier than it can serve; ``Retry-After`` says when to try again."""

    status, title = 503, "Service unavailable"

    def __init__(self, detail: str, field: str | None = None, retry_after: int = 1) -> None:
        super().__init__(detail, field)
        self.retry_after = retry_after


class Overloaded(Unavailable):
    """503: every database connection stayed busy for the request's wait
    (:mod:`app.admission`)."""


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


def _reply(request: Request, status: int, title: str, detail: str, field: str | None = None,
           headers: dict[str, str] | None = None) -> JSONResponse:
    rid = request_id_of(request)
    body = Problem(title=title, status=status, detail=detail, field=field, request_id=rid)
    headers = {**(headers or {}), **({REQUEST_ID_HEADER: rid} if rid else {})}
    return JSONResponse(body.model_dump(exclude_none=True), status_code=status, media_type=PROBLEM,
                        headers=headers)


def _route(request: Request) -> str:
    """The route's path as a template (``/api/v1/jobs/{job_id}``): each path segment that
    is a path parameter's value named by the parameter (the route object of an included
    router knows only its own part of the path)."""
    names = {str(v): k for k, v in request.path_params.items()}
    return "/".join(f"{{{names[seg]}}}" if seg in names else seg
                    for seg in request.url.path.split("/"))


def _log_server_error(request: Request, status: int, exc: BaseException) -> None:
    """One log line for a 5xx: status, method, route, request id and the exception (with
    its traceback, except for a refusal of the service's own making)."""
    own = isinstance(exc, Overloaded)
    log.log(logging.WARNING if own else logging.ERROR,
            "%d on %s %s (request %s): %s: %s", status, request.method, _route(request),
            request_id_of(request) or "-", type(exc).__name__, exc,
            exc_info=None if own else exc)


def _server_error(request: Request, exc: BaseException, status: int, title: str,
                  detail: str, headers: dict[str, str] | None = None) -> JSONResponse:
    _log_server_error(request, status, exc)
    return _reply(request, status, title, detail, headers=headers)


def _unavailable(request: Request, exc: BaseException, problem: Unavailable) -> JSONResponse:
    return _server_error(request, exc, problem.status, problem.title, problem.detail,
                         {"Retry-After": str(problem.retry_after)})


def install(app: FastAPI, retry_after: int = 1) -> None:
    """Register the handlers that turn errors into problem+json. Every 5xx is logged with
    its exception, route and request id (:mod:`app.request_ids`), and every 503 says
    ``Retry-After`` (``retry_after`` s unless the error names its own)."""

    @app.exception_handler(ProblemError)
    async def _problem(request: Request, exc: ProblemError) -> JSONResponse:
        if isinstance(exc, Unavailable):
            return _unavailable(request, exc.__cause__ or exc, exc)
        if exc.status >= 500:
            return _server_error(request, exc.__cause__ or exc, exc.status, exc.title,
                                 exc.detail)
        return _reply(request, exc.status, exc.title, exc.detail, exc.field)

    @app.exception_handler(InputError)
    async def _input(request: Request, exc: InputError) -> JSONResponse:
        return _reply(request, 422, "Invalid input", str(exc), exc.field)

    @app.exception_handler(RequestValidationError)
    async def _validation(request: Request, exc: RequestValidationError) -> JSONResponse:
        field, reason = first_error(exc.errors(), skip={"body"})
        return _reply(request, 422, "Invalid input", f"{field}: {reason}", field)

    @app.exception_handler(OperationalError)
    async def _database(request: Request, exc: OperationalError) -> JSONResponse:
        return _unavailable(request, exc, Unavailable(
            "the database cannot be reached; try again later", retry_after=retry_after))

    @app.exception_handler(PoolTimeout)
    async def _pool(request: Request, exc: PoolTimeout) -> JSONResponse:
        return _unavailable(request, exc, Unavailable(
            f"no database connection came free in time; try again in {retry_after} s",
            retry_after=retry_after))

    @app.exception_handler(IntegrityError)
    async def _integrity(request: Request, exc: IntegrityError) -> JSONResponse:
        return await _problem(request, Conflict("the change conflicts with what is stored (a "
                                                "unique key or a missing reference); nothing "
                                                "was stored"))

    @app.exception_handler(SQLAlchemyError)
    async def _refused(request: Request, exc: SQLAlchemyError) -> JSONResponse:
        return _server_error(request, exc, 500, "Internal error", f"the database refused "
                             f"the change ({type(exc).__name__}); nothing was stored")

    @app.exception_handler(OSError)
    async def _disk(request: Request, exc: OSError) -> JSONResponse:
        if exc.errno == errno.ENOSPC:
            return await _problem(request, FullDisk("the disk is full; nothing was stored"))
        return _server_error(request, exc, 500, "Internal error",
                             f"storage failed: {exc.strerror or exc}")

    @app.exception_handler(BodyTooLarge)
    async def _too_large(request: Request, exc: BodyTooLarge) -> JSONResponse:
        return _reply(request, 413, "Payload too large", str(exc.detail), "body")

    @app.exception_handler(StarletteHTTPException)
    async def _http(request: Request, exc: StarletteHTTPException) -> JSONResponse:
        headers = dict(exc.headers or {})
        if exc.status_code == 405:  # every route of the path, not just the first that matched
            headers["Allow"] = ", ".join(sorted(_allowed(request)))
        if exc.status_code >= 500:
            if exc.status_code == 503:
                headers.setdefault("Retry-After", str(retry_after))
            return _server_error(request, exc, exc.status_code, str(exc.detail),
                                 str(exc.detail), headers)
        return _reply(request, exc.status_code, str(exc.detail), str(exc.detail),
                      headers=headers)

    @app.exception_handler(Exception)
    async def _unexpected(request: Request, exc: Exception) -> JSONResponse:
        return _server_error(request, exc, 500, "Internal error",
                             f"an unexpected {type(exc).__name__}; the log has it under "
                             f"request {request_id_of(request) or '-'}")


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
