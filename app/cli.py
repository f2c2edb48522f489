"""The ``probepath`` console script: ``serve`` and ``worker`` here, the rest in planner.cli."""

from __future__ import annotations

import sys
from collections.abc import Sequence

from app.settings import Settings

LOOPBACK = ("127.0.0.1", "localhost", "::1")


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


def main(argv: Sequence[str] | None = None) -> int:
    """Dispatch ``serve`` and ``worker``; hand every other command to the planner's CLI."""
    args = list(sys.argv[1:] if argv is None else argv)
    if args and args[0] == "serve":
        import uvicorn

        from app.settings import get_settings
        settings = get_settings()
        uvicorn.run("app.main:app", host=serve_host(settings), port=settings.port)
        return 0
    if args and args[0] == "hash-key":
        import hashlib
        if len(args) != 2:
            print("usage: probepath hash-key KEY  (prints the SHA-256 for PROBEPATH_API_KEYS)")
            return 2
        print(hashlib.sha256(args[1].encode()).hexdigest())
        return 0
    if args and args[0] == "worker":
        from app.celery_app import celery
        celery.worker_main(["worker", "--loglevel=INFO", "--concurrency=1", *args[1:]])
        return 0
    from planner.cli import main as planner_main
    return planner_main(args)


if __name__ == "__main__":
    raise SystemExit(main())
