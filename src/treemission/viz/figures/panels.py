"""One 3-D panel: the static parts as context plus any moving-part layers, framed and lit."""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from matplotlib.figure import Figure
from matplotlib.patches import Patch
from matplotlib.ticker import MaxNLocator
from mpl_toolkits.mplot3d import Axes3D

from ...spaces.base import Array
from .display import DisplayModels, ShownPart
from .scene import Layer, Lines, draw_layers, draw_overlay, frame_axes, view_direction
from .settings import RGB, FigureSettings

RGBA = tuple[float, float, float, float]


def rgba(rgb: RGB | RGBA, alpha: float) -> RGBA:
    """An RGB triple (or the RGB of an RGBA) with an alpha."""
    return (rgb[0], rgb[1], rgb[2], alpha)


def crease_colour(part: ShownPart) -> RGB:
    """The colour of a part's outline: its own colour, darkened."""
    return (0.4 * part.rgba[0], 0.4 * part.rgba[1], 0.4 * part.rgba[2])


def static_alpha(part: ShownPart, settings: FigureSettings, faint: bool = False) -> float:
    """Opacity of a static part's faces: its own alpha times the see-through factor."""
    return part.rgba[3] * (settings.faint_alpha if faint else settings.static_alpha)


def context_layers(models: DisplayModels, settings: FigureSettings,
                   faint: bool = False) -> list[Layer]:
    """The static parts as see-through layers in their own colours (fainter when ``faint``)."""
    return [Layer(p.triangles, rgba(p.rgba, static_alpha(p, settings, faint)))
            for p in models.static if p.triangles.size]


def crease_lines(models: DisplayModels, settings: FigureSettings, faint: bool = False) -> list[Lines]:
    """The outlines of the see-through static parts (opaque ones show their own faces)."""
    edge_a = settings.edge_alpha * (0.5 if faint else 1.0)
    return [Lines(p.edges, rgba(crease_colour(p), edge_a)) for p in models.static
            if p.see_through and p.edges.size]


def static_handles(models: DisplayModels, settings: FigureSettings, faint: bool = False) -> list[Patch]:
    """Legend entries of the static parts, by name, in their drawn colours."""
    return [Patch(color=rgba(p.rgba, max(static_alpha(p, settings, faint), 0.25)), label=p.name)
            for p in models.static]


def content_points(layers: Sequence[Layer], lines: Sequence[Lines] = ()) -> Array:
    """All vertices (n, 3) of some layers and lines, for framing a view."""
    pts = [lay.triangles.reshape(-1, 3) for lay in layers]
    pts += [ln.segments.reshape(-1, 3) for ln in lines]
    return np.concatenate(pts) if pts else np.empty((0, 3))


def polyline(points: Array) -> Array:
    """Segments (k-1, 2, 3) joining consecutive points (k, 3)."""
    p = np.asarray(points, dtype=np.float64)
    return np.stack([p[:-1], p[1:]], axis=1)


def light_direction(settings: FigureSettings) -> Array:
    """Light from above and to the left of the camera, unit (3,)."""
    return view_direction(settings.elev_deg + 35.0, settings.azim_deg - 40.0)


def square_cell(fig: Figure, rows: int, cols: int, k: int, top: float = 1.0,
                bottom: float = 0.0) -> tuple[float, float, float, float]:
    """Figure-fraction rect of a square axes for grid cell ``k`` (row-major) of the band
    ``bottom..top``: as tall as the cell and centred in it, overhanging the sides of a
    narrow cell (3-D axes draw into a square; tall scenes leave its sides empty)."""
    w_in, h_in = fig.get_size_inches()
    cell_h = (top - bottom) / rows
    side_w = cell_h * h_in / w_in
    row, col = divmod(k, cols)
    x_centre = (col + 0.5) / cols
    return (x_centre - side_w / 2.0, top - (row + 1) * cell_h, side_w, cell_h)


Where = int | tuple[int, int, int] | tuple[float, float, float, float]
"""A subplot position (``111`` or ``(rows, cols, index)``) or a figure-fraction rect."""


def scene_panel(fig: Figure, where: Where, models: DisplayModels, layers: Sequence[Layer],
                settings: FigureSettings, *, faint: bool = False,
                lines: Sequence[Lines] = (), overlay: Sequence[Lines] = (),
                frame: Array | None = None, axes_visible: bool = True,
                zoom: float = 1.0) -> Axes3D:
    """A 3-D axes at ``where`` with the static parts, ``layers`` and ``lines``, all
    depth-sorted together, and ``overlay`` lines drawn on top.

    The view covers the assembly's view box and ``frame`` (n, 3) points at equal scale; ``frame``
    defaults to all layers and lines (pass a common one to make panels comparable).
    """
    ax: Axes3D  # matplotlib types add_axes/add_subplot as returning the 2-D Axes
    if isinstance(where, tuple) and len(where) == 4:
        ax = fig.add_axes(where, projection="3d")
        ax.patch.set_alpha(0.0)
    else:
        ax = fig.add_subplot(*((where,) if isinstance(where, int) else where), projection="3d")
    ax.view_init(elev=settings.elev_deg, azim=settings.azim_deg)
    ax.set_proj_type("persp", focal_length=1.0)
    all_layers = [*context_layers(models, settings, faint), *layers]
    all_lines = [*crease_lines(models, settings, faint), *lines]
    if all_layers or all_lines:
        draw_layers(ax, all_layers, light_direction(settings), settings.ambient, all_lines)
    if overlay:
        draw_overlay(ax, overlay)
    if frame is None:
        frame = content_points(layers, [*lines, *overlay])
    frame_axes(ax, np.concatenate([models.bounds, frame]), zoom=zoom)
    style_axes(ax, axes_visible)
    return ax


def style_axes(ax: Axes3D, visible: bool) -> None:
    """Light panes and mm labels, or no axes at all."""
    if not visible:
        ax.set_axis_off()
        return
    for axis, name in ((ax.xaxis, "x"), (ax.yaxis, "y"), (ax.zaxis, "z")):
        axis.set_pane_color((0.96, 0.96, 0.97, 1.0))
        axis.label.set_text(f"{name} (mm)")
        axis.label.set_fontsize(8)
    ax.tick_params(labelsize=7, pad=0)
    for axis in (ax.xaxis, ax.yaxis, ax.zaxis):
        axis.set_major_locator(MaxNLocator(nbins=4))


CANDIDATES: tuple[RGB, ...] = (
    (0.55, 0.25, 0.85), (0.95, 0.75, 0.05), (0.1, 0.75, 0.85), (0.9, 0.3, 0.7), (0.2, 0.35, 0.95),
    (0.55, 0.8, 0.1), (0.95, 0.45, 0.0), (0.35, 0.2, 0.45), (0.0, 0.5, 0.45), (0.6, 0.4, 0.2),
)
"""Colours :func:`distinct_colours` chooses from."""


def distinct_colours(avoid: Sequence[Sequence[float]], count: int) -> list[RGB]:
    """``count`` colours of :data:`CANDIDATES`, each as far (in RGB) from every colour of
    ``avoid`` and from those chosen before it as can be: legend entries never share a
    colour with a part, whatever colours an assembly gives its parts."""
    taken = [np.asarray(c[:3], dtype=np.float64) for c in avoid]
    chosen: list[RGB] = []
    for _ in range(count):
        def gap(c: RGB) -> float:
            return min((float(np.linalg.norm(np.asarray(c) - t)) for t in taken), default=np.inf)
        best = max((c for c in CANDIDATES if c not in chosen), key=gap)
        chosen.append(best)
        taken.append(np.asarray(best))
    return chosen
