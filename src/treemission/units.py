"""The one place where the planner's millimetres become MuJoCo's metres."""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

M_PER_MM = 1e-3
"""Metres per millimetre."""

STEEL_DENSITY = 7850.0
"""Density of steel, kg/m^3."""


def mm_to_m(value: ArrayLike) -> NDArray[np.float64]:
    """Lengths in mm -> metres (any shape)."""
    return np.asarray(value, dtype=np.float64) * M_PER_MM


def m_to_mm(value: ArrayLike) -> NDArray[np.float64]:
    """Lengths in metres -> mm (any shape)."""
    return np.asarray(value, dtype=np.float64) / M_PER_MM
