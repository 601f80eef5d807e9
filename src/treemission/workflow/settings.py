"""The settings of the workflow's stages, frozen: what a ``plan`` and a ``run`` do."""

from __future__ import annotations

from dataclasses import dataclass, field

from ..collision import CollisionSettings
from ..planning import DEFAULT_PLANNER, Budget
from ..planning.smoothing import SmoothingSettings
from ..sim.replay import ReplaySettings

RUN_RESOLUTION = 0.5
"""mm: how far any point of the part moves between the frames of ``run``'s replay, at
most (:func:`replay_resolution`)."""


def replay_resolution(clearance: float | None) -> float:
    """mm between the frames of a replay that can prove free a path that keeps
    ``clearance`` mm (None: not known): :data:`RUN_RESOLUTION`, or half the clearance when
    that is less. The replay proves the motion between two frames free only when their
    clearances add up to more than the frames' spacing, so frames farther apart than the
    path's clearance cannot prove a path that keeps only that (a part a few mm across
    keeps hundredths of a mm). At clearance 0 (or unknown) no spacing can:
    :data:`RUN_RESOLUTION`."""
    if clearance is None or clearance <= 0.0:
        return RUN_RESOLUTION
    return min(RUN_RESOLUTION, clearance / 2.0)


@dataclass(frozen=True)
class PlanSettings:
    """One planning run: the planner (``"name"`` or ``"name:key=value,..."``, see
    :data:`treemission.planning.PLANNERS`), its budget, the collision check (None: the
    problem's own default, :meth:`Problem.collision_settings`) and the smoothing."""

    planner: str = DEFAULT_PLANNER
    budget: Budget = field(default_factory=Budget)
    collision: CollisionSettings | None = None
    smoothing: SmoothingSettings = field(default_factory=SmoothingSettings)


@dataclass(frozen=True)
class RunSettings:
    """``run``: plan, then (``verify``) replay in MuJoCo, then (``viz``) figures, video
    and page."""

    plan: PlanSettings = field(default_factory=PlanSettings)
    verify: bool = True
    replay: ReplaySettings = field(default_factory=lambda: ReplaySettings(resolution=RUN_RESOLUTION))
    viz: bool = True


__all__ = ["RUN_RESOLUTION", "PlanSettings", "RunSettings", "replay_resolution"]
