"""Plan and smooth one removal: the work behind ``treemission plan``.

Everything is passed in: the assembly, its state space, the settings. The only
randomness is the ``np.random.Generator`` made from the seed, used first to draw a goal
from a goal region (if the assembly has one), then by the planner and the smoother.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import asdict, dataclass, field

import numpy as np

from ..assemblies.source import AssemblySource
from ..collision import AssemblyChecker, CollisionSettings
from ..errors import PlanningFailedError
from ..io.pathfile import PathFile
from ..model.assembly import Assembly
from ..planning import PlannerSettings, PlanResult, RRTConnect
from ..planning.smoothing import SmoothingSettings, shortcut
from ..spaces import MotionSpace, path_length
from .endpoints import check_free, check_in_volume, goal_state, pose_text


@dataclass(frozen=True)
class PlanSettings:
    """All settings of one planning run (the space's own are the space's)."""

    planner: PlannerSettings = field(default_factory=PlannerSettings)
    collision: CollisionSettings = field(default_factory=CollisionSettings)
    smoothing: SmoothingSettings = field(default_factory=SmoothingSettings)


@dataclass(frozen=True)
class PlanOutcome:
    """The path file contents plus the raw search result (trees, for figures)."""

    path: PathFile
    search: PlanResult


def plan_removal(assembly: Assembly, space: MotionSpace, seed: int, source: AssemblySource,
                 settings: PlanSettings | None = None, checker: AssemblyChecker | None = None,
                 progress: Callable[[int, int, int], None] | None = None) -> PlanOutcome:
    """Check start and goal, search with RRT-Connect, smooth by shortcutting.

    ``source`` says where the assembly came from; the path file records it. Raises
    :class:`PoseInCollisionError` for a start or goal in collision (the floor included),
    :class:`InputError` for one outside the working volume, and
    :class:`PlanningFailedError` when the iteration budget runs out.
    """
    settings = settings or PlanSettings()
    checker = checker or AssemblyChecker(assembly, space, settings.collision)
    rng = np.random.default_rng(seed)
    start = space.from_placement(assembly.start)
    goal = goal_state(assembly, space, checker, rng)
    for state, what in ((start, "start"), (goal, "goal")):
        check_free(checker, state, what, pose_text(space, state))
        check_in_volume(state, assembly.volume, what)
    c = checker.counters
    checks0, fcl0, motions0 = c.poses, c.fcl, c.segments
    search = RRTConnect(space, checker, settings.planner).plan(start, goal, rng, progress=progress)
    plan_checks, plan_fcl, plan_motions = c.poses - checks0, c.fcl - fcl0, c.segments - motions0
    if search.path is None:
        raise PlanningFailedError(
            f"no path found in {search.iterations} iterations (trees of {search.start_tree[0].shape[0]} "
            f"and {search.goal_tree[0].shape[0]} nodes)")
    smooth = shortcut(space, checker, search.path, rng, settings.smoothing)
    raw, smoothed = space.to_poses(search.path), space.to_poses(smooth.path)
    stats = {
        "iterations": search.iterations,
        "start_tree_nodes": int(search.start_tree[0].shape[0]),
        "goal_tree_nodes": int(search.goal_tree[0].shape[0]),
        "plan_collision_checks": int(plan_checks),
        "plan_fcl_queries": int(plan_fcl),
        "plan_motion_checks": int(plan_motions),
        "smooth_collision_checks": int(c.poses - checks0 - plan_checks),
        "smooth_fcl_queries": int(c.fcl - fcl0 - plan_fcl),
        "plan_seconds": search.seconds,
        "smooth_seconds": smooth.seconds,
        "shortcuts": smooth.shortcuts,
        "raw_waypoints": int(raw.shape[0]),
        "smoothed_waypoints": int(smoothed.shape[0]),
        "raw_length_mm": path_length(space, search.path),
        "smoothed_length_mm": path_length(space, smooth.path),
        "settings": {**asdict(settings), "space": asdict(space.settings)},
    }
    path = PathFile(seed=seed, start=tuple(float(v) for v in raw[0]), goal=tuple(float(v) for v in raw[-1]),
                    raw=raw, smoothed=smoothed, stats=stats, space=space.name, assembly=source)
    return PlanOutcome(path=path, search=search)


TIMING_KEYS = ("plan_seconds", "smooth_seconds")
"""Stats that vary from run to run; everything else is fixed by the seed."""
