"""The 26 directions of the 3 x 3 x 3 grid: the straight lines an assembly's parts are
tried along (translations out of an assembly, the blocking relation)."""

from __future__ import annotations

import itertools

import numpy as np
from numpy.typing import NDArray

Array = NDArray[np.float64]


def directions26() -> Array:
    """The 26 unit directions (26, 3) of the 3 x 3 x 3 grid: the 6 axes first (+z, +y,
    +x, -x, -y, -z), then the 12 edge and the 8 corner diagonals."""
    grid = [np.array(v, dtype=np.float64) for v in itertools.product((-1, 0, 1), repeat=3) if any(v)]
    grid.sort(key=lambda v: (int(np.count_nonzero(v)), tuple(-v[::-1])))
    return np.stack([v / np.linalg.norm(v) for v in grid])


def direction_name(d: Array) -> str:
    """E.g. ``"+z"`` or ``"+x-y"`` for a grid direction (3,)."""
    parts = [f"{'+' if v > 0 else '-'}{axis}" for axis, v in zip("xyz", d, strict=True) if abs(v) > 1e-9]
    return "".join(parts) or "0"


__all__ = ["direction_name", "directions26"]
