"""Session set-up shared by all tests.

MuJoCo reads MUJOCO_GL when it is first imported, so the headless GL backend is chosen
here, at import, before any test module imports mujoco. mujoco is then imported at once,
so the process's GL backend is fixed: an in-process ``main()`` of a command that renders
nothing (which switches rendering off in a process that has not imported mujoco yet)
leaves it, and ``MUJOCO_GL`` for the subprocesses the tests start, alone.
"""

from treemission.glbackend import choose_gl_backend

choose_gl_backend()

import mujoco  # noqa: E402, F401  (after the backend is chosen, on purpose)
