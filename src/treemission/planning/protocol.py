"""What a planner needs from a problem: a state space and a validity check.

The planner never sees a mesh or a shaft. States are float arrays of shape (dim,);
batches are (n, dim).
"""

from __future__ import annotations

from typing import Protocol

import numpy as np
from numpy.typing import NDArray

Array = NDArray[np.float64]


class StateSpace(Protocol):
    """Sampling, metric and steering of a configuration space."""

    @property
    def dim(self) -> int:
        """Width of a state array."""
        ...

    def sample(self, rng: np.random.Generator) -> Array:
        """One state drawn from the sampling region, shape (dim,)."""
        ...

    def distances(self, states: Array, q: Array) -> Array:
        """Distance from each row of ``states`` (n, dim) to ``q`` (dim,); shape (n,)."""
        ...

    def steer(self, a: Array, b: Array) -> Array:
        """The state one step from ``a`` towards ``b`` (``b`` itself when within a step)."""
        ...

    def interpolate(self, a: Array, b: Array, t: float) -> Array:
        """The state at fraction ``t`` in [0, 1] of the motion from ``a`` to ``b``."""
        ...


class ValidityChecker(Protocol):
    """Collision checks of single states and of motions between two states."""

    def is_valid(self, q: Array) -> bool:
        """True when state ``q`` is free."""
        ...

    def is_motion_valid(self, a: Array, b: Array) -> bool:
        """True when the motion from ``a`` (assumed free) to ``b`` is free, ``b`` included."""
        ...
