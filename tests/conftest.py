"""Session set-up shared by all tests.

MuJoCo reads MUJOCO_GL when it is first imported, so the headless GL backend is chosen
here, at import, before any test module imports mujoco.
"""

from treemission.glbackend import choose_gl_backend

choose_gl_backend()
