"""Figure 1, ``overview.png``: the assembly with the moving part at start, 33 %, 66 %
and goal of the smoothed path."""

from __future__ import annotations

from matplotlib.figure import Figure
from matplotlib.patches import Patch

from ..path import PathFile
from ..space import MotionSpace
from .along import states_at_fractions
from .canvas import new_figure
from .display import DisplayModels, parts_at
from .panels import rgba, scene_panel, static_handles
from .scene import Layer
from .settings import FigureSettings

FILENAME = "overview.png"
PANELS = (1.75, 1.75)
"""Figure size (width, height) in panels."""


def overview_figure(path: PathFile, space: MotionSpace, models: DisplayModels,
                    settings: FigureSettings) -> Figure:
    """Start (green), 33 % (gold), 66 % (orange) and goal (red) poses of the smoothed
    path, by length in the planner's metric, among the see-through static parts (each
    in its own colour)."""
    pal = settings.palette
    fractions = (0.0, 1 / 3, 2 / 3, 1.0)
    colours = (pal.start, pal.third, pal.two_thirds, pal.goal)
    labels = ("start", "33 % of path", "66 % of path", "goal")
    states = states_at_fractions(space, space.from_poses(path.smoothed), fractions)
    layers = [Layer(tris, rgba(c, 1.0))
              for tris, c in zip(parts_at(models, space, states), colours, strict=True)]
    fig = new_figure(PANELS, settings)
    ax = scene_panel(fig, 111, models, layers, settings, zoom=0.94)
    handles = [Patch(color=c, label=lab) for c, lab in zip(colours, labels, strict=True)]
    handles += static_handles(models, settings)
    ax.legend(handles=handles, loc="upper left", fontsize=8, frameon=False)
    ax.set_title(f"{models.moving_name} removal, smoothed path (seed {path.seed})", fontsize=11)
    fig.subplots_adjust(left=0.0, right=1.0, bottom=0.0, top=0.96)
    return fig
