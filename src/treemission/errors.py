"""The one exception hierarchy of treemission.

Every error the package raises on purpose derives from :class:`TreemissionError`.
The CLI turns these into one-line messages and exit codes; anything else is a bug
and keeps its traceback.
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


class PoseInCollisionError(InputError):
    """A start or goal pose handed in by the user is in collision."""


class PathFileError(TreemissionError):
    """A path file is missing, unreadable or does not follow ``treemission.path/1``."""

    exit_code = 2


class PlanningFailedError(TreemissionError):
    """The planner used its whole budget without connecting start and goal."""


class VerificationFailedError(TreemissionError):
    """The physics cross-check found penetration along a path."""


class RenderBackendError(TreemissionError):
    """No headless OpenGL backend could be brought up for offscreen rendering."""


class ModelError(TreemissionError):
    """The MJCF model could not be built, written or loaded."""
