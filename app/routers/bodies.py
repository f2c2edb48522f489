"""Bodies, their fixture parts and their MP sets."""

from __future__ import annotations

from typing import Annotated, Any

from fastapi import APIRouter, Depends, File, Form, Query, Request, Response, UploadFile
from fastapi.concurrency import run_in_threadpool
from fastapi.responses import PlainTextResponse
from pydantic import ValidationError
from sqlalchemy.exc import IntegrityError
from sqlalchemy.orm import Session

from app.artifacts import Artifacts
from app.deps import (
    ArtifactsDep,
    ParserDep,
    SessionDep,
    SettingsDep,
    StoreDep,
    TenantDep,
    UnitOfWorkDep,
)
from app.models import BodyRow, FixtureRow, MPSetRow
from app.problems import Conflict, FullDisk, Invalid, NotFound, TooLarge, links, responses
from app.schemas import BodyRead, FixtureRead, MPSetCreate, MPSetRead, MPSetSummary, Page
from app.service import (
    create_body,
    create_fixture,
    create_mp_set,
    csv_template,
    delete_body,
    delete_fixture,
    get_body,
    get_mp_set,
    read_mp_upload,
)
from app.service import list_bodies as list_stored_bodies
from app.service import list_fixtures as list_stored_fixtures
from app.service import list_mp_sets as list_stored_mp_sets
from planner.errors import first_error

router = APIRouter(tags=["bodies"])
Limit = Annotated[int, Query(ge=1, le=200)]
Offset = Annotated[int, Query(ge=0, le=1_000_000_000)]


async def _read_capped(upload: UploadFile, limit: int) -> bytes:
    """The upload's bytes, counted on the stream (Content-Length is not trusted)."""
    chunks, size = [], 0
    while chunk := await upload.read(1 << 20):
        size += len(chunk)
        if size > limit:
            raise TooLarge(f"the upload exceeds the limit of {limit} bytes", "file")
        chunks.append(chunk)
    return b"".join(chunks)


async def _read_body_capped(request: Request, limit: int) -> bytes:
    """A request's body, counted on the stream: refused once past ``limit`` (or at once
    when Content-Length says so), never read whole first."""
    declared = request.headers.get("content-length", "")
    if declared.isdigit() and int(declared) > limit:
        raise TooLarge(f"the body of {declared} bytes exceeds the limit of {limit} bytes",
                       "body")
    chunks, size = [], 0
    async for chunk in request.stream():
        size += len(chunk)
        if size > limit:
            raise TooLarge(f"the body exceeds the limit of {limit} bytes", "body")
        chunks.append(chunk)
    return b"".join(chunks)




@router.post("/bodies", status_code=201, response_model=BodyRead, operation_id="create_body",
             responses={**responses(Invalid, TooLarge, FullDisk),
                        **links(201, "body_id", "get_body", "create_mp_set", "list_mp_sets",
                                "create_fixture", "list_fixtures", "delete_body")})
async def post_body(session: SessionDep, store: StoreDep, settings: SettingsDep,
                    tenant: TenantDep, parser: ParserDep, response: Response,
                    file: Annotated[UploadFile, File()],
                    name: Annotated[str, Form(min_length=1, max_length=200)] = "body",
                    units: Annotated[str, Form()] = "mm",
                    transform: Annotated[str | None, Form()] = None) -> BodyRow:
    """Upload a mesh (STL, OBJ, PLY, glTF/GLB, STEP, or gzipped), with its units and an
    optional rigid transform (a JSON 4x4 matrix). Answers with its triangle count, bounds and
    area. A STEP file declares its own unit (leave units at mm)."""
    data = await _read_capped(file, settings.max_upload_bytes)
    # parsing a mesh takes seconds of GIL-holding work: in a process of its own (the
    # thread only waits for it), so the event loop keeps serving meanwhile
    row = await run_in_threadpool(create_body, session, store, settings, name,
                                  file.filename or "", data, units, transform, tenant,
                                  parser)
    response.headers["Location"] = f"/api/v1/bodies/{row.id}"
    return row


@router.get("/bodies", response_model=Page[BodyRead], operation_id="list_bodies")
def list_bodies(session: SessionDep, tenant: TenantDep, limit: Limit = 50,
                offset: Offset = 0) -> Page[BodyRead]:
    """Stored bodies, newest first."""
    return list_stored_bodies(session, tenant, limit, offset)


@router.get("/bodies/{body_id}", response_model=BodyRead, operation_id="get_body",
            responses=responses(NotFound))
def read_body(session: SessionDep, tenant: TenantDep, body_id: str) -> BodyRow:
    """One body."""
    return get_body(session, body_id, tenant)


@router.delete("/bodies/{body_id}", status_code=204, operation_id="delete_body",
               responses=responses(NotFound, Conflict))
def remove_body(uow: UnitOfWorkDep, artifacts: ArtifactsDep, tenant: TenantDep,
                body_id: str) -> Response:
    """Delete a body with its MP sets, fixture parts and finished jobs; refused while a job
    uses it."""
    jobs = delete_body(uow.session, body_id, tenant)
    uow.after_commit(lambda: forget_all(artifacts, jobs))  # only once the rows are gone
    return Response(status_code=204)


def forget_all(artifacts: Artifacts, jobs: list[str]) -> None:
    """Drop the stored artifacts of ``jobs``."""
    for job_id in jobs:
        artifacts.forget(job_id)


def _create_fixture_flushed(session: Session, *args: Any) -> FixtureRow:
    try:
        row = create_fixture(session, *args)
        session.flush()  # the unique name is checked here, by the database
    except IntegrityError as exc:  # a concurrent upload took the name after the check
        raise Conflict("the body has a fixture part of this name already", "name") from exc
    return row


@router.post("/bodies/{body_id}/fixtures", status_code=201, response_model=FixtureRead,
             operation_id="create_fixture",
             responses={**responses(NotFound, Invalid, TooLarge, Conflict, FullDisk),
                        201: {"links": {
                            "DeleteFixture": {"operationId": "delete_fixture", "parameters": {
                                "body_id": "$response.body#/body_id",
                                "fixture_id": "$response.body#/id"}},
                            "ListFixtures": {"operationId": "list_fixtures", "parameters": {
                                "body_id": "$response.body#/body_id"}}}}})
async def post_fixture(session: SessionDep, store: StoreDep, settings: SettingsDep,
                       tenant: TenantDep, parser: ParserDep, response: Response, body_id: str,
                       file: Annotated[UploadFile, File()],
                       name: Annotated[str, Form(min_length=1, max_length=100,
                                                 pattern=r"^[A-Za-z0-9][A-Za-z0-9_.\-]*$")],
                       units: Annotated[str | None, Form()] = None,
                       transform: Annotated[str | None, Form()] = None) -> FixtureRow:
    """Attach a fixture part to a body: a locator pillar, a clamp, a pin, a base plate (a
    mesh or STEP file; its units and rigid transform into the machine frame are the body's
    unless given, and an identity matrix undoes the body's transform). Every job made
    afterwards on this body plans among all its parts: no part of the probe comes nearer one
    than its clearance. Refused, and nothing stored, when the file does not parse, holds no
    triangles, lies far from the body, or the body reaches into it."""
    data = await _read_capped(file, settings.max_upload_bytes)
    row = await run_in_threadpool(_create_fixture_flushed, session, store, settings, body_id,
                                  name, file.filename or "", data, units, transform, tenant,
                                  parser)
    response.headers["Location"] = f"/api/v1/bodies/{body_id}/fixtures/{row.id}"
    return row


@router.get("/bodies/{body_id}/fixtures", response_model=Page[FixtureRead],
            operation_id="list_fixtures", responses=responses(NotFound))
def list_fixtures(session: SessionDep, tenant: TenantDep, body_id: str, limit: Limit = 50,
                  offset: Offset = 0) -> Page[FixtureRead]:
    """The fixture parts of a body, newest first."""
    return list_stored_fixtures(session, tenant, body_id, limit, offset)


@router.delete("/bodies/{body_id}/fixtures/{fixture_id}", status_code=204,
               operation_id="delete_fixture", responses=responses(NotFound))
def remove_fixture(session: SessionDep, tenant: TenantDep, body_id: str,
                   fixture_id: str) -> Response:
    """Detach a fixture part (jobs made before keep the scene they were made with)."""
    delete_fixture(session, body_id, fixture_id, tenant)
    return Response(status_code=204)


async def read_mp_payload(request: Request, settings: SettingsDep, keep_valid: bool = False,
                          type_from_label: bool = False) -> tuple[str, list[dict[str, Any]]]:
    """The MP set's name and points from the request's body: a dependency, so FastAPI
    reads and parses the body before it resolves the unit of work, and a slow client holds
    none of the database's slots (:mod:`app.admission`)."""
    kind = request.headers.get("content-type", "")
    if kind.startswith("multipart/form-data"):
        form = await request.form()
        upload = form.get("file")
        if not isinstance(upload, UploadFile) and not hasattr(upload, "read"):
            raise Invalid("upload the CSV as the form field 'file'", "file")
        data = await _read_capped(upload, settings.max_upload_bytes)  # type: ignore[arg-type]
        name = str(form.get("name") or "mps")
        points = await run_in_threadpool(read_mp_upload,
                                         getattr(upload, "filename", "") or "mps.csv", data,
                                         type_from_label, keep_valid)
        return name, points
    raw = await _read_body_capped(request, settings.max_json_bytes)
    try:
        payload = MPSetCreate.model_validate_json(raw)
    except ValidationError as exc:
        field, reason = first_error(exc.errors())
        raise Invalid(f"expected JSON {{name, points}}: {reason}" if not field else reason,
                      field or "body") from exc
    return payload.name, payload.points


MPPayloadDep = Annotated[tuple[str, list[dict[str, Any]]], Depends(read_mp_payload)]


@router.post("/bodies/{body_id}/mp-sets", status_code=201, response_model=MPSetSummary,
             operation_id="create_mp_set",
             responses={**responses(NotFound, Invalid, TooLarge),
                        201: {"links": {
                            "GetMpSet": {"operationId": "get_mp_set",
                                         "parameters": {"mp_set_id": "$response.body#/id"}},
                            "CreateJob": {"operationId": "create_job", "requestBody": {
                                "body_id": "$response.body#/body_id",
                                "mp_set_id": "$response.body#/id"}}}}},
             openapi_extra={"requestBody": {"content": {
                 "application/json": {"schema": MPSetCreate.model_json_schema()},
                 "multipart/form-data": {"schema": {"type": "object", "properties": {
                     "file": {"type": "string", "format": "binary"},
                     "name": {"type": "string"}}, "required": ["file"]}}}}})
async def post_mp_set(payload: MPPayloadDep, session: SessionDep, settings: SettingsDep,
                      tenant: TenantDep, response: Response, body_id: str) -> MPSetRow:
    """Add MPs to a body, as JSON (``{"name", "points"}``) or as an upload (``file``: CSV,
    JSON or a QIF 3.0 plan, by its suffix). Every MP is validated; the error names each
    rejected row and why, and nothing is stored unless ``keep_valid`` is set.
    ``type_from_label`` takes the type from GM DES-style ids (S, T, X, V/Q)."""
    name, points = payload
    row = await run_in_threadpool(create_mp_set, session, settings, body_id, name,
                                  points, tenant)
    response.headers["Location"] = f"/api/v1/mp-sets/{row.id}"
    return row


@router.get("/bodies/{body_id}/mp-sets", response_model=Page[MPSetSummary],
            operation_id="list_mp_sets", responses=responses(NotFound))
def list_mp_sets(session: SessionDep, tenant: TenantDep, body_id: str, limit: Limit = 50,
                 offset: Offset = 0) -> Page[MPSetSummary]:
    """The MP sets of a body."""
    return list_stored_mp_sets(session, tenant, body_id, limit, offset)


@router.get("/mp-sets/template.csv", operation_id="get_mp_csv_template",
            response_class=PlainTextResponse,
            responses={200: {"content": {"text/csv": {}}, "description": "the CSV template"}})
def mp_csv_template() -> PlainTextResponse:
    """A CSV template with every column and one example row per MP type."""
    return PlainTextResponse(csv_template(), media_type="text/csv", headers={
        "Content-Disposition": 'attachment; filename="probepath-mps-template.csv"'})


@router.get("/mp-sets/{mp_set_id}", response_model=MPSetRead, operation_id="get_mp_set",
            responses=responses(NotFound))
def read_mp_set(session: SessionDep, tenant: TenantDep, mp_set_id: str) -> MPSetRow:
    """One MP set with its points, as stored."""
    return get_mp_set(session, mp_set_id, tenant)
