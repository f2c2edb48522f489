"""Small joint instances and their optimum by brute force, for the joint bound's and the
joint search's tests."""

from __future__ import annotations

import itertools

import numpy as np

from planner.probe.head import index_grid, rotation_time
from planner.probe.orientations import assign_orientations
from planner.probe.pose import Pose
from tests.scenes import bridge_config

CFG = bridge_config()
HOME = (0.0, 0.0)


def instance(rng: np.random.Generator, n: int) -> tuple[np.ndarray, list[list[Pose]]]:
    """Home and ``n`` MPs at random places (translation at 85 mm/s, both ways alike), each
    with one to three random orientations of the index grid."""
    grid = index_grid(CFG.probe)
    places = rng.uniform(0, 400, size=(n + 1, 3))
    translation = np.linalg.norm(places[:, None] - places[None], axis=2) / CFG.speed
    choices = [[Pose((float(a), float(b)), 0.0)
                for a, b in grid[rng.choice(len(grid), int(rng.integers(1, 4)), replace=False)]]
               for _ in range(n)]
    return translation, choices


def best_tour(translation: np.ndarray, choices: list[list[Pose]]) -> float:
    """The cheapest tour from home over every order, each with its exact orientations (the
    dynamic programme, itself pinned against every combination in test_orientations)."""
    n = len(choices)
    best = np.inf
    for order in itertools.permutations(range(1, n + 1)):
        tour = [0, *order]
        picks = assign_orientations(tour, choices, HOME, CFG)
        stops = [HOME, *(choices[v - 1][k].angles for v, k in zip(order, picks, strict=True)),
                 HOME]
        turns = sum(float(rotation_time(np.array(a), np.array(b), CFG))
                    for a, b in itertools.pairwise(stops))
        moves = sum(translation[u, w] for u, w in itertools.pairwise([*tour, 0]))
        best = min(best, moves + turns)
    return float(best)
