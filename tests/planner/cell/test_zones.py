"""The zones where a cell's far arm reaches across the body: the regions they give each
machine keep every pair of points the two may reach the gap apart, a crossing is allowed
only inside its zone, and a zone is given up when it costs more than it gains."""

from __future__ import annotations

import numpy as np
from scipy.spatial import cKDTree

from planner.cell.zones import Reach, Zone, choose_zones, regions
from planner.config import CellConfig

CELL = CellConfig(plane_gap=20.0)
# the second machine (its side y > 0) reaches to y = -300 across x in [0, 200], z in [0, 100];
# the first to y = +250 across x in [400, 500], z in [50, 300]; and to y = 120 above them
ZONES = [Zone(1, np.array([0.0, 0.0]), np.array([200.0, 100.0]), -300.0, 0),
         Zone(0, np.array([400.0, 50.0]), np.array([500.0, 300.0]), 250.0, 1),
         Zone(0, np.array([150.0, 150.0]), np.array([450.0, 400.0]), 120.0, 2)]


def _allowed(region: object, points: np.ndarray) -> np.ndarray:
    return region.segments_clear(points, points, 0.0)  # type: ignore[attr-defined]


def test_the_regions_keep_any_two_points_of_the_two_machines_the_gap_apart() -> None:
    """Of 60,000 random points about the zones, those each machine may reach (outside its
    region) are never nearer the other machine's than plane_gap, though each reaches deep
    across the plane inside its zones."""
    first, second = regions(ZONES, CELL, 0.0)
    rng = np.random.default_rng(11)
    points = rng.uniform([-100, -400, -100], [600, 400, 500], size=(60000, 3))
    a, b = points[_allowed(first, points)], points[_allowed(second, points)]
    assert len(a) > 10000 and len(b) > 10000
    distance, _ = cKDTree(b).query(a)
    assert distance.min() >= CELL.plane_gap - 1e-9
    assert (b[:, 1] < -250).any() and (a[:, 1] > 200).any()  # the crossings are there


def test_a_machine_crosses_the_plane_only_inside_its_zone() -> None:
    """The second machine may be at y = -280 inside its zone (the zone's offset -300 plus
    half the gap clear) but not beside it, nor beyond its offset; the first machine keeps
    out of the zone's column short of -300 less half the gap, and off the plane elsewhere."""
    first, second = regions(ZONES, CELL, 0.0)
    inside = np.array([[100.0, -285.0, 50.0]])
    assert _allowed(second, inside).all()
    assert not _allowed(second, np.array([[100.0, -295.0, 50.0]])).any()
    assert not _allowed(second, np.array([[260.0, -200.0, 50.0], [100.0, -200.0, 140.0]])).any()
    assert not _allowed(first, np.array([[100.0, -305.0, 50.0]])).any()
    assert _allowed(first, np.array([[100.0, -315.0, 50.0], [300.0, -15.0, 50.0]])).all()
    assert not _allowed(first, np.array([[300.0, -5.0, 50.0]])).any()


def test_one_piece_per_machine_without_zones_is_the_plane() -> None:
    """With no zone each region is one piece: the plane's half-space short of half the gap."""
    first, second = regions([], CELL, 35.0)
    assert len(first.pieces) == len(second.pieces) == 1
    assert first.pieces[0].offset == 25.0 and second.pieces[0].offset == -45.0


def _reach(boxes: dict[tuple[int, int], tuple[list[float], list[float]]], n: int) -> Reach:
    can = np.zeros((2, n), dtype=bool)
    low, high = np.full((2, n, 3), np.nan), np.full((2, n, 3), np.nan)
    for (s, i), (lo, hi) in boxes.items():
        can[s, i] = True
        low[s, i], high[s, i] = lo, hi
    return Reach(can, low, high, low.copy(), high.copy())


def test_of_two_arms_reaching_across_at_the_same_place_the_larger_keeps_it() -> None:
    """Two MPs on the first side only the second machine reaches, one on the second side
    only the first reaches, all at the same place along the car: the second machine's zone
    is kept, the first's is left out, naming why."""
    u = np.array([-390.0, -390.0, 390.0])
    reach = _reach({(1, 0): ([0, -400, 0], [100, 2500, 100]),
                    (1, 1): ([50, -400, 0], [150, 2500, 100]),
                    (0, 2): ([0, -2500, 0], [100, 400, 100])}, 3)
    kept, why = choose_zones(reach, u, CELL, 0.0)
    assert sorted(z.mp for z in kept) == [0, 1]
    assert why == {2: "its reach across the body meets the other arm's"}


def test_a_zone_that_costs_the_near_arm_more_than_it_gains_is_given_up() -> None:
    """One MP only the far arm reaches, across the place where the near arm measures two
    others: its zone would cost those two, so it is left out; with one of them away along
    the car, it gains one for one lost and is still left out; away both, it is kept."""
    u = np.array([-390.0, -395.0, -395.0])
    near = ([0, -2500, 0], [100, -380, 100])
    reach = _reach({(1, 0): ([0, -400, 0], [100, 2500, 100]), (0, 1): near, (0, 2): near}, 3)
    kept, why = choose_zones(reach, u, CELL, 0.0)
    assert kept == [] and "cost the near arm 2 MPs" in why[0]
    apart = _reach({(1, 0): ([0, -400, 0], [100, 2500, 100]), (0, 1): near,
                    (0, 2): ([500, -2500, 0], [600, -380, 100])}, 3)
    assert choose_zones(apart, u, CELL, 0.0)[0] == []
    away = _reach({(1, 0): ([0, -400, 0], [100, 2500, 100]),
                   (0, 1): ([500, -2500, 0], [600, -380, 100]),
                   (0, 2): ([500, -2500, 0], [600, -380, 100])}, 3)
    kept, why = choose_zones(away, u, CELL, 0.0)
    assert [z.mp for z in kept] == [0] and why == {}
    assert kept[0].offset == -410.0  # half the gap beyond the far arm's reach
