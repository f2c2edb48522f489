"""Array type aliases shared by the planner's signatures (shapes are in each docstring)."""

from __future__ import annotations

import numpy as np
import numpy.typing as npt

FloatArray = npt.NDArray[np.float64]
"""Coordinates, normals, times: float64 arrays."""

IntArray = npt.NDArray[np.int64]
"""Indices, tours, scaled costs: int64 arrays."""

BoolArray = npt.NDArray[np.bool_]
"""Masks and verdicts."""
