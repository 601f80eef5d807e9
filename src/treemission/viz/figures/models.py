"""Figure 2, ``models.png``: the moving part's visual mesh beside its collision mesh."""

from __future__ import annotations

import numpy as np
import trimesh
from matplotlib.figure import Figure
from mpl_toolkits.mplot3d import Axes3D

from ...geometry.rotations import from_axis_angle, to_matrix
from ...model.assembly import MovingPart
from ...spaces.base import Array
from .canvas import new_figure
from .panels import RGBA, light_direction, rgba, style_axes
from .scene import Layer, draw_layers, frame_axes, mesh_triangles, place, reduce_faces
from .settings import FigureSettings

FILENAME = "models.png"
PANELS = (2.5, 0.9)
"""Figure size (width, height) in panels: two wide panels, fine detail needs the pixels."""
BUDGET = 4
"""The models figure draws up to this many times ``FigureSettings.max_faces`` triangles."""


def _turn_onto_x(direction: Array) -> Array:
    """The smallest rotation (3, 3) taking the unit vector ``direction`` to +x."""
    d = np.asarray(direction, dtype=np.float64)
    d = d / np.linalg.norm(d)
    x = np.array([1.0, 0.0, 0.0])
    k = np.cross(d, x)
    s, c = float(np.linalg.norm(k)), float(d @ x)
    if s < 1e-12:
        return np.eye(3) if c > 0 else np.diag([-1.0, -1.0, 1.0])  # a half turn about z
    return to_matrix(from_axis_angle(k / s, float(np.arctan2(s, c))))


def lying_rotation(part: MovingPart) -> Array:
    """The rotation (3, 3) that lays the part along +x: its axis of symmetry if it has
    one, else the direction in which its collision mesh's vertices spread most."""
    if part.axis is not None:
        return _turn_onto_x(np.asarray(part.axis, dtype=np.float64))
    v = np.asarray(part.collision.vertices, dtype=np.float64)
    _, _, vt = np.linalg.svd(v - v.mean(axis=0), full_matrices=False)
    return _turn_onto_x(vt[0])


def _part_panel(ax: Axes3D, mesh: trimesh.Trimesh, rotation: Array, colour: RGBA,
                settings: FigureSettings) -> None:
    """One mesh laid along world +x, shaded, at equal scale."""
    tris = place(mesh_triangles(mesh), rotation, np.zeros(3))
    ax.view_init(elev=settings.elev_deg, azim=settings.azim_deg)
    ax.set_proj_type("persp", focal_length=1.0)
    draw_layers(ax, [Layer(tris, colour)], light_direction(settings), settings.ambient)
    pts = tris.reshape(-1, 3)
    lo, hi = pts.min(axis=0), pts.max(axis=0)
    length = scale_length(float(hi[0] - lo[0]))
    y, z = float(lo[1]), float(lo[2] - 0.12 * max(float(hi[2] - lo[2]), 1.0))
    ax.plot([lo[0], lo[0] + length], [y, y], [z, z], color="k", lw=2.0, solid_capstyle="butt")
    ax.text(lo[0] + length / 2, y, z - 0.06 * max(float(hi[2] - lo[2]), 1.0), f"{length:g} mm", ha="center",
            va="top", fontsize=8)
    frame_axes(ax, np.vstack([pts, [[lo[0], y, z - 0.1 * max(float(hi[2] - lo[2]), 1.0)]]]), pad=0.02, zoom=1.0)
    style_axes(ax, visible=False)


def scale_length(span: float) -> float:
    """A round length (1, 2 or 5 times a power of ten, mm) about a quarter of ``span``
    (mm), for a scale bar."""
    target = max(span / 4.0, 1e-9)
    power = 10.0 ** np.floor(np.log10(target))
    return float(max((m * power for m in (1.0, 2.0, 5.0) if m * power <= target), default=power))


def models_figure(part: MovingPart, settings: FigureSettings) -> Figure:
    """Left: the moving part's visual mesh (what pictures and the video show); right:
    its collision mesh (what the planner checks). Both in the part's frame, turned to
    lie along +x (mm), each with a scale bar."""
    budget = BUDGET * settings.max_faces
    visual = reduce_faces(part.visual if part.visual is not None else part.collision, budget)
    collision = reduce_faces(part.collision, budget)
    rotation = lying_rotation(part)
    fig = new_figure(PANELS, settings)
    # 3-D axes draw into a square: make each square as wide as its half of the figure
    # and let it overhang top and bottom, where the lying part leaves it empty.
    side = PANELS[0] / 2.0 / PANELS[1]
    bottom = 0.42 - side / 2.0
    left = fig.add_axes((0.0, bottom, 0.5, side), projection="3d")
    right = fig.add_axes((0.5, bottom, 0.5, side), projection="3d")
    _part_panel(left, visual, rotation, rgba(settings.palette.detail, 1.0), settings)
    _part_panel(right, collision, rotation, rgba(part.rgba, 1.0), settings)
    source = part.visual if part.visual is not None else part.collision
    seen = "" if part.visual is not None else " (none given: the collision mesh)"
    for x, text in ((0.25, f"Visual{seen}: {len(source.faces)} triangles"),
                    (0.75, f"Collision (the planner's): {len(part.collision.faces)} triangles")):
        fig.text(x, 0.84, text, ha="center", fontsize=9)
    length = float(np.ptp(np.asarray(part.collision.vertices) @ rotation.T, axis=0)[0])
    fig.suptitle(f"{part.name} ({length:.0f} mm long): visual versus collision model", fontsize=11, y=0.97)
    return fig
