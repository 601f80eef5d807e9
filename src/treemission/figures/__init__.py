"""Report figures: matplotlib (Agg canvases, no pyplot) PNGs of any assembly with its
moving part along a path, the part's visual and collision meshes, the raw and smoothed
path, the RRT-Connect trees and a removal sequence. All geometry in mm; see
:func:`draw_figures`, which takes the assembly, the path's state space and the path."""

from .draw import (
    TreePair,
    draw_figures,
    draw_models,
    draw_overview,
    draw_path,
    draw_sequence,
    draw_trees,
    figure_files,
)
from .settings import FigureSettings, Palette

__all__ = [
    "FigureSettings",
    "Palette",
    "TreePair",
    "draw_figures",
    "draw_models",
    "draw_overview",
    "draw_path",
    "draw_sequence",
    "draw_trees",
    "figure_files",
]
