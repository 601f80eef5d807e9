"""Write the report figures as PNG files: all at once or one at a time."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from ..errors import InputError
from ..assemblies.sm465.geometry import Transmission
from ..path import PathFile
from . import models, overview, path_figure, sequence
from . import trees as trees_figure
from .canvas import save_png
from .display import DisplayModels, display_models
from .settings import FigureSettings

TreePair = tuple[tuple[np.ndarray, np.ndarray], tuple[np.ndarray, np.ndarray]]
"""((start nodes (n, 6) axis form mm, start parents (n,) int, -1 at the root),
(goal nodes, goal parents))."""


def _prepare(out_dir: Path, transmission: Transmission | None,
             settings: FigureSettings | None) -> tuple[Path, Transmission, FigureSettings]:
    out = Path(out_dir)
    if out.exists() and not out.is_dir():
        raise InputError(f"{out}: exists and is not a directory; pass a directory for the figures")
    out.mkdir(parents=True, exist_ok=True)
    tm = Transmission() if transmission is None else transmission
    return out, tm, FigureSettings() if settings is None else settings


def _models(transmission: Transmission, settings: FigureSettings) -> DisplayModels:
    return display_models(transmission, settings.display_segments)


def draw_overview(out_dir: Path, path: PathFile, transmission: Transmission | None = None,
                  settings: FigureSettings | None = None) -> Path:
    """Write ``overview.png`` (start, 33 %, 66 %, goal of the smoothed path) into
    ``out_dir``; returns its path."""
    out, tm, s = _prepare(out_dir, transmission, settings)
    return save_png(overview.overview_figure(path, _models(tm, s), s), out / overview.FILENAME)


def draw_models(out_dir: Path, transmission: Transmission | None = None,
                settings: FigureSettings | None = None) -> Path:
    """Write ``models.png`` (detailed versus planning mainshaft) into ``out_dir``."""
    out, tm, s = _prepare(out_dir, transmission, settings)
    return save_png(models.models_figure(tm, s), out / models.FILENAME)


def draw_path(out_dir: Path, path: PathFile, transmission: Transmission | None = None,
              settings: FigureSettings | None = None) -> Path:
    """Write ``path.png`` (raw versus smoothed path) into ``out_dir``."""
    out, tm, s = _prepare(out_dir, transmission, settings)
    return save_png(path_figure.path_figure(path, _models(tm, s), s), out / path_figure.FILENAME)


def draw_trees(out_dir: Path, path: PathFile, tree_pair: TreePair,
               transmission: Transmission | None = None,
               settings: FigureSettings | None = None) -> Path:
    """Write ``trees.png`` (both RRT-Connect trees and the raw solution) into ``out_dir``."""
    out, tm, s = _prepare(out_dir, transmission, settings)
    fig = trees_figure.trees_figure(path, tree_pair, _models(tm, s), s)
    return save_png(fig, out / trees_figure.FILENAME)


def draw_sequence(out_dir: Path, path: PathFile, transmission: Transmission | None = None,
                  settings: FigureSettings | None = None) -> Path:
    """Write ``sequence.png`` (eight frames along the smoothed path) into ``out_dir``."""
    out, tm, s = _prepare(out_dir, transmission, settings)
    return save_png(sequence.sequence_figure(path, _models(tm, s), s), out / sequence.FILENAME)


def figure_files(trees: bool) -> list[str]:
    """File names :func:`draw_figures` writes, in its order (``trees.png`` only with ``trees``)."""
    names = [overview.FILENAME, models.FILENAME, path_figure.FILENAME]
    if trees:
        names.append(trees_figure.FILENAME)
    return [*names, sequence.FILENAME]


def draw_figures(out_dir: Path, path: PathFile, transmission: Transmission | None = None,
                 trees: TreePair | None = None,
                 settings: FigureSettings | None = None) -> list[Path]:
    """Write every figure into ``out_dir`` and return their paths, in the order
    overview, models, path, trees, sequence; ``trees.png`` only when ``trees`` is
    given. Each PNG is written atomically (temporary file and rename)."""
    out, tm, s = _prepare(out_dir, transmission, settings)
    shown = _models(tm, s)
    written = [
        save_png(overview.overview_figure(path, shown, s), out / overview.FILENAME),
        save_png(models.models_figure(tm, s), out / models.FILENAME),
        save_png(path_figure.path_figure(path, shown, s), out / path_figure.FILENAME),
    ]
    if trees is not None:
        fig = trees_figure.trees_figure(path, trees, shown, s)
        written.append(save_png(fig, out / trees_figure.FILENAME))
    written.append(save_png(sequence.sequence_figure(path, shown, s), out / sequence.FILENAME))
    return written
