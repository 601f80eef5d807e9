"""Report figures: matplotlib (Agg canvases, no pyplot) PNGs of any assembly with its
moving part along a path, the part's visual and collision meshes, the raw and smoothed
path, the planner's graph, a removal sequence, the clearance along the path (from
MuJoCo's replay) and the pose along it. All geometry in mm; see
:func:`draw_figures`, which takes the assembly, the path's state space, the plan and a sink."""

from .clearance import ClearanceData
from .draw import (
    draw_clearance,
    draw_figures,
    draw_models,
    draw_overview,
    draw_path,
    draw_pose,
    draw_sequence,
    draw_trees,
    figure_files,
)
from .settings import FigureSettings, Palette

__all__ = [
    "ClearanceData",
    "FigureSettings",
    "Palette",
    "draw_clearance",
    "draw_figures",
    "draw_models",
    "draw_overview",
    "draw_path",
    "draw_pose",
    "draw_sequence",
    "draw_trees",
    "figure_files",
]
