"""Figure 2, ``models.png``: the detailed mainshaft beside its planning model."""

from __future__ import annotations

import numpy as np
import trimesh
from matplotlib.figure import Figure
from mpl_toolkits.mplot3d import Axes3D

from ..assemblies.sm465.geometry import Transmission
from ..pose import rotation_from_axis
from .canvas import new_figure
from .panels import light_direction, rgba, style_axes
from .scene import Layer, draw_layers, frame_axes, mesh_triangles, place
from .settings import FigureSettings

FILENAME = "models.png"
PANELS = (2.5, 0.9)
"""Figure size (width, height) in panels: two wide panels, the teeth need the pixels."""


def _shaft_panel(ax: Axes3D, mesh: trimesh.Trimesh, colour: tuple[float, float, float],
                 settings: FigureSettings) -> None:
    """One shaft lying along world +x, shaded, at equal scale."""
    tris = place(mesh_triangles(mesh), rotation_from_axis(np.array([1.0, 0.0, 0.0])), np.zeros(3))
    ax.view_init(elev=settings.elev_deg, azim=settings.azim_deg)
    ax.set_proj_type("persp", focal_length=1.0)
    draw_layers(ax, [Layer(tris, rgba(colour, 1.0))], light_direction(settings), settings.ambient)
    frame_axes(ax, tris.reshape(-1, 3), pad=0.02, zoom=1.0)
    style_axes(ax, visible=False)


def models_figure(transmission: Transmission, settings: FigureSettings) -> Figure:
    """Left: the detailed mainshaft (helical and spur teeth, synchro rings, collars,
    centre bores). Right: the planning model, every part a cylinder at its outermost
    radius. Both in the shaft's own frame turned to lie along +x (mm)."""
    pal = settings.palette
    fig = new_figure(PANELS, settings)
    # 3-D axes draw into a square: make each square as wide as its half of the figure
    # and let it overhang top and bottom, where the lying shaft leaves it empty.
    side = PANELS[0] / 2.0 / PANELS[1]
    bottom = 0.42 - side / 2.0
    left = fig.add_axes((0.0, bottom, 0.5, side), projection="3d")
    right = fig.add_axes((0.5, bottom, 0.5, side), projection="3d")
    _shaft_panel(left, transmission.mainshaft_detailed, pal.detail, settings)
    _shaft_panel(right, transmission.mainshaft, pal.mainshaft, settings)
    for x, text in ((0.25, "Detailed: helical and spur teeth, synchro rings, collars"),
                    (0.75, "Planning: each part a cylinder at its outermost radius")):
        fig.text(x, 0.84, text, ha="center", fontsize=9)
    fig.suptitle(
        "SM-465 mainshaft (330 mm long): detailed versus planning model", fontsize=11, y=0.97)
    return fig
