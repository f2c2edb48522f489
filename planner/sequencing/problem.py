"""The tour problem: an (a)symmetric cost matrix with A_inf entries and a start node."""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property

import numpy as np
import numpy.typing as npt
from scipy.sparse import csr_matrix
from scipy.sparse.csgraph import connected_components

from planner.arrays import FloatArray, IntArray


def tour_cost(tour: npt.ArrayLike, costs: FloatArray) -> float:
    """Cost of the closed tour (the return to the first node included).

    Examples
    --------
    >>> import numpy as np
    >>> tour_cost([0, 2, 1], np.array([[0, 1, 2], [1, 0, 3], [2, 3, 0.0]]))
    6.0
    """
    t = np.asarray(tour, dtype=np.int64)
    return float(costs[t, np.roll(t, -1)].sum())


@dataclass(frozen=True)
class TourProblem:
    """Visit every node once, starting and ending at ``start``.

    Parameters
    ----------
    costs : (n, n) float
        Leg costs; ``inf`` for A_inf; the diagonal is ignored.
    start : int
        The node the tour starts and ends at (home).
    """

    costs: FloatArray
    start: int = 0

    def __post_init__(self) -> None:
        c = np.asarray(self.costs, dtype=np.float64)
        if c.ndim != 2 or c.shape[0] != c.shape[1] or len(c) < 1:
            raise ValueError(f"costs must be a square matrix, got shape {c.shape}")
        if np.isnan(c).any() or (c < 0).any():
            raise ValueError("costs must be non-negative and not NaN")
        if not 0 <= self.start < len(c):
            raise ValueError("start is not a node")
        c = c.copy()
        np.fill_diagonal(c, 0.0)
        object.__setattr__(self, "costs", c)

    @property
    def size(self) -> int:
        """Number of nodes."""
        return len(self.costs)

    @cached_property
    def symmetric(self) -> bool:
        """True when every leg costs the same both ways (looked at once: at 5,000 nodes the
        look costs a third of a second)."""
        return bool(np.array_equal(self.costs, self.costs.T))

    @cached_property
    def finite_max(self) -> float:
        """The largest finite leg (0 without any; looked at once, like :attr:`symmetric`)."""
        finite = self.costs[np.isfinite(self.costs)]
        return float(finite.max()) if len(finite) else 0.0

    def penalised(self) -> FloatArray:
        """Costs with A_inf replaced by a penalty larger than any finite tour.

        A tour that uses a penalised leg is therefore worse than every tour that
        does not, so a solver that minimises the penalised cost never takes an
        A_inf leg when a finite tour is within its reach.
        """
        penalty = (self.size + 1) * max(self.finite_max, 1.0)
        result: FloatArray = np.where(np.isfinite(self.costs), self.costs, penalty)
        return result

    def components(self) -> list[IntArray]:
        """Groups of nodes joined by finite legs (both ways), largest first.

        A finite tour needs one group; the others name the nodes that cannot be joined.
        """
        finite = np.isfinite(self.costs) & np.isfinite(self.costs.T)
        _, labels = connected_components(csr_matrix(finite), directed=False)
        groups = [np.flatnonzero(labels == k) for k in np.unique(labels)]
        return sorted(groups, key=lambda g: (-len(g), int(g[0])))

    def rotate(self, tour: npt.ArrayLike) -> IntArray:
        """The same cycle, starting at ``start``."""
        t = np.asarray(tour, dtype=np.int64)
        pos = int(np.flatnonzero(t == self.start)[0])
        return np.roll(t, -pos)
