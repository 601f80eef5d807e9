"""The built-in SM-465 removal problem: start and goal poses, and their checks."""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from .errors import InputError, PoseInCollisionError
from .geometry import TransmissionSpec
from .pose import to_axis_form

if TYPE_CHECKING:  # the checker pulls in FCL; the defaults here must stay light to import
    from .collision import TransmissionCollisionChecker

Pose = tuple[float, float, float, float, float]

START_LIFT = 10.0
"""mm the start pose is lifted above the assembled pose in +z."""

START_REASON = (
    "start = assembled pose lifted {lift:g} mm in +z: in the cylinder model the meshing "
    "gears touch the countershaft at exactly the sum of their tip radii (the contact "
    "vanishes between 8 and 8.5 mm of lift), so the real shaft first lifts straight up, "
    "which its 22 mm of play in the bearing hole allows"
)


@dataclass(frozen=True)
class RemovalProblem:
    """Start and goal poses (x, y, z, theta, phi), mm and rad."""

    start: Pose
    goal: Pose


def default_start(spec: TransmissionSpec | None = None, lift: float = START_LIFT) -> Pose:
    """The assembled mainshaft pose lifted ``lift`` mm in +z: (80, 0, 237.5, pi/2, 0)."""
    x, y, z, th, ph = (spec or TransmissionSpec()).assembled_pose
    return (x, y, z + lift, th, ph)


def default_goal(spec: TransmissionSpec | None = None, clearance: float = 22.5) -> Pose:
    """Removed: upright (theta = 0) above the middle of the open top, its lower end face
    ``clearance`` mm above the top of the walls: (0, 0, 500, 0, 0)."""
    s = spec or TransmissionSpec()
    z = s.case.top + s.mainshaft.half_length + clearance
    return (0.0, 0.0, z, 0.0, 0.0)


def parse_pose(values: list[float] | tuple[float, ...], what: str) -> Pose:
    """Validate 5 user numbers as a pose; raises :class:`InputError` with a one-line reason."""
    if len(values) != 5:
        raise InputError(f"{what} needs 5 numbers x y z theta phi (mm, mm, mm, rad, rad), got {len(values)}")
    if not all(math.isfinite(v) for v in values):
        raise InputError(f"{what} has a non-finite number: {list(values)}")
    return (float(values[0]), float(values[1]), float(values[2]), float(values[3]), float(values[4]))


def check_in_volume(pose: Pose, lower: tuple[float, float, float], upper: tuple[float, float, float],
                    what: str) -> None:
    """Raise :class:`InputError` when the pose's position (mm) lies outside the working
    volume, the box ``lower``..``upper`` the planner samples positions in."""
    if all(lo <= v <= hi for v, lo, hi in zip(pose[:3], lower, upper, strict=True)):
        return
    box = ", ".join(f"{axis} {lo:g}..{hi:g}" for axis, lo, hi in zip("xyz", lower, upper, strict=True))
    shown = ", ".join(f"{v:g}" for v in pose[:3])
    raise InputError(f"{what} position ({shown}) mm lies outside the working volume ({box} mm)")


def check_free(checker: TransmissionCollisionChecker, pose: Pose, what: str) -> None:
    """Raise :class:`PoseInCollisionError` naming the part hit when ``pose`` collides."""
    q = to_axis_form(np.asarray(pose))
    if checker.is_valid(q):
        return
    shown = ", ".join(f"{v:g}" for v in pose)
    if checker.is_free(q):
        margin = checker.settings.fine_margin
        raise PoseInCollisionError(
            f"{what} pose ({shown}) is free but closer than {margin:g} mm to an obstacle, the "
            f"clearance the planner keeps; move it away from the nearest part")
    parts = " and ".join(checker.colliding_parts(q)) or "an obstacle"
    raise PoseInCollisionError(f"{what} pose ({shown}) is in collision with the {parts}; choose a free pose")
