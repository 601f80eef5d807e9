"""Free-joint coordinates of the mainshaft: the one place where planner states become qpos.

A planner state is in axis form (x, y, z, ux, uy, uz): the axis midpoint in mm and the
unit axis (see :mod:`treemission.pose`). The mainshaft body frame is the shaft frame
(origin at the axis midpoint, body +z along the axis), so its free-joint qpos is the
position in metres followed by the unit quaternion (w, x, y, z) of
:func:`treemission.pose.rotation_from_axis` (w >= 0).
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike

from ..pose import Array, rotation_from_axis
from ..units import mm_to_m


def quat_from_matrix(r: ArrayLike) -> Array:
    """Unit quaternions (w, x, y, z) of rotation matrices ``r`` (..., 3, 3); (..., 4).

    Shepperd's method: the largest of the four squared components is taken from the
    diagonal and the others from off-diagonal sums, so no branch loses precision. The
    sign is chosen so that w >= 0.
    """
    m = np.asarray(r, dtype=np.float64)
    m00, m11, m22 = m[..., 0, 0], m[..., 1, 1], m[..., 2, 2]
    # 4 * squares of (w, x, y, z); pick the largest per matrix.
    sq = np.stack([1 + m00 + m11 + m22, 1 + m00 - m11 - m22,
                   1 - m00 + m11 - m22, 1 - m00 - m11 + m22], axis=-1)
    big = np.argmax(sq, axis=-1)
    s = 2.0 * np.sqrt(np.maximum(np.take_along_axis(sq, big[..., None], -1)[..., 0], 1e-300))
    d21, d02, d10 = m[..., 2, 1] - m[..., 1, 2], m[..., 0, 2] - m[..., 2, 0], m[..., 1, 0] - m[..., 0, 1]
    a01, a02, a12 = m[..., 0, 1] + m[..., 1, 0], m[..., 0, 2] + m[..., 2, 0], m[..., 1, 2] + m[..., 2, 1]
    candidates = np.stack([
        np.stack([s / 4, d21 / s, d02 / s, d10 / s], axis=-1),
        np.stack([d21 / s, s / 4, a01 / s, a02 / s], axis=-1),
        np.stack([d02 / s, a01 / s, s / 4, a12 / s], axis=-1),
        np.stack([d10 / s, a02 / s, a12 / s, s / 4], axis=-1),
    ], axis=-2)
    q = np.take_along_axis(candidates, big[..., None, None], -2)[..., 0, :]
    q = np.where(q[..., :1] < 0.0, -q, q)
    unit: Array = q / np.linalg.norm(q, axis=-1, keepdims=True)
    return unit


def poses_to_qpos(states: ArrayLike) -> Array:
    """Axis-form states (n, 6) in mm -> mainshaft free-joint qpos (n, 7): metres + (w, x, y, z)."""
    q = np.asarray(states, dtype=np.float64)
    if q.ndim != 2 or q.shape[1] != 6:
        raise ValueError(f"expected axis-form states of shape (n, 6), got {q.shape}")
    axes = q[:, 3:6] / np.linalg.norm(q[:, 3:6], axis=1, keepdims=True)
    return np.concatenate([mm_to_m(q[:, :3]), quat_from_matrix(rotation_from_axis(axes))], axis=1)


def pose_to_qpos(state: ArrayLike) -> Array:
    """One axis-form state (6,) in mm -> free-joint qpos (7,): metres + (w, x, y, z)."""
    q = np.asarray(state, dtype=np.float64)
    if q.shape != (6,):
        raise ValueError(f"expected one axis-form state of shape (6,), got {q.shape}")
    qpos: Array = poses_to_qpos(q[None, :])[0]
    return qpos
