"""Figure 3, ``path.png``: the raw and the smoothed path side by side."""

from __future__ import annotations

import numpy as np
from matplotlib.figure import Figure
from matplotlib.lines import Line2D

from ..path import PathFile, path_length
from ..pose import Array
from .along import states_at_fractions
from .canvas import new_figure
from .display import DisplayModels, shaft_at
from .panels import content_points, polyline, rgba, scene_panel
from .scene import Layer, Lines
from .settings import FigureSettings

FILENAME = "path.png"
PANELS = (2.0, 1.15)
"""Figure size (width, height) in panels."""
GHOSTS = 4
"""Intermediate shaft poses drawn along each path, evenly spaced by arc length."""
TRAJECTORY = (0.1, 0.1, 0.1)
MARK_MM = 7.0
"""Half-size of the cross that marks a waypoint, mm."""


def waypoint_marks(points: Array, half: float = MARK_MM) -> Array:
    """Three axis-parallel segments per point (k, 3) crossing at it; (3k, 2, 3)."""
    d = half * np.eye(3)
    p = np.asarray(points, dtype=np.float64)[:, None, :]
    return np.stack([p - d, p + d], axis=2).reshape(-1, 2, 3)


def path_layers(poses: Array, models: DisplayModels, settings: FigureSettings) -> list[Layer]:
    """The shaft at start (green), goal (red) and ``GHOSTS`` poses between (grey,
    see-through), evenly spaced by arc length along the waypoints (k, 5)."""
    pal = settings.palette
    states = states_at_fractions(poses, np.linspace(0.0, 1.0, GHOSTS + 2), settings.w_rot)
    ghost = rgba(pal.ghost, 0.35)
    colours = [ghost] * GHOSTS + [rgba(pal.start, 1.0), rgba(pal.goal, 1.0)]
    order = [*range(1, GHOSTS + 1), 0, GHOSTS + 1]
    return [Layer(shaft_at(models, states[i]), c) for i, c in zip(order, colours, strict=True)]


def trajectory_lines(poses: Array) -> list[Lines]:
    """The axis midpoint's trajectory (exactly the polyline of the waypoint positions:
    the motion is linear in position) and a cross at every waypoint."""
    colour = rgba(TRAJECTORY, 1.0)
    return [Lines(polyline(poses[:, :3]), colour, 1.2),
            Lines(waypoint_marks(poses[:, :3]), colour, 1.0)]


def path_figure(path: PathFile, models: DisplayModels, settings: FigureSettings) -> Figure:
    """Left: the raw planner path; right: the smoothed one. Each shows the shaft axis
    midpoint's trajectory (black, waypoints crossed), the shaft at start (green), goal
    (red) and a few poses between (grey), in a faint transmission; both panels share
    one frame so that they compare directly."""
    panels = [("Raw", path.raw), ("Smoothed", path.smoothed)]
    layers = [path_layers(poses, models, settings) for _, poses in panels]
    lines = [trajectory_lines(poses) for _, poses in panels]
    frame = content_points([lay for group in layers for lay in group])
    fig = new_figure(PANELS, settings)
    for k, (name, poses) in enumerate(panels):
        ax = scene_panel(fig, (1, 2, k + 1), models, layers[k], settings, faint=True,
                         overlay=lines[k], frame=frame)
        length = path_length(poses, settings.w_rot)
        ax.set_title(f"{name} path: {poses.shape[0]} waypoints, {length:.0f} mm", fontsize=10)
    pal = settings.palette
    handles = [Line2D([], [], color=TRAJECTORY, lw=1.2, marker="+", label="axis midpoint"),
               Line2D([], [], color=pal.start, lw=6, label="start"),
               Line2D([], [], color=pal.goal, lw=6, label="goal"),
               Line2D([], [], color=rgba(pal.ghost, 0.6), lw=6, label="poses along path")]
    fig.legend(handles=handles, loc="lower center", ncol=4, fontsize=8, frameon=False,
               bbox_to_anchor=(0.5, 0.0))
    fig.subplots_adjust(left=0.0, right=0.97, bottom=0.1, top=0.97, wspace=0.05)
    return fig
