"""Figure 5, ``sequence.png``: eight frames of the removal along the smoothed path."""

from __future__ import annotations

import math

import numpy as np
from matplotlib.figure import Figure

from ...planning.plan import Plan
from ...spaces import MotionSpace
from .along import along_path
from .canvas import new_figure
from .display import DisplayModels, parts_at
from .panels import content_points, rgba, scene_panel, square_cell
from .scene import Layer
from .settings import FigureSettings

FILENAME = "sequence.png"
ROWS, COLS = 2, 4
PANELS = (4.0, 2.4)
"""Figure size (width, height) in panels: one panel per frame."""
TOP = 0.95
"""Figure fraction above which the title sits."""
ZOOM = 1.1
"""Enlargement of the scene within each frame's square axes."""


def sequence_figure(plan: Plan, space: MotionSpace, models: DisplayModels,
                    settings: FigureSettings, start_note: str | None = None) -> Figure:
    """The moving part (its own colour) at ``ROWS * COLS`` points evenly spaced in the
    planner's metric along the smoothed path, first to last, among the see-through
    static parts; all frames share one view. Each frame is labelled with the translation
    of the part frame's origin and the rotation up to it. ``start_note``: why the start
    pose is where it is (the assembly's note), written under the figure."""
    frames = ROWS * COLS
    fractions = np.linspace(0.0, 1.0, frames)
    along = along_path(space, plan.smoothed, fractions)
    colour = rgba(models.moving_rgba, 1.0)
    layers = [Layer(tris, colour) for tris in parts_at(models, space, along.states)]
    frame = content_points(layers)
    fig = new_figure(PANELS, settings)
    for k, layer in enumerate(layers):
        rect = square_cell(fig, ROWS, COLS, k, top=TOP, bottom=0.04)
        scene_panel(fig, rect, models, [layer], settings, frame=frame, axes_visible=False,
                    zoom=ZOOM)
        fig.text(rect[0] + rect[2] / 2, rect[1] + rect[3] - 0.01,
                 f"{k + 1}/{frames}: translation {along.travel[k]:.0f} mm, rotation "
                 f"{math.degrees(along.turn[k]):.0f}\N{DEGREE SIGN}",
                 ha="center", va="top", fontsize=9)
    total = float(along.metric[-1])
    fig.suptitle(f"Removal sequence: translation {along.travel[-1]:.0f} mm and rotation "
                 f"{math.degrees(along.turn[-1]):.0f}\N{DEGREE SIGN} in all; frames evenly spaced in the planner's "
                 f"metric ({total:.0f} = translation + {space.settings.w_rot:.4g} mm/rad \N{MULTIPLICATION SIGN} "
                 "rotation); each frame: translation and rotation so far", fontsize=10)
    if start_note:
        fig.text(0.5, 0.005, f"Frame 1, the start: {start_note}", ha="center", va="bottom", fontsize=8,
                 wrap=True, style="italic")
    return fig
