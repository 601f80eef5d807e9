"""Plan and smooth one removal: the work behind ``treemission plan``.

Everything is passed in; the only randomness is the ``np.random.Generator`` made from
the seed, first used by the planner and then by the smoother.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import asdict, dataclass, field

import numpy as np

from .collision import CollisionSettings, TransmissionCollisionChecker
from .errors import PlanningFailedError
from .path import PathFile, path_length
from .planner import PlannerSettings, PlanResult, RRTConnect
from .pose import to_axis_form, to_pose
from .problem import RemovalProblem, check_free, check_in_volume
from .smoothing import SmoothingSettings, shortcut
from .space import ShaftSpace, ShaftSpaceSettings


@dataclass(frozen=True)
class PlanSettings:
    """All settings of one planning run."""

    space: ShaftSpaceSettings = field(default_factory=ShaftSpaceSettings)
    planner: PlannerSettings = field(default_factory=PlannerSettings)
    collision: CollisionSettings = field(default_factory=CollisionSettings)
    smoothing: SmoothingSettings = field(default_factory=SmoothingSettings)


@dataclass(frozen=True)
class PlanOutcome:
    """The path file contents plus the raw search result (trees, for figures)."""

    path: PathFile
    search: PlanResult


def plan_removal(problem: RemovalProblem, seed: int, settings: PlanSettings | None = None,
                 checker: TransmissionCollisionChecker | None = None,
                 progress: Callable[[int, int, int], None] | None = None) -> PlanOutcome:
    """Check start and goal, search with RRT-Connect, smooth by shortcutting.

    Raises :class:`PoseInCollisionError` for a start or goal in collision (the floor
    included), :class:`InputError` for one outside the working volume, and
    :class:`PlanningFailedError` when the iteration budget runs out.
    """
    settings = settings or PlanSettings()
    checker = checker or TransmissionCollisionChecker(settings=settings.collision)
    for pose, what in ((problem.start, "start"), (problem.goal, "goal")):
        check_free(checker, pose, what)
        check_in_volume(pose, settings.space.lower, settings.space.upper, what)
    space = ShaftSpace(settings.space)
    rng = np.random.default_rng(seed)
    c = checker.counters
    checks0, fcl0 = c.poses, c.fcl
    search = RRTConnect(space, checker, settings.planner).plan(
        to_axis_form(problem.start), to_axis_form(problem.goal), rng, progress=progress)
    plan_checks, plan_fcl = c.poses - checks0, c.fcl - fcl0
    if search.path is None:
        raise PlanningFailedError(
            f"no path found in {search.iterations} iterations (trees of {search.start_tree[0].shape[0]} "
            f"and {search.goal_tree[0].shape[0]} nodes)")
    smooth = shortcut(space, checker, search.path, rng, settings.smoothing)
    raw, smoothed = to_pose(search.path), to_pose(smooth.path)
    w = settings.space.w_rot
    stats = {
        "iterations": search.iterations,
        "start_tree_nodes": int(search.start_tree[0].shape[0]),
        "goal_tree_nodes": int(search.goal_tree[0].shape[0]),
        "plan_collision_checks": int(plan_checks),
        "plan_fcl_queries": int(plan_fcl),
        "smooth_collision_checks": int(c.poses - checks0 - plan_checks),
        "smooth_fcl_queries": int(c.fcl - fcl0 - plan_fcl),
        "plan_seconds": search.seconds,
        "smooth_seconds": smooth.seconds,
        "shortcuts": smooth.shortcuts,
        "raw_waypoints": int(raw.shape[0]),
        "smoothed_waypoints": int(smoothed.shape[0]),
        "raw_length_mm": path_length(raw, w),
        "smoothed_length_mm": path_length(smoothed, w),
        "settings": asdict(settings),
    }
    path = PathFile(seed=seed, start=problem.start, goal=problem.goal, raw=raw, smoothed=smoothed, stats=stats)
    return PlanOutcome(path=path, search=search)


TIMING_KEYS = ("plan_seconds", "smooth_seconds")
"""Stats that vary from run to run; everything else is fixed by the seed."""
