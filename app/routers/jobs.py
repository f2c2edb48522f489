"""Planning jobs and their results."""

from __future__ import annotations

import json
from collections.abc import Callable
from typing import TYPE_CHECKING, Annotated, Any, Literal

from fastapi import APIRouter, Header, Query, Response
from fastapi.concurrency import run_in_threadpool
from fastapi.encoders import jsonable_encoder
from fastapi.responses import HTMLResponse, PlainTextResponse
from pydantic import TypeAdapter
from sqlalchemy.orm import Session

from app.artifacts import Artifacts
from app.deps import (
    ArtifactsDep,
    RunnerDep,
    SessionDep,
    SettingsDep,
    StoreDep,
    TenantDep,
    UnitOfWorkDep,
    run_unit,
)
from app.jobs.queue import cancel
from app.jobs.runner import hand_to_runner
from app.models import JobRow
from app.problems import Conflict, Invalid, NotFound, links, responses
from app.schemas import JobCreate, JobRead, JobStatus, Page
from app.service import (
    get_job,
    get_mp_set,
    job_config,
    job_inputs,
    job_result,
    job_result_text,
    submit_job,
    succeeded_job,
)
from app.service import list_jobs as list_stored_jobs
from app.storage import MeshStore
from app.unit_of_work import UnitOfWork
from planner.config import PlanConfig
from planner.errors import InputError
from planner.geometry.scene import Scene
from planner.pipeline.kinds import Result
from planner.pipeline.load import load_result
from planner.points import MPSet

if TYPE_CHECKING:

    from planner.io.dmis import DmisOptions

router = APIRouter(tags=["jobs"])
_JSON_OBJECT = TypeAdapter(dict[str, Any])


def _json_bytes(data: dict[str, Any]) -> bytes:
    """``data`` as FastAPI would answer it (pydantic's JSON: NaN as null), made in a worker
    thread: a plan of megabytes serialised in the event loop stalled every other request."""
    return _JSON_OBJECT.dump_json(data)


@router.post("/jobs", status_code=202, response_model=JobRead, operation_id="create_job",
             responses={**responses(NotFound, Invalid),
                        **links(202, "job_id", "get_job", "cancel_job", "get_job_plan",
                                "get_job_program", "get_job_programs", "get_job_report",
                                "get_job_picture",
                                "get_job_scene", "get_job_view", "get_job_summary")})
def post_job(uow: UnitOfWorkDep, runner: RunnerDep, tenant: TenantDep, response: Response,
             request: JobCreate, settings: SettingsDep,
             idempotency_key: Annotated[str | None, Header(max_length=200)] = None) -> JobRow:
    """Queue a planning job. Resubmitting with the same ``Idempotency-Key`` returns the
    same job. The job is handed to the runner only after its row has committed. A job whose
    searches' budgets exceed the wall-clock limit of a job is refused (422 naming
    ``solver.time_limit``)."""
    row, new = submit_job(uow.session, request, idempotency_key, tenant,
                          settings.job_time_limit)
    if new:  # a failed commit enqueues nothing
        job_id = row.id
        uow.after_commit(lambda: hand_to_runner(runner, job_id))
    response.headers["Location"] = f"/api/v1/jobs/{row.id}"
    return row


@router.get("/jobs", response_model=Page[JobRead], operation_id="list_jobs")
async def list_jobs(uow: UnitOfWorkDep, tenant: TenantDep, status: JobStatus | None = None,
                    limit: Annotated[int, Query(ge=1, le=200)] = 50,
                    offset: Annotated[int, Query(ge=0, le=1_000_000_000)] = 0
                    ) -> Page[JobRead]:
    """Jobs, newest first, optionally with one status."""
    return await run_unit(  # polled too: one thread hop, as read_job
        uow, lambda s: list_stored_jobs(s, tenant, status, limit, offset))


@router.get("/jobs/{job_id}", response_model=JobRead, operation_id="get_job",
            responses=responses(NotFound))
async def read_job(uow: UnitOfWorkDep, tenant: TenantDep, job_id: str) -> JobRead:
    """A job's status, stage, progress, timings and error."""
    # the route clients poll: its read, its answer's validation and the unit of work's end
    # in one thread hop (a sync route takes three)
    return await run_unit(uow, lambda s: JobRead.model_validate(get_job(s, job_id, tenant)))


@router.post("/jobs/{job_id}/cancel", response_model=JobRead, operation_id="cancel_job",
             responses=responses(NotFound))
def cancel_job(session: SessionDep, tenant: TenantDep, job_id: str) -> JobRow:
    """Stop a job: a queued one at once, a running one at its next progress report."""
    get_job(session, job_id, tenant)
    cancel(session, job_id)
    session.expire_all()
    return get_job(session, job_id, tenant)


@router.get("/jobs/{job_id}/plan", operation_id="get_job_plan", response_model=None,
            responses={200: {"content": {"application/json": {"schema": {"type": "object"}}},
                             "description": "the plan"}, **responses(NotFound, Conflict)})
async def read_plan(uow: UnitOfWorkDep, tenant: TenantDep, job_id: str) -> Response:
    """The optimised plan and the baseline, every move (``PlanResult`` as JSON)."""
    text = await run_unit(uow, lambda s: job_result_text(s, job_id, tenant))
    return Response(await run_in_threadpool(_json_bytes, json.loads(text)),
                    media_type="application/json")


def _program_inputs(session: Session, tenant: str, job_id: str
                    ) -> tuple[dict[str, Any], MPSet, PlanConfig, DmisOptions]:
    """What a job's DMIS programs are written from: its result's data, MPs, configuration,
    and the options naming the program after the job (404, or 409 while not succeeded)."""
    from planner.io.dmis import DmisOptions
    data = job_result(session, job_id, tenant)
    job = get_job(session, job_id, tenant)
    mps = MPSet(get_mp_set(session, job.mp_set_id, tenant).points)
    return data, mps, job_config(job), DmisOptions(program_name=f"JOB_{job_id[:12]}")


def _program(inputs: tuple[dict[str, Any], MPSet, PlanConfig, DmisOptions],
             machine: str | None) -> str:
    from planner.cell import IdleMachineError
    data, mps, config, options = inputs
    try:
        return load_result(data).program(mps, config, machine, options)
    except InputError as exc:
        raise Invalid(exc.reason + (" (?machine=NAME), or get programs.zip"
                                    if machine is None else ""), "machine") from exc
    except KeyError as exc:
        raise NotFound(str(exc.args[0]), "machine") from exc
    except IdleMachineError as exc:
        raise Conflict(str(exc), "machine") from exc


@router.get("/jobs/{job_id}/program.dms", operation_id="get_job_program",
            response_class=PlainTextResponse, responses={
                200: {"content": {"text/plain": {}}, "description": "the DMIS program"},
                **responses(NotFound, Conflict, Invalid)})
async def read_program(uow: UnitOfWorkDep, tenant: TenantDep, job_id: str,
                       machine: Annotated[str | None, Query(max_length=64)] = None
                       ) -> PlainTextResponse:
    """The optimised plan as a DMIS 5.x program (``text/plain``, with a file name). A
    cell's job has one per machine: name it with ``machine`` (``programs.zip`` has all)."""
    inputs = await run_unit(uow, lambda s: _program_inputs(s, tenant, job_id))
    text = await run_in_threadpool(_program, inputs, machine)
    filename = f"probepath-{job_id}" + (f"-{machine}" if machine else "") + ".dms"
    return PlainTextResponse(text, headers={
        "Content-Disposition": f'attachment; filename="{filename}"'})


@router.get("/jobs/{job_id}/programs.zip", operation_id="get_job_programs",
            response_class=Response, responses={
                200: {"content": {"application/zip": {}},
                      "description": "every machine's DMIS program"},
                **responses(NotFound, Conflict)})
async def read_programs(uow: UnitOfWorkDep, tenant: TenantDep, job_id: str) -> Response:
    """Every machine's DMIS program in one zip: ``<machine>.dms`` for a cell's job,
    ``program.dms`` for one machine's."""
    from planner.io.outputs import zip_texts
    data, mps, config, options = await run_unit(
        uow, lambda s: _program_inputs(s, tenant, job_id))
    payload = await run_in_threadpool(
        lambda: zip_texts(load_result(data).programs(mps, config, options)))
    return Response(payload, media_type="application/zip", headers={
        "Content-Disposition": f'attachment; filename="probepath-{job_id}.zip"'})


def _stored_or_inputs(session: Session, store: MeshStore, artifacts: Artifacts,
                      tenant: str, job_id: str, name: str
                      ) -> bytes | tuple[Result, Scene, MPSet]:
    """A succeeded job's artifact ``name`` when it is kept, else what renders it (404, or
    409 while the job has not succeeded)."""
    succeeded_job(session, job_id, tenant)
    kept = artifacts.kept(job_id, name)
    return kept if kept is not None else job_inputs(session, store, tenant, job_id)


async def _artifact(uow: UnitOfWork, store: MeshStore, artifacts: Artifacts, tenant: str,
                    job_id: str, name: str,
                    render: Callable[[Result, Scene, MPSet], bytes]) -> bytes:
    """The kept artifact, or rendered from the job's inputs once the request's unit of
    work has ended (no connection or slot held while matplotlib draws)."""
    got = await run_unit(uow, lambda s: _stored_or_inputs(s, store, artifacts, tenant,
                                                          job_id, name))
    if isinstance(got, bytes):
        return got
    return await run_in_threadpool(artifacts.get_or_make, job_id, name, lambda: render(*got))


@router.get("/jobs/{job_id}/report.html", operation_id="get_job_report",
            response_class=HTMLResponse, responses={
                200: {"content": {"text/html": {}}, "description": "the report"},
                **responses(NotFound, Conflict)})
async def read_report(uow: UnitOfWorkDep, store: StoreDep, artifacts: ArtifactsDep,
                      tenant: TenantDep, job_id: str) -> HTMLResponse:
    """A one-page report: Table 4 against the baseline, gap, pictures, MPs left out."""
    title = f"probepath job {job_id}"
    return HTMLResponse(await _artifact(
        uow, store, artifacts, tenant, job_id, "report.html",
        lambda result, body, mps: result.report(body, mps, title=title).encode()))


@router.get("/jobs/{job_id}/picture.png", operation_id="get_job_picture",
            response_class=Response, responses={
                200: {"content": {"image/png": {}}, "description": "a picture"},
                **responses(NotFound, Conflict)})
async def read_picture(uow: UnitOfWorkDep, store: StoreDep, artifacts: ArtifactsDep,
                       tenant: TenantDep, job_id: str,
                       view: Literal["side", "top", "front", "iso"] = "side") -> Response:
    """The body, MPs and path from a standard view, as PNG."""
    return Response(await _artifact(
        uow, store, artifacts, tenant, job_id, f"{view}.png",
        lambda result, body, mps: result.picture(body, mps, view)), media_type="image/png")


@router.get("/jobs/{job_id}/scene.json", operation_id="get_job_scene", response_model=None,
            responses={200: {"content": {"application/json": {"schema": {"type": "object"}}},
                             "description": "the scene"}, **responses(NotFound, Conflict)})
async def read_scene(uow: UnitOfWorkDep, store: StoreDep, tenant: TenantDep,
                     job_id: str) -> Response:
    """What the 3D view draws: the body decimated for display, MPs, path legs, rotations."""
    result, body, mps = await run_unit(uow, lambda s: job_inputs(s, store, tenant, job_id))
    payload = await run_in_threadpool(lambda: _json_bytes(result.scene_data(body, mps)))
    return Response(payload, media_type="application/json")


@router.get("/jobs/{job_id}/view", operation_id="get_job_view", response_class=HTMLResponse,
            responses={200: {"content": {"text/html": {}}, "description": "the 3D view"},
                       **responses(NotFound, Conflict)})
async def read_view(uow: UnitOfWorkDep, tenant: TenantDep, job_id: str) -> HTMLResponse:
    """The interactive 3D view of a finished job (orbit and zoom with the mouse)."""
    await run_unit(uow, lambda s: succeeded_job(s, job_id, tenant))
    return HTMLResponse(VIEW_PAGE.replace("{job}", job_id))


VIEW_PAGE = """<!doctype html>
<html lang="en"><head><meta charset="utf-8"><title>probepath job {job}</title>
<style>
html, body { margin: 0; height: 100%; font-family: sans-serif; }
#scene { position: absolute; left: 0; top: 0; right: 360px; bottom: 0; }
#panel { position: absolute; right: 0; top: 0; width: 344px; bottom: 0; overflow: auto;
         padding: 8px; background: #fff; border-left: 1px solid #ccc; font-size: 12px; }
table { border-collapse: collapse; } td, th { border: 1px solid #ddd; padding: 2px 4px; }
</style></head><body>
<div id="scene" data-job="{job}" data-api="/api/v1"></div><div id="panel">loading...</div>
<script src="/static/view.js"></script>
</body></html>
"""


@router.get("/jobs/{job_id}/summary", operation_id="get_job_summary",
            responses=responses(NotFound, Conflict))
async def read_summary(uow: UnitOfWorkDep, tenant: TenantDep, job_id: str) -> dict[str, Any]:
    """Table-4 metrics of the plan and the baseline, improvement rates, gap, stage times
    (a cell's: the makespan, the splits tried and each machine's)."""
    data = await run_unit(uow, lambda s: job_result(s, job_id, tenant))
    figures: dict[str, Any] = await run_in_threadpool(
        lambda: jsonable_encoder(load_result(data).figures()))
    return figures
