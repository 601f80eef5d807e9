"""Report figures: matplotlib (Agg canvases, no pyplot) PNGs of any assembly with its
moving part along a path, the part's visual and collision meshes, the raw and smoothed
path, the RRT-Connect trees, a removal sequence, the clearance along the path (from
MuJoCo's replay) and the pose along it. All geometry in mm; see
:func:`draw_figures`, which takes the assembly, the path's state space and the path."""

from .clearance import ClearanceData
from .draw import (
    TreePair,
    draw_clearance,
    draw_figures,
    draw_models,
    draw_overview,
    draw_path,
    draw_pose,
    draw_sequence,
    draw_trees,
    figure_files,
    kept_margin,
)
from .settings import FigureSettings, Palette

__all__ = [
    "ClearanceData",
    "FigureSettings",
    "Palette",
    "TreePair",
    "draw_clearance",
    "draw_figures",
    "draw_models",
    "draw_overview",
    "draw_path",
    "draw_pose",
    "draw_sequence",
    "draw_trees",
    "figure_files",
    "kept_margin",
]
