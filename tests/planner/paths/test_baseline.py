"""The hand-programming baseline: a competent programmer's order of the plan's own MPs."""

from __future__ import annotations

import itertools

import numpy as np

from planner.pipeline import Problem, plan
from planner.points import MPSet
from planner.sequencing import MaxIterations
from tests.scenes import bridge_config, mp, sheet

S, C = np.sin(np.radians(30)), np.cos(np.radians(30))
# given out of order: six MPs facing up and four leaning 30 deg towards -y
MPS = MPSet([mp("U3", (330.0, 0.0, 0.0), (0.0, 0.0, 1.0)),
             mp("L2", (250.0, -60.0, 0.0), (0.0, -S, C)),
             mp("U1", (90.0, 0.0, 0.0), (0.0, 0.0, 1.0)),
             mp("U5", (170.0, 0.0, 0.0), (0.0, 0.0, 1.0)),
             mp("L1", (50.0, -60.0, 0.0), (0.0, -S, C)),
             mp("U2", (250.0, 0.0, 0.0), (0.0, 0.0, 1.0)),
             mp("L3", (150.0, -60.0, 0.0), (0.0, -S, C)),
             mp("U4", (10.0, 0.0, 0.0), (0.0, 0.0, 1.0)),
             mp("L4", (350.0, -60.0, 0.0), (0.0, -S, C)),
             mp("U6", (370.0, 0.0, 0.0), (0.0, 0.0, 1.0))])


def test_the_hand_program_measures_one_tip_at_a_time_each_swept_nearest_first() -> None:
    """From home above x = 0 with the head at A0B0, the programmer measures the upward
    MPs first (no turn), nearest-neighbour from home (x = 10, 90, 170, ...), then turns
    once to the leaning MPs' tip and sweeps them back from the nearest (x = 350, 250, ...);
    the order the MPs were given in plays no part. One rotation out, one home."""
    config = bridge_config(home=(0.0, 0.0, 300.0), orientations="fixed")
    result = plan(Problem(sheet(400.0), MPS), config, stop=MaxIterations(20), workers=1)
    base = result.baseline
    assert base.sequence == ["U4", "U1", "U5", "U2", "U3", "U6", "L4", "L2", "L3", "L1"]
    assert base.summary.rotations == 2
    assert base.summary.probe_directions == 2


def test_the_hand_program_measures_exactly_the_plans_mps() -> None:
    """An MP the plan leaves out (here: one on the sheet's underside, which the head cannot
    point up at) is left out of the baseline too, with the same reason; the touch angles
    are reported for both."""
    config = bridge_config(home=(0.0, 0.0, 300.0), orientations="fixed")
    under = MPSet([*MPS, mp("D", (200.0, 40.0, 0.0), (0.0, 0.0, -1.0))])
    result = plan(Problem(sheet(400.0), under), config, stop=MaxIterations(20), workers=1)
    assert "D" in result.plan.summary.inaccessible
    assert sorted(result.baseline.sequence) == sorted(result.plan.sequence)
    assert result.baseline.summary.inaccessible == result.plan.summary.inaccessible
    s = result.baseline.summary
    assert sum(s.touch_angles.values()) == s.measured
    assert s.touch_angle_max < 7.5  # each MP's closest tip on the 7.5 deg index grid


def test_consecutive_hand_program_mps_change_tip_only_between_groups() -> None:
    """Along the baseline's moves each tip is taken up once (no tip comes back)."""
    config = bridge_config(home=(0.0, 0.0, 300.0), orientations="fixed")
    result = plan(Problem(sheet(400.0), MPS), config, stop=MaxIterations(20), workers=1)
    held = [m.angles for m in result.baseline.moves if m.kind == "touch"]
    runs = [k for k, _ in itertools.groupby(held)]
    assert len(runs) == len(set(runs)) == 2
