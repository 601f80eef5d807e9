"""The mainshaft's state space, R^3 x S^2 in axis form, for the generic planner."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .errors import InputError
from .pose import W_ROT, Array, axis_angle, distance, interpolate, sample_axes


@dataclass(frozen=True)
class ShaftSpaceSettings:
    """Sampling box for the axis midpoint (mm, world frame), EXTEND step limits
    (``step_size`` mm of travel, ``step_size_rot`` rad of axis turn) and the metric's
    rotation weight ``w_rot`` (mm/rad)."""

    lower: tuple[float, float, float] = (-250.0, -200.0, 50.0)
    upper: tuple[float, float, float] = (250.0, 200.0, 560.0)
    step_size: float = 20.0
    step_size_rot: float = 0.15
    w_rot: float = W_ROT

    def __post_init__(self) -> None:
        if any(hi <= lo for lo, hi in zip(self.lower, self.upper, strict=True)):
            raise InputError(f"sampling box is empty: lower {self.lower}, upper {self.upper}")
        if not (self.step_size > 0 and self.step_size_rot > 0 and self.w_rot >= 0):
            raise InputError(f"step sizes must be above 0 and the rotation weight at least 0, got step_size "
                             f"{self.step_size}, step_size_rot {self.step_size_rot}, w_rot {self.w_rot}")


class ShaftSpace:
    """Axis-form states (x, y, z, ux, uy, uz): uniform positions in a box, uniform axes
    on the sphere, distance = position distance + w_rot * great-circle angle."""

    dim = 6

    def __init__(self, settings: ShaftSpaceSettings | None = None) -> None:
        self.settings = settings or ShaftSpaceSettings()
        self._lo = np.asarray(self.settings.lower, dtype=np.float64)
        self._span = np.asarray(self.settings.upper, dtype=np.float64) - self._lo

    def sample(self, rng: np.random.Generator) -> Array:
        """A uniform random state, (6,)."""
        pos = self._lo + self._span * rng.random(3)
        return np.concatenate([pos, sample_axes(rng)])

    def distances(self, states: Array, q: Array) -> Array:
        """Metric from each of ``states`` (n, 6) to ``q`` (6,), in mm; (n,)."""
        dp = np.sqrt(np.sum((states[:, :3] - q[:3]) ** 2, axis=1))
        cos = np.clip(states[:, 3:6] @ q[3:6], -1.0, 1.0)
        total: Array = dp + self.settings.w_rot * np.arccos(cos)
        return total

    def steer(self, a: Array, b: Array) -> Array:
        """Move from ``a`` towards ``b`` by at most ``step_size`` mm and ``step_size_rot``
        rad; returns ``b`` itself when it is within both limits."""
        s = self.settings
        dx, dy, dz = float(b[0] - a[0]), float(b[1] - a[1]), float(b[2] - a[2])
        dp = math.sqrt(dx * dx + dy * dy + dz * dz)
        da = axis_angle(a[3:6], b[3:6])
        t = 1.0
        if dp > s.step_size:
            t = s.step_size / dp
        if da > s.step_size_rot:
            t = min(t, s.step_size_rot / da)
        return b.copy() if t >= 1.0 else interpolate(a, b, t)

    def interpolate(self, a: Array, b: Array, t: float) -> Array:
        """Linear in position, SLERP on the axis."""
        return interpolate(a, b, t)

    def distance(self, a: Array, b: Array) -> float:
        """Metric between two states, mm."""
        return float(distance(a, b, self.settings.w_rot))
