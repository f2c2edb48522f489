"""300 MPs on one side of the DrivAer body, planned for a horizontal arm on that side.

The MPs are sampled by casting rays from the body's -Y side (+Y direction) on a grid over
its length and height; each first hit becomes an MP with the face normal turned towards the
ray (the free side), in the paper's type mix scaled to 300 (199 surface, 19 trim, 49 holes,
8 threads, 16 circular and 9 square slots; sizes as in the example). The machine is a
horizontal arm whose ram comes from -Y (the side the MPs face); home is 800 mm off the
body's side at mid-length, 300 mm above its top. Prints MPs measured and left out (by
reason), the verifier's report and the stage times, for ``--kinds`` (default
``horizontal_arm,bridge``: the bridge for comparison). Needs ../shared/data. Run:
``.venv/bin/python bench/bench_drivaer_side.py [--mps 300] [--time-limit 10]``.
"""

from __future__ import annotations

import argparse
import collections
import time
from pathlib import Path

import numpy as np

from planner.config import PlanConfig
from planner.geometry.body import Body, load_body
from planner.planning import plan
from planner.points import MPSet, MPType
from planner.probe.touches import surface_basis
from planner.sequencing import MaxRuntime

DRIVAER = Path(__file__).resolve().parents[2] / "shared/data/drivaer_fastback_openfoam9/body.obj.gz"
MIX = {MPType.SURFACE: 199, MPType.TRIM: 19, MPType.HOLE: 49, MPType.THREAD: 8,
       MPType.CIRCULAR_SLOT: 16, MPType.SQUARE_SLOT: 9}


def side_mps(body: Body, count: int, seed: int = 0) -> MPSet:
    """``count`` MPs on the body's -Y side, in the paper's mix (see the module)."""
    mesh = body.to_trimesh()
    lo, hi = body.bounds
    rng = np.random.default_rng(seed)
    n = 6 * count
    origins = np.column_stack([rng.uniform(lo[0] + 50, hi[0] - 50, n),
                               np.full(n, lo[1] - 500.0),
                               rng.uniform(lo[2] + 30, hi[2] - 30, n)])
    ray = np.array([0.0, 1.0, 0.0])
    locs, index, tri = mesh.ray.intersects_location(origins, np.tile(ray, (n, 1)),
                                                    multiple_hits=False)
    order = np.argsort(index)
    locs, tri = locs[order], tri[order]
    normals = mesh.face_normals[tri]
    normals[normals @ ray > 0] *= -1
    keep = np.abs(normals @ ray) > 0.05  # not grazing
    locs, normals = locs[keep][:count], normals[keep][:count]
    if len(locs) < count:
        raise RuntimeError(f"only {len(locs)} hits for {count} MPs")
    types = [t for t, k in MIX.items() for _ in range(round(k * count / 300))][:count]
    types += [MPType.SURFACE] * (count - len(types))
    rng.shuffle(types)  # type: ignore[arg-type]
    rows = []
    for k, (p, nrm, t) in enumerate(zip(locs, normals, types, strict=True)):
        row: dict[str, object] = {"id": f"{t.value[:2].upper()}{k:03d}", "type": t.value,
                                  "x": p[0], "y": p[1], "z": p[2],
                                  "i": nrm[0], "j": nrm[1], "k": nrm[2]}
        if t.needs_diameter:
            sizes = [6.0, 8.0, 10.0, 12.0, 16.0, 20.0] if t == MPType.HOLE else [5.0, 6.8, 8.5]
            row["diameter"] = float(rng.choice(sizes))
        elif t.is_slot:
            axis = surface_basis(nrm)[0]
            width = float(rng.choice([8.0, 10.0, 12.0, 16.0]))
            row.update(width=width, length=width + float(rng.choice([6.0, 10.0, 16.0])),
                       ax=axis[0], ay=axis[1], az=axis[2])
        rows.append(row)
    return MPSet(rows)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--mps", type=int, default=300)
    ap.add_argument("--kinds", default="horizontal_arm,bridge")
    ap.add_argument("--time-limit", type=float, default=10.0)
    args = ap.parse_args()
    t = time.perf_counter()
    body = load_body(DRIVAER, units="m")
    mps = side_mps(body, args.mps)
    lo, hi = body.bounds
    print(f"DrivAer body: {len(body.faces)} triangles, {len(mps)} MPs on its -Y side "
          f"({time.perf_counter() - t:.1f} s to load and sample)")
    home = (float((lo[0] + hi[0]) / 2), float(lo[1] - 800), float(hi[2] + 300))
    for kind in args.kinds.split(","):
        config = PlanConfig(machine={"kind": kind}, home=home)
        t = time.perf_counter()
        result = plan(body, mps, config, stop=MaxRuntime(args.time_limit))
        wall = time.perf_counter() - t
        s = result.plan.summary
        reasons = collections.Counter(why.split(":")[0].split(" in all")[0].split(" (")[0]
                                      for why in s.inaccessible.values())
        v = result.verification
        least = {p: min(k.values()) for p, k in v["min_distance"].items()}
        print(f"{kind}: {s.measured} of {len(mps)} MPs measured "
              f"({100 * s.measured / len(mps):.1f}%), {len(s.inaccessible)} left out; plan "
              f"{s.total_time:.1f} s; wall {wall:.1f} s")
        for why, n in reasons.most_common():
            print(f"  {n:4d} {why}")
        print(f"  verifier: {v['moves']} moves, {len(v['contacts'])} with a contact, "
              f"{v['repairs']} re-solves; least distance "
              + ", ".join(f"{p} {d:.1f} mm" for p, d in least.items()))
        print("  stages: " + ", ".join(f"{k} {x:.1f} s" for k, x in result.stage_seconds.items()))


if __name__ == "__main__":
    main()
