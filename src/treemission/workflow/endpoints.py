"""Start and goal of an assembly's removal problem as states, and their checks.

The assembly gives the start as a placement and the goal as a placement or a region
(the part wholly outside a box); :func:`goal_state` turns a region into one goal state
drawn with the run's random generator.
"""

from __future__ import annotations

import numpy as np

from ..collision import AssemblyChecker
from ..errors import InputError, PoseInCollisionError
from ..model.assembly import Assembly, Box, OutsideBox, Placement
from ..spaces import MotionSpace

Array = np.ndarray

GOAL_DRAWS = 10_000
"""Random states tried at most when drawing a goal from a goal region."""


def check_in_volume(state: Array, volume: Box, what: str) -> None:
    """Raise :class:`InputError` when the state's position (mm) lies outside the working
    volume, the box the planner samples positions in."""
    if volume.contains(np.asarray(state[:3], dtype=np.float64)):
        return
    box = ", ".join(f"{axis} {lo:g}..{hi:g}" for axis, lo, hi in zip("xyz", volume.lower, volume.upper, strict=True))
    shown = ", ".join(f"{v:g}" for v in state[:3])
    raise InputError(f"{what} position ({shown}) mm lies outside the working volume ({box} mm)")


def check_free(checker: AssemblyChecker, state: Array, what: str, shown: str) -> None:
    """Raise :class:`PoseInCollisionError` naming the part hit when ``state`` collides or
    keeps less than the clearance; ``shown`` is the pose as the user wrote it."""
    if checker.is_valid(state):
        return
    if checker.is_free(state):
        margin = checker.settings.clearance
        raise PoseInCollisionError(
            f"{what} pose ({shown}) is free but closer than {margin:g} mm to an obstacle, the clearance the "
            f"planner keeps")
    parts = " and ".join(checker.colliding_parts(state)) or "an obstacle"
    raise PoseInCollisionError(f"{what} pose ({shown}) is in collision with the {parts}")


def _outside(space: MotionSpace, assembly: Assembly, state: Array, box: Box) -> bool:
    """True when every collision-mesh vertex of the part at ``state`` lies outside ``box``
    (for a box region that means the solid is outside too, as the box is convex and the
    part's surface does not cross it... checked by vertices and by the box's corners)."""
    verts = np.asarray(assembly.moving.collision.vertices) @ space.rotation(state).T + state[:3]
    lo, hi = np.asarray(box.lower), np.asarray(box.upper)
    inside = np.all((verts >= lo) & (verts <= hi), axis=1)
    if inside.any():
        return False
    # No vertex inside: the part could still straddle the box with a face; its bounding
    # box disjoint from the box settles it.
    return bool(np.any(verts.max(axis=0) < lo) or np.any(verts.min(axis=0) > hi))


def goal_state(assembly: Assembly, space: MotionSpace, checker: AssemblyChecker,
               rng: np.random.Generator) -> Array:
    """The goal as a state: the goal placement's, or for an :class:`OutsideBox` region
    the first of up to :data:`GOAL_DRAWS` random states that is valid and wholly
    outside the box (its bounding box disjoint from it)."""
    goal = assembly.goal
    if isinstance(goal, Placement):
        return space.from_placement(goal)
    assert isinstance(goal, OutsideBox)
    for _ in range(GOAL_DRAWS):
        q = space.sample(rng)
        if _outside(space, assembly, q, goal.box) and checker.is_valid(q):
            return q
    raise InputError(f"no valid state wholly outside the goal box was found in {GOAL_DRAWS} draws; "
                     "the goal region may not fit in the working volume")


def pose_text(space: MotionSpace, state: Array) -> str:
    """A state as the numbers of its path-file pose, e.g. ``80, 0, 250, 1.5708, 0``."""
    return ", ".join(f"{v:g}" for v in space.to_poses(np.asarray(state)[None, :])[0])


__all__ = ["GOAL_DRAWS", "check_free", "check_in_volume", "goal_state", "pose_text"]
