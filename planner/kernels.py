"""The planner's numba kernels compiled ahead of a run: ``python -m planner.kernels``.

The kernels (the DSV node test, the local-path search, the bounds and the paper's
metaheuristics) are compiled the first time a process calls them, about 30 s on one core
here, and cached beside their modules (``__pycache__``, ``numba.njit(cache=True)``); a later
process loads them from there in well under a second. Until the cache exists every new process
compiles them itself: each worker of a test run or of the service, each command-line plan.
Running this once after installing (the Dockerfile does; ``make test`` does before the suite)
writes the cache. Numba compiles on first call only, so the kernels are reached here the way
a plan reaches them: a three-MP plan of a plate with a wall, and every solver on a small tour.
"""

from __future__ import annotations

import time

import numpy as np
import trimesh


def compile_path_kernels() -> None:
    """Plan a small scene with the default solver: the DSV node test, the local-path
    search and the bounds."""
    from planner.config import PlanConfig
    from planner.geometry.body import body_from_arrays
    from planner.pipeline import Problem, plan
    from planner.points import MPSet
    from planner.sequencing import MaxIterations

    plate = trimesh.creation.box((200.0, 100.0, 2.0))
    plate.apply_translation((100.0, 0.0, -1.0))
    wall = trimesh.creation.box((4.0, 100.0, 30.0))
    wall.apply_translation((102.0, 0.0, 15.0))
    body = body_from_arrays(np.vstack([plate.vertices, wall.vertices]),
                            np.vstack([plate.faces, wall.faces + len(plate.vertices)]))
    mps = MPSet([{"id": id_, "type": "surface", "x": x, "y": 0.0, "z": z,
                  "i": i, "j": 0.0, "k": k}
                 for id_, x, z, i, k in (("A", 50.0, 0.0, 0.0, 1.0), ("B", 150.0, 0.0, 0.0, 1.0),
                                          ("W", 100.0, 15.0, -1.0, 0.0))])
    plan(Problem(body, mps), PlanConfig(home=(100.0, 0.0, 300.0)), stop=MaxIterations(10),
         workers=1)


def compile_solver_kernels() -> None:
    """Every solver once on a small tour problem (its costs are copied to a C-ordered float
    array, so a plan's calls have the same types and find these compilations)."""
    from planner.sequencing import SOLVERS, MaxIterations, TourProblem, solve

    points = np.random.default_rng(0).random((8, 2)) * 100.0
    costs = np.linalg.norm(points[:, None] - points[None], axis=2)
    for name in SOLVERS:
        solve(TourProblem(costs), name, MaxIterations(5))


def compile_kernels(workers: int = 2) -> float:
    """Compile (or load) every kernel: the path kernels and the solvers' in two processes
    at once when ``workers`` > 1 (each about 15 s on a cold cache), else in this one.

    Returns
    -------
    float
        Seconds it took (about 30 on one core on a cold cache, 1 to 2 on a warm one).
    """
    start = time.perf_counter()
    if workers > 1:
        import multiprocessing

        context = multiprocessing.get_context("spawn")
        solvers = context.Process(target=compile_solver_kernels)
        solvers.start()
        compile_path_kernels()
        solvers.join()
        if solvers.exitcode != 0:
            raise RuntimeError(f"compiling the solvers' kernels failed (exit {solvers.exitcode})")
    else:
        compile_path_kernels()
        compile_solver_kernels()
    return time.perf_counter() - start


if __name__ == "__main__":
    print(f"planner kernels compiled or loaded in {compile_kernels():.1f} s")
