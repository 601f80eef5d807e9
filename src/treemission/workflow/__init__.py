"""The workflow: a problem built once (:class:`Problem`) and the stages over it
(:func:`plan`, :func:`verify`, :func:`drive`, :func:`draw`, :func:`film`, :func:`run`); a
disassembly built once (:class:`DisassemblyProblem`) and its sequence
(:func:`plan_sequence`, :func:`run_sequence`, :func:`verify_sequence`)."""

from .drive import check_drive, drive
from .problem import Problem, load_problem
from .sequence import DisassemblyProblem, SequenceResult, SequenceSettings, load_disassembly, plan_sequence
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
from .teardown import SequenceRunSettings, run_sequence, verify_sequence

__all__ = [
    "RUN_RESOLUTION",
    "DisassemblyProblem",
    "PlanSettings",
    "Problem",
    "RunObserver",
    "RunResult",
    "RunSettings",
    "RunSink",
    "SequenceResult",
    "SequenceRunSettings",
    "SequenceSettings",
    "check_drive",
    "check_film",
    "check_plan",
    "check_replay",
    "draw",
    "drive",
    "film",
    "load_disassembly",
    "load_problem",
    "plan",
    "plan_sequence",
    "replay_resolution",
    "run",
    "run_sequence",
    "verify",
    "verify_sequence",
]
