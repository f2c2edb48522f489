"""The lines the safety benches print for one plan (shared by bench_safety.py and
bench_drivaer_side.py, which run from this folder)."""

from __future__ import annotations

import collections

from planner.pipeline import PlanResult


def print_result(kind: str, result: PlanResult, total: int, wall: float) -> None:
    """MPs measured and left out (by reason), the verifier's report and the stage times."""
    s = result.plan.summary
    reasons = collections.Counter(why.split(":")[0].split(" in all")[0].split(" (")[0]
                                  for why in s.inaccessible.values())
    v = result.verification
    least = {p: min(k.values()) for p, k in v["min_distance"].items()}
    print(f"{kind}: {s.measured} of {total} MPs measured ({100 * s.measured / total:.1f}%), "
          f"{len(s.inaccessible)} left out; plan {s.total_time:.1f} s; wall {wall:.1f} s")
    for why, n in reasons.most_common():
        print(f"  {n:4d} {why}")
    print(f"  verifier: {v['moves']} moves, {len(v['contacts'])} with a contact, "
          f"{v['repairs']} repairs; least distance "
          + ", ".join(f"{p} {d:.1f} mm" for p, d in least.items()))
    print("  stages: " + ", ".join(f"{k} {x:.1f} s" for k, x in result.stage_seconds.items()))
