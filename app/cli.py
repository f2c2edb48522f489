"""The ``probepath`` console script: the planner's commands plus the service's.

The service adds ``serve``, ``worker`` and ``hash-key`` to the planner's command tree
(:func:`planner.cli.build_parser`). This module imports only the standard library and the
planner at module level, so the command line works where the ``service`` extra is not
installed; ``serve`` and ``worker`` then say which extra to install.
"""

from __future__ import annotations

import argparse
import hashlib
import sys
from collections.abc import Sequence
from typing import TYPE_CHECKING

from planner.cli import build_parser, run

if TYPE_CHECKING:
    from app.settings import Settings

LOOPBACK = ("127.0.0.1", "localhost", "::1")
SERVICE_EXTRA = "pip install 'probepath[service]'"


def serve_host(settings: Settings) -> str:
    """Where to listen: without API keys, only on localhost (and say so)."""
    if settings.key_tenants or settings.host in LOOPBACK:
        if not settings.key_tenants:
            print("probepath: no API keys configured (PROBEPATH_API_KEYS): serving on "
                  f"{settings.host} only", file=sys.stderr)
        return settings.host
    print(f"probepath: no API keys configured (PROBEPATH_API_KEYS): refusing to listen on "
          f"{settings.host}; serving on 127.0.0.1 only", file=sys.stderr)
    return "127.0.0.1"


def add_service_commands(sub: argparse._SubParsersAction[argparse.ArgumentParser]) -> None:
    """Add ``serve``, ``worker``, ``migrate`` and ``hash-key`` to a command tree."""
    sv = sub.add_parser("serve", help="run the REST service (needs probepath[service])",
                        description="Run the REST service. Settings come from PROBEPATH_* "
                        "variables; --host and --port override PROBEPATH_HOST/PORT.")
    sv.add_argument("--host", help="address to listen on (default PROBEPATH_HOST, 127.0.0.1)")
    sv.add_argument("--port", type=int, help="port (default PROBEPATH_PORT, 8000)")
    sv.set_defaults(handler=_serve)
    wk = sub.add_parser("worker", help="run a Celery worker for PROBEPATH_RUNNER=celery "
                        "(needs probepath[service])",
                        description="Run a Celery worker (concurrency 1: the matrix uses every "
                        "core); further arguments go to `celery worker`, e.g. --pool=solo "
                        "--hostname=w1@%h.")
    wk.set_defaults(handler=_worker, passes_on=True)
    mg = sub.add_parser("migrate", help="bring the database up to the current schema "
                        "(needs probepath[service])",
                        description="Run the database migrations (the ones inside the "
                        "installed package) against PROBEPATH_DATABASE_URL; `serve` does the "
                        "same when it starts.")
    mg.set_defaults(handler=_migrate)
    hk = sub.add_parser("hash-key", help="print the SHA-256 of an API key for "
                        "PROBEPATH_API_KEYS",
                        description="Print the SHA-256 digest of KEY, as PROBEPATH_API_KEYS "
                        "stores it.")
    hk.add_argument("key", metavar="KEY")
    hk.set_defaults(handler=_hash_key)


def main(argv: Sequence[str] | None = None) -> int:
    """Run the ``probepath`` command line; returns the exit status."""
    parser, sub = build_parser()
    add_service_commands(sub)
    return run(parser, argv)


def _missing_extra(exc: ImportError) -> int:
    print(f"probepath: error: this command needs the service extra (missing module "
          f"{exc.name!r}): {SERVICE_EXTRA}", file=sys.stderr)
    return 2


def _settings_error(exc: Exception) -> int:
    """Bad PROBEPATH_* settings: say which and why, and do not start."""
    from pydantic import ValidationError

    if not isinstance(exc, ValidationError):
        raise exc
    err = exc.errors()[0]
    reason = str(err["msg"]).removeprefix("Value error, ")
    if err["loc"]:  # a check of several settings names them in its reason
        reason = "PROBEPATH_" + "_".join(str(x) for x in err["loc"]).upper() + ": " + reason
    print(f"probepath: error: {reason}", file=sys.stderr)
    return 2


def _serve(args: argparse.Namespace) -> int:
    try:
        import uvicorn

        from app.settings import get_settings
    except ImportError as exc:
        return _missing_extra(exc)
    try:
        settings = get_settings()
        import app.main  # noqa: F401  (fails here, not in uvicorn, without the extra)
    except ImportError as exc:
        return _missing_extra(exc)
    except ValueError as exc:  # pydantic's ValidationError: settings refused
        return _settings_error(exc)
    overrides = {k: v for k, v in (("host", args.host), ("port", args.port)) if v is not None}
    if overrides:
        settings = settings.model_copy(update=overrides)
    uvicorn.run("app.main:app", host=serve_host(settings), port=settings.port)
    return 0


def _worker(args: argparse.Namespace) -> int:
    try:
        from app.jobs.celery_app import celery
    except ImportError as exc:
        return _missing_extra(exc)
    except ValueError as exc:  # pydantic's ValidationError: settings refused
        return _settings_error(exc)
    celery.worker_main(["worker", "--loglevel=INFO", "--concurrency=1", *args.passed_on])
    return 0


def _migrate(args: argparse.Namespace) -> int:
    try:
        from app.db import upgrade
        from app.settings import get_settings
    except ImportError as exc:
        return _missing_extra(exc)
    try:
        settings = get_settings()
    except ValueError as exc:  # pydantic's ValidationError: settings refused
        return _settings_error(exc)
    upgrade(settings.sqlalchemy_url)
    print("probepath: the database is at the current schema", file=sys.stderr)
    return 0


def _hash_key(args: argparse.Namespace) -> int:
    print(hashlib.sha256(args.key.encode()).hexdigest())
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
