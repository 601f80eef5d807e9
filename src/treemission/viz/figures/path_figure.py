"""Figure 3, ``path.png``: the raw and the smoothed path side by side."""

from __future__ import annotations

import math

import numpy as np
from matplotlib.figure import Figure
from matplotlib.lines import Line2D

from ...planning.plan import Plan
from ...spaces import MotionSpace, arc_lengths, path_length
from ...spaces.base import Array
from .along import states_at_fractions
from .canvas import new_figure
from .display import DisplayModels, parts_at
from .panels import content_points, polyline, rgba, scene_panel
from .scene import Layer, Lines
from .settings import FigureSettings

FILENAME = "path.png"
PANELS = (2.0, 1.15)
"""Figure size (width, height) in panels."""
GHOSTS = 4
"""Intermediate poses of the part drawn along each path, evenly spaced in the planner's metric."""
TRAJECTORY = (0.1, 0.1, 0.1)
MARK = 0.02
"""Half-size of the cross that marks a waypoint, as a fraction of the view box's size."""


def mark_size(models: DisplayModels) -> float:
    """Half-size (mm) of a waypoint's cross in scenes of ``models``."""
    return MARK * float(np.ptp(models.view, axis=0).max())


def waypoint_marks(points: Array, half: float) -> Array:
    """Three axis-parallel segments per point (k, 3) crossing at it; (3k, 2, 3)."""
    d = half * np.eye(3)
    p = np.asarray(points, dtype=np.float64)[:, None, :]
    return np.stack([p - d, p + d], axis=2).reshape(-1, 2, 3)


def path_layers(space: MotionSpace, states: Array, models: DisplayModels,
                settings: FigureSettings) -> list[Layer]:
    """The part at start (green), goal (red) and ``GHOSTS`` poses between (grey,
    see-through), evenly spaced in the planner's metric along the waypoint states (k, dim)."""
    pal = settings.palette
    shown = parts_at(models, space, states_at_fractions(space, states, np.linspace(0.0, 1.0, GHOSTS + 2)))
    ghost = rgba(pal.ghost, 0.35)
    colours = [ghost] * GHOSTS + [rgba(pal.start, 1.0), rgba(pal.goal, 1.0)]
    order = [*range(1, GHOSTS + 1), 0, GHOSTS + 1]
    return [Layer(shown[i], c) for i, c in zip(order, colours, strict=True)]


def trajectory_lines(poses: Array, half: float) -> list[Lines]:
    """The part frame origin's trajectory (exactly the polyline of the waypoint positions:
    the motion is linear in position) and a cross at every waypoint; ``poses`` (k, >= 3)."""
    colour = rgba(TRAJECTORY, 1.0)
    return [Lines(polyline(poses[:, :3]), colour, 1.2),
            Lines(waypoint_marks(poses[:, :3], half), colour, 1.0)]


def path_figure(plan: Plan, space: MotionSpace, models: DisplayModels,
                settings: FigureSettings) -> Figure:
    """Left: the raw planner path; right: the smoothed one. Each shows the trajectory of
    the part frame's origin (black, waypoints crossed), the part at start (green), goal
    (red) and a few poses between (grey), among the faint static parts; both panels
    share one frame so that they compare directly. Each title gives the translation (mm)
    and rotation (degrees) along the path and, by its name, the planner's metric
    (translation + w_rot x rotation). The legend sits below the axes' labels."""
    panels = [("Raw", plan.raw), ("Smoothed", plan.smoothed)]
    layers = [path_layers(space, states, models, settings) for _, states in panels]
    lines = [trajectory_lines(states, mark_size(models)) for _, states in panels]
    frame = content_points([lay for group in layers for lay in group])
    fig = new_figure(PANELS, settings)
    for k, (name, states) in enumerate(panels):
        ax = scene_panel(fig, (1, 2, k + 1), models, layers[k], settings, faint=True,
                         overlay=lines[k], frame=frame)
        length = path_length(space, states)
        travel, turn = arc_lengths(space, states)
        ax.set_title(f"{name} path: {states.shape[0]} waypoints\ntranslation {travel[-1]:.0f} mm, rotation "
                     f"{math.degrees(turn[-1]):.0f}\N{DEGREE SIGN}; planner's metric {length:.0f}", fontsize=9)
    pal = settings.palette
    handles = [Line2D([], [], color=TRAJECTORY, lw=1.2, marker="+", label=f"{models.moving_name} origin"),
               Line2D([], [], color=pal.start, lw=6, label="start"),
               Line2D([], [], color=pal.goal, lw=6, label="goal"),
               Line2D([], [], color=rgba(pal.ghost, 0.6), lw=6, label="poses along path")]
    fig.legend(handles=handles, loc="lower center", ncol=4, fontsize=8, frameon=False,
               bbox_to_anchor=(0.5, 0.03))
    fig.text(0.5, 0.01, f"planner's metric = translation + {space.settings.w_rot:.4g} mm/rad "
                        "\N{MULTIPLICATION SIGN} rotation (a weighted sum, not a distance travelled)",
             ha="center", va="bottom", fontsize=7)
    fig.subplots_adjust(left=0.0, right=0.97, bottom=0.19, top=0.88, wspace=0.05)
    return fig
