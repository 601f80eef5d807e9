"""R^3 x S^2: the state space of a part with an axis of symmetry (the SM-465 shafts).

A state is (x, y, z, ux, uy, uz): the part frame's origin in mm and the unit direction
of its symmetry axis (the part frame's +z). Turning the part about that axis changes
nothing, so the roll is not part of the state; the rotation of a state is the one
:func:`treemission.geometry.sphere.rotation_from_axis` gives, Rz(phi) Ry(theta). Path files store
(x, y, z, theta, phi): the axis is (sin theta cos phi, sin theta sin phi, cos theta).

Distance = position distance + ``w_rot`` x great-circle angle between the axes; motions
are linear in position and SLERP on the axis; sampling is uniform in the working volume
and on the sphere.
"""

from __future__ import annotations

import math

import numpy as np

from ..geometry import rotations
from ..geometry.sphere import (
    axis_angle,
    great_circle_angle,
    interpolate,
    rotation_from_axis,
    sample_axes,
    to_axis_form,
    to_pose,
    transported_rotations,
)
from ..limits import MAX_ANGLE_RAD
from ..model.assembly import Placement
from .base import Array, BoxSampledSpace


class R3S2Space(BoxSampledSpace):
    """Axis-form states of an axially symmetric part (see the module docstring)."""

    name = "R3xS2"
    pose_layout: tuple[str, ...] = ("x", "y", "z", "theta", "phi")
    dim = 6

    def sample(self, rng: np.random.Generator) -> Array:
        """A uniform random state, (6,): the position first, then the orientation."""
        pos = self._sample_position(rng)
        return np.concatenate([pos, sample_axes(rng)])

    def distances(self, states: Array, q: Array) -> Array:
        """Metric from each of ``states`` (n, 6) to ``q`` (6,), mm; (n,)."""
        dp = np.sqrt(np.sum((states[:, :3] - q[:3]) ** 2, axis=1))
        cos = np.clip(states[:, 3:6] @ q[3:6], -1.0, 1.0)
        total: Array = dp + self.settings.w_rot * np.arccos(cos)
        return total

    def distance(self, a: Array, b: Array) -> float:
        """Metric between two states, mm."""
        dx, dy, dz = float(b[0] - a[0]), float(b[1] - a[1]), float(b[2] - a[2])
        return math.sqrt(dx * dx + dy * dy + dz * dz) + self.settings.w_rot * axis_angle(a[3:6], b[3:6])

    def steer(self, a: Array, b: Array) -> Array:
        """Move from ``a`` towards ``b`` by at most ``step_size`` mm and ``step_size_rot``
        rad; ``b`` itself when it is within both limits."""
        s = self.settings
        dx, dy, dz = float(b[0] - a[0]), float(b[1] - a[1]), float(b[2] - a[2])
        dp = math.sqrt(dx * dx + dy * dy + dz * dz)
        da = axis_angle(a[3:6], b[3:6])
        t = 1.0
        if dp > s.step_size:
            t = s.step_size / dp
        if da > s.step_size_rot:
            t = min(t, s.step_size_rot / da)
        return b.copy() if t >= 1.0 else self.interpolate(a, b, np.array([t]))[0]

    def interpolate(self, a: Array, b: Array, t: float | Array) -> Array:
        """Linear in position, SLERP on the axis; (6,) or (k, 6)."""
        ts = np.asarray(t, dtype=np.float64)
        if ts.ndim == 1 and a.dtype == np.float64 and b.dtype == np.float64:
            from .kernels import interpolate_axis_form

            states: Array = interpolate_axis_form(a, b, ts)
            return states
        return interpolate(a, b, t)

    def turn(self, a: Array, b: Array) -> float:
        """Great-circle angle (rad) between the axes of two states (6,)."""
        return axis_angle(a[3:6], b[3:6])

    @staticmethod
    def turns(a: Array, b: Array) -> Array:
        """Great-circle angles (rad) between the axes of ``a`` and ``b`` (n, 6); (n,)."""
        return great_circle_angle(a[:, 3:6], b[:, 3:6])

    def rotation(self, q: Array) -> Array:
        """Rotation (3, 3) taking the part's +z to the state's axis."""
        return rotation_from_axis(q[3:6])

    def rotations(self, states: Array) -> Array:
        """Rotations (n, 3, 3)."""
        return rotation_from_axis(states[:, 3:6] / np.linalg.norm(states[:, 3:6], axis=1, keepdims=True))

    def world_axes(self, states: Array, axis: Array) -> Array:
        """Where the part-frame direction ``axis`` (3,) points at each of ``states`` (n, 6),
        world frame; (n, 3). For the symmetry axis (+z) that is the state's own axis."""
        if axis[0] == 0.0 and axis[1] == 0.0 and axis[2] > 0.0:
            unit: Array = states[:, 3:6] / np.linalg.norm(states[:, 3:6], axis=1, keepdims=True)
            return unit
        turned: Array = self.rotations(states) @ axis
        return turned

    def quaternions(self, states: Array) -> Array:
        """Orientations (n, 4), w >= 0."""
        return rotations.from_matrix(self.rotations(states))

    def display_rotations(self, states: Array) -> Array:
        """Rotations (n, 3, 3) that follow the axes of a sequence of states without
        spinning: the first is :meth:`rotation`, each next one the previous turned by the
        smallest rotation between consecutive axes (parallel transport). The part's +z
        always lies on the state's axis; the roll about it, which the state leaves open,
        changes only as the axis turns, so a part that is not quite symmetric (a detailed
        visual mesh) does not flip where the axis passes the pole."""
        if len(states) == 0:
            return np.empty((0, 3, 3))
        axes = states[:, 3:6] / np.linalg.norm(states[:, 3:6], axis=1, keepdims=True)
        return transported_rotations(axes)

    @staticmethod
    def to_poses(states: Array) -> Array:
        """(x, y, z, theta, phi) poses (n, 5)."""
        return to_pose(states)

    @staticmethod
    def from_poses(poses: Array) -> Array:
        """States (n, 6) of (x, y, z, theta, phi) poses (n, 5)."""
        return to_axis_form(np.asarray(poses, dtype=np.float64))

    @staticmethod
    def pose_fault(poses: Array, unit: bool = True) -> tuple[int, str] | None:
        """The first of the finite poses (n, 5) whose angles cannot be taken, and why
        (|theta| or |phi| beyond :data:`~treemission.limits.MAX_ANGLE_RAD`), or None.
        ``unit`` is for the protocol: any (theta, phi) is a unit axis."""
        size = np.abs(np.asarray(poses, dtype=np.float64)[:, 3:5])
        if not np.any(size > MAX_ANGLE_RAD):
            return None
        i = int(np.argmax(np.max(size, axis=1)))
        return i, (f"an angle of {float(np.max(size[i])):g} rad, beyond the limit |theta|, |phi| <= "
                   f"{MAX_ANGLE_RAD:g} rad")

    def from_placement(self, placement: Placement) -> Array:
        """The state of a placement: its position and where it turns the part's +z."""
        axis = placement.rotation()[:, 2]
        return np.concatenate([np.asarray(placement.position, dtype=np.float64), axis / np.linalg.norm(axis)])


__all__ = ["R3S2Space"]
