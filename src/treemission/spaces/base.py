"""What every state space of a rigid moving part provides, and the settings they share.

A state is a float array (dim,); batches are (n, dim). The space owns the state: its
metric, interpolation, sampling, the bound on how far any point of the part moves along
a motion, the conversion to a rigid transform (FCL) and to MuJoCo free-joint qpos, and
the pose layout of path files. Everything downstream calls the space; nothing else
reads the numbers of a state.

Lengths in mm, angles in rad. A motion between two states is the space's own
interpolation; its "turn" is the rotation angle between the two orientations.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Protocol

import numpy as np
from numpy.typing import NDArray

from ..errors import InputError
from ..limits import count_text
from ..model.assembly import Box, Placement

Array = NDArray[np.float64]


@dataclass(frozen=True)
class SpaceSettings:
    """Sampling and steering of a part's state space.

    ``lower``/``upper``: the box (mm, world) positions are sampled in, the working volume;
    ``step_size`` (mm of travel) and ``step_size_rot`` (rad of turn) limit one EXTEND;
    ``w_rot`` (mm/rad) weighs turning against travel in the metric; ``fixed``: the
    orientation (w, x, y, z), part frame to world, that a translation-only space keeps
    (:class:`~treemission.spaces.r3.R3Space` needs it; the spaces that turn ignore it).
    """

    lower: tuple[float, float, float]
    upper: tuple[float, float, float]
    step_size: float
    step_size_rot: float
    w_rot: float
    fixed: tuple[float, float, float, float] | None = None

    def __post_init__(self) -> None:
        if not all(math.isfinite(v) for v in (*self.lower, *self.upper)):
            raise InputError(f"the working volume needs finite corners, got {self.lower} .. {self.upper}")
        if any(hi <= lo for lo, hi in zip(self.lower, self.upper, strict=True)):
            raise InputError(f"the working volume is empty: lower {self.lower}, upper {self.upper}")
        if not (self.step_size > 0 and self.step_size_rot > 0 and self.w_rot >= 0):
            raise InputError(f"step sizes must be above 0 and the rotation weight at least 0, got step_size "
                             f"{self.step_size}, step_size_rot {self.step_size_rot}, w_rot {self.w_rot}")
        if self.fixed is not None and (len(self.fixed) != 4 or not all(math.isfinite(v) for v in self.fixed)
                                       or abs(math.sqrt(sum(v * v for v in self.fixed)) - 1.0) > 1e-6):
            raise InputError(f"the fixed orientation of a space must be a unit quaternion (w, x, y, z), got "
                             f"{self.fixed}")

    @classmethod
    def for_part(cls, volume: Box, reach: float, steps: float = 0.12, turn_ratio: float = 1.25) -> SpaceSettings:
        """Settings from the problem's scale: the rotation weight is the part's ``reach``
        (mm, so a turn counts as far as its farthest point travels); one step moves the
        part at most ``steps`` times its reach, and turns it at most so far that its
        farthest point travels ``turn_ratio`` times that (for the built-in SM-465:
        19.9 mm and 0.15 rad)."""
        step = steps * reach
        return cls(lower=volume.lower, upper=volume.upper, step_size=step, step_size_rot=turn_ratio * steps,
                   w_rot=reach)


class BoxSampledSpace:
    """What every space shares: their settings, the part's reach (mm), and positions drawn
    uniformly in the working volume. Subclasses add the orientation."""

    def __init__(self, settings: SpaceSettings, reach: float) -> None:
        self.settings = settings
        self.reach = float(reach)
        self._lo = np.asarray(settings.lower, dtype=np.float64)
        self._span = np.asarray(settings.upper, dtype=np.float64) - self._lo

    def straight_targets(self, q: Array, directions: Array) -> Array:
        """States (k, dim): ``q`` with its position moved along each unit direction of
        ``directions`` (k, 3) as far as the working volume's boundary, its orientation
        kept. (Every space's state starts with the position, mm.)"""
        q = np.asarray(q, dtype=np.float64)
        p = q[:3]
        hi = self._lo + self._span
        out = np.repeat(q[None, :], len(directions), axis=0)
        for i, d in enumerate(np.asarray(directions, dtype=np.float64)):
            with np.errstate(divide="ignore", invalid="ignore"):
                ends = np.where(d > 0, (hi - p) / d, np.where(d < 0, (self._lo - p) / d, np.inf))
            out[i, :3] = p + max(0.0, float(np.min(ends))) * d
        return out

    def _sample_position(self, rng: np.random.Generator) -> Array:
        """A position (3,) uniform in the working volume, mm."""
        position: Array = self._lo + self._span * rng.random(3)
        return position


class MotionSpace(Protocol):
    """A rigid part's state space (see the module docstring)."""

    name: str
    """``"R3xS2"``, ``"SE3"`` or ``"R3"``: stored in path files."""
    pose_layout: tuple[str, ...]
    """Names of a pose's numbers in a path file, e.g. ``("x", "y", "z", "theta", "phi")``."""
    reach: float
    """mm: no point of the part lies farther from its frame origin."""
    settings: SpaceSettings

    @property
    def dim(self) -> int:
        """Width of a state array."""
        ...

    def sample(self, rng: np.random.Generator) -> Array:
        """A uniform random state in the working volume, (dim,)."""
        ...

    def distances(self, states: Array, q: Array) -> Array:
        """Metric from each of ``states`` (n, dim) to ``q`` (dim,), mm; (n,)."""
        ...

    def distance(self, a: Array, b: Array) -> float:
        """Metric between two states, mm."""
        ...

    def steer(self, a: Array, b: Array) -> Array:
        """One EXTEND step from ``a`` towards ``b`` (``b`` itself within a step)."""
        ...

    def interpolate(self, a: Array, b: Array, t: float | Array) -> Array:
        """States at fractions ``t`` of the motion a -> b: (dim,) or (k, dim)."""
        ...

    def turn(self, a: Array, b: Array) -> float:
        """Rotation angle (rad) between the orientations of two states (dim,)."""
        ...

    def turns(self, a: Array, b: Array) -> Array:
        """Rotation angle (rad) between consecutive orientations: ``a``, ``b`` (n, dim) -> (n,)."""
        ...

    def rotation(self, q: Array) -> Array:
        """Part frame to world rotation (3, 3) of one state."""
        ...

    def rotations(self, states: Array) -> Array:
        """Rotations (n, 3, 3) of states (n, dim)."""
        ...

    def world_axes(self, states: Array, axis: Array) -> Array:
        """Where the part-frame direction ``axis`` (3,) points at each of ``states`` (n,
        dim), in the world frame; (n, 3)."""
        ...

    def quaternions(self, states: Array) -> Array:
        """Orientations (n, 4) (w, x, y, z), w >= 0, of states (n, dim)."""
        ...

    def display_rotations(self, states: Array) -> Array:
        """Rotations (n, 3, 3) to show the part at a sequence of states (n, dim) along a
        motion: :meth:`rotations` where the state fixes the orientation; for a part whose
        roll is not part of the state, frames that follow the states without spinning."""
        ...

    def to_poses(self, states: Array) -> Array:
        """Path-file poses (n, len(pose_layout)) of states (n, dim)."""
        ...

    def from_poses(self, poses: Array) -> Array:
        """States (n, dim) of path-file poses (n, len(pose_layout))."""
        ...

    def pose_fault(self, poses: Array, unit: bool = True) -> tuple[int, str] | None:
        """The index of the first of the finite poses (n, len(pose_layout)) that does
        not name a state, and what is wrong with it (for a message: "holds ..."), or
        None when all do; ``unit``: orientations must be stored normalised (path files),
        not merely nonzero (a pose typed on the command line)."""
        ...

    def from_placement(self, placement: Placement) -> Array:
        """The state (dim,) of a placement."""
        ...


MAX_MOTION_TURN = math.pi - 1e-3
"""rad: the largest turn one motion (between two consecutive states of a path) may make.
SLERP is undefined between opposite orientations (antipodal axes in R3xS2, a half turn in
SE3) and ill-conditioned next to them: two readers of the same numbers could turn
different ways. So no motion turns by more than this; the checker rejects such a motion
(a path keeps a waypoint between), and a path file holding one is refused."""


def sweep_bound(space: MotionSpace, a: Array, b: Array) -> float:
    """Upper bound (mm) on how far any point of the part moves on the motion a -> b:
    the travel of the frame origin plus reach times the turn."""
    dx, dy, dz = float(b[0] - a[0]), float(b[1] - a[1]), float(b[2] - a[2])
    return math.sqrt(dx * dx + dy * dy + dz * dz) + space.reach * space.turn(a, b)


def segment_lengths(space: MotionSpace, states: Array, weight: float) -> Array:
    """Travel plus ``weight`` times turn (mm) of each motion between consecutive states
    (k, dim); (k - 1,). With ``weight`` = the metric's w_rot this is the planner's metric;
    with ``weight`` = the part's reach it is :func:`sweep_bound`."""
    dp = np.linalg.norm(np.diff(states[:, :3], axis=0), axis=1)
    total: Array = dp + weight * space.turns(states[:-1], states[1:])
    return total


def frame_count(space: MotionSpace, states: Array, resolution: float) -> int:
    """How many states :func:`densify` returns for ``states`` (k, dim), computed without
    making them (a float count beyond 2**53 is rounded, never overflowed)."""
    if not resolution > 0:
        raise InputError(f"resolution must be more than 0 mm, got {resolution}")
    if len(states) < 2:
        return len(states)
    total = 1.0 + float(np.sum(np.maximum(1.0, np.ceil(segment_lengths(space, states, space.reach) / resolution))))
    return int(total) if math.isfinite(total) else 2**63


def densify(space: MotionSpace, states: Array, resolution: float, max_states: int | None = None) -> Array:
    """States (m, dim) along a waypoint path (k, dim) such that no point of the part
    moves more than ``resolution`` mm between consecutive states; waypoints are kept
    exactly and each segment is cut into equal fractions. With ``max_states``, raises
    :class:`InputError` (naming the count) before allocating anything when more states
    than that would be needed."""
    count = frame_count(space, states, resolution)
    if max_states is not None and count > max_states:
        sweep = float(np.sum(segment_lengths(space, states, space.reach))) if len(states) > 1 else 0.0
        raise InputError(f"sampling this path every {resolution:g} mm of point travel takes {count_text(count)} "
                         f"states, "
                         f"more than the budget of {max_states} (the path sweeps {sweep:.6g} mm)")
    if len(states) < 2:
        return np.array(states, dtype=np.float64)
    cuts = np.maximum(1.0, np.ceil(segment_lengths(space, states, space.reach) / resolution)).astype(np.int64)
    out = [states[:1]]
    for a, b, n in zip(states[:-1], states[1:], cuts, strict=True):
        out.append(space.interpolate(a, b, np.arange(1, n + 1) / n))
    return np.vstack(out)


def path_length(space: MotionSpace, states: Array) -> float:
    """Length of a waypoint path (k, dim) in the space's metric, mm."""
    return float(np.sum(segment_lengths(space, states, space.settings.w_rot))) if len(states) > 1 else 0.0


def arc_lengths(space: MotionSpace, states: Array) -> tuple[Array, Array]:
    """Cumulative travel (mm) and cumulative turn (rad) along states (k, dim); each (k,)."""
    if len(states) < 2:
        return np.zeros(len(states)), np.zeros(len(states))
    travel = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(states[:, :3], axis=0), axis=1))])
    turn = np.concatenate([[0.0], np.cumsum(space.turns(states[:-1], states[1:]))])
    return travel, turn


__all__ = ["MAX_MOTION_TURN", "MotionSpace", "SpaceSettings", "arc_lengths", "densify", "frame_count", "path_length",
           "segment_lengths", "sweep_bound"]
