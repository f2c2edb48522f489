"""Planning jobs and their results."""

from __future__ import annotations

from typing import TYPE_CHECKING, Annotated, Any, Literal

from fastapi import APIRouter, Header, Query, Response
from fastapi.concurrency import run_in_threadpool
from fastapi.responses import HTMLResponse, PlainTextResponse

from app.deps import (
    ArtifactsDep,
    RunnerDep,
    SessionDep,
    SettingsDep,
    StoreDep,
    TenantDep,
    UnitOfWorkDep,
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
    submit_job,
)
from app.service import list_jobs as list_stored_jobs
from planner.config import PlanConfig
from planner.errors import InputError
from planner.pipeline.kinds import Result
from planner.pipeline.load import load_result
from planner.points import MPSet

if TYPE_CHECKING:

    from planner.io.dmis import DmisOptions

router = APIRouter(tags=["jobs"])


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
    return await run_in_threadpool(  # polled too: one thread hop, as read_job
        uow.run, lambda s: list_stored_jobs(s, tenant, status, limit, offset))


@router.get("/jobs/{job_id}", response_model=JobRead, operation_id="get_job",
            responses=responses(NotFound))
async def read_job(uow: UnitOfWorkDep, tenant: TenantDep, job_id: str) -> JobRead:
    """A job's status, stage, progress, timings and error."""
    # the route clients poll: its read, its answer's validation and the unit of work's end
    # in one thread hop (a sync route takes three)
    return await run_in_threadpool(
        uow.run, lambda s: JobRead.model_validate(get_job(s, job_id, tenant)))


@router.post("/jobs/{job_id}/cancel", response_model=JobRead, operation_id="cancel_job",
             responses=responses(NotFound))
def cancel_job(session: SessionDep, tenant: TenantDep, job_id: str) -> JobRow:
    """Stop a job: a queued one at once, a running one at its next progress report."""
    get_job(session, job_id, tenant)
    cancel(session, job_id)
    session.expire_all()
    return get_job(session, job_id, tenant)


@router.get("/jobs/{job_id}/plan", operation_id="get_job_plan",
            responses=responses(NotFound, Conflict))
def read_plan(session: SessionDep, tenant: TenantDep, job_id: str) -> dict[str, Any]:
    """The optimised plan and the baseline, every move (``PlanResult`` as JSON)."""
    return job_result(session, job_id, tenant)


def _program_inputs(session: SessionDep, tenant: str, job_id: str
                    ) -> tuple[Result, MPSet, PlanConfig, DmisOptions]:
    """What a job's DMIS programs are written from: its result, MPs, configuration, and
    the options naming the program after the job (404, or 409 while not succeeded)."""
    from planner.io.dmis import DmisOptions
    data = job_result(session, job_id, tenant)
    job = get_job(session, job_id, tenant)
    mps = MPSet(get_mp_set(session, job.mp_set_id, tenant).points)
    return (load_result(data), mps, job_config(job),
            DmisOptions(program_name=f"JOB_{job_id[:12]}"))


@router.get("/jobs/{job_id}/program.dms", operation_id="get_job_program",
            response_class=PlainTextResponse, responses={
                200: {"content": {"text/plain": {}}, "description": "the DMIS program"},
                **responses(NotFound, Conflict, Invalid)})
def read_program(session: SessionDep, tenant: TenantDep, job_id: str,
                 machine: Annotated[str | None, Query(max_length=64)] = None
                 ) -> PlainTextResponse:
    """The optimised plan as a DMIS 5.x program (``text/plain``, with a file name). A
    cell's job has one per machine: name it with ``machine`` (``programs.zip`` has all)."""
    from planner.cell import IdleMachineError
    result, mps, config, options = _program_inputs(session, tenant, job_id)
    try:
        text = result.program(mps, config, machine, options)
    except InputError as exc:
        raise Invalid(exc.reason + (" (?machine=NAME), or get programs.zip"
                                    if machine is None else ""), "machine") from exc
    except KeyError as exc:
        raise NotFound(str(exc.args[0]), "machine") from exc
    except IdleMachineError as exc:
        raise Conflict(str(exc), "machine") from exc
    filename = f"probepath-{job_id}" + (f"-{machine}" if machine else "") + ".dms"
    return PlainTextResponse(text, headers={
        "Content-Disposition": f'attachment; filename="{filename}"'})


@router.get("/jobs/{job_id}/programs.zip", operation_id="get_job_programs",
            response_class=Response, responses={
                200: {"content": {"application/zip": {}},
                      "description": "every machine's DMIS program"},
                **responses(NotFound, Conflict)})
def read_programs(session: SessionDep, tenant: TenantDep, job_id: str) -> Response:
    """Every machine's DMIS program in one zip: ``<machine>.dms`` for a cell's job,
    ``program.dms`` for one machine's."""
    from planner.io.outputs import zip_texts
    result, mps, config, options = _program_inputs(session, tenant, job_id)
    payload = zip_texts(result.programs(mps, config, options))
    return Response(payload, media_type="application/zip", headers={
        "Content-Disposition": f'attachment; filename="probepath-{job_id}.zip"'})


@router.get("/jobs/{job_id}/report.html", operation_id="get_job_report",
            response_class=HTMLResponse, responses={
                200: {"content": {"text/html": {}}, "description": "the report"},
                **responses(NotFound, Conflict)})
def read_report(session: SessionDep, store: StoreDep, artifacts: ArtifactsDep,
                tenant: TenantDep, job_id: str) -> HTMLResponse:
    """A one-page report: Table 4 against the baseline, gap, pictures, MPs left out."""
    def make() -> bytes:
        result, body, mps = job_inputs(session, store, tenant, job_id)
        return result.report(body, mps, title=f"probepath job {job_id}").encode()

    job_result(session, job_id, tenant)  # 404 / 409 before anything is rendered or read
    return HTMLResponse(artifacts.get_or_make(job_id, "report.html", make))


@router.get("/jobs/{job_id}/picture.png", operation_id="get_job_picture",
            response_class=Response, responses={
                200: {"content": {"image/png": {}}, "description": "a picture"},
                **responses(NotFound, Conflict)})
def read_picture(session: SessionDep, store: StoreDep, artifacts: ArtifactsDep,
                 tenant: TenantDep, job_id: str,
                 view: Literal["side", "top", "front", "iso"] = "side") -> Response:
    """The body, MPs and path from a standard view, as PNG."""
    def make() -> bytes:
        result, body, mps = job_inputs(session, store, tenant, job_id)
        return result.picture(body, mps, view)

    job_result(session, job_id, tenant)
    return Response(artifacts.get_or_make(job_id, f"{view}.png", make), media_type="image/png")


@router.get("/jobs/{job_id}/scene.json", operation_id="get_job_scene",
            responses=responses(NotFound, Conflict))
def read_scene(session: SessionDep, store: StoreDep, tenant: TenantDep,
               job_id: str) -> dict[str, Any]:
    """What the 3D view draws: the body decimated for display, MPs, path legs, rotations."""
    result, body, mps = job_inputs(session, store, tenant, job_id)
    return result.scene_data(body, mps)


@router.get("/jobs/{job_id}/view", operation_id="get_job_view", response_class=HTMLResponse,
            responses={200: {"content": {"text/html": {}}, "description": "the 3D view"},
                       **responses(NotFound, Conflict)})
def read_view(session: SessionDep, tenant: TenantDep, job_id: str) -> HTMLResponse:
    """The interactive 3D view of a finished job (orbit and zoom with the mouse)."""
    job_result(session, job_id, tenant)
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
def read_summary(session: SessionDep, tenant: TenantDep, job_id: str) -> dict[str, Any]:
    """Table-4 metrics of the plan and the baseline, improvement rates, gap, stage times
    (a cell's: the makespan, the splits tried and each machine's)."""
    return load_result(job_result(session, job_id, tenant)).figures()
