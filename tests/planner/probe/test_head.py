"""The indexing head: grid, stylus directions and rotation times."""

from __future__ import annotations

import itertools

import numpy as np
import pytest
from numpy.testing import assert_allclose

from planner.config import PlanConfig, ProbeConfig
from planner.probe.head import index_grid, rotation_angle, rotation_time, stylus_direction


def test_ph10m_grid_has_one_a0_and_48_b_per_a() -> None:
    """A 0..105 and B -180..180 at 7.5 deg give 1 + 14 * 48 orientations, B=180 folded."""
    grid = index_grid(ProbeConfig())
    assert len(grid) == 1 + 14 * 48
    assert len(np.unique(grid, axis=0)) == len(grid)
    assert not np.any(grid[:, 1] == 180.0)


def test_stylus_directions_follow_the_documented_convention() -> None:
    """A0 points down, A90B0 to -Y, A90B90 to +X, A90B180 to +Y."""
    assert_allclose(stylus_direction([[0, 0], [90, 0], [90, 90], [90, 180]]),
                    [[0, 0, -1], [0, -1, 0], [1, 0, 0], [0, 1, 0]], atol=1e-12)


@pytest.mark.parametrize("frm, to, angle", [
    ((30, 170), (30, -175), 15.0),
    ((30, -175), (30, 170), 15.0),
    ((0, 0), (90, 180), 270.0),
    ((45, -90), (45, 90), 180.0),
    ((15, 0), (15, 0), 0.0),
])
def test_rotation_angle_takes_b_the_short_way(frm, to, angle: float) -> None:
    """B wraps round at +-180 deg; A does not."""
    assert float(rotation_angle(frm, to)) == pytest.approx(angle)


def test_rotation_time_is_angle_over_omega_plus_pause_and_zero_without_rotation() -> None:
    """Eq. 7: (|dA| + |dB|) / omega + t_s, and 0 when the orientation is kept."""
    cfg = PlanConfig(angular_speed=2.0, rotation_pause=0.5)
    assert float(rotation_time((0, 0), (30, 170), cfg)) == pytest.approx((30 + 170) / 2 + 0.5)
    assert float(rotation_time((30, 170), (30, 170), cfg)) == 0.0


@pytest.mark.parametrize("wraps", [False, True])
def test_the_rotation_matrix_is_every_pairs_rotation_time(wraps: bool) -> None:
    """Looked up over the distinct angles, every entry is the rotation time of its pair
    computed directly (nodes without an orientation too), with and without a wrapping B."""
    from planner.probe.head import rotation_matrix

    config = PlanConfig(machine={"b_wraps": wraps})
    rng = np.random.default_rng(5)
    angles = np.column_stack([rng.choice([0.0, 7.5, 15.0, 45.0, 90.0], 200),
                              rng.choice([-180.0, -97.5, 0.0, 90.0, 172.5], 200)])
    angles[rng.choice(200, 15, replace=False)] = np.nan
    got = rotation_matrix(angles, config)
    for i, j in itertools.product(range(0, 200, 7), range(0, 200, 3)):
        assert got[i, j] == float(rotation_time(angles[i], angles[j], config))
