"""The workflow: a problem built once (:class:`Problem`) and the stages over it
(:func:`plan`, :func:`verify`, :func:`drive`, :func:`draw`, :func:`film`, :func:`run`)."""

from .drive import check_drive, drive
from .problem import Problem, load_problem
from .settings import RUN_RESOLUTION, PlanSettings, RunSettings, replay_resolution
from .stages import (
    RunObserver,
    RunResult,
    RunSink,
    check_film,
    check_plan,
    check_replay,
    draw,
    film,
    plan,
    run,
    verify,
)

__all__ = ["RUN_RESOLUTION", "PlanSettings", "Problem", "RunObserver", "RunResult", "RunSettings", "RunSink",
           "check_drive", "check_film", "check_plan", "check_replay", "draw", "drive", "film", "load_problem",
           "plan", "replay_resolution", "run", "verify"]
