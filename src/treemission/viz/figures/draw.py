"""Write the report figures as PNG files: all at once or one at a time.

Every figure is drawn for an assembly, the state space its path was planned in, and
the plan, and written through a sink: ``draw_*(assembly, space, plan, sink, ...)``.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from ...errors import InputError
from ...files import Sink
from ...model.assembly import Assembly
from ...planning.plan import Plan
from ...spaces import MotionSpace
from . import clearance as clearance_module
from . import models, overview, path_figure, pose, sequence
from . import trees as trees_figure
from .canvas import save_png
from .clearance import ClearanceData
from .display import DisplayModels, display_models
from .settings import FigureSettings


def _check(plan: Plan, space: MotionSpace, settings: FigureSettings | None) -> FigureSettings:
    if plan.space != space.name:
        raise InputError(f"the path is a {plan.space} path but the part moves in {space.name}; "
                         "draw it with the space it was planned in")
    return FigureSettings() if settings is None else settings


def _models(assembly: Assembly, settings: FigureSettings) -> DisplayModels:
    return display_models(assembly, settings)


def _panel_models(assembly: Assembly, settings: FigureSettings) -> DisplayModels:
    """The display meshes of the many-panel figures: at most ``settings.panel_faces``
    triangles a part."""
    return display_models(assembly, replace(settings, max_faces=min(settings.panel_faces, settings.max_faces)))


def draw_overview(assembly: Assembly, space: MotionSpace, plan: Plan, sink: Sink,
                  settings: FigureSettings | None = None) -> str:
    """Write ``overview.png`` (start, 33 %, 66 %, goal of the smoothed path); returns its name."""
    s = _check(plan, space, settings)
    return save_png(overview.overview_figure(plan, space, _models(assembly, s), s), sink, overview.FILENAME)


def draw_models(assembly: Assembly, space: MotionSpace, plan: Plan, sink: Sink,
                settings: FigureSettings | None = None) -> str:
    """Write ``models.png`` (the moving part's visual versus collision mesh)."""
    s = _check(plan, space, settings)
    return save_png(models.models_figure(assembly.moving, s), sink, models.FILENAME)


def draw_path(assembly: Assembly, space: MotionSpace, plan: Plan, sink: Sink,
              settings: FigureSettings | None = None) -> str:
    """Write ``path.png`` (raw versus smoothed path)."""
    s = _check(plan, space, settings)
    return save_png(path_figure.path_figure(plan, space, _panel_models(assembly, s), s), sink, path_figure.FILENAME)


def draw_trees(assembly: Assembly, space: MotionSpace, plan: Plan, sink: Sink,
               settings: FigureSettings | None = None) -> str:
    """Write ``trees.png`` (the planner's graph and the raw solution); the plan must hold
    its graph (a plan read from a file has none)."""
    s = _check(plan, space, settings)
    if plan.graph is None:
        raise InputError("the plan holds no planner graph (a path read from a file has none)")
    fig = trees_figure.trees_figure(plan, space, plan.graph, _models(assembly, s), s)
    return save_png(fig, sink, trees_figure.FILENAME)


def draw_sequence(assembly: Assembly, space: MotionSpace, plan: Plan, sink: Sink,
                  settings: FigureSettings | None = None) -> str:
    """Write ``sequence.png`` (eight frames along the smoothed path)."""
    s = _check(plan, space, settings)
    fig = sequence.sequence_figure(plan, space, _panel_models(assembly, s), s, _start_note(assembly, space, plan))
    return save_png(fig, sink, sequence.FILENAME)


def draw_pose(assembly: Assembly, space: MotionSpace, plan: Plan, sink: Sink,
              settings: FigureSettings | None = None) -> str:
    """Write ``pose.png`` (position and rotation against the fraction of the path)."""
    s = _check(plan, space, settings)
    return save_png(pose.pose_figure(plan, space, assembly.moving.name, s), sink, pose.FILENAME)


def draw_clearance(assembly: Assembly, space: MotionSpace, plan: Plan, sink: Sink,
                   data: ClearanceData, settings: FigureSettings | None = None) -> str:
    """Write ``clearance.png`` (MuJoCo's clearance along the path, from ``data``, the
    per-frame record of its replay)."""
    s = _check(plan, space, settings)
    fig = clearance_module.clearance_figure(data, space, plan.clearance, assembly.moving.name, s)
    return save_png(fig, sink, clearance_module.FILENAME)


def _start_note(assembly: Assembly, space: MotionSpace, plan: Plan) -> str | None:
    """The assembly's note on its start pose, when the path starts there (within 1e-6 mm
    and rad); None otherwise or without a note."""
    note = assembly.note("start")
    if note is None:
        return None
    own = space.to_poses(space.from_placement(assembly.start)[None, :])[0]
    here = space.to_poses(plan.start[None, :])[0]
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


def draw_figures(assembly: Assembly, space: MotionSpace, plan: Plan, sink: Sink,
                 settings: FigureSettings | None = None, clearance: ClearanceData | None = None) -> list[str]:
    """Write every figure through ``sink`` and return their names, in the order of
    :func:`figure_files`: overview, models, path, trees, sequence, clearance, pose;
    ``trees.png`` only when the plan holds its planner's graph, ``clearance.png`` only
    with the MuJoCo replay's per-frame ``clearance``. The display meshes are built once
    for all of them (and once more, coarser, for the many-panel figures)."""
    s = _check(plan, space, settings)
    shown, small = _models(assembly, s), _panel_models(assembly, s)
    written = [
        save_png(overview.overview_figure(plan, space, shown, s), sink, overview.FILENAME),
        save_png(models.models_figure(assembly.moving, s), sink, models.FILENAME),
        save_png(path_figure.path_figure(plan, space, small, s), sink, path_figure.FILENAME),
    ]
    if plan.graph is not None:
        fig = trees_figure.trees_figure(plan, space, plan.graph, shown, s)
        written.append(save_png(fig, sink, trees_figure.FILENAME))
    fig = sequence.sequence_figure(plan, space, small, s, _start_note(assembly, space, plan))
    written.append(save_png(fig, sink, sequence.FILENAME))
    if clearance is not None:
        fig = clearance_module.clearance_figure(clearance, space, plan.clearance, assembly.moving.name, s)
        written.append(save_png(fig, sink, clearance_module.FILENAME))
    written.append(save_png(pose.pose_figure(plan, space, assembly.moving.name, s), sink, pose.FILENAME))
    return written
