"""Figure 4, ``trees.png``: both RRT-Connect trees, in 3-D, front view and top view."""

from __future__ import annotations

import numpy as np
from matplotlib.axes import Axes
from matplotlib.collections import LineCollection
from matplotlib.figure import Figure
from matplotlib.lines import Line2D

from ..errors import InputError
from ..path import PathFile
from ..space import MotionSpace
from ..space.base import Array
from .canvas import new_figure
from .display import DisplayModels
from .panels import crease_colour, polyline, rgba, scene_panel
from .scene import Lines
from .settings import FigureSettings

FILENAME = "trees.png"
PANELS = (3.0, 1.1)
"""Figure size (width, height) in panels."""

Tree = tuple[np.ndarray, np.ndarray]
"""(nodes (n, dim): states of the space, position first (mm); parents (n,) int with -1
at the root)."""

VIEWS = (("Front view (y-z)", (1, 2), ("y (mm)", "z (mm)")),
         ("Top view (x-y)", (0, 1), ("x (mm)", "y (mm)")))
"""The 2-D panels: title, the two world axes shown (indices), their labels."""


def tree_edges(tree: Tree) -> Array:
    """Segments (m, 2, 3) from every non-root node's position (the part frame origin)
    to its parent's."""
    nodes, parents = np.asarray(tree[0], dtype=np.float64), np.asarray(tree[1])
    if nodes.ndim != 2 or nodes.shape[1] < 3 or parents.shape != (nodes.shape[0],):
        raise InputError(f"a tree is (nodes (n, dim), parents (n,)); got shapes {nodes.shape}, "
                         f"{parents.shape}")
    child = np.flatnonzero(parents >= 0)
    if np.any(parents[child] >= nodes.shape[0]):
        raise InputError("a tree's parent index points past its last node")
    return np.stack([nodes[child, :3], nodes[parents[child], :3]], axis=1)


def _tree_lines(path: PathFile, space: MotionSpace, trees: tuple[Tree, Tree],
                settings: FigureSettings) -> list[Lines]:
    pal = settings.palette
    return [Lines(tree_edges(trees[1]), rgba(pal.goal_tree, 0.8), 0.8),
            Lines(tree_edges(trees[0]), rgba(pal.start_tree, 1.0), 1.6),
            Lines(polyline(space.from_poses(path.raw)[:, :3]), rgba(pal.solution, 1.0), 1.1)]


def _flat_panel(ax: Axes, lines: list[Lines], context: list[Lines], dims: tuple[int, int],
                labels: tuple[str, str], title: str) -> None:
    """Project segments onto two world axes; the static parts' creases give context."""
    for ln in [*context, *lines]:
        ax.add_collection(LineCollection(list(ln.segments[:, :, dims]), colors=[ln.rgba],
                                         linewidths=ln.width))
    pts = np.concatenate([np.empty((0, 3)), *(ln.segments.reshape(-1, 3) for ln in [*context, *lines])])
    if pts.shape[0] == 0:
        pts = np.zeros((1, 3))
    lo, hi = pts[:, dims].min(axis=0), pts[:, dims].max(axis=0)
    pad = 0.04 * max(float((hi - lo).max()), 1.0)
    ax.set_xlim(lo[0] - pad, hi[0] + pad)
    ax.set_ylim(lo[1] - pad, hi[1] + pad)
    ax.set_aspect("equal")
    ax.set_xlabel(labels[0], fontsize=8)
    ax.set_ylabel(labels[1], fontsize=8)
    ax.tick_params(labelsize=7)
    ax.set_title(title, fontsize=10)


def trees_figure(path: PathFile, space: MotionSpace, trees: tuple[Tree, Tree], models: DisplayModels,
                 settings: FigureSettings) -> Figure:
    """Start tree (blue) and goal tree (green) as edges between the nodes' positions
    (the part frame's origin), with the raw solution path (red): a 3-D view among the
    faint static parts, then the front (y-z) and top (x-y) projections over the static
    parts' outlines."""
    lines = _tree_lines(path, space, trees, settings)
    context = [Lines(p.edges, rgba(crease_colour(p), 0.35), 0.6) for p in models.static]
    fig = new_figure(PANELS, settings)
    ax = scene_panel(fig, (1, 3, 1), models, [], settings, faint=True, overlay=lines)
    ax.set_title("Both trees, 3-D", fontsize=10)
    for k, (title, dims, labels) in enumerate(VIEWS):
        _flat_panel(fig.add_subplot(1, 3, k + 2), lines, context, dims, labels, title)
    pal = settings.palette
    n_start, n_goal = (np.asarray(t[0]).shape[0] for t in trees)
    handles = [Line2D([], [], color=pal.start_tree, lw=1.5, label=f"start tree ({n_start} nodes)"),
               Line2D([], [], color=pal.goal_tree, lw=1.5, label=f"goal tree ({n_goal} nodes)"),
               Line2D([], [], color=pal.solution, lw=2.0, label="solution path (raw)")]
    handles += [Line2D([], [], color=rgba(crease_colour(p), 0.6), lw=1.0, label=p.name) for p in models.static]
    fig.legend(handles=handles, loc="lower center", ncol=min(len(handles), 5), fontsize=8, frameon=False)
    fig.subplots_adjust(left=0.01, right=0.98, bottom=0.14, top=0.93, wspace=0.25)
    return fig
