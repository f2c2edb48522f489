"""The ``probepath`` console script: ``serve`` and ``worker`` here, the rest in planner.cli."""

from __future__ import annotations

import sys
from collections.abc import Sequence


def main(argv: Sequence[str] | None = None) -> int:
    """Dispatch ``serve`` and ``worker``; hand every other command to the planner's CLI."""
    args = list(sys.argv[1:] if argv is None else argv)
    if args and args[0] == "serve":
        import uvicorn

        from app.settings import get_settings
        settings = get_settings()
        uvicorn.run("app.main:app", host=settings.host, port=settings.port)
        return 0
    if args and args[0] == "worker":
        from app.celery_app import celery
        celery.worker_main(["worker", "--loglevel=INFO", "--concurrency=1", *args[1:]])
        return 0
    from planner.cli import main as planner_main
    return planner_main(args)


if __name__ == "__main__":
    raise SystemExit(main())
