"""SE(3): the state space of a part with no axis of symmetry.

A state is (x, y, z, qw, qx, qy, qz): the part frame's origin in mm and its orientation
as a unit quaternion, part frame to world, kept with qw >= 0. Path files store the same
seven numbers.

Distance = position distance + ``w_rot`` x rotation angle (the angle of the turn from
one orientation to the other, in [0, pi]); motions are linear in position and SLERP on
the shorter arc; sampling is uniform in the working volume and on SO(3).
"""

from __future__ import annotations

import math

import numpy as np

from ..geometry import rotations
from ..model.assembly import Placement
from .base import Array, BoxSampledSpace

UNIT_TOLERANCE = 1e-6
"""How far from 1 the length of a stored unit quaternion may be."""


class SE3Space(BoxSampledSpace):
    """Position + unit quaternion states (see the module docstring)."""

    name = "SE3"
    pose_layout: tuple[str, ...] = ("x", "y", "z", "qw", "qx", "qy", "qz")
    dim = 7

    def sample(self, rng: np.random.Generator) -> Array:
        """A uniform random state, (7,): the position first, then the orientation."""
        pos = self._sample_position(rng)
        return np.concatenate([pos, rotations.uniform(rng)])

    def distances(self, states: Array, q: Array) -> Array:
        """Metric from each of ``states`` (n, 7) to ``q`` (7,), mm; (n,)."""
        # np.sum and np.clip as their ufuncs (the same results: |dot| >= 0 or NaN)
        dp = np.sqrt(np.add.reduce((states[:, :3] - q[:3]) ** 2, axis=1))
        dot = np.minimum(np.abs(states[:, 3:7] @ q[3:7]), 1.0)
        total: Array = dp + self.settings.w_rot * 2.0 * np.arccos(dot)
        return total

    def distance(self, a: Array, b: Array) -> float:
        """Metric between two states, mm."""
        dx, dy, dz = float(b[0] - a[0]), float(b[1] - a[1]), float(b[2] - a[2])
        turn = rotations.angle_one(a[3:7], b[3:7])
        return math.sqrt(dx * dx + dy * dy + dz * dz) + self.settings.w_rot * turn

    def steer(self, a: Array, b: Array) -> Array:
        """Move from ``a`` towards ``b`` by at most ``step_size`` mm and ``step_size_rot``
        rad; ``b`` itself when it is within both limits."""
        s = self.settings
        d = b[:3] - a[:3]
        dp = math.sqrt(float(d @ d))
        da = rotations.angle_one(a[3:7], b[3:7])
        t = 1.0
        if dp > s.step_size:
            t = s.step_size / dp
        if da > s.step_size_rot:
            t = min(t, s.step_size_rot / da)
        return b.copy() if t >= 1.0 else self._interpolate_one(a, b, t, da)

    def interpolate(self, a: Array, b: Array, t: float | Array) -> Array:
        """Linear in position, SLERP on the shorter arc; (7,) or (k, 7). The end states
        are reproduced exactly; intermediate quaternions are kept with qw >= 0."""
        ts = np.asarray(t, dtype=np.float64)
        if ts.ndim == 0:
            return self._interpolate_one(a, b, float(ts))
        if ts.ndim == 1:
            return self._interpolate_many(a, b, ts)
        pos = a[:3] + ts[..., None] * (b[:3] - a[:3])
        pos = np.where(ts[..., None] == 1.0, b[:3], pos)
        quat = rotations.slerp(a[3:7], b[3:7], ts)
        inner = (ts[..., None] != 0.0) & (ts[..., None] != 1.0)
        quat = np.where(inner, rotations.canonical(quat), quat)
        return np.concatenate([pos, quat], axis=-1)

    @staticmethod
    def _interpolate_many(a: Array, b: Array, ts: Array) -> Array:
        """:meth:`interpolate` at fractions ``ts`` (k,): the same operations, written
        into one array."""
        out = np.empty((len(ts), 7))
        out[:, :3] = a[:3] + ts[:, None] * (b[:3] - a[:3])
        out[:, 3:] = rotations.canonical(rotations.slerp(a[3:7], b[3:7], ts))
        ends = ts == 0.0
        out[ends, 3:] = a[3:7]
        ends = ts == 1.0
        out[ends] = b
        return out

    @staticmethod
    def _interpolate_one(a: Array, b: Array, t: float, turn: float | None = None) -> Array:
        """:meth:`interpolate` at one fraction ``t``, in plain floats (the same
        operations, so the same bits); ``turn``: the angle from ``a`` to ``b``, when the
        caller has it."""
        if t == 1.0:
            return np.array(b, dtype=np.float64)
        x0, y0, z0 = a[:3].tolist()
        x1, y1, z1 = b[:3].tolist()
        pos = [x0 + t * (x1 - x0), y0 + t * (y1 - y0), z0 + t * (z1 - z0)]
        w, x, y, z = quat = rotations.slerp_floats(a[3:7], b[3:7], t, turn)
        if t != 0.0 and rotations._flips(w, x, y, z):
            quat = [-w, -x, -y, -z]
        return np.array(pos + quat)

    def turn(self, a: Array, b: Array) -> float:
        """Rotation angle (rad) from the orientation of ``a`` to that of ``b`` (7,)."""
        return rotations.angle_one(a[3:7], b[3:7])

    @staticmethod
    def turns(a: Array, b: Array) -> Array:
        """Rotation angles (rad) from the orientations of ``a`` to ``b`` (n, 7); (n,)."""
        return rotations.angle_between(a[:, 3:7], b[:, 3:7])

    def rotation(self, q: Array) -> Array:
        """Rotation (3, 3) of one state."""
        u = q[3:7]
        n = math.sqrt(float(u.dot(u)))  # np.linalg.norm of a vector, the same bits
        w, x, y, z = u.tolist()
        return rotations.matrix_one(w / n, x / n, y / n, z / n)

    def rotations(self, states: Array) -> Array:
        """Rotations (n, 3, 3)."""
        return rotations.to_matrix(rotations.normalise(states[:, 3:7]))

    def world_axes(self, states: Array, axis: Array) -> Array:
        """Where the part-frame direction ``axis`` (3,) points at each of ``states`` (n, 7),
        world frame; (n, 3)."""
        turned: Array = self.rotations(states) @ axis
        return turned

    def quaternions(self, states: Array) -> Array:
        """Orientations (n, 4), w >= 0."""
        return rotations.canonical(rotations.normalise(states[:, 3:7]))

    def display_rotations(self, states: Array) -> Array:
        """The states' own rotations (n, 3, 3): an SE(3) state fixes the orientation."""
        return self.rotations(states)

    @staticmethod
    def to_poses(states: Array) -> Array:
        """(x, y, z, qw, qx, qy, qz) poses (n, 7)."""
        return np.array(states, dtype=np.float64)

    @staticmethod
    def from_poses(poses: Array) -> Array:
        """States (n, 7): the quaternion normalised and given qw >= 0."""
        p = np.array(poses, dtype=np.float64)
        return np.concatenate([p[:, :3], rotations.canonical(rotations.normalise(p[:, 3:7]))], axis=1)

    @staticmethod
    def pose_fault(poses: Array, unit: bool = True) -> tuple[int, str] | None:
        """The first of the finite poses (n, 7) whose quaternion names no orientation, and
        why, or None: a zero quaternion; with ``unit`` (a path file's poses) also one
        whose length is not 1 within :data:`UNIT_TOLERANCE`."""
        norms = np.linalg.norm(np.asarray(poses, dtype=np.float64)[:, 3:7], axis=1)
        bad = np.flatnonzero(~(norms > 0))
        if bad.size:
            return int(bad[0]), "a zero quaternion"
        if unit:
            bad = np.flatnonzero(np.abs(norms - 1.0) > UNIT_TOLERANCE)
            if bad.size:
                return int(bad[0]), f"a quaternion of length {norms[bad[0]]:.9g}, not a unit quaternion"
        return None

    def from_placement(self, placement: Placement) -> Array:
        """The state of a placement."""
        q = rotations.canonical(rotations.normalise(placement.quat))
        return np.concatenate([np.asarray(placement.position, dtype=np.float64), q])


__all__ = ["UNIT_TOLERANCE", "SE3Space"]
