"""Offscreen rendering of a planned path to MP4 (MuJoCo renderer, H.264 via imageio).

Call :func:`treemission.sim.gl.choose_gl_backend` before this package (which
imports mujoco) is imported.
"""

from __future__ import annotations

from .closeup import Tightest
from .settings import RenderResult, RenderSettings
from .video import closeup_name, render_video, still_name

__all__ = ["RenderResult", "RenderSettings", "Tightest", "closeup_name", "render_video", "still_name"]
