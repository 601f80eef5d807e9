"""States at given fractions of a path's length, in the planner's metric."""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike

from ..path import segment_lengths
from ..pose import Array, interpolate, to_axis_form


def states_at_fractions(poses: ArrayLike, fractions: ArrayLike, w_rot: float) -> Array:
    """Axis-form states (m, 6) at arc-length ``fractions`` (m,) in [0, 1] of the
    waypoint path ``poses`` (k, 5) (mm, rad).

    The metric grows linearly in the interpolation parameter of each segment (linear
    position, constant-speed SLERP), so a fraction maps to a segment and a local t
    exactly. Fraction 0 is the first waypoint, 1 the last.
    """
    q = to_axis_form(np.atleast_2d(np.asarray(poses, dtype=np.float64)))
    f = np.clip(np.asarray(fractions, dtype=np.float64).reshape(-1), 0.0, 1.0)
    if q.shape[0] == 1:
        return np.repeat(q, f.shape[0], axis=0)
    seg = segment_lengths(q, w_rot)
    cum = np.concatenate([[0.0], np.cumsum(seg)])
    if cum[-1] <= 0.0:
        return np.repeat(q[:1], f.shape[0], axis=0)
    s = f * cum[-1]
    i = np.clip(np.searchsorted(cum, s, side="right") - 1, 0, seg.shape[0] - 1)
    t = np.where(seg[i] > 0, (s - cum[i]) / np.where(seg[i] > 0, seg[i], 1.0), 0.0)
    return np.stack([interpolate(q[j], q[j + 1], min(tj, 1.0)) for j, tj in zip(i, t, strict=True)])
