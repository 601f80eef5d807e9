"""The ``drive`` stage: a plan's smoothed path played dynamically in MuJoCo through the
driver (:mod:`treemission.sim.mjcf.driver`), with the tracking error and penetration
(:mod:`treemission.sim.replay.dynamic`)."""

from __future__ import annotations

from typing import TYPE_CHECKING

from ..planning import ProgressFn
from ..planning.plan import Plan
from .problem import Problem
from .stages import check_plan

if TYPE_CHECKING:
    from ..sim.replay.dynamic import DriveReport, DriveSettings


def check_drive(problem: Problem, plan: Plan, settings: DriveSettings) -> int:
    """The drive's step count; :class:`InputError` for a plan of another problem and
    :class:`~treemission.errors.WorkBudgetError` when the drive is beyond its budget
    (this builds the driven model)."""
    from ..sim.replay.dynamic import drive_steps

    check_plan(problem, plan)
    return drive_steps(plan.smoothed, problem.space, problem.driven_model, settings)


def drive(problem: Problem, plan: Plan, settings: DriveSettings | None = None,
          progress: ProgressFn | None = None) -> DriveReport:
    """Play ``plan``'s smoothed path through the driver of the problem's driven scene at
    ``settings.speed`` and report the largest tracking error against the driver's stated
    bound, the deepest penetration and the clearance of the poses the part took."""
    from ..sim.replay.dynamic import DriveSettings, drive_path

    settings = settings or DriveSettings()
    check_drive(problem, plan, settings)
    return drive_path(plan.smoothed, problem.space, problem.driven_model, settings, progress=progress,
                      decomposition_error_mm=problem.decomposition_error)


__all__ = ["check_drive", "drive"]
