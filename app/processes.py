"""How the service's own child processes start: its mesh parser and its embedded workers.

Both are forked from the planner's fork server (:func:`planner.parallel.forkserver_context`),
a fresh interpreter with no threads and no signal handlers of the service's, which has
imported what they run: a worker then starts (and a dead one is replaced) in a fraction of
a second, not the seconds a new interpreter takes to import the planner and the service.
"""

from __future__ import annotations

import multiprocessing as mp

from planner.parallel import forkserver_context

SERVICE_PRELOAD = ("planner.geometry.body", "planner.geometry.scene", "app.jobs.execution")
"""The modules the mesh parser and the workers run, beside the planner's pools' own."""


def service_context() -> mp.context.ForkServerContext:
    """The context the service starts its child processes from."""
    return forkserver_context(SERVICE_PRELOAD)
