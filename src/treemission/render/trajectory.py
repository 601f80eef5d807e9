"""Shaft states along a path at constant speed, with a roll that does not spin."""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import ArrayLike

from ..path import segment_lengths
from ..pose import Array, interpolate, to_axis_form, transported_rotations


def motion_frame_count(poses: ArrayLike, step_mm: float, reach_mm: float) -> int:
    """How many states :func:`constant_speed_states` returns, computed without making them
    (as a float first, so a path far longer than ``step_mm`` gives a huge number, not an
    overflow)."""
    q = to_axis_form(np.atleast_2d(np.asarray(poses, dtype=np.float64)))
    if q.shape[0] < 2:
        return 1
    total = float(segment_lengths(q, reach_mm).sum())
    if total <= 0.0:
        return 1
    count = math.ceil(total / step_mm) + 1 if math.isfinite(total / step_mm) else 2**63
    return int(count)


def constant_speed_states(poses: ArrayLike, step_mm: float, reach_mm: float) -> Array:
    """Axis-form states (n, 6) along waypoints (k, 5) spaced evenly in shaft travel.

    Consecutive states are the same travel apart (at most ``step_mm``, measured by
    :func:`treemission.path.segment_lengths` with the shaft's reach); the first and last states are the first and last
    waypoints. The motion inside a segment is :func:`treemission.pose.interpolate`,
    whose travel grows linearly with the fraction, so equal fractions of travel are
    equal fractions of time. A path without length gives its one start state.
    """
    q = to_axis_form(np.atleast_2d(np.asarray(poses, dtype=np.float64)))
    if q.shape[0] < 2:
        return q[:1].copy()
    lengths = segment_lengths(q, reach_mm)
    total = float(lengths.sum())
    if total <= 0.0:
        return q[:1].copy()
    count = math.ceil(total / step_mm)
    travel = np.linspace(0.0, total, count + 1)
    ends = np.concatenate([[0.0], np.cumsum(lengths)])
    seg = np.clip(np.searchsorted(ends, travel, side="right") - 1, 0, len(lengths) - 1)
    frac = np.clip((travel - ends[seg]) / np.where(lengths[seg] > 0, lengths[seg], 1.0), 0, 1)
    frac[-1] = 1.0
    out = np.empty((count + 1, 6))
    for i in np.unique(seg):
        mask = seg == i
        out[mask] = interpolate(q[i], q[i + 1], frac[mask])
    return out


def shaft_frames(states: Array) -> tuple[Array, Array]:
    """Positions (n, 3) mm and rotations (n, 3, 3) for axis-form states (n, 6).

    The rotations follow the axes by parallel transport
    (:func:`treemission.pose.transported_rotations`), so a shaft that is not
    symmetric keeps its roll instead of spinning where the axis passes the pole.
    """
    return states[:, :3].copy(), transported_rotations(states[:, 3:6])


def frame_schedule(motion_frames: int, hold_frames: int) -> Array:
    """Index (into the motion states) of every video frame: the first state held
    ``hold_frames`` extra times, all states, the last state held likewise. Shape
    (motion_frames + 2 * hold_frames,), integer."""
    idx = np.arange(motion_frames)
    return np.concatenate(
        [np.zeros(hold_frames, dtype=int), idx, np.full(hold_frames, motion_frames - 1)]
    )
