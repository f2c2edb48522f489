"""The result every solver returns."""

from __future__ import annotations

from dataclasses import dataclass, field
from enum import StrEnum

import numpy as np
import numpy.typing as npt


class Status(StrEnum):
    """How a solve ended."""

    FEASIBLE = "feasible"
    """A tour with only finite legs."""
    INFEASIBLE = "infeasible"
    """No tour avoids A_inf legs: the returned tour uses at least one."""


@dataclass(frozen=True)
class SolveResult:
    """A tour and how it was found.

    Attributes
    ----------
    tour : (n,) int
        Node order, starting at the start node (home); the return leg is implied.
    cost : float
        Sum of the legs including the return (inf when a leg is A_inf).
    status : Status
    iterations : int
    runtime : float
        Seconds.
    solver : str
    history : list of (seconds, cost)
        Improvements of the best cost over time.
    """

    tour: npt.NDArray[np.int64]
    cost: float
    status: Status
    iterations: int
    runtime: float
    solver: str
    history: list[tuple[float, float]] = field(default_factory=list)

    def is_feasible(self) -> bool:
        """True when no leg of the tour is A_inf."""
        return self.status == Status.FEASIBLE

    def summary(self) -> str:
        """One readable line."""
        return (f"{self.solver}: cost {self.cost:.2f} ({self.status.value}), "
                f"{self.iterations} iterations in {self.runtime:.2f} s")
