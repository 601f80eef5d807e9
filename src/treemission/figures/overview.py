"""Figure 1, ``overview.png``: the transmission with the mainshaft at start, 33 %,
66 % and goal of the smoothed path."""

from __future__ import annotations

from matplotlib.figure import Figure
from matplotlib.patches import Patch

from ..path import PathFile
from .along import states_at_fractions
from .canvas import new_figure
from .display import DisplayModels, shaft_at
from .panels import rgba, scene_panel
from .scene import Layer
from .settings import FigureSettings

FILENAME = "overview.png"
PANELS = (1.75, 1.75)
"""Figure size (width, height) in panels."""


def overview_figure(path: PathFile, models: DisplayModels, settings: FigureSettings) -> Figure:
    """Start (green), 33 % (gold), 66 % (orange) and goal (red) poses of the smoothed
    path, by arc length, in the see-through case (blue) with the countershaft (orange)."""
    pal = settings.palette
    fractions = (0.0, 1 / 3, 2 / 3, 1.0)
    colours = (pal.start, pal.third, pal.two_thirds, pal.goal)
    labels = ("start (assembled)", "33 % of path", "66 % of path", "goal (removed)")
    states = states_at_fractions(path.smoothed, fractions, settings.w_rot)
    layers = [Layer(shaft_at(models, q), rgba(c, 1.0))
              for q, c in zip(states, colours, strict=True)]
    fig = new_figure(PANELS, settings)
    ax = scene_panel(fig, 111, models, layers, settings, zoom=0.94)
    handles = [Patch(color=c, label=lab) for c, lab in zip(colours, labels, strict=True)]
    handles += [Patch(color=rgba(pal.case, 0.35), label="case"),
                Patch(color=rgba(pal.countershaft, 0.5), label="countershaft")]
    ax.legend(handles=handles, loc="upper left", fontsize=8, frameon=False)
    ax.set_title(f"Mainshaft removal, smoothed path (seed {path.seed})", fontsize=11)
    fig.subplots_adjust(left=0.0, right=1.0, bottom=0.0, top=0.96)
    return fig
