"""Where along a path a figure shows the part: states at fractions of the path's length
in the planner's metric, with the travel and turn up to each.

The planner's metric of a motion is its travel (mm, of the part frame's origin) plus
``w_rot`` (mm/rad, :attr:`SpaceSettings.w_rot`) times its turn; both grow linearly in
the interpolation parameter of each segment (linear position, constant-rate SLERP), so
a fraction maps to a segment and a local t exactly (:func:`treemission.spaces.arc_lengths`).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike

from ...spaces import MotionSpace, arc_lengths
from ...spaces.base import Array


@dataclass(frozen=True)
class Along:
    """States (m, dim) along a path, and up to each the ``travel`` (mm), ``turn`` (rad)
    and ``metric`` (mm, the planner's metric) from the path's start; each (m,)."""

    states: Array
    travel: Array
    turn: Array
    metric: Array


def metric_lengths(space: MotionSpace, states: Array) -> tuple[Array, Array, Array]:
    """Cumulative (travel mm, turn rad, planner's metric mm) along states (k, dim); each (k,)."""
    travel, turn = arc_lengths(space, states)
    return travel, turn, travel + space.settings.w_rot * turn


def along_path(space: MotionSpace, states: ArrayLike, fractions: ArrayLike) -> Along:
    """The states at ``fractions`` (m,) in [0, 1] of the planner-metric length of the
    waypoint path ``states`` (k, dim), with travel and turn up to each. Fraction 0 is the
    first waypoint, 1 the last; a path without length gives its first state."""
    q = np.atleast_2d(np.asarray(states, dtype=np.float64))
    f = np.clip(np.asarray(fractions, dtype=np.float64).reshape(-1), 0.0, 1.0)
    zeros = np.zeros(f.shape[0])
    travel, turn, metric = metric_lengths(space, q)
    if q.shape[0] == 1 or metric[-1] <= 0.0:
        return Along(np.repeat(q[:1], f.shape[0], axis=0), zeros, zeros.copy(), zeros.copy())
    seg = np.diff(metric)
    s = f * metric[-1]
    i = np.clip(np.searchsorted(metric, s, side="right") - 1, 0, seg.shape[0] - 1)
    t = np.clip(np.where(seg[i] > 0, (s - metric[i]) / np.where(seg[i] > 0, seg[i], 1.0), 0.0), 0.0, 1.0)
    out = np.stack([space.interpolate(q[j], q[j + 1], float(tj)) for j, tj in zip(i, t, strict=True)])
    return Along(out, travel[i] + t * (travel[i + 1] - travel[i]), turn[i] + t * (turn[i + 1] - turn[i]),
                 metric[i] + t * seg[i])


def states_at_fractions(space: MotionSpace, states: ArrayLike, fractions: ArrayLike) -> Array:
    """Just the states (m, dim) of :func:`along_path`."""
    return along_path(space, states, fractions).states
