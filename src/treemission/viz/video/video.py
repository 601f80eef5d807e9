"""Render a planned path to an MP4 with MuJoCo's offscreen renderer.

The video: the start held, the motion at constant point speed filmed by a camera that
tracks the part (:mod:`.framing`), cut once to a slow close-up of the tightest moment
seen across its gap (:mod:`.closeup`), the goal held; over every frame a caption with
the progress, the arc length so far (translation mm, rotation degrees) and the live
clearance (:mod:`.overlay`). A held picture is drawn once and repeated, and the video
has a single keyframe, so held frames are identical.

The GL backend must be chosen before mujoco is imported:
call :func:`treemission.sim.gl.choose_gl_backend` first thing in the process.
"""

from __future__ import annotations

import copy
import dataclasses
import math
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path

import mujoco
import numpy as np
from scipy.spatial import ConvexHull, QhullError

from ...errors import RenderBackendError, WorkBudgetError
from ...files import Sink
from ...limits import MAX_RENDER_FRAMES, count_text
from ...model.assembly import Assembly
from ...sim.replay import VerificationReport, replay_states
from ...sim.replay.body import MovingBody
from ...spaces import MotionSpace, arc_lengths, segment_lengths
from ...spaces.base import Array
from ...units import mm_to_m
from .closeup import Tightest, clearances, closeup_view, find_tightest, nearest_points
from .encode import Frame, mp4_writer, write_png
from .framing import View, Window, track
from .overlay import Caption, Painter, text_band
from .scene import (
    PATH_LINE_SEGMENTS,
    Camera,
    add_gap_marks,
    add_polyline,
    check_image_size,
    decimate_polyline,
    resolve_camera,
)
from .settings import RenderResult, RenderSettings
from .trajectory import (
    constant_speed_states,
    display_frames,
    display_qpos,
    motion_frame_count,
    states_at_sweep,
    sweep_length,
)

Progress = Callable[[int, int], None]
"""Called as progress(frames_done, frames_total) after each frame."""

VISIBLE_GROUPS = (0, 1, 2)
"""Geom groups drawn: the model's visual geoms live in group 2, collision in 3."""


def still_name(mp4: str) -> str:
    """The name of the still of the middle of the motion: ``<stem>_still.png`` beside the MP4."""
    name = Path(mp4)
    return str(name.with_name(f"{name.stem}_still.png"))


def closeup_name(mp4: str) -> str:
    """The name of the close-up of the tightest moment: ``<stem>_closeup.png`` beside the MP4."""
    name = Path(mp4)
    return str(name.with_name(f"{name.stem}_closeup.png"))


def video_frames(waypoints: Array, space: MotionSpace, settings: RenderSettings, reach_mm: float | None = None) -> int:
    """Most frames of the video of the waypoint path ``waypoints`` (k, dim): the motion
    at ``settings.step_mm`` per frame (of a part that reaches ``reach_mm`` from its frame
    origin; None: the space's reach, that of the collision mesh), the held frames at both
    ends and the close-up, computed without making them (``hold_frames`` is an exact
    Python int for any finite ``hold_seconds``). The video is this long unless nothing
    comes within the clearance search's cutoff: then it has no close-up."""
    states = np.asarray(waypoints, dtype=np.float64)
    reach = space.reach if reach_mm is None else reach_mm
    ramp, hold = settings.closeup_frames
    closeup = 2 * ramp + hold if states.shape[0] > 1 else 0
    return motion_frame_count(space, states, settings.step_mm, reach) + 2 * settings.hold_frames + closeup


def check_frame_budget(waypoints: Array, space: MotionSpace, settings: RenderSettings,
                       reach_mm: float | None = None, budget: int = MAX_RENDER_FRAMES) -> int:
    """:func:`video_frames`; :class:`InputError` with the numbers when over ``budget``.
    :func:`render_video` checks again with the reach of the model's moving body, which
    may carry a larger visual mesh than the space's collision mesh."""
    frames = video_frames(waypoints, space, settings, reach_mm)
    if frames > budget:
        raise WorkBudgetError(f"the video of this path takes {count_text(frames)} frames at {settings.fps} frames/s "
                              f"and {settings.speed:g} mm/s, more than the budget of {budget} frames", "video")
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


def film_model(model: mujoco.MjModel, settings: RenderSettings, fovy_deg: float) -> mujoco.MjModel:
    """A copy of ``model`` to film with: an offscreen buffer of just the video's size with
    ``settings.multisamples`` anti-aliasing samples, and the free camera's field of view
    ``fovy_deg`` (the tracking camera films with the named camera's). The model itself
    is left as it is."""
    film = copy.copy(model)
    film.vis.global_.offwidth = settings.width
    film.vis.global_.offheight = settings.height
    film.vis.quality.offsamples = settings.multisamples
    film.vis.global_.fovy = fovy_deg
    return film


def _main_view(model: mujoco.MjModel, camera: Camera, aspect: float) -> View:
    """The direction and field of view of the camera the video is filmed with."""
    if isinstance(camera, int):
        data = mujoco.MjData(model)
        mujoco.mj_kinematics(model, data)
        mujoco.mj_camlight(model, data)
        forward = -data.cam_xmat[camera].reshape(3, 3)[:, 2]
        return View.looking(forward, float(model.cam_fovy[camera]), aspect)
    return View(float(camera.azimuth), float(camera.elevation), float(model.vis.global_.fovy), aspect)


def _visible_points(model: mujoco.MjModel, data: mujoco.MjData, geoms: Sequence[int]) -> Array:
    """Points (n, 3), world metres, whose hull holds the given geoms as placed in ``data``:
    mesh vertices, box corners, other shapes' bounding cubes (planes skipped)."""
    cube = np.array(np.meshgrid([-1.0, 1.0], [-1.0, 1.0], [-1.0, 1.0])).reshape(3, -1).T
    out = [np.empty((0, 3))]
    for g in geoms:
        kind = model.geom_type[g]
        if kind == mujoco.mjtGeom.mjGEOM_PLANE:
            continue
        if kind == mujoco.mjtGeom.mjGEOM_MESH and model.geom_dataid[g] >= 0:
            mesh = model.geom_dataid[g]
            adr, num = model.mesh_vertadr[mesh], model.mesh_vertnum[mesh]
            local = model.mesh_vert[adr:adr + num].astype(np.float64)
        elif kind == mujoco.mjtGeom.mjGEOM_BOX:
            local = cube * model.geom_size[g]
        else:
            local = cube * model.geom_rbound[g]
        out.append(data.geom_xpos[g] + local @ data.geom_xmat[g].reshape(3, 3).T)
    return _hull(np.concatenate(out))


def _hull(points: Array) -> Array:
    """The vertices (k, 3) of the convex hull of ``points`` (n, 3) (the points themselves
    when they span no volume)."""
    if points.shape[0] < 5:
        return points
    try:
        hull = ConvexHull(points)
    except QhullError:
        return points
    vertices: Array = points[hull.vertices]
    return vertices


@dataclass(frozen=True)
class _Content:
    """What the tracking camera keeps in view: ``static`` points (k, 3), world metres
    (the static parts, cut to where the moving part can go), and ``moving`` points
    (m, 3) in the moving body's frame, metres."""

    static: Array
    moving: Array


def _content(model: mujoco.MjModel, assembly: Assembly, body: MovingBody) -> _Content:
    data = mujoco.MjData(model)
    mujoco.mj_kinematics(model, data)
    shown = [g for g in range(model.ngeom) if model.geom_group[g] in VISIBLE_GROUPS]
    static = _visible_points(model, data, [g for g in shown if model.geom_bodyid[g] != body.body_id])
    reach = body.reach
    box = mm_to_m(np.stack([np.asarray(assembly.volume.lower) - reach, np.asarray(assembly.volume.upper) + reach]))
    static = np.clip(static, box[0], box[1]) if static.size else box
    own = [g for g in shown if model.geom_bodyid[g] == body.body_id] or list(body.geoms)
    world = _visible_points(model, data, own)
    rot, pos = data.xmat[body.body_id].reshape(3, 3), data.xpos[body.body_id]
    return _Content(static=static, moving=(world - pos) @ rot)


def _world(local: Array, positions_mm: Array, rotations: Array) -> list[Array]:
    """Body-frame points (m, 3) placed at each frame; a list of (m, 3), metres."""
    pos = mm_to_m(positions_mm)
    return [p + local @ r.T for p, r in zip(pos, rotations, strict=True)]


@dataclass(frozen=True)
class _Shot:
    """One picture of the video: the body at ``qpos`` (7,), filmed by ``camera``, with
    ``caption``, gap ``marks`` (two world points, metres) and the path line or not;
    appended ``repeat`` times."""

    qpos: Array
    camera: Camera
    caption: Caption | None
    repeat: int = 1
    marks: tuple[Array, Array] | None = None
    line: bool = True


class _FrameSource:
    """Renders the moving body at a given qpos, with the path line drawn in."""

    def __init__(self, renderer: mujoco.Renderer, settings: RenderSettings, qposadr: int, line_mm: np.ndarray,
                 mark_radius_m: float) -> None:
        self._renderer, self._settings = renderer, settings
        self._model = renderer.model
        self._data = mujoco.MjData(self._model)
        self._adr, self._line = qposadr, line_mm
        self._option = _scene_option()
        self._mark = mark_radius_m
        self._painter = Painter(settings.width, settings.height)
        flags = renderer.scene.flags  # kept by update_scene
        flags[mujoco.mjtRndFlag.mjRND_SHADOW] = settings.shadows
        flags[mujoco.mjtRndFlag.mjRND_REFLECTION] = settings.reflections

    def render(self, shot: _Shot) -> Frame:
        self._data.qpos[self._adr : self._adr + 7] = shot.qpos
        mujoco.mj_kinematics(self._model, self._data)
        mujoco.mj_camlight(self._model, self._data)
        self._renderer.update_scene(self._data, shot.camera, self._option)
        if shot.line:
            add_polyline(self._renderer.scene, self._line, self._settings.path_width_px, self._settings.path_rgba)
        if shot.marks is not None:
            add_gap_marks(self._renderer.scene, shot.marks[0], shot.marks[1], self._mark)
        frame: Frame = self._renderer.render()
        if shot.caption is not None:
            frame = self._painter.draw(frame, shot.caption)
        return frame


def _encode(source: _FrameSource, shots: Sequence[_Shot], keep: Sequence[int],
            append: Callable[[Frame], None], progress: Progress | None) -> list[Frame]:
    """Render every shot once and append it ``repeat`` times; returns the pictures of
    the shots numbered in ``keep``."""
    total = sum(s.repeat for s in shots)
    if total == 0:
        raise ValueError("a video needs at least one frame")
    kept: dict[int, Frame] = {}
    done = 0
    for k, shot in enumerate(shots):
        image = source.render(shot)
        if k in keep:
            kept[k] = image.copy()
        for _ in range(shot.repeat):
            append(image)
            done += 1
            if progress is not None:
                progress(done, total)
    return [kept[k] for k in keep]


@dataclass(frozen=True)
class _Motion:
    """The main motion: ``states`` (n, dim), body ``qpos`` (n, 7), display ``positions``
    (n, 3) mm and ``rotations`` (n, 3, 3), point travel ``sweep`` (n,) mm from the start,
    cumulative ``travel`` (n,) mm and ``turn`` (n,) rad, and MuJoCo's clearance ``report``."""

    states: Array
    qpos: Array
    positions: Array
    rotations: Array
    sweep: Array
    travel: Array
    turn: Array
    report: VerificationReport


def _motion(space: MotionSpace, waypoints: Array, model: mujoco.MjModel, body: MovingBody,
            settings: RenderSettings, verification: VerificationReport | None) -> tuple[_Motion, Tightest | None]:
    """The video's frames, their clearances and the tightest moment: read off
    ``verification`` (the replay of the same waypoints) where it is given, else replayed
    at the video's frames and refined (:func:`find_tightest`)."""
    states = constant_speed_states(space, waypoints, settings.step_mm, body.reach)
    positions, rotations = display_frames(space, states)
    qpos = display_qpos(space, states)
    travel, turn = arc_lengths(space, states)
    length = sweep_length(space, waypoints, body.reach)
    sweep = np.linspace(0.0, length, states.shape[0]) if states.shape[0] > 1 else np.zeros(1)
    read = None if verification is None else _read_off(verification, space, waypoints, model, body, sweep)
    if read is not None:
        report, tight = read
        return _Motion(states, qpos, positions, rotations, sweep, travel, turn, report), tight
    motion = _Motion(states, qpos, positions, rotations, sweep, travel, turn, clearances(space, states, model, body))
    tight = None
    if settings.closeup_seconds > 0 and waypoints.shape[0] > 1:
        tight = find_tightest(space, waypoints, model, body, motion.sweep, motion.report)
    return motion, tight


def _read_off(verification: VerificationReport, space: MotionSpace, waypoints: Array, model: mujoco.MjModel,
              body: MovingBody, sweep: Array) -> tuple[VerificationReport, Tightest | None] | None:
    """The clearance report at the video's frames (at point travel ``sweep`` (n,) mm),
    each taking the replay frame nearest to it, and the replay's tightest frame; None
    when ``verification`` is not the replay of ``waypoints``."""
    frames = replay_states(waypoints, space, model, verification.settings.resolution, body.name)
    if frames.shape[0] != verification.frames:
        return None
    at = np.concatenate([[0.0], np.cumsum(segment_lengths(space, frames, body.reach))]) if len(frames) > 1 \
        else np.zeros(1)
    right = np.clip(np.searchsorted(at, sweep), 0, len(at) - 1)
    left = np.clip(right - 1, 0, len(at) - 1)
    pick = np.where(np.abs(at[left] - sweep) <= np.abs(at[right] - sweep), left, right)
    v = verification
    report = dataclasses.replace(v, frames=len(pick), clearance_profile=v.clearance_profile[pick],
                                 nearest=v.nearest[pick], travel=v.travel[pick], turn=v.turn[pick])
    k = v.min_clearance_frame
    if v.clearance_capped[k] or v.nearest[k] < 0:
        return report, None
    pair = int(v.nearest[k])
    tight = Tightest(sweep_mm=float(at[k]), state=frames[k].copy(), clearance_mm=float(v.clearance_profile[k]),
                     geoms=v.nearest_pairs[pair], parts=v.nearest_parts[pair])
    return report, tight


def _clearance_line(c: float, capped: bool, part: str | None, cutoff: float) -> str:
    if capped or part is None:
        return f"clearance over {cutoff:g} mm (the search cutoff)"
    return f"clearance {c:.2f} mm to {part}" if c < 10 else f"clearance {c:.1f} mm to {part}"


def _captions(motion: _Motion, moving: str, tight: float | None) -> list[Caption]:
    r = motion.report
    cutoff = r.settings.clearance_cutoff
    end = float(motion.sweep[-1]) if motion.sweep[-1] > 0 else 1.0
    out = []
    for i in range(motion.states.shape[0]):
        k = int(r.nearest[i])
        part = None if k < 0 else r.nearest_parts[k][1]
        c = float(r.clearance_profile[i])
        warn = tight is not None and k >= 0 and c <= 1.5 * tight + 0.5
        arc = f"translation {motion.travel[i]:.0f} mm, rotation {math.degrees(motion.turn[i]):.0f}\N{DEGREE SIGN}"
        out.append(Caption((f"{moving} removal: {100 * motion.sweep[i] / end:.0f} % of the path", arc,
                            _clearance_line(c, bool(r.clearance_capped[i]), part, cutoff)),
                           progress=float(motion.sweep[i] / end), warn=warn))
    return out


def _main_shots(motion: _Motion, cameras: list[Camera], captions: list[Caption] | None,
                hold: int) -> list[_Shot]:
    n = motion.states.shape[0]
    shots = []
    for i in range(n):
        repeat = 1 + (hold if i == 0 else 0) + (hold if i == n - 1 else 0)
        shots.append(_Shot(motion.qpos[i], cameras[i], None if captions is None else captions[i], repeat))
    return shots


def _closeup_shots(space: MotionSpace, waypoints: Array, model: mujoco.MjModel, body: MovingBody,
                   motion: _Motion, tight: Tightest, settings: RenderSettings, main: View,
                   moving: str) -> tuple[list[_Shot], float, float]:
    """The close-up shots (approach, hold, departure), the marks' radius (m) and the
    camera distance (m)."""
    data = mujoco.MjData(model)
    k = int(np.searchsorted(motion.sweep, tight.sweep_mm))
    ramp, hold = settings.closeup_frames
    height_mm = max(settings.closeup_min_mm, settings.closeup_height * max(tight.clearance_mm, 0.0))
    span = height_mm / 3.0
    where = np.concatenate([tight.sweep_mm + np.linspace(-span, 0.0, ramp + 1),
                            tight.sweep_mm + np.linspace(0.0, span, ramp + 1)[1:]])
    where = np.clip(where, 0.0, float(motion.sweep[-1]))
    states = states_at_sweep(space, waypoints, where, body.reach)
    states[ramp] = tight.state
    shown = display_qpos(space, np.vstack([motion.states[:k + 1], states]))[k + 1:]
    report = clearances(space, states, model, body)
    body.place(data, shown[ramp])
    mujoco.mj_kinematics(model, data)
    cutoff = report.settings.clearance_cutoff
    found = nearest_points(model, data, tight.geoms, cutoff)
    a, b = (found[1], found[2]) if found is not None else (data.xpos[body.body_id], data.xpos[body.body_id])
    groups = np.array([int(g in VISIBLE_GROUPS) for g in range(6)], dtype=np.uint8)
    view, lookat, distance = closeup_view(model, data, a, b, main.axes[2], main.fovy_deg, main.aspect,
                                          float(mm_to_m(height_mm)), groups)
    camera = view.camera(lookat, distance)
    travel, turn = arc_lengths(space, np.vstack([motion.states[:k + 1], states]))
    end = float(motion.sweep[-1]) if motion.sweep[-1] > 0 else 1.0
    shots = []
    for j in range(states.shape[0]):
        body.place(data, shown[j])
        mujoco.mj_kinematics(model, data)
        pair = int(report.nearest[j])
        geoms = tight.geoms if pair < 0 else report.nearest_pairs[pair]
        part = tight.parts[1] if pair < 0 else report.nearest_parts[pair][1]
        near = nearest_points(model, data, geoms, cutoff)
        marks = None if near is None else (near[1], near[2])
        value = (f"clearance {near[0]:.2f} mm: {moving} to {part}" if near is not None
                 else f"clearance over {cutoff:g} mm (the search cutoff)")
        lines = ("Tightest moment, seen across the gap (marks: nearest points of the collision models)"
                 if j == ramp else "Close-up of the tightest moment",
                 f"translation {travel[k + 1 + j]:.0f} mm, rotation {math.degrees(turn[k + 1 + j]):.0f}\N{DEGREE SIGN}",
                 value)
        caption = Caption(lines, progress=float(where[j] / end), warn=True) if settings.overlay else None
        shots.append(_Shot(shown[j], camera, caption, hold if j == ramp else 1, marks, line=False))
    return shots, float(mm_to_m(height_mm)) / 90.0, distance


def _cameras(model: mujoco.MjModel, assembly: Assembly, body: MovingBody, motion: _Motion,
             settings: RenderSettings, camera: Camera, view: View) -> list[Camera]:
    n = motion.states.shape[0]
    if settings.framing == "camera":
        return [camera] * n
    content = _content(model, assembly, body)
    top = settings.margin + (text_band(settings.height) if settings.overlay else 0.0)
    window = Window(settings.margin, 1.0 - settings.margin, min(top, 0.45), 1.0 - settings.margin)
    moving = _world(content.moving, motion.positions, motion.rotations)
    lookat, distance = track(content.static, moving, view, window,
                             smooth_frames=round(settings.smooth_seconds * settings.fps))
    return [view.camera(lookat[i], float(distance[i])) for i in range(n)]


def render_video(
    waypoints: Array,
    assembly: Assembly,
    space: MotionSpace,
    sink: Sink,
    name: str = "removal.mp4",
    settings: RenderSettings | None = None,
    model: mujoco.MjModel | None = None,
    progress: Progress | None = None,
    verification: VerificationReport | None = None,
) -> RenderResult:
    """Render the waypoint path ``waypoints`` (k, dim; states of ``space``, planned for
    ``assembly``) to an H.264 MP4 written through ``sink`` as ``name``.

    The moving part's body moves along the path at ``settings.speed`` (mm/s of its
    fastest point, with the reach of the body's geoms in the model), held still for
    ``settings.hold_seconds`` at both ends; the trajectory of its frame origin is drawn
    as a line. The camera looks the way of ``settings.camera`` (the model's first camera
    by default) and, with the ``track`` framing, moves so that the assembly fills the
    picture and the whole moving part stays in it. When the motion passes its tightest
    moment the video cuts to a slow close-up seen across the gap, the nearest points
    marked and the clearance written, for ``settings.closeup_seconds``. With
    ``verification`` (the MuJoCo replay of these waypoints) the captions' clearances and
    the tightest moment are read off its frames; without, the video's frames are
    replayed (:func:`treemission.viz.video.closeup.find_tightest`). Orientations are
    ``space.display_rotations``. ``model`` defaults to
    :func:`treemission.sim.mjcf.build_model` of ``assembly`` and is not changed (the
    video is filmed with :func:`film_model` of it). Also writes a still of the middle of
    the motion (:func:`still_name`) and the close-up's held picture (:func:`closeup_name`,
    when there is a tightest moment within the clearance search's cutoff). Raises
    InputError for a camera the model lacks, a size beyond its offscreen buffer or a
    video of more than ``MAX_RENDER_FRAMES`` frames (checked before anything is
    allocated), RenderBackendError if no GL context can be made. The path line is drawn
    from at most ``PATH_LINE_SEGMENTS`` segments, so a path of any number of waypoints
    renders.
    """
    settings = RenderSettings() if settings is None else settings
    waypoints = np.asarray(waypoints, dtype=np.float64)
    if model is None:
        from ...sim.mjcf import build_model

        model = build_model(assembly)
    check_image_size(model, settings.width, settings.height)
    camera = resolve_camera(model, settings.camera)
    body = MovingBody.of(model, assembly.moving.name)
    check_frame_budget(waypoints, space, settings, body.reach)
    started = time.perf_counter()
    view = _main_view(model, camera, settings.width / settings.height)
    motion, tight = _motion(space, waypoints, model, body, settings, verification)
    if settings.closeup_seconds <= 0 or waypoints.shape[0] < 2:
        tight = None
    ramp, _ = settings.closeup_frames
    film = film_model(model, settings, view.fovy_deg)
    cameras = _cameras(film, assembly, body, motion, settings, camera, view)
    captions = _captions(motion, assembly.moving.name, None if tight is None else tight.clearance_mm)
    shots = _main_shots(motion, cameras, captions if settings.overlay else None, settings.hold_frames)
    still_shot = len(shots) // 2
    closeup_shot: int | None = None
    mark_radius = 0.0
    if tight is not None:
        extra, mark_radius, distance = _closeup_shots(space, waypoints, film, body, motion, tight, settings, view,
                                                      assembly.moving.name)
        film.vis.map.znear = min(float(film.vis.map.znear), 0.2 * distance / max(float(film.stat.extent), 1e-9))
        at = int(np.searchsorted(motion.sweep, tight.sweep_mm))
        at = min(at, len(shots) - 1)
        shots = [*shots[:at + 1], *extra, *shots[at + 1:]]
        closeup_shot = at + 1 + ramp
        if still_shot > at:
            still_shot += len(extra)
    line = decimate_polyline(waypoints[:, :3], PATH_LINE_SEGMENTS)
    still = still_name(name)
    closeup = closeup_name(name) if closeup_shot is not None else None
    frames = sum(s.repeat for s in shots)
    keep = [still_shot] if closeup_shot is None else [still_shot, closeup_shot]
    renderer = _open_renderer(film, settings)
    try:
        source = _FrameSource(renderer, settings, body.qpos_adr, line, mark_radius)
        with sink.open(name) as tmp:
            with mp4_writer(tmp, settings.fps, settings.crf, keyint=frames + 1, preset=settings.preset) as append:
                pictures = _encode(source, shots, keep, append, progress)
            size = tmp.stat().st_size
            with sink.open(still) as png:  # before the MP4 appears under its name
                write_png(pictures[0], png)
            if closeup is not None:
                with sink.open(closeup) as png:
                    write_png(pictures[1], png)
    finally:
        renderer.close()
    wall = time.perf_counter() - started
    return RenderResult(
        mp4=name, still=still, frames=frames, seconds=frames / settings.fps,
        wall_seconds=wall, fps_achieved=frames / wall, size_bytes=size,
        rendered=len(shots), closeup=closeup, tightest=tight,
        still_index=sum(s.repeat for s in shots[:still_shot]),
        closeup_index=None if closeup_shot is None else sum(s.repeat for s in shots[:closeup_shot]),
    )
