"""States of the moving part along a path at constant point speed, and their free-joint qpos.

Works on the states of any :class:`~treemission.spaces.MotionSpace`: the spacing is the
space's own bound on point travel (:func:`treemission.spaces.segment_lengths` with the
part's reach as the weight of a turn), the motion inside a segment is the space's own
interpolation, and the orientation shown is :meth:`MotionSpace.display_rotations`
(parallel transport of the part frame along the axis for R3 x S2, so that a part shown
with a detailed, not quite symmetric mesh does not spin about its axis).
"""

from __future__ import annotations

import math

import numpy as np

from ...geometry.rotations import from_matrix
from ...spaces import MotionSpace, segment_lengths
from ...spaces.base import Array
from ...units import mm_to_m


def motion_frame_count(space: MotionSpace, states: Array, step_mm: float, reach_mm: float) -> int:
    """How many states :func:`constant_speed_states` returns for waypoint states (k, dim),
    computed without making them (as a float first, so a path far longer than
    ``step_mm`` gives a huge number, not an overflow)."""
    q = np.atleast_2d(np.asarray(states, dtype=np.float64))
    if q.shape[0] < 2:
        return 1
    total = float(segment_lengths(space, q, reach_mm).sum())
    if total <= 0.0:
        return 1
    count = math.ceil(total / step_mm) + 1 if math.isfinite(total / step_mm) else 2**63
    return int(count)


def constant_speed_states(space: MotionSpace, states: Array, step_mm: float, reach_mm: float) -> Array:
    """States (n, dim) along waypoint states (k, dim) spaced evenly in point travel.

    Consecutive states are the same travel apart (at most ``step_mm``, measured by
    :func:`treemission.spaces.segment_lengths` with weight ``reach_mm``: the travel of the
    frame origin plus reach times the turn); the first and last states are the first and
    last waypoints. Inside a segment the motion is ``space.interpolate``, linear in
    position and at constant angular rate, so its travel grows linearly with the
    fraction and equal fractions of travel are equal fractions of time. A path without
    length gives its one start state.
    """
    q = np.atleast_2d(np.asarray(states, dtype=np.float64))
    if q.shape[0] < 2:
        return q[:1].copy()
    total = sweep_length(space, q, reach_mm)
    if total <= 0.0:
        return q[:1].copy()
    count = math.ceil(total / step_mm)
    return states_at_sweep(space, q, np.linspace(0.0, total, count + 1), reach_mm)


def sweep_length(space: MotionSpace, states: Array, reach_mm: float) -> float:
    """Point travel (mm) of the whole waypoint path (k, dim): the sum of
    :func:`treemission.spaces.segment_lengths` with weight ``reach_mm``; 0 for one state."""
    q = np.atleast_2d(np.asarray(states, dtype=np.float64))
    return float(segment_lengths(space, q, reach_mm).sum()) if q.shape[0] > 1 else 0.0


def states_at_sweep(space: MotionSpace, states: Array, sweep_mm: Array, reach_mm: float) -> Array:
    """States (m, dim) at the point travels ``sweep_mm`` (m,) from the start of the
    waypoint path ``states`` (k, dim), measured as in :func:`sweep_length` and clipped to
    the path; the path's last state for the travel at its end."""
    q = np.atleast_2d(np.asarray(states, dtype=np.float64))
    travel = np.asarray(sweep_mm, dtype=np.float64).reshape(-1)
    if q.shape[0] < 2:
        return np.repeat(q[:1], travel.shape[0], axis=0)
    lengths = segment_lengths(space, q, reach_mm)
    ends = np.concatenate([[0.0], np.cumsum(lengths)])
    travel = np.clip(travel, 0.0, ends[-1])
    seg = np.clip(np.searchsorted(ends, travel, side="right") - 1, 0, len(lengths) - 1)
    frac = np.clip((travel - ends[seg]) / np.where(lengths[seg] > 0, lengths[seg], 1.0), 0, 1)
    frac[travel >= ends[-1]] = 1.0
    out = np.empty((travel.shape[0], q.shape[1]))
    for i in np.unique(seg):
        mask = seg == i
        out[mask] = space.interpolate(q[i], q[i + 1], frac[mask])
    return out


def display_frames(space: MotionSpace, states: Array) -> tuple[Array, Array]:
    """Positions (n, 3) mm and rotations (n, 3, 3) that show the part at states (n, dim),
    in order along a motion (:meth:`MotionSpace.display_rotations`)."""
    q = np.atleast_2d(np.asarray(states, dtype=np.float64))
    return q[:, :3].copy(), space.display_rotations(q)


def free_joint_qpos(positions_mm: Array, rotations: Array) -> Array:
    """Free-joint qpos (n, 7): position in metres and unit quaternion (w, x, y, z), w >= 0,
    from positions (n, 3) mm and rotation matrices (n, 3, 3). The moving body's frame is
    the part frame, so these place the body where the part is."""
    pos = mm_to_m(np.asarray(positions_mm, dtype=np.float64))
    return np.concatenate([pos, from_matrix(rotations)], axis=1)


def display_qpos(space: MotionSpace, states: Array) -> Array:
    """Free-joint qpos (n, 7) of the moving body at states (n, dim) along a motion."""
    return free_joint_qpos(*display_frames(space, states))


def frame_schedule(motion_frames: int, hold_frames: int) -> Array:
    """Index (into the motion states) of every video frame: the first state held
    ``hold_frames`` extra times, all states, the last state held likewise. Shape
    (motion_frames + 2 * hold_frames,), integer."""
    idx = np.arange(motion_frames)
    return np.concatenate(
        [np.zeros(hold_frames, dtype=int), idx, np.full(hold_frames, motion_frames - 1)]
    )
