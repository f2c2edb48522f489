"""The joint bound: never above the best tour in any orientations, found by brute force."""

from __future__ import annotations

import numpy as np

from planner.probe.orientations import least_rotation, rotation_bound
from planner.sequencing.blend import blended_bound
from tests.planner.sequencing.brute import CFG, HOME, best_tour, instance


def test_no_tour_in_any_orientations_costs_less_than_the_blended_bound() -> None:
    """30 random instances of 5 MPs: the bound is at most the brute-force optimum over all
    120 orders, each exactly assigned, and at least the bound it replaces (the translation's
    Held-Karp bound plus the head's travel); on some it is strictly tighter."""
    rng = np.random.default_rng(7)
    tighter = 0
    for _ in range(30):
        translation, choices = instance(rng, 5)
        least = least_rotation(choices, HOME, CFG)
        floor = rotation_bound(choices, HOME, CFG)
        found = blended_bound(translation, least, floor)
        best = best_tour(translation, choices)
        assert found.complete
        assert found.value <= best + 1e-6
        assert found.value >= found.translation_bound + floor - 1e-9
        tighter += found.value > found.translation_bound + floor + 1e-3
    assert tighter >= 5


def test_a_pair_bound_that_overstates_a_turn_is_caught_by_brute_force() -> None:
    """The check can fail: with every pair's least rotation doubled the bound rises above
    the optimum on some instance."""
    rng = np.random.default_rng(7)
    over = 0
    for _ in range(10):
        translation, choices = instance(rng, 5)
        least = 2 * least_rotation(choices, HOME, CFG)
        found = blended_bound(translation, least, rotation_bound(choices, HOME, CFG))
        over += found.value > best_tour(translation, choices) + 1e-6
    assert over >= 1


def test_the_blend_keeps_the_larger_of_its_two_ends() -> None:
    """Where the pairs say nothing (no least rotation) the floor's end wins (theta 0);
    where the floor says nothing the pairs' end wins (theta 1)."""
    rng = np.random.default_rng(2)
    translation, choices = instance(rng, 6)
    least = least_rotation(choices, HOME, CFG)
    no_pairs = blended_bound(translation, np.zeros_like(least), 50.0)
    assert no_pairs.theta == 0.0
    assert no_pairs.value == no_pairs.translation_bound + 50.0
    no_floor = blended_bound(translation, least, 0.0)
    assert no_floor.theta == 1.0
