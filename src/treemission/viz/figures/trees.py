"""Figure 4, ``trees.png``: the graph the planner grew (RRT-Connect's two trees, or a
roadmap), in 3-D, front view and top view."""

from __future__ import annotations

import numpy as np
from matplotlib.axes import Axes
from matplotlib.collections import LineCollection, PolyCollection
from matplotlib.figure import Figure
from matplotlib.lines import Line2D
from matplotlib.patches import Patch

from ...errors import InputError
from ...planning import PlannerGraph
from ...planning.plan import Plan
from ...spaces import MotionSpace
from ...spaces.base import Array
from .canvas import new_figure
from .display import DisplayModels
from .panels import crease_colour, polyline, rgba, scene_panel
from .scene import Lines
from .settings import RGB, FigureSettings

FILENAME = "trees.png"
PANELS = (3.0, 1.1)
"""Figure size (width, height) in panels."""


VIEWS = (("Front view (y-z)", (1, 2), ("y (mm)", "z (mm)")),
         ("Top view (x-y)", (0, 1), ("x (mm)", "y (mm)")))
"""The 2-D panels: title, the two world axes shown (indices), their labels."""


def graph_edges(graph: PlannerGraph, component: int) -> Array:
    """Segments (m, 2, 3) between the positions (the part frame's origin) of the two ends
    of every edge whose first end lies in ``component``."""
    vertices = np.asarray(graph.vertices, dtype=np.float64)
    edges = np.asarray(graph.edges, dtype=np.int64).reshape(-1, 2)
    if vertices.ndim != 2 or vertices.shape[1] < 3 or graph.component.shape != (vertices.shape[0],):
        raise InputError(f"a planner graph is (vertices (n, dim), component (n,)); got shapes {vertices.shape}, "
                         f"{graph.component.shape}")
    if edges.size and (edges.min() < 0 or edges.max() >= vertices.shape[0]):
        raise InputError("a planner graph's edge points past its last vertex")
    mine = edges[graph.component[edges[:, 0]] == component] if edges.size else edges
    return np.stack([vertices[mine[:, 0], :3], vertices[mine[:, 1], :3]], axis=1) if mine.size \
        else np.zeros((0, 2, 3))


def _colour(settings: FigureSettings, k: int) -> RGB:
    """The first component's colour (the start tree's), then the second's, then alternating."""
    pal = settings.palette
    return pal.start_tree if k % 2 == 0 else pal.goal_tree


def _tree_lines(plan: Plan, graph: PlannerGraph, settings: FigureSettings) -> list[Lines]:
    """Later components thin, the raw solution, then the first component (the start
    tree) thick and last, so on top."""
    pal = settings.palette
    rest = [Lines(graph_edges(graph, k), rgba(_colour(settings, k), 0.8), 0.8)
            for k in range(len(graph.component_names) - 1, 0, -1)]
    first = [Lines(graph_edges(graph, 0), rgba(_colour(settings, 0), 1.0), 2.2)] if graph.component_names else []
    return [*rest, Lines(polyline(plan.raw[:, :3]), rgba(pal.solution, 0.9), 1.1), *first]


def _flat_panel(ax: Axes, fig: Figure, lines: list[Lines], models: DisplayModels, nodes: Array, colour: RGB,
                dims: tuple[int, int], labels: tuple[str, str], title: str) -> None:
    """Project the static parts (filled, faint, in their colours, outlined by their
    creases), the tree edges and the start tree's nodes onto two world axes."""
    for part in models.static:
        if part.triangles.size:
            ax.add_collection(PolyCollection(list(part.triangles[:, :, dims]), facecolors=[rgba(part.rgba, 0.06)],
                                             edgecolors="none", zorder=1))
        if part.edges.size:
            ax.add_collection(LineCollection(list(part.edges[:, :, dims]), colors=[rgba(crease_colour(part), 0.5)],
                                             linewidths=0.6, zorder=2))
    for k, ln in enumerate(lines):
        ax.add_collection(LineCollection(list(ln.segments[:, :, dims]), colors=[ln.rgba], linewidths=ln.width,
                                         zorder=3 + k))
    ax.scatter(nodes[:, dims[0]], nodes[:, dims[1]], s=9, color=colour, edgecolors="white", linewidths=0.4,
               zorder=3 + len(lines))
    pts = np.concatenate([models.view, *(ln.segments.reshape(-1, 3) for ln in lines), nodes[:, :3]])
    lo, hi = pts[:, dims].min(axis=0), pts[:, dims].max(axis=0)
    pad = 0.04 * max(float((hi - lo).max()), 1.0)
    lo, hi = lo - pad, hi + pad
    # Widen the shorter range so that equal scale fills the panel's box exactly: every
    # panel keeps the same size whatever the shape of its view.
    box = ax.get_position()
    fig_w, fig_h = fig.get_size_inches()
    box_ratio = (box.height * fig_h) / (box.width * fig_w)
    span = hi - lo
    want = np.array([max(span[0], span[1] / box_ratio), max(span[1], span[0] * box_ratio)])
    mid = (lo + hi) / 2.0
    ax.set_xlim(mid[0] - want[0] / 2, mid[0] + want[0] / 2)
    ax.set_ylim(mid[1] - want[1] / 2, mid[1] + want[1] / 2)
    ax.set_aspect("equal", adjustable="box")
    ax.set_xlabel(labels[0], fontsize=8)
    ax.set_ylabel(labels[1], fontsize=8)
    ax.tick_params(labelsize=7)
    ax.set_title(title, fontsize=10)


PANEL_RECTS = ((0.01, 0.17, 0.3, 0.74), (0.36, 0.17, 0.29, 0.74), (0.69, 0.17, 0.29, 0.74))
"""Figure-fraction rects of the three panels: the same size (the 3-D one a little wider
for its tick labels)."""


def trees_figure(plan: Plan, space: MotionSpace, graph: PlannerGraph, models: DisplayModels,
                 settings: FigureSettings) -> Figure:
    """The planner's graph, each component in its colour (RRT-Connect: the start tree
    blue, thick, nodes marked, drawn on top; the goal tree green) as edges between the
    vertices' positions (the part frame's origin), with the raw solution path (red): a
    3-D view among the faint static parts, then the front (y-z) and top (x-y)
    projections over the static parts (filled, in their colours)."""
    lines = _tree_lines(plan, graph, settings)
    pal = settings.palette
    first = graph.component == 0
    start_nodes = np.asarray(graph.vertices, dtype=np.float64)[first, :3].reshape(-1, 3)
    fig = new_figure(PANELS, settings)
    ax = scene_panel(fig, PANEL_RECTS[0], models, [], settings, faint=True, overlay=lines)
    ax.scatter(start_nodes[:, 0], start_nodes[:, 1], start_nodes[:, 2], s=8, color=pal.start_tree,
               depthshade=False, zorder=10)
    ax.set_title("The planner's graph, 3-D", fontsize=10)
    for k, (title, dims, labels) in enumerate(VIEWS):
        _flat_panel(fig.add_axes(PANEL_RECTS[k + 1]), fig, lines, models, start_nodes, pal.start_tree, dims, labels,
                    title)
    handles: list[Line2D | Patch] = [
        Line2D([], [], color=_colour(settings, k), lw=2.2 if k == 0 else 1.0, marker="o" if k == 0 else None,
               ms=4, label=f"{name} ({graph.count(name)} nodes)")
        for k, name in enumerate(graph.component_names)]
    handles.append(Line2D([], [], color=pal.solution, lw=1.5, label="solution path (raw)"))
    handles += [Patch(facecolor=rgba(p.rgba, 0.25), edgecolor=rgba(crease_colour(p), 0.8), label=p.name)
                for p in models.static]
    fig.legend(handles=handles, loc="lower center", ncol=min(len(handles), 5), fontsize=8, frameon=False)
    return fig
