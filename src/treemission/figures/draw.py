"""Write the report figures as PNG files: all at once or one at a time.

Every figure is drawn for an assembly, the state space its path was planned in, and
the path: ``draw_*(assembly, space, path, out_dir, ...)``.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from ..assembly.record import Assembly
from ..errors import InputError
from ..path import PathFile
from ..space import MotionSpace
from . import models, overview, path_figure, sequence
from . import trees as trees_figure
from .canvas import save_png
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
    fig = path_figure.path_figure(path, space, _models(assembly, s), s)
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
    fig = sequence.sequence_figure(path, space, _models(assembly, s), s)
    return save_png(fig, out / sequence.FILENAME)


def figure_files(trees: bool) -> list[str]:
    """File names :func:`draw_figures` writes, in its order (``trees.png`` only with ``trees``)."""
    names = [overview.FILENAME, models.FILENAME, path_figure.FILENAME]
    if trees:
        names.append(trees_figure.FILENAME)
    return [*names, sequence.FILENAME]


def draw_figures(assembly: Assembly, space: MotionSpace, path: PathFile, out_dir: Path,
                 trees: TreePair | None = None, settings: FigureSettings | None = None) -> list[Path]:
    """Write every figure into ``out_dir`` and return their paths, in the order
    overview, models, path, trees, sequence; ``trees.png`` only when ``trees`` is
    given. Each PNG is written atomically (temporary file and rename). The display
    meshes are built once for all of them."""
    out, s = _prepare(out_dir, path, space, settings)
    shown = _models(assembly, s)
    written = [
        save_png(overview.overview_figure(path, space, shown, s), out / overview.FILENAME),
        save_png(models.models_figure(assembly.moving, s), out / models.FILENAME),
        save_png(path_figure.path_figure(path, space, shown, s), out / path_figure.FILENAME),
    ]
    if trees is not None:
        fig = trees_figure.trees_figure(path, space, trees, shown, s)
        written.append(save_png(fig, out / trees_figure.FILENAME))
    written.append(save_png(sequence.sequence_figure(path, space, shown, s), out / sequence.FILENAME))
    return written
