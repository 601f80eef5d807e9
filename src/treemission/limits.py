"""Bounds on the numbers a user can hand in, in one light module (no numpy, no mujoco),
so the command line can check them while it parses and the library where it works.

Each bound keeps the work a command may start finite and known before it starts: no
value inside them overflows a float or asks for more memory than a workstation has.
"""

from __future__ import annotations

MAX_COORDINATE_MM = 10_000.0
"""Working volume of a path file: |x|, |y|, |z| <= 10 000 mm (the SM-465 case is about
500 mm across), so no distance between two poses overflows."""

MAX_ANGLE_RAD = 1_000.0
"""Largest |theta| and |phi| of a pose in a path file, rad (any axis needs only pi)."""

MAX_REPLAY_FRAMES = 2_000_000
"""Frame budget of a MuJoCo replay: about 2.5 minutes at 13 000 frames/s and about 200 MB
of states. The count follows from the path's sweep and the resolution and is checked
before anything is allocated."""

MAX_RENDER_FRAMES = 100_000
"""Frame budget of a video: 55 minutes at 30 frames/s, over an hour of rendering on a
software renderer. Checked before anything is allocated."""

MAX_FPS = 240
"""Highest frame rate of a video, frames per second."""

OFFSCREEN_WIDTH = 1920
OFFSCREEN_HEIGHT = 1080
"""Size in pixels of the model's offscreen framebuffer (``<visual><global offwidth
offheight>``): the largest video MuJoCo can render from it (it refuses more)."""

def count_text(count: int) -> str:
    """A count for a message: exact below a million, else three digits ('7.78e+08')."""
    return str(count) if count < 1_000_000 else f"{count:.3g}"


__all__ = ["MAX_ANGLE_RAD", "MAX_COORDINATE_MM", "MAX_FPS", "MAX_RENDER_FRAMES", "MAX_REPLAY_FRAMES",
           "OFFSCREEN_HEIGHT", "OFFSCREEN_WIDTH", "count_text"]
