"""R^3: the state space of a part that only translates.

A state is (x, y, z): the part frame's origin in mm. The orientation is the space's own,
fixed for every state (``SpaceSettings.fixed``, the part's start orientation), so the
part never turns: a burr piece slid out along the grid's axes, say. Path files store the
same three numbers.

Distance = Euclidean distance of the positions (no turn, so ``w_rot`` plays no part);
motions are linear; sampling is uniform in the working volume; the bound on any point's
travel along a motion is the frame origin's travel.
"""

from __future__ import annotations

import math

import numpy as np

from ..errors import InputError
from ..geometry import rotations
from ..model.assembly import Placement
from .base import Array, BoxSampledSpace, SpaceSettings

ORIENTATION_TOLERANCE = 1e-6
"""rad: how far a placement's orientation may be from the space's fixed one and still
be a state of the space (rounding of the same orientation written another way)."""


class R3Space(BoxSampledSpace):
    """Translation-only states at a fixed orientation (see the module docstring)."""

    name = "R3"
    pose_layout: tuple[str, ...] = ("x", "y", "z")
    dim = 3

    def __init__(self, settings: SpaceSettings, reach: float) -> None:
        if settings.fixed is None:
            raise InputError("the R3 space keeps one orientation: its settings must name it ('fixed')")
        super().__init__(settings, reach)
        quat = rotations.canonical(rotations.normalise(np.asarray(settings.fixed, dtype=np.float64)))
        self._quat: Array = quat
        self._rot: Array = rotations.to_matrix(quat)
        self._quat.flags.writeable = False
        self._rot.flags.writeable = False

    @property
    def orientation(self) -> Array:
        """The fixed orientation (4,) (w, x, y, z), w >= 0, part frame to world."""
        return self._quat

    def sample(self, rng: np.random.Generator) -> Array:
        """A uniform random position in the working volume, (3,)."""
        return self._sample_position(rng)

    def distances(self, states: Array, q: Array) -> Array:
        """Euclidean distance from each of ``states`` (n, 3) to ``q`` (3,), mm; (n,)."""
        total: Array = np.sqrt(np.add.reduce((states[:, :3] - q[:3]) ** 2, axis=1))
        return total

    def distance(self, a: Array, b: Array) -> float:
        """Euclidean distance between two states, mm."""
        dx, dy, dz = float(b[0] - a[0]), float(b[1] - a[1]), float(b[2] - a[2])
        return math.sqrt(dx * dx + dy * dy + dz * dz)

    def steer(self, a: Array, b: Array) -> Array:
        """Move from ``a`` towards ``b`` by at most ``step_size`` mm; ``b`` itself when
        it is within a step."""
        dp = self.distance(a, b)
        step = self.settings.step_size
        if dp <= step:
            return np.array(b, dtype=np.float64)
        return self._interpolate_one(a, b, step / dp)

    def interpolate(self, a: Array, b: Array, t: float | Array) -> Array:
        """Linear: (3,) at one fraction, (k, 3) at fractions (k,) (any shape of ``t``
        adds a last axis of 3). The end states are reproduced exactly."""
        ts = np.asarray(t, dtype=np.float64)
        if ts.ndim == 0:
            return self._interpolate_one(a, b, float(ts))
        a3, b3 = np.asarray(a, dtype=np.float64)[:3], np.asarray(b, dtype=np.float64)[:3]
        out: Array = a3 + ts[..., None] * (b3 - a3)
        return np.where(ts[..., None] == 1.0, b3, out)

    @staticmethod
    def _interpolate_one(a: Array, b: Array, t: float) -> Array:
        """:meth:`interpolate` at one fraction, in plain floats."""
        if t == 1.0:
            return np.array(b[:3], dtype=np.float64)
        x0, y0, z0 = (float(v) for v in a[:3])
        x1, y1, z1 = (float(v) for v in b[:3])
        return np.array([x0 + t * (x1 - x0), y0 + t * (y1 - y0), z0 + t * (z1 - z0)])

    def turn(self, a: Array, b: Array) -> float:
        """0: the part never turns."""
        return 0.0

    @staticmethod
    def turns(a: Array, b: Array) -> Array:
        """Zeros (n,) for ``a``, ``b`` (n, 3): the part never turns."""
        return np.zeros(len(a))

    def rotation(self, q: Array) -> Array:
        """The fixed rotation (3, 3), part frame to world (a copy)."""
        return np.array(self._rot)

    def rotations(self, states: Array) -> Array:
        """The fixed rotation for each of ``states`` (n, 3); (n, 3, 3)."""
        return np.repeat(self._rot[None, :, :], len(states), axis=0)

    def world_axes(self, states: Array, axis: Array) -> Array:
        """Where the part-frame direction ``axis`` (3,) points at each of ``states`` (n,
        3): the same world direction for all; (n, 3)."""
        turned: Array = self._rot @ np.asarray(axis, dtype=np.float64)
        return np.repeat(turned[None, :], len(states), axis=0)

    def quaternions(self, states: Array) -> Array:
        """The fixed orientation (n, 4), w >= 0, for each of ``states`` (n, 3)."""
        return np.repeat(self._quat[None, :], len(states), axis=0)

    def display_rotations(self, states: Array) -> Array:
        """The fixed rotation for each state (n, 3, 3)."""
        return self.rotations(states)

    @staticmethod
    def to_poses(states: Array) -> Array:
        """(x, y, z) poses (n, 3)."""
        return np.array(np.asarray(states, dtype=np.float64)[:, :3])

    @staticmethod
    def from_poses(poses: Array) -> Array:
        """States (n, 3) of (x, y, z) poses (n, 3)."""
        return np.array(np.asarray(poses, dtype=np.float64)[:, :3])

    @staticmethod
    def pose_fault(poses: Array, unit: bool = True) -> tuple[int, str] | None:
        """None: every finite (x, y, z) is a state (``unit`` is for the protocol; an R3
        pose holds no orientation)."""
        return None

    def from_placement(self, placement: Placement) -> Array:
        """The state of a placement; :class:`InputError` when its orientation is not the
        space's fixed one (the part cannot turn to reach it)."""
        angle = rotations.angle_one(np.asarray(placement.quat, dtype=np.float64), self._quat)
        if angle > ORIENTATION_TOLERANCE:
            shown = ", ".join(f"{v:.6g}" for v in placement.quat)
            fixed = ", ".join(f"{v:.6g}" for v in self._quat)
            raise InputError(f"the placement at {tuple(round(v, 6) for v in placement.position)} mm turns the part "
                             f"to ({shown}), {math.degrees(angle):.4g} degrees from the orientation ({fixed}) it "
                             f"keeps in the translation-only R3 space")
        return np.asarray(placement.position, dtype=np.float64).copy()


__all__ = ["ORIENTATION_TOLERANCE", "R3Space"]
