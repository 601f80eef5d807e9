"""Session set-up shared by all tests.

MuJoCo reads MUJOCO_GL when it is first imported, so the headless GL backend is chosen
here, at import, before any test module imports mujoco. mujoco is then imported at once,
so the process's GL backend is fixed: an in-process ``main()`` of a command that renders
nothing (which switches rendering off in a process that has not imported mujoco yet)
leaves it, and ``MUJOCO_GL`` for the subprocesses the tests start, alone.
"""

from __future__ import annotations


from treemission.glbackend import choose_gl_backend

choose_gl_backend()

import mujoco  # noqa: E402, F401  (after the backend is chosen, on purpose)

from typing import TYPE_CHECKING  # noqa: E402

import pytest  # noqa: E402

if TYPE_CHECKING:
    from treemission.assembly.record import Assembly
    from treemission.collision import AssemblyChecker
    from treemission.space import MotionSpace


@pytest.fixture(scope="session")
def sm465() -> Assembly:
    """The built-in SM-465 assembly at its reference geometry, built once per run."""
    from treemission.assemblies import builtin

    return builtin("sm465")


@pytest.fixture(scope="session")
def sm465_space(sm465: Assembly) -> MotionSpace:
    """The SM-465 mainshaft's state space (R3xS2)."""
    from treemission.space import space_for

    return space_for(sm465)


@pytest.fixture(scope="session")
def sm465_checker(sm465: Assembly, sm465_space: MotionSpace) -> AssemblyChecker:
    """A collision checker of the SM-465 at the default settings (its counters are
    shared across tests: do not assert on them)."""
    from treemission.collision import AssemblyChecker

    return AssemblyChecker(sm465, sm465_space)
