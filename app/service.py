"""What the routes do: store bodies and MP sets, submit and look up jobs."""

from __future__ import annotations

import json
import math
from collections.abc import Callable
from typing import Any, TypeVar

import numpy as np
from sqlalchemy.orm import Session

from app import repository
from app.models import DEFAULT_TENANT, BodyRow, FixtureRow, JobRow, MPSetRow, new_id, now
from app.parsing import MeshParser, checked_fixture
from app.problems import Conflict, Invalid, NotFound, TooLarge
from app.schemas import (
    BodyRead,
    FixtureRead,
    JobCreate,
    JobRead,
    MPSetSummary,
    Page,
    SolverOptions,
    TableSpec,
)
from app.settings import Settings
from app.storage import MeshStore
from planner.config import PlanConfig
from planner.errors import InputError
from planner.geometry.body import Body, load_body
from planner.geometry.scene import Scene, Table, load_fixture_part
from planner.geometry.units import MESH_FORMATS, UNIT_SCALE
from planner.io.mps import CSV_COLUMNS, OPTIONAL_COLUMNS, read_mp_file
from planner.pipeline.budget import plan_budgets
from planner.pipeline.compare import SOLVERS
from planner.pipeline.kinds import Result
from planner.pipeline.load import load_result
from planner.points import MPSet

ACTIVE = ("queued", "running")


def file_type_of(filename: str) -> str:
    """``stl``, ``obj.gz`` ... from an upload's file name (no path parts kept)."""
    name = filename.replace("\\", "/").rsplit("/", 1)[-1].lower()
    parts = name.split(".")
    if len(parts) >= 3 and parts[-1] == "gz":
        kind = f"{parts[-2]}.gz"
    else:
        kind = parts[-1] if len(parts) > 1 else ""
    if kind.removesuffix(".gz") not in MESH_FORMATS:
        raise Invalid(f"unsupported mesh file {name!r}; use one of {MESH_FORMATS} (or .gz)",
                      "file")
    return kind


def create_body(session: Session, store: MeshStore, settings: Settings, name: str,
                filename: str, data: bytes, units: str, transform: str | None,
                tenant: str = DEFAULT_TENANT,
                parse: Callable[..., Body] = load_body) -> BodyRow:
    """Validate a mesh upload, store the file once and add its row. ``parse`` is
    :func:`load_body` or a stand-in that runs it elsewhere (:class:`app.parsing.MeshParser`)."""
    if len(data) > settings.max_upload_bytes:
        raise TooLarge(f"the file has {len(data)} bytes; the limit is "
                       f"{settings.max_upload_bytes}", "file")
    if units not in UNIT_SCALE:
        raise Invalid(f"unknown unit {units!r}; use one of {sorted(UNIT_SCALE)}", "units")
    kind = file_type_of(filename)
    matrix = _transform(transform)
    try:
        body = parse(data, units=units, transform=matrix, file_type=kind)
    except InputError as exc:  # what is wrong with the mesh is wrong with the uploaded file
        raise Invalid(exc.reason, "file" if exc.field.startswith("body") else exc.field) from exc
    if len(body.faces) > settings.max_triangles:
        raise TooLarge(f"the mesh has {len(body.faces)} triangles; the limit is "
                       f"{settings.max_triangles}", "file")
    digest = store.put(data, kind)
    row = BodyRow(tenant=tenant, name=name, units=units, transform=matrix, file_type=kind,
                  sha256=digest,
                  triangles=len(body.faces), bounds=body.bounds.tolist(), area=body.area)
    repository.add(session, row)
    return row


def _transform(text: str | None) -> list[list[float]] | None:
    if not text:
        return None
    try:
        value = json.loads(text)
        matrix = np.asarray(value, dtype=float)
    except (ValueError, TypeError) as exc:
        raise Invalid("transform must be a JSON 4x4 matrix", "transform") from exc
    if matrix.shape != (4, 4):
        raise Invalid("transform must be a JSON 4x4 matrix", "transform")
    result: list[list[float]] = matrix.tolist()
    return result


def load_stored_body(row: BodyRow, store: MeshStore) -> Body:
    """The planner's Body for a stored row."""
    return load_body(store.get(row.sha256, row.file_type), units=row.units,  # type: ignore[arg-type]
                     transform=row.transform, file_type=row.file_type)


MAX_FIXTURE_PARTS = 200
"""Fixture parts one body may have (each is checked on every move of every job)."""


def create_fixture(session: Session, store: MeshStore, settings: Settings, body_id: str,
                   name: str, filename: str, data: bytes, units: str | None,
                   transform: str | None, tenant: str = DEFAULT_TENANT,
                   parser: MeshParser | None = None) -> FixtureRow:
    """Validate a fixture part's upload against its body (it must parse, hold triangles,
    lie near the body and not reach into it), store the file once and add its row. Units
    and transform default to the body's."""
    body = get_body(session, body_id, tenant)
    units = units or body.units
    if len(data) > settings.max_upload_bytes:
        raise TooLarge(f"the file has {len(data)} bytes; the limit is "
                       f"{settings.max_upload_bytes}", "file")
    if units not in UNIT_SCALE:
        raise Invalid(f"unknown unit {units!r}; use one of {sorted(UNIT_SCALE)}", "units")
    existing = repository.fixtures_of(session, body_id)
    if any(f.name == name for f in existing):
        raise Conflict(f"body {body_id!r} has a fixture part named {name!r} already", "name")
    if len(existing) >= MAX_FIXTURE_PARTS:
        raise TooLarge(f"body {body_id!r} has {len(existing)} fixture parts; the limit is "
                       f"{MAX_FIXTURE_PARTS}", "file")
    kind = file_type_of(filename)
    matrix = _transform(transform) if transform else body.transform
    body_options = {"units": body.units, "transform": body.transform,
                    "file_type": body.file_type}
    options = {"units": units, "transform": matrix, "file_type": kind}
    run = parser.run if parser is not None else (lambda f, *a: f(*a))
    try:
        part = run(checked_fixture, store.get(body.sha256, body.file_type), body_options,
                   data, name, options)
    except InputError as exc:  # what is wrong with the part is wrong with the uploaded file
        raise Invalid(f"{exc.field}: {exc.reason}" if exc.field.startswith("fixture")
                      else exc.reason,
                      "file" if exc.field.startswith("fixture") else exc.field) from exc
    if len(part.mesh.faces) > settings.max_triangles:
        raise TooLarge(f"the mesh has {len(part.mesh.faces)} triangles; the limit is "
                       f"{settings.max_triangles}", "file")
    digest = store.put(data, kind)
    row = FixtureRow(tenant=tenant, body_id=body_id, name=name, units=units, transform=matrix,
                     file_type=kind, sha256=digest, triangles=len(part.mesh.faces),
                     bounds=part.mesh.bounds.tolist(), closed=part.closed)
    repository.add(session, row)
    return row


def list_fixtures(session: Session, tenant: str, body_id: str, limit: int,
                  offset: int) -> Page[FixtureRead]:
    """A body's fixture parts, newest first (404 for another tenant's body)."""
    get_body(session, body_id, tenant)
    result: Page[FixtureRead] = _page(session, FixtureRow, FixtureRead, tenant,
                                      [FixtureRow.body_id == body_id], limit, offset)
    return result


def delete_fixture(session: Session, body_id: str, fixture_id: str,
                   tenant: str = DEFAULT_TENANT) -> None:
    """Remove a fixture part from its body (jobs made before keep planning with it: each
    holds its scene)."""
    get_body(session, body_id, tenant)
    row = _owned(session, FixtureRow, fixture_id, tenant, "fixture part", "fixture_id")
    if row.body_id != body_id:
        raise NotFound(f"body {body_id!r} has no fixture part {fixture_id!r}", "fixture_id")
    session.delete(row)


def scene_snapshot(session: Session, body: BodyRow, table: TableSpec | None) -> dict[str, Any]:
    """What a new job plans among: the body's fixture parts (their files by digest, as
    uploaded) and the table, validated against the body's box."""
    parts = [{"id": f.id, "name": f.name, "sha256": f.sha256, "file_type": f.file_type,
              "units": f.units, "transform": f.transform}
             for f in sorted(repository.fixtures_of(session, body.id), key=lambda f: f.name)]
    spec = None
    if table is not None:
        try:
            Table(table.z, table.x, table.y)
        except InputError as exc:
            raise Invalid(exc.reason, exc.field) from exc
        low = float(body.bounds[0][2])
        if low < table.z:
            raise Invalid(f"the body reaches {table.z - low:.1f} mm below the table's top at "
                          f"z = {table.z:g} mm", "table.z")
        spec = table.model_dump()
    return {"fixture": parts, "table": spec}


def load_scene(body: Body, snapshot: dict[str, Any] | None, store: MeshStore) -> Scene:
    """The planner's Scene for a job: its body with the fixture parts and table it holds."""
    if not snapshot:
        return Scene(body)
    parts = tuple(load_fixture_part(store.get(p["sha256"], p["file_type"]), p["name"],
                                    units=p["units"], transform=p["transform"],
                                    file_type=p["file_type"])
                  for p in snapshot.get("fixture", []))
    t = snapshot.get("table")
    table = None if t is None else Table(t["z"], None if t.get("x") is None else tuple(t["x"]),
                                         None if t.get("y") is None else tuple(t["y"]))
    return Scene(body, parts, table)


Owned = TypeVar("Owned", BodyRow, FixtureRow, MPSetRow, JobRow)


def _owned(session: Session, model: type[Owned], row_id: str, tenant: str, what: str,
           field: str) -> Owned:
    """The tenant's row of ``model``, or 404: another tenant's row does not exist for it."""
    row = repository.owned(session, model, row_id, tenant)
    if row is None:
        raise NotFound(f"no {what} {row_id!r}", field)
    return row


def get_body(session: Session, body_id: str, tenant: str = DEFAULT_TENANT) -> BodyRow:
    """The tenant's body, or 404."""
    return _owned(session, BodyRow, body_id, tenant, "body", "body_id")


def delete_body(session: Session, body_id: str, tenant: str = DEFAULT_TENANT) -> list[str]:
    """Delete a body and its MP sets, refused while a job uses it; the ids of the finished
    jobs deleted with it."""
    row = get_body(session, body_id, tenant)
    busy = len(repository.jobs_on_body(session, body_id, ACTIVE))
    if busy:
        raise Conflict(f"body {body_id!r} is used by {busy} queued or running job(s)", "body_id")
    jobs = repository.jobs_on_body(session, body_id)
    repository.delete_body_with_sets_and_jobs(session, row)
    return jobs


def create_mp_set(session: Session, settings: Settings, body_id: str, name: str,
                  points: list[dict[str, Any]], tenant: str = DEFAULT_TENANT) -> MPSetRow:
    """Validate MPs (each error names the row and field) and store them."""
    body = get_body(session, body_id, tenant)
    if len(points) > settings.max_mps:
        raise TooLarge(f"{len(points)} MPs; the limit is {settings.max_mps}", "points")
    mps = MPSet(points)
    _check_near(mps, body, settings)
    stored = [p.model_dump(exclude_none=True) for p in mps]
    row = MPSetRow(tenant=tenant, body_id=body_id, name=name, count=len(mps), points=stored)
    repository.add(session, row)
    return row


def _check_near(mps: MPSet, body: BodyRow, settings: Settings) -> None:
    """MPs must lie near the body: within its box grown by ``settings.mp_margin``."""
    lo = np.asarray(body.bounds[0]) - settings.mp_margin
    hi = np.asarray(body.bounds[1]) + settings.mp_margin
    outside = np.flatnonzero(np.any((mps.positions < lo) | (mps.positions > hi), axis=1))
    if len(outside):
        k = int(outside[0])
        raise Invalid(f"MP {mps[k].id!r} lies {settings.mp_margin:g} mm or more outside the "
                      f"body's bounds ({len(outside)} MP(s) in all)", f"points[{k}]")


def get_mp_set(session: Session, mp_set_id: str, tenant: str = DEFAULT_TENANT) -> MPSetRow:
    """The tenant's MP set, or 404."""
    return _owned(session, MPSetRow, mp_set_id, tenant, "MP set", "mp_set_id")


def _check_budget(request: JobCreate, job_time_limit: float) -> None:
    """Raise :class:`Invalid` on ``solver.time_limit`` when the job's stages are given more
    than ``job_time_limit`` seconds in all (:func:`~planner.pipeline.budget.plan_budgets`)."""
    solver = request.solver
    budgets = plan_budgets(request.config, solver.bound_seconds, solver.compare_seconds,
                           len(SOLVERS))
    given = budgets.total(solver.time_limit)
    if given <= job_time_limit:
        return
    most = math.floor(budgets.most_time_limit(job_time_limit) * 100) / 100  # never above
    advice = (f"give at most {most:.2f}".rstrip("0").rstrip(".") + " s" if most > 0 else
              "lower bound_seconds or compare_seconds")
    raise Invalid(f"a time_limit of {solver.time_limit:g} s gives the plan's stages "
                  f"{given:.0f} s of budgets in all ({budgets.per_second:g} times the time "
                  f"limit, and {budgets.fixed:g} s of bounds and comparison), more than the "
                  f"job's wall-clock limit of {job_time_limit:g} s (PROBEPATH_JOB_TIME_LIMIT): "
                  f"{advice}, or raise that limit", "solver.time_limit")


def submit_job(session: Session, request: JobCreate, key: str | None,
               tenant: str = DEFAULT_TENANT, job_time_limit: float | None = None
               ) -> tuple[JobRow, bool]:
    """Add a queued job, or find the one with this idempotency key. True when new.

    A job whose stages are given more than ``job_time_limit`` seconds of budgets in all
    (:func:`~planner.pipeline.budget.plan_budgets`) is refused, naming ``solver.time_limit``:
    its worker would stop it at that limit with time of its budgets left.

    With a key the row is inserted with ``ON CONFLICT DO NOTHING`` on the unique key and
    then read back, so concurrent requests with one key all get the one job: the database
    decides which insert wins (the losers wait for the winner's commit), never a check made
    before it.
    """
    key = f"{tenant}:{key}" if key else None
    if key:
        existing = repository.job_by_key(session, key)
        if existing is not None:
            return existing, False
    get_body(session, request.body_id, tenant)
    mp_set = get_mp_set(session, request.mp_set_id, tenant)
    if mp_set.body_id != request.body_id:
        raise Invalid(f"MP set {mp_set.id!r} belongs to another body", "mp_set_id")
    config = request.config  # validated with the request (a 422 names the field)
    if job_time_limit is not None:
        _check_budget(request, job_time_limit)
    # every field as resolved now, not only those the request gave: a later release's
    # defaults must not change what a stored job's program and plan mean
    scene = scene_snapshot(session, get_body(session, request.body_id, tenant), request.table)
    values = {"id": new_id(), "tenant": tenant, "body_id": request.body_id,
              "mp_set_id": request.mp_set_id, "config": config.model_dump(mode="json"),
              "scene": scene,
              "solver": request.solver.model_dump(), "idempotency_key": key,
              "status": "queued", "stage": "queued", "progress": 0.0, "cancel_requested": 0,
              "attempts": 0, "created_at": now()}
    if key is None:
        row = JobRow(**values)
        repository.add(session, row)
        return row, True
    inserted = repository.insert_job_once(session, values)
    found = repository.job_by_key(session, key, fresh=True)
    assert found is not None  # inserted here, or by the request that won
    return found, inserted


def get_job(session: Session, job_id: str, tenant: str = DEFAULT_TENANT) -> JobRow:
    """The tenant's job, or 404."""
    return _owned(session, JobRow, job_id, tenant, "job", "job_id")


def job_config(job: JobRow) -> PlanConfig:
    """The job's configuration, from the one form it is stored in (every field as resolved
    at submission: ``PlanConfig.model_dump(mode="json")``)."""
    return PlanConfig.model_validate(job.config)


def job_solver(job: JobRow) -> SolverOptions:
    """The job's solver options, as validated at submission."""
    return SolverOptions.model_validate(job.solver)


def succeeded_job(session: Session, job_id: str, tenant: str = DEFAULT_TENANT) -> JobRow:
    """The tenant's succeeded job (404, or 409 while it has not succeeded), its result not
    loaded."""
    row = get_job(session, job_id, tenant)
    if row.status != "succeeded":
        raise Conflict(f"job {job_id!r} is {row.status}; results exist once it succeeded",
                       "job_id")
    return row


def job_result_text(session: Session, job_id: str, tenant: str = DEFAULT_TENANT) -> str:
    """The stored result of a succeeded job as its JSON text (:meth:`Result.to_dict`), or
    409 while it has not succeeded."""
    row = succeeded_job(session, job_id, tenant)
    if row.result is None:
        raise Conflict(f"job {job_id!r} has no stored result", "job_id")
    return row.result


def job_result(session: Session, job_id: str, tenant: str = DEFAULT_TENANT) -> dict[str, Any]:
    """The stored result data of a succeeded job (:meth:`Result.to_dict`), or 409 while it
    is not."""
    data: dict[str, Any] = json.loads(job_result_text(session, job_id, tenant))
    return data


def read_mp_upload(filename: str, data: bytes, type_from_label: bool,
                   keep_valid: bool) -> list[dict[str, Any]]:
    """MP records from an uploaded CSV, JSON or QIF file (by its suffix).

    Every rejected row is reported; with any, nothing is stored unless ``keep_valid``.
    """
    mps = read_mp_file(filename, data, type_from_label).mpset(keep_valid=keep_valid)
    return [p.model_dump(exclude_none=True) for p in mps]


def csv_template() -> str:
    """A CSV with the columns and one example row per MP type."""
    rows = [",".join((*CSV_COLUMNS, *OPTIONAL_COLUMNS)),
            "S001,surface,1200,-850,900,0,-1,0,,,,,,,0.5,",
            "T001,trim,1250,-850,950,0,0,1,,,,,,,,",
            "H001,hole,1300,-850,700,0,-1,0,10,,,,,,0.1,",
            "M001,thread,1320,-850,700,0,-1,0,6.8,,,,,,,1.5",
            "C001,circular_slot,1400,-850,700,0,-1,0,,8,16,1,0,0,,",
            "Q001,square_slot,1450,-850,700,0,-1,0,,8,20,0,0,1,,"]
    return "\n".join(rows) + "\n"



def _page(session: Session, model: Any, schema: Any, tenant: str, where: list[Any],
          limit: int, offset: int) -> Any:
    """One page of the tenant's ``model`` rows (newest first) as ``Page[schema]``."""
    rows, total = repository.page(session, model, tenant, where, limit, offset)
    return Page[schema](items=[schema.model_validate(r) for r in rows], total=total,
                        limit=limit, offset=offset)


def list_bodies(session: Session, tenant: str, limit: int, offset: int) -> Page[BodyRead]:
    """The tenant's bodies, newest first."""
    result: Page[BodyRead] = _page(session, BodyRow, BodyRead, tenant, [], limit, offset)
    return result


def list_mp_sets(session: Session, tenant: str, body_id: str, limit: int,
                 offset: int) -> Page[MPSetSummary]:
    """A body's MP sets, newest first (404 for another tenant's body)."""
    get_body(session, body_id, tenant)
    result: Page[MPSetSummary] = _page(session, MPSetRow, MPSetSummary, tenant,
                                       [MPSetRow.body_id == body_id], limit, offset)
    return result


def list_jobs(session: Session, tenant: str, status: str | None, limit: int,
              offset: int) -> Page[JobRead]:
    """The tenant's jobs, newest first, optionally with one status."""
    where = [JobRow.status == status] if status else []
    result: Page[JobRead] = _page(session, JobRow, JobRead, tenant, where, limit, offset)
    return result


def job_inputs(session: Session, store: MeshStore, tenant: str,
               job_id: str) -> tuple[Result, Scene, MPSet]:
    """A succeeded job's result with its body (among its fixture and table) and MPs (404,
    or 409 while not succeeded)."""
    data = job_result(session, job_id, tenant)
    job = get_job(session, job_id, tenant)
    body = load_stored_body(get_body(session, job.body_id, tenant), store)
    mps = MPSet(get_mp_set(session, job.mp_set_id, tenant).points)
    return load_result(data), load_scene(body, job.scene, store), mps
