"""Figure 5, ``sequence.png``: eight frames of the removal along the smoothed path."""

from __future__ import annotations

import numpy as np
from matplotlib.figure import Figure

from ..path import PathFile, path_length
from .along import states_at_fractions
from .canvas import new_figure
from .display import DisplayModels, shaft_at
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
"""Enlargement of the (tall) scene within each frame's square axes."""


def sequence_figure(path: PathFile, models: DisplayModels, settings: FigureSettings) -> Figure:
    """The mainshaft (red) at ``ROWS * COLS`` points evenly spaced by arc length along
    the smoothed path, first to last, in the see-through case (blue) with the
    countershaft (orange); all frames share one view."""
    frames = ROWS * COLS
    fractions = np.linspace(0.0, 1.0, frames)
    states = states_at_fractions(path.smoothed, fractions, settings.w_rot)
    layers = [Layer(shaft_at(models, q), rgba(settings.palette.mainshaft, 1.0)) for q in states]
    frame = content_points(layers)
    total = path_length(path.smoothed, settings.w_rot)
    fig = new_figure(PANELS, settings)
    for k, (layer, f) in enumerate(zip(layers, fractions, strict=True)):
        rect = square_cell(fig, ROWS, COLS, k, top=TOP, bottom=0.01)
        scene_panel(fig, rect, models, [layer], settings, frame=frame, axes_visible=False,
                    zoom=ZOOM)
        fig.text(rect[0] + rect[2] / 2, rect[1] + rect[3] - 0.01,
                 f"{k + 1}/{frames}: {100 * f:.0f} % ({f * total:.0f} mm)", ha="center",
                 va="top", fontsize=9)
    fig.suptitle(f"Removal sequence along the smoothed path ({total:.0f} mm)", fontsize=11)
    return fig
