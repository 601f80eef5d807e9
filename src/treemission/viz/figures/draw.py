"""Write the report figures as PNG files: all at once or one at a time.

Every figure is drawn for an assembly, the state space its path was planned in, and
the path: ``draw_*(assembly, space, path, out_dir, ...)``.
"""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import numpy as np

from ...errors import InputError
from ...io.pathfile import PathFile
from ...model.assembly import Assembly
from ...spaces import MotionSpace
from . import clearance as clearance_module
from . import models, overview, path_figure, pose, sequence
from . import trees as trees_figure
from .canvas import save_png
from .clearance import ClearanceData
from .display import DisplayModels, display_models
from .settings import FigureSettings

TreePair = tuple[tuple[np.ndarray, np.ndarray], tuple[np.ndarray, np.ndarray]]
"""((start nodes (n, dim) states of the space, start parents (n,) int, -1 at the root),
(goal nodes, goal parents))."""


def _prepare(out_dir: Path, path: PathFile, space: MotionSpace,
             settings: FigureSettings | None) -> tuple[Path, FigureSettings]:
    if path.space != space.name:
        raise InputError(f"the path is a {path.space} path but the part moves in {space.name}; "
                         "draw it with the space it was planned in")
    out = Path(out_dir)
    if out.exists() and not out.is_dir():
        raise InputError(f"{out}: exists and is not a directory; pass a directory for the figures")
    out.mkdir(parents=True, exist_ok=True)
    return out, FigureSettings() if settings is None else settings


def _models(assembly: Assembly, settings: FigureSettings) -> DisplayModels:
    return display_models(assembly, settings)


def _panel_models(assembly: Assembly, settings: FigureSettings) -> DisplayModels:
    """The display meshes of the many-panel figures: at most ``settings.panel_faces``
    triangles a part."""
    return display_models(assembly, replace(settings, max_faces=min(settings.panel_faces, settings.max_faces)))


def draw_overview(assembly: Assembly, space: MotionSpace, path: PathFile, out_dir: Path,
                  settings: FigureSettings | None = None) -> Path:
    """Write ``overview.png`` (start, 33 %, 66 %, goal of the smoothed path) into
    ``out_dir``; returns its path."""
    out, s = _prepare(out_dir, path, space, settings)
    fig = overview.overview_figure(path, space, _models(assembly, s), s)
    return save_png(fig, out / overview.FILENAME)


def draw_models(assembly: Assembly, space: MotionSpace, path: PathFile, out_dir: Path,
                settings: FigureSettings | None = None) -> Path:
    """Write ``models.png`` (the moving part's visual versus collision mesh) into ``out_dir``."""
    out, s = _prepare(out_dir, path, space, settings)
    return save_png(models.models_figure(assembly.moving, s), out / models.FILENAME)


def draw_path(assembly: Assembly, space: MotionSpace, path: PathFile, out_dir: Path,
              settings: FigureSettings | None = None) -> Path:
    """Write ``path.png`` (raw versus smoothed path) into ``out_dir``."""
    out, s = _prepare(out_dir, path, space, settings)
    fig = path_figure.path_figure(path, space, _panel_models(assembly, s), s)
    return save_png(fig, out / path_figure.FILENAME)


def draw_trees(assembly: Assembly, space: MotionSpace, path: PathFile, out_dir: Path,
               trees: TreePair, settings: FigureSettings | None = None) -> Path:
    """Write ``trees.png`` (both RRT-Connect trees and the raw solution) into ``out_dir``."""
    out, s = _prepare(out_dir, path, space, settings)
    fig = trees_figure.trees_figure(path, space, trees, _models(assembly, s), s)
    return save_png(fig, out / trees_figure.FILENAME)


def draw_sequence(assembly: Assembly, space: MotionSpace, path: PathFile, out_dir: Path,
                  settings: FigureSettings | None = None) -> Path:
    """Write ``sequence.png`` (eight frames along the smoothed path) into ``out_dir``."""
    out, s = _prepare(out_dir, path, space, settings)
    fig = sequence.sequence_figure(path, space, _panel_models(assembly, s), s, _start_note(assembly, space, path))
    return save_png(fig, out / sequence.FILENAME)


def draw_pose(assembly: Assembly, space: MotionSpace, path: PathFile, out_dir: Path,
              settings: FigureSettings | None = None) -> Path:
    """Write ``pose.png`` (position and rotation against the fraction of the path) into ``out_dir``."""
    out, s = _prepare(out_dir, path, space, settings)
    return save_png(pose.pose_figure(path, space, assembly.moving.name, s), out / pose.FILENAME)


def draw_clearance(assembly: Assembly, space: MotionSpace, path: PathFile, out_dir: Path,
                   data: ClearanceData, settings: FigureSettings | None = None) -> Path:
    """Write ``clearance.png`` (MuJoCo's clearance along the path, from ``data``, the
    per-frame record of its replay) into ``out_dir``."""
    out, s = _prepare(out_dir, path, space, settings)
    fig = clearance_module.clearance_figure(data, space, kept_margin(path), assembly.moving.name, s)
    return save_png(fig, out / clearance_module.FILENAME)


def kept_margin(path: PathFile) -> float | None:
    """The clearance (mm) the planner kept along ``path``: the fine margin of the
    collision check it was planned with (``stats.settings.collision.fine_margin``), or
    None when the path file does not record it."""
    settings = path.stats.get("settings") if isinstance(path.stats, dict) else None
    collision = settings.get("collision") if isinstance(settings, dict) else None
    margin = collision.get("fine_margin") if isinstance(collision, dict) else None
    return float(margin) if isinstance(margin, int | float) and not isinstance(margin, bool) else None


def _start_note(assembly: Assembly, space: MotionSpace, path: PathFile) -> str | None:
    """The assembly's note on its start pose, when the path starts there (within 1e-6 mm
    and rad); None otherwise or without a note."""
    note = assembly.note("start")
    if note is None:
        return None
    own = space.to_poses(space.from_placement(assembly.start)[None, :])[0]
    here = np.asarray(path.start, dtype=np.float64)
    return note if here.shape == own.shape and np.allclose(here, own, atol=1e-6) else None


def figure_files(trees: bool, clearance: bool = True) -> list[str]:
    """File names :func:`draw_figures` writes, in its order (``trees.png`` only with
    ``trees``, ``clearance.png`` only with ``clearance``)."""
    names = [overview.FILENAME, models.FILENAME, path_figure.FILENAME]
    if trees:
        names.append(trees_figure.FILENAME)
    names.append(sequence.FILENAME)
    if clearance:
        names.append(clearance_module.FILENAME)
    return [*names, pose.FILENAME]


def draw_figures(assembly: Assembly, space: MotionSpace, path: PathFile, out_dir: Path,
                 trees: TreePair | None = None, settings: FigureSettings | None = None,
                 clearance: ClearanceData | None = None) -> list[Path]:
    """Write every figure into ``out_dir`` and return their paths, in the order of
    :func:`figure_files`: overview, models, path, trees, sequence, clearance, pose;
    ``trees.png`` only when ``trees`` is given, ``clearance.png`` only with the MuJoCo
    replay's per-frame ``clearance``. Each PNG is written atomically (temporary file and
    rename). The display meshes are built once for all of them (and once more, coarser,
    for the many-panel figures)."""
    out, s = _prepare(out_dir, path, space, settings)
    shown, small = _models(assembly, s), _panel_models(assembly, s)
    written = [
        save_png(overview.overview_figure(path, space, shown, s), out / overview.FILENAME),
        save_png(models.models_figure(assembly.moving, s), out / models.FILENAME),
        save_png(path_figure.path_figure(path, space, small, s), out / path_figure.FILENAME),
    ]
    if trees is not None:
        fig = trees_figure.trees_figure(path, space, trees, shown, s)
        written.append(save_png(fig, out / trees_figure.FILENAME))
    fig = sequence.sequence_figure(path, space, small, s, _start_note(assembly, space, path))
    written.append(save_png(fig, out / sequence.FILENAME))
    if clearance is not None:
        fig = clearance_module.clearance_figure(clearance, space, kept_margin(path), assembly.moving.name, s)
        written.append(save_png(fig, out / clearance_module.FILENAME))
    written.append(save_png(pose.pose_figure(path, space, assembly.moving.name, s), out / pose.FILENAME))
    return written
