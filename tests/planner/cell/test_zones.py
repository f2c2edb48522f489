"""Where a cell's far arm reaches across the body: the regions its claims give each machine
keep every pair of points the two may reach the gap apart, a crossing is allowed only inside
a claim, and a claim is given up when it costs more than it gains."""

from __future__ import annotations

import numpy as np
from scipy.spatial import cKDTree

from planner.cell.zones import Claim, Reach, choose_claims, regions
from planner.config import CellConfig

CELL = CellConfig(plane_gap=20.0)
E = 1e5
# the second machine (its side y > 0) reaches to y = -300 across x in [0, 200], z in [0, 100]
# and back to its side; the first to y = +250 across x in [400, 500], z in [50, 300], and a
# probe's box at y 100..250 beside it
CLAIMS = [Claim(1, np.array([[[0.0, -300.0, 0.0], [200.0, E, 100.0]]]), 0),
          Claim(0, np.array([[[400.0, -E, 50.0], [500.0, 250.0, 300.0]],
                             [[500.0, 100.0, 50.0], [560.0, 250.0, 120.0]]]), 1)]


def _allowed(region: object, points: np.ndarray) -> np.ndarray:
    return region.segments_clear(points, points, 0.0)  # type: ignore[attr-defined]


def test_the_regions_keep_any_two_points_of_the_two_machines_the_gap_apart() -> None:
    """Of 60,000 random points about the claims, those each machine may reach (outside its
    region) are never nearer the other machine's than arm_gap (plane_gap about the plane),
    though each reaches deep across the plane inside its claims."""
    first, second = regions(CLAIMS, CELL, 0.0)
    rng = np.random.default_rng(11)
    points = rng.uniform([-100, -400, -100], [650, 400, 400], size=(60000, 3))
    a, b = points[_allowed(first, points)], points[_allowed(second, points)]
    assert len(a) > 10000 and len(b) > 10000
    distance, _ = cKDTree(b).query(a)
    assert distance.min() >= CELL.arm_gap - 1e-9
    assert (b[:, 1] < -250).any() and (a[:, 1] > 200).any()  # the crossings are there


def test_a_machine_crosses_the_plane_only_inside_its_claims() -> None:
    """The second machine may be at y = -290 inside its claim but not beside it, nor beyond
    its end; the first keeps out of that claim grown by arm_gap, and off the plane's gap
    elsewhere."""
    first, second = regions(CLAIMS, CELL, 0.0)
    assert _allowed(second, np.array([[100.0, -290.0, 50.0]])).all()
    assert not _allowed(second, np.array([[100.0, -305.0, 50.0], [260.0, -200.0, 50.0],
                                          [100.0, -200.0, 140.0]])).any()
    assert not _allowed(first, np.array([[100.0, -305.0, 50.0], [205.0, -200.0, 50.0]])).any()
    assert _allowed(first, np.array([[100.0, -315.0, 50.0], [300.0, -15.0, 50.0],
                                     [100.0, -200.0, 115.0]])).all()
    assert not _allowed(first, np.array([[300.0, -5.0, 50.0]])).any()


def test_without_claims_each_region_is_the_plane() -> None:
    """With no claim each region is its half-space short of half the gap."""
    first, second = regions([], CELL, 35.0)
    assert not first.openings and not first.blocks and not second.openings
    assert first.offset == 25.0 and second.offset == -45.0


def _reach(boxes: dict[tuple[int, int], list[list[float]]], n: int) -> Reach:
    can = np.zeros((2, n), dtype=bool)
    parts = {}
    for (s, i), box in boxes.items():
        can[s, i] = True
        parts[s, i] = np.array([box])
    return Reach(can, parts, {k: v.copy() for k, v in parts.items()})


def test_of_two_arms_reaching_across_at_the_same_place_the_larger_keeps_it() -> None:
    """Two MPs on the first side only the second machine reaches, one on the second side
    only the first reaches, all at the same place along the car: the second machine's
    claims are kept, the first's is left out, naming why."""
    u = np.array([-390.0, -390.0, 390.0])
    reach = _reach({(1, 0): [[0, -400, 0], [100, E, 100]],
                    (1, 1): [[50, -400, 0], [150, E, 100]],
                    (0, 2): [[0, -E, 0], [100, 400, 100]]}, 3)
    kept, why = choose_claims(reach, u, CELL, 0.0)
    assert sorted(c.mp for c in kept) == [0, 1]
    assert why == {2: "its reach across the body meets the other arm's"}


def test_a_claim_that_costs_the_near_arm_more_than_it_gains_is_given_up() -> None:
    """One MP only the far arm reaches, behind the sheet where the near arm measures two
    others: its claim would cost those two, so it is left out; with one of them away along
    the car, it gains one for one lost and is still left out; away both, it is kept."""
    u = np.array([-390.0, -405.0, -405.0])
    far = [[0, -398, 0], [100, E, 100]]
    near = [[0, -E, 0], [100, -402, 100]]
    away = [[500, -E, 0], [600, -402, 100]]
    kept, why = choose_claims(_reach({(1, 0): far, (0, 1): near, (0, 2): near}, 3), u, CELL,
                              0.0)
    assert kept == [] and "cost the near arm as many MPs or more" in why[0]
    assert choose_claims(_reach({(1, 0): far, (0, 1): near, (0, 2): away}, 3), u, CELL,
                         0.0)[0] == []
    kept, why = choose_claims(_reach({(1, 0): far, (0, 1): away, (0, 2): away}, 3), u, CELL,
                              0.0)
    assert [c.mp for c in kept] == [0] and why == {}


def test_claims_that_share_what_they_cost_are_kept_together() -> None:
    """Three claims: two cost the same one near MP, the third three others. Together the
    first two gain two for one lost and are kept; the third gains one for three and is
    left out, though all three claims overlap."""
    u = np.array([-390.0, -390.0, -390.0, -405.0, -405.0, -405.0, -405.0])
    far = [[0, -398, 0], [300, E, 100]]
    shared = [[0, -E, 0], [50, -402, 100]]
    beside = [[250, -E, 0], [300, -402, 100]]
    reach = _reach({(1, 0): [[0, -398, 0], [60, E, 100]], (1, 1): [[0, -398, 0], [80, E, 100]],
                    (1, 2): far, (0, 3): shared, (0, 4): beside, (0, 5): beside,
                    (0, 6): beside}, 7)
    kept, why = choose_claims(reach, u, CELL, 0.0)
    assert sorted(c.mp for c in kept) == [0, 1]
    assert why == {2: "reaching across the body for it would cost the near arm as many MPs "
                      "or more"}
