"""The one exception hierarchy of treemission.

Every error the package raises on purpose derives from :class:`TreemissionError`.
The CLI turns these into one-line messages and exit codes; anything else is a bug
and keeps its traceback.

Policy: library code raises these with a message about the problem (the value, the
part, the file), never about how the CLI spells its options; the CLI appends its own
advice (which flag to change) by error type. Settings dataclasses reject bad values
with :class:`InputError`; a bare ``ValueError`` means a caller broke an API contract
(a bug) and is not turned into an exit code.
"""

from __future__ import annotations


class TreemissionError(Exception):
    """Base class of every deliberate treemission error.

    ``exit_code`` is what the CLI exits with when this error reaches it.
    """

    exit_code: int = 1


class InputError(TreemissionError):
    """A user-supplied value is malformed or out of range (CLI exit code 2)."""

    exit_code = 2


class WorkBudgetError(InputError):
    """A command would take more work than its budget allows (``budget``: ``"replay"``
    frames, ``"video"`` frames), known before the work starts."""

    def __init__(self, message: str, budget: str) -> None:
        super().__init__(message)
        self.budget = budget


class PoseInCollisionError(InputError):
    """A start or goal pose handed in by the user is in collision."""


class PathFileError(TreemissionError):
    """A path file is missing, unreadable or does not follow its format."""

    exit_code = 2


class PlanningFailedError(TreemissionError):
    """The planner used its whole budget without connecting start and goal; ``stats``
    is the work it did (a :class:`~treemission.planning.plan.PlanStats`) and ``graph``
    what it grew (a :class:`~treemission.planning.protocol.PlannerGraph`), when known."""

    def __init__(self, message: str, stats: object = None, graph: object = None) -> None:
        super().__init__(message)
        self.stats = stats
        self.graph = graph


class SequenceIncompleteError(TreemissionError):
    """A disassembly sequence ended with parts that did not come out (CLI exit code 1;
    the steps that came out are written)."""


class VerificationFailedError(TreemissionError):
    """The physics cross-check found penetration along a path."""


class RenderBackendError(TreemissionError):
    """No headless OpenGL backend could be brought up for offscreen rendering.

    An environment the user controls (``MUJOCO_GL``, missing system libraries), so the
    CLI exits with code 2 like any other bad input."""

    exit_code = 2


class WriteError(TreemissionError):
    """An output file could not be written (the disk is full, the folder went away): the
    work failed (CLI exit code 1). Nothing half-written is left under the file's name."""


class ModelError(TreemissionError):
    """The MJCF model could not be built, written or loaded."""
