"""Figure ``pose.png``: the part's pose against the fraction of the path.

Top: x, y and z of the part frame's origin (mm). Bottom: the rotation from the start
pose (degrees, the angle of the rotation taking the start orientation to the current
one; for a part with an axis of symmetry, the angle its axis has turned) and the
rotation turned so far (degrees, cumulative, which only grows). The x axis is shared
with the clearance figure (:mod:`.arc`).
"""

from __future__ import annotations

import numpy as np
from matplotlib.figure import Figure

from ...planning.plan import Plan
from ...spaces import MotionSpace
from .along import along_path
from .arc import metric_axis
from .canvas import new_figure
from .settings import FigureSettings

FILENAME = "pose.png"
PANELS = (2.4, 1.5)
"""Figure size (width, height) in panels."""
SAMPLES = 600
"""Points along the path drawn, evenly spaced in the planner's metric."""
XYZ = ((0.85, 0.2, 0.15), (0.15, 0.6, 0.2), (0.15, 0.3, 0.85))


def pose_figure(plan: Plan, space: MotionSpace, title: str, settings: FigureSettings) -> Figure:
    """Position and rotation of the part along the smoothed path (see the module docstring)."""
    fractions = np.linspace(0.0, 1.0, SAMPLES)
    along = along_path(space, plan.smoothed, fractions)
    states = along.states
    start = np.repeat(states[:1], states.shape[0], axis=0)
    from_start = np.degrees(space.turns(start, states))
    fig = new_figure(PANELS, settings)
    top = fig.add_axes((0.08, 0.56, 0.89, 0.36))
    bottom = fig.add_axes((0.08, 0.2, 0.89, 0.3))
    for k, (name, colour) in enumerate(zip("xyz", XYZ, strict=True)):
        top.plot(fractions, states[:, k], color=colour, lw=1.4, label=f"{name} (mm)")
    top.set_ylabel("position of the part\nframe's origin (mm)", fontsize=8)
    top.legend(loc="best", fontsize=8, ncol=3)
    bottom.plot(fractions, from_start, color=(0.45, 0.2, 0.6), lw=1.4, label="rotation from the start pose (deg)")
    bottom.plot(fractions, np.degrees(along.turn), color=(0.45, 0.2, 0.6), lw=1.0, ls="--",
                label="rotation turned so far (deg)")
    bottom.set_ylabel("rotation (deg)", fontsize=8)
    bottom.legend(loc="best", fontsize=8)
    for ax in (top, bottom):
        ax.grid(alpha=0.3)
        ax.tick_params(labelsize=8)
    metric_axis(top, fractions, along.travel, along.turn, space.settings.w_rot, labels=False)
    top.tick_params(labelbottom=False)
    metric_axis(bottom, fractions, along.travel, along.turn, space.settings.w_rot)
    total_rot = float(np.degrees(along.turn[-1]))
    fig.suptitle(f"{title}: pose along the smoothed path ({along.travel[-1]:.0f} mm of translation, "
                 f"{total_rot:.0f}\N{DEGREE SIGN} of rotation in all)", fontsize=10, y=0.97)
    return fig


__all__ = ["FILENAME", "pose_figure"]
