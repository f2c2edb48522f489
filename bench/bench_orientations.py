"""Head orientations chosen with the sequence (``orientations = "joint"``) against the fixed
rule (each MP's closest free orientation), on the same body, MPs, machine and solver budget.

Plans the built-in example (543 MPs) for the bridge and the horizontal arm, and with
``--drivaer`` also ``--mps`` MPs on the DrivAer body's -Y side (../shared/data), each once per
mode (``--repeat`` times: the solver's runs differ), and prints per plan: MPs measured, total
time and its rotation share, rotations, probe directions, the verifier's contacts, and wall
time; then joint / fixed for the total, the wall difference, and the competent hand program
of the same MPs (the plan's baseline); and for each joint plan its gap: the tour on the
tip-only matrix against ``joint_lower_bound`` (the bound over every candidate orientation;
whether it converged), and the seconds the joint search used of its budget. ``--defaults``
plans the example with the CLI's defaults only (``PlanConfig()``: a horizontal arm, home
(0, 0, 2000)) in place of ``--kinds``. ``--without-ruin`` also plans each joint case with
``SearchBudget(ruin_recreate=False)`` (the joint search before ruin and recreate), in the
same run. ``--skip-example`` plans the DrivAer side alone. Run:
``.venv/bin/python bench/bench_orientations.py [--kinds bridge,horizontal_arm] [--drivaer]
[--repeat 3] [--defaults] [--without-ruin] [--skip-example]``.
"""

from __future__ import annotations

import argparse
import time

from scenes import drivaer_side

from planner.config import PlanConfig
from planner.example import example
from planner.geometry.body import Body
from planner.pipeline import PlanResult, Problem, SearchBudget, plan
from planner.points import MPSet
from planner.sequencing import MaxRuntime


def _line(mode: str, r: PlanResult, wall: float) -> str:
    s = r.plan.summary
    v = r.verification
    return (f"  {mode:5s}: {s.measured} MPs, total {s.total_time:8.1f} s (rotation "
            f"{s.rotation_time:7.1f} s, {s.rotations} rotations, {s.probe_directions} directions), "
            f"verifier {len(v['contacts'])} contacts; wall {wall:5.1f} s")


def _gap(r: PlanResult) -> str:
    """The joint plan's tour on the matrix against its bound, and the search's seconds."""
    st = r.matrix_stats
    on, bound = st["tour_cost_on_matrix"], st["joint_lower_bound"]
    old = st["joint_bound_translation"] + st["joint_bound_rotation_floor"]
    return (f"         gap: tour on the matrix {on:.1f} s, joint bound {bound:.1f} s "
            f"(complete {st['joint_bound_complete']}, theta {st['joint_bound_theta']:.2f}; "
            f"translation + head travel alone {old:.1f} s): {on / bound:.3f}x; joint search "
            f"{st['joint_search_seconds']:.1f} s of {st.get('joint_search_budget', 0.0):.1f} s")


def _compare(name: str, body: Body, mps: MPSet, base: PlanConfig, seconds: float,
             repeat: int, without_ruin: bool = False) -> None:
    print(name, flush=True)
    ratios = []
    modes = ("fixed", "joint", "joint without ruin") if without_ruin else ("fixed", "joint")
    for _ in range(repeat):
        got = {}
        for mode in modes:
            t = time.perf_counter()
            config = base.model_copy(update={"orientations": mode.split()[0]})
            budget = SearchBudget(ruin_recreate=mode == "joint")
            r = plan(Problem(body, mps), config, stop=MaxRuntime(seconds), budget=budget)
            got[mode] = (r, time.perf_counter() - t)
        for mode, (r, wall) in got.items():
            print(_line(mode, r, wall))
            if mode != "fixed":
                print(_gap(r))
        if without_ruin:
            old = got["joint without ruin"][0].plan.summary.total_time
            print(f"  joint / fixed total without ruin: "
                  f"{old / got['fixed'][0].plan.summary.total_time:.3f}x")
        (f, fw), (j, jw) = got["fixed"], got["joint"]
        ratio = j.plan.summary.total_time / f.plan.summary.total_time
        ratios.append(ratio)
        hand = j.baseline.summary.total_time
        print(f"  joint / fixed total: {ratio:.3f}x; joint wall {jw - fw:+.1f} s; same MPs "
              f"measured: {sorted(j.plan.sequence) == sorted(f.plan.sequence)}; hand program "
              f"{hand:.1f} s (joint {j.plan.summary.total_time / hand:.3f}x, fixed "
              f"{f.plan.summary.total_time / hand:.3f}x)", flush=True)
    if repeat > 1:
        print(f"  joint / fixed over {repeat} runs: {min(ratios):.3f}x to {max(ratios):.3f}x, "
              f"median {sorted(ratios)[len(ratios) // 2]:.3f}x", flush=True)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--kinds", default="bridge,horizontal_arm")
    ap.add_argument("--time-limit", type=float, default=10.0)
    ap.add_argument("--drivaer", action="store_true")
    ap.add_argument("--mps", type=int, default=300)
    ap.add_argument("--repeat", type=int, default=1)
    ap.add_argument("--defaults", action="store_true")
    ap.add_argument("--without-ruin", action="store_true")
    ap.add_argument("--skip-example", action="store_true")
    args = ap.parse_args()
    body, mps = example()
    if args.skip_example:
        pass
    elif args.defaults:
        _compare(f"example, {len(mps)} MPs, the CLI's defaults", body, mps, PlanConfig(),
                 args.time_limit, args.repeat, args.without_ruin)
    for kind in [] if args.defaults or args.skip_example else args.kinds.split(","):
        config = PlanConfig(machine={"kind": kind}, home=(2300.0, -2500.0, 1900.0))
        _compare(f"example, {len(mps)} MPs, {kind}", body, mps, config, args.time_limit,
                 args.repeat, args.without_ruin)
    if args.drivaer:
        car, side, config = drivaer_side(args.mps)
        _compare(f"DrivAer -Y side, {len(side)} MPs, horizontal_arm", car, side, config,
                 args.time_limit, args.repeat, args.without_ruin)


if __name__ == "__main__":
    main()
