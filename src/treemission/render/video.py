"""Render a planned path to an MP4 with MuJoCo's offscreen renderer.

The GL backend must be chosen before mujoco is imported:
call :func:`treemission.glbackend.choose_gl_backend` first thing in the process.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from pathlib import Path

import mujoco
import numpy as np

from ..assembly.record import Assembly
from ..errors import InputError, RenderBackendError
from ..limits import MAX_RENDER_FRAMES, count_text
from ..path import PathFile
from ..space import MotionSpace
from ..space.base import Array
from ..verify.body import MovingBody
from .encode import Frame, mp4_writer, write_png
from .scene import (
    PATH_LINE_SEGMENTS,
    Camera,
    add_polyline,
    check_image_size,
    decimate_polyline,
    resolve_camera,
)
from .settings import RenderResult, RenderSettings
from .trajectory import constant_speed_states, display_qpos, frame_schedule, motion_frame_count

Progress = Callable[[int, int], None]
"""Called as progress(frames_done, frames_total) after each frame."""

VISIBLE_GROUPS = (0, 1, 2)
"""Geom groups drawn: the model's visual geoms live in group 2, collision in 3."""


def still_path(out_mp4: Path) -> Path:
    """Where the still of the middle frame goes: ``<stem>_still.png`` next to the MP4."""
    out_mp4 = Path(out_mp4)
    return out_mp4.with_name(f"{out_mp4.stem}_still.png")


def path_states(path: PathFile, space: MotionSpace) -> Array:
    """The smoothed path's waypoints as states (k, dim) of ``space``; InputError if the
    path was planned in another space."""
    if path.space != space.name:
        raise InputError(f"the path is a {path.space} path but the part moves in {space.name}; "
                         "render it with the space it was planned in")
    return space.from_poses(np.asarray(path.smoothed, dtype=np.float64))


def video_frames(path: PathFile, space: MotionSpace, settings: RenderSettings, reach_mm: float | None = None) -> int:
    """Frames of the video of ``path``: the motion at ``settings.step_mm`` per frame (of a
    part that reaches ``reach_mm`` from its frame origin; None: the space's reach, that of
    the collision mesh) plus the held frames at both ends, computed without making them
    (``hold_frames`` is an exact Python int for any finite ``hold_seconds``)."""
    states = path_states(path, space)
    reach = space.reach if reach_mm is None else reach_mm
    return motion_frame_count(space, states, settings.step_mm, reach) + 2 * settings.hold_frames


def check_frame_budget(path: PathFile, space: MotionSpace, settings: RenderSettings, reach_mm: float | None = None,
                       budget: int = MAX_RENDER_FRAMES) -> int:
    """:func:`video_frames`; :class:`InputError` with the numbers when over ``budget``.
    :func:`render_video` checks again with the reach of the model's moving body, which
    may carry a larger visual mesh than the space's collision mesh."""
    frames = video_frames(path, space, settings, reach_mm)
    if frames > budget:
        raise InputError(f"the video of this path takes {count_text(frames)} frames at {settings.fps} frames/s and "
                         f"{settings.speed:g} mm/s, more than the budget of {budget} frames")
    return frames


def _open_renderer(model: mujoco.MjModel, settings: RenderSettings) -> mujoco.Renderer:
    try:
        return mujoco.Renderer(model, height=settings.height, width=settings.width)
    except (RuntimeError, ImportError, OSError, mujoco.FatalError) as exc:
        raise RenderBackendError(
            f"cannot open MuJoCo's offscreen renderer ({exc}); call choose_gl_backend() "
            "before importing mujoco, or set MUJOCO_GL=egl"
        ) from exc


def _scene_option() -> mujoco.MjvOption:
    option = mujoco.MjvOption()
    option.geomgroup[:] = [int(g in VISIBLE_GROUPS) for g in range(len(option.geomgroup))]
    return option


class _FrameSource:
    """Renders the moving body at a given qpos, with the path line drawn in."""

    def __init__(self, renderer: mujoco.Renderer, settings: RenderSettings, camera: Camera,
                 qposadr: int, line_mm: np.ndarray) -> None:
        self._renderer, self._settings = renderer, settings
        self._model = renderer.model
        self._data = mujoco.MjData(self._model)
        self._adr, self._line = qposadr, line_mm
        self._camera = camera
        self._option = _scene_option()
        flags = renderer.scene.flags  # kept by update_scene
        flags[mujoco.mjtRndFlag.mjRND_SHADOW] = settings.shadows
        flags[mujoco.mjtRndFlag.mjRND_REFLECTION] = settings.reflections

    def render(self, qpos: np.ndarray) -> Frame:
        self._data.qpos[self._adr : self._adr + 7] = qpos
        mujoco.mj_kinematics(self._model, self._data)
        mujoco.mj_camlight(self._model, self._data)
        self._renderer.update_scene(self._data, self._camera, self._option)
        add_polyline(self._renderer.scene, self._line, self._settings.path_width_px,
                     self._settings.path_rgba)
        frame: Frame = self._renderer.render()
        return frame


def _encode(source: _FrameSource, qpos: np.ndarray, schedule: np.ndarray,
            append: Callable[[Frame], None], progress: Progress | None) -> Frame:
    """Render and append the frame of every schedule entry (a held state is rendered
    once and repeated); returns the middle frame of the video."""
    if len(schedule) == 0:
        raise ValueError("a video needs at least one frame")
    shown = int(schedule[0])
    image = source.render(qpos[shown])
    middle = image
    for done, index in enumerate(schedule, start=1):
        if index != shown:
            image, shown = source.render(qpos[index]), int(index)
        append(image)
        if done - 1 == len(schedule) // 2:
            middle = image.copy()
        if progress is not None:
            progress(done, len(schedule))
    return middle


def render_video(
    path: PathFile,
    assembly: Assembly,
    space: MotionSpace,
    out_mp4: Path,
    settings: RenderSettings | None = None,
    model: mujoco.MjModel | None = None,
    progress: Progress | None = None,
) -> RenderResult:
    """Render the smoothed path of ``path`` (planned in ``space`` for ``assembly``) to an
    H.264 MP4 at ``out_mp4``.

    The moving part's body moves along the path at ``settings.speed`` (mm/s of its
    fastest point, with the reach of the body's geoms in the model), held still for
    ``settings.hold_seconds`` at both ends; the trajectory of its frame origin is drawn
    as a line. Orientations are ``space.display_rotations``. ``model`` defaults to
    :func:`treemission.mjcf.build_model` of ``assembly``. Also writes the middle frame
    as a PNG (:func:`still_path`). Raises InputError for a path of another space, a
    camera the model lacks, a size beyond its offscreen buffer or a video of more than
    ``MAX_RENDER_FRAMES`` frames (checked before anything is allocated),
    RenderBackendError if no GL context can be made. The path line is drawn from at
    most ``PATH_LINE_SEGMENTS`` segments, so a path of any number of waypoints renders.
    """
    settings = RenderSettings() if settings is None else settings
    waypoints = path_states(path, space)
    if model is None:
        from ..mjcf import build_model

        model = build_model(assembly)
    check_image_size(model, settings.width, settings.height)
    camera = resolve_camera(model, settings.camera)
    body = MovingBody.of(model, assembly.moving.name)
    check_frame_budget(path, space, settings, body.reach)
    states = constant_speed_states(space, waypoints, settings.step_mm, body.reach)
    qpos = display_qpos(space, states)
    schedule = frame_schedule(len(qpos), settings.hold_frames)
    line = decimate_polyline(waypoints[:, :3], PATH_LINE_SEGMENTS)
    out_mp4, still = Path(out_mp4), still_path(out_mp4)
    started = time.perf_counter()
    renderer = _open_renderer(model, settings)
    try:
        source = _FrameSource(renderer, settings, camera, body.qpos_adr, line)
        with mp4_writer(out_mp4, settings.fps, settings.crf) as append:
            middle = _encode(source, qpos, schedule, append, progress)
            write_png(middle, still)  # before the MP4 appears under its name
    finally:
        renderer.close()
    wall = time.perf_counter() - started
    return RenderResult(
        mp4=out_mp4, still=still, frames=len(schedule), seconds=len(schedule) / settings.fps,
        wall_seconds=wall, fps_achieved=len(schedule) / wall, size_bytes=out_mp4.stat().st_size,
    )
