"""Figure 1, ``overview.png``: the assembly with the moving part at the start and the
goal (opaque) and at a third and two thirds of the smoothed path (see-through), with the
path of the part frame's origin drawn over it."""

from __future__ import annotations

from matplotlib.figure import Figure
from matplotlib.lines import Line2D
from matplotlib.patches import Patch

from ...planning.plan import Plan
from ...spaces import MotionSpace
from .along import states_at_fractions
from .canvas import new_figure
from .display import DisplayModels, parts_at
from .panels import distinct_colours, polyline, rgba, scene_panel, static_handles
from .scene import Layer, Lines
from .settings import FigureSettings

FILENAME = "overview.png"
PANELS = (1.75, 1.75)
"""Figure size (width, height) in panels."""
GHOST_ALPHA = 0.45
"""Opacity of the intermediate poses."""
PATH_RGB = (0.1, 0.1, 0.1)


def overview_figure(plan: Plan, space: MotionSpace, models: DisplayModels,
                    settings: FigureSettings) -> Figure:
    """Start (green) and goal (red) poses of the smoothed path, and see-through poses at
    1/3 and 2/3 of it (by length in the planner's metric) in two colours chosen away from
    every part's own, among the see-through static parts; the black line is the path of
    the part frame's origin."""
    pal = settings.palette
    fractions = (0.0, 1 / 3, 2 / 3, 1.0)
    avoid = [pal.start, pal.goal, *(p.rgba[:3] for p in models.static), models.moving_rgba[:3]]
    middle = distinct_colours(avoid, 2)
    colours = (rgba(pal.start, 1.0), rgba(middle[0], GHOST_ALPHA), rgba(middle[1], GHOST_ALPHA), rgba(pal.goal, 1.0))
    labels = ("start", "1/3 of the path (see-through)", "2/3 of the path (see-through)", "goal")
    waypoints = plan.smoothed
    states = states_at_fractions(space, waypoints, fractions)
    layers = [Layer(tris, c) for tris, c in zip(parts_at(models, space, states), colours, strict=True)]
    line = Lines(polyline(waypoints[:, :3]), rgba(PATH_RGB, 1.0), 1.4)
    fig = new_figure(PANELS, settings)
    ax = scene_panel(fig, 111, models, layers, settings, zoom=0.94, overlay=[line])
    handles: list[Patch | Line2D] = [Patch(color=c[:3], alpha=c[3], label=lab)
                                     for c, lab in zip(colours, labels, strict=True)]
    handles.append(Line2D([], [], color=PATH_RGB, lw=1.4, label=f"path of the {models.moving_name} frame's origin"))
    handles += static_handles(models, settings)
    ax.legend(handles=handles, loc="upper left", fontsize=8, frameon=False)
    ax.set_title(f"{models.moving_name} removal, smoothed path (seed {plan.seed})", fontsize=11)
    fig.subplots_adjust(left=0.0, right=1.0, bottom=0.0, top=0.96)
    return fig
