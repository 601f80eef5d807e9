"""Offscreen rendering: real MuJoCo frames, real H.264 MP4s decoded back."""

from __future__ import annotations

import dataclasses
import math
import os
import re
import stat
import subprocess
import sys
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import imageio.v3 as iio
import mujoco
import numpy as np
import pytest

from treemission.errors import InputError, RenderBackendError
from treemission.files import FolderSink
from treemission.io.pathfile import load_path
from treemission.model.assembly import Assembly
from treemission.model.source import AssemblySource
from treemission.sim import gl as glbackend
from treemission.sim.mjcf import build_model
from treemission.sim.replay import verify_states
from treemission.sim.replay.body import MovingBody
from treemission.spaces import MotionSpace, R3S2Space, densify, segment_lengths, space_for
from treemission.viz.video import RenderResult, RenderSettings, render_video, still_name
from treemission.viz.video.closeup import clearances, closeup_view, find_tightest
from treemission.viz.video.framing import View, Window, fit, track
from treemission.viz.video.overlay import Caption, Painter
from treemission.viz.video.scene import add_polyline, decimate_polyline, resolve_camera
from treemission.viz.video.trajectory import (
    constant_speed_states,
    display_frames,
    display_qpos,
    frame_schedule,
    motion_frame_count,
    sweep_length,
)
from treemission.viz.video.video import check_frame_budget, video_frames

START = (80.0, 0.0, 250.0, math.pi / 2, 0.0)
WAYPOINTS = np.array([START, (40.0, 0.0, 312.5, 1.2, 0.0), (0.0, 0.0, 412.5, 0.3, 0.5)])
SMALL = RenderSettings(width=320, height=240, fps=10, speed=400.0, hold_seconds=0.3)


SAMPLE = Path(__file__).parents[1] / "renders" / "sample_path.json"


def _path(poses: np.ndarray) -> np.ndarray:
    """The waypoint states of (x, y, z, theta, phi) poses."""
    return R3S2Space.from_poses(poses)


@dataclass(frozen=True)
class _Rendered:
    """A :class:`RenderResult` with its files as paths in ``folder``."""

    result: RenderResult
    folder: Path

    @property
    def mp4(self) -> Path:
        return self.folder / self.result.mp4

    @property
    def still(self) -> Path:
        return self.folder / self.result.still

    @property
    def closeup(self) -> Path | None:
        return None if self.result.closeup is None else self.folder / self.result.closeup

    def __getattr__(self, name: str) -> Any:
        return getattr(self.result, name)


def _render(waypoints: np.ndarray, assembly: Assembly, space: MotionSpace, out: Path, *args: Any,
            **kwargs: Any) -> _Rendered:
    """render_video into ``out``'s folder under ``out``'s name."""
    result = render_video(np.asarray(waypoints), assembly, space, FolderSink(out.parent), out.name, *args, **kwargs)
    return _Rendered(result, out.parent)


@pytest.fixture(scope="module")
def model(sm465: Assembly) -> mujoco.MjModel:
    return build_model(sm465)


@pytest.fixture(scope="module")
def reach(model: mujoco.MjModel, sm465: Assembly) -> float:
    return MovingBody.of(model, sm465.moving.name).reach


@pytest.fixture(scope="module")
def rendered(model: mujoco.MjModel, sm465: Assembly, sm465_space: MotionSpace,
             tmp_path_factory: pytest.TempPathFactory):
    out = tmp_path_factory.mktemp("video") / "removal.mp4"
    calls: list[tuple[int, int]] = []
    result = _render(_path(WAYPOINTS), sm465, sm465_space, out, SMALL, model=model,
                          progress=lambda i, n: calls.append((i, n)))
    return result, calls


def test_video_decodes_with_the_reported_frames(
    rendered: tuple[RenderResult, list], sm465_space: MotionSpace, reach: float,
) -> None:
    result, _ = rendered
    frames = np.stack(list(iio.imiter(result.mp4, plugin="FFMPEG")))
    assert frames.shape == (result.frames, SMALL.height, SMALL.width, 3)
    assert result.seconds == pytest.approx(result.frames / SMALL.fps)
    assert result.size_bytes == result.mp4.stat().st_size > 0
    assert result.fps_achieved > 0
    travel = segment_lengths(sm465_space, sm465_space.from_poses(WAYPOINTS), reach).sum()
    ramp, hold = SMALL.closeup_frames
    assert result.closeup is not None  # the start sits within the search cutoff of the countershaft
    assert result.frames == math.ceil(travel / SMALL.step_mm) + 1 + 2 * SMALL.hold_frames + 2 * ramp + hold
    assert result.frames == video_frames(_path(WAYPOINTS), sm465_space, SMALL, reach)
    assert result.rendered == math.ceil(travel / SMALL.step_mm) + 1 + 2 * ramp + 1  # a held picture is drawn once


def test_the_part_moves_between_frames_and_holds_at_the_ends(
    rendered: tuple[RenderResult, list],
) -> None:
    result, _ = rendered
    frames = np.stack(list(iio.imiter(result.mp4, plugin="FFMPEG"))).astype(np.float64)
    diffs = np.abs(np.diff(frames, axis=0)).mean(axis=(1, 2, 3))
    hold = SMALL.hold_frames
    ramp, close_hold = SMALL.closeup_frames
    assert hold >= 2 and close_hold >= 2 and result.closeup_index is not None
    c = result.closeup_index
    # Held pictures: the start, the close-up's tightest state, the goal. One keyframe for the
    # whole video, so a held picture never changes when the encoder refreshes it.
    held = np.concatenate([diffs[:hold], diffs[c:c + close_hold - 1], diffs[-hold:]])
    assert held.max() < 0.05, f"hold frames differ by {held.max():.3f} grey levels"
    moving = np.concatenate([diffs[hold:c - ramp - 1], diffs[c + close_hold + ramp:-hold]])
    assert moving.min() > 5 * max(held.max(), 0.05), f"frames {moving.argmin()} do not move"
    slow = diffs[c - ramp:c - 1]  # the close-up's approach moves too, slowly
    assert slow.min() > 0.0


def test_still_is_the_middle_frame(rendered: tuple[RenderResult, list]) -> None:
    result, _ = rendered
    assert result.still == result.mp4.with_name(still_name(result.mp4.name))
    assert result.still == result.mp4.with_name("removal_still.png")
    still = iio.imread(result.still)
    assert still.shape == (SMALL.height, SMALL.width, 3)
    middle = iio.imread(result.mp4, index=result.still_index, plugin="FFMPEG")
    assert np.abs(still.astype(float) - middle).mean() < 3.0
    assert still.std() > 10, "the still is blank"
    assert result.closeup == result.mp4.with_name("removal_closeup.png")
    closeup = iio.imread(result.closeup)
    shown = iio.imread(result.mp4, index=result.closeup_index, plugin="FFMPEG")
    assert np.abs(closeup.astype(float) - shown).mean() < 3.0 and closeup.std() > 10


def test_progress_counts_every_frame_and_no_temporaries_remain(
    rendered: tuple[RenderResult, list],
) -> None:
    result, calls = rendered
    assert calls == [(i, result.frames) for i in range(1, result.frames + 1)]
    assert sorted(p.name for p in result.mp4.parent.iterdir()) == [
        "removal.mp4", "removal_closeup.png", "removal_still.png"]


def test_interrupted_render_leaves_no_file(model: mujoco.MjModel, sm465: Assembly, sm465_space: MotionSpace,
                                           tmp_path: Path) -> None:
    def stop(done: int, total: int) -> None:
        if done == 3:
            raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        _render(_path(WAYPOINTS), sm465, sm465_space, tmp_path / "cut.mp4", SMALL, model=model,
                     progress=stop)
    assert list(tmp_path.iterdir()) == []


@pytest.mark.parametrize("bad", [
    {"width": 321}, {"height": 0}, {"width": 2.5}, {"fps": 0}, {"speed": -1.0},
    {"speed": math.inf}, {"hold_seconds": -0.1}, {"crf": 52}, {"camera": ""},
    {"path_rgba": (1.0, 0.0, 0.0)},
])
def test_bad_settings_are_input_errors(bad: dict) -> None:
    with pytest.raises(InputError, match=next(iter(bad))):
        RenderSettings(**bad)


def test_unknown_camera_lists_the_cameras(model: mujoco.MjModel, sm465: Assembly, sm465_space: MotionSpace,
                                          tmp_path: Path) -> None:
    names = [model.camera(i).name for i in range(model.ncam)]
    assert names == [c.name for c in sm465.cameras]  # the assembly's cameras, by name
    with pytest.raises(InputError, match="unknown camera 'nope'") as info:
        _render(_path(WAYPOINTS), sm465, sm465_space, tmp_path / "x.mp4",
                     RenderSettings(width=320, height=240, camera="nope"), model=model)
    assert all(name in str(info.value) for name in names)
    assert list(tmp_path.iterdir()) == []


def test_size_beyond_the_offscreen_buffer_names_the_maximum(
    model: mujoco.MjModel, sm465: Assembly, sm465_space: MotionSpace, tmp_path: Path,
) -> None:
    w, h = int(model.vis.global_.offwidth), int(model.vis.global_.offheight)
    with pytest.raises(InputError, match=f"maximum is {w}x{h}"):
        _render(_path(WAYPOINTS), sm465, sm465_space, tmp_path / "x.mp4",
                     RenderSettings(width=w + 2, height=h), model=model)


def _green_pixels(image: np.ndarray) -> int:
    rgb = image.astype(int)
    return int(((rgb[..., 1] > 180) & (rgb[..., 0] < 80) & (rgb[..., 2] < 80)).sum())


def test_path_line_is_drawn_into_the_scene(model: mujoco.MjModel) -> None:
    # In front of the case, in the overview camera's view; the repeated point is skipped.
    points = np.array([(-150, -150, 32.5), (150, -150, 32.5), (150, -150, 32.5), (150, -150, 262.5)])
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    with mujoco.Renderer(model, 240, 320) as renderer:
        renderer.update_scene(data, "overview")
        plain = renderer.render()
        renderer.update_scene(data, "overview")
        assert add_polyline(renderer.scene, points, 3.0, (0.0, 1.0, 0.0, 1.0)) == 2
        lined = renderer.render()
    assert _green_pixels(plain) == 0
    assert _green_pixels(lined) > 300


def test_states_are_evenly_spaced_in_point_travel(sm465_space: MotionSpace) -> None:
    reach = 170.0
    waypoints = sm465_space.from_poses(WAYPOINTS)
    states = constant_speed_states(sm465_space, waypoints, 7.0, reach)
    steps = segment_lengths(sm465_space, states, reach)
    assert np.allclose(states[[0, -1]], waypoints[[0, -1]])
    assert steps.max() <= 7.0 + 1e-9
    # Equal spacing, up to the chord/arc difference where a frame straddles a waypoint.
    assert np.ptp(steps) < 0.05 * steps.mean()
    total = segment_lengths(sm465_space, waypoints, reach).sum()
    assert len(states) == math.ceil(total / 7.0) + 1


def test_a_pure_turn_takes_time(sm465_space: MotionSpace) -> None:
    turn = sm465_space.from_poses(np.array([START, (*START[:3], 0.0, 0.0)]))
    states = constant_speed_states(sm465_space, turn, 10.0, 170.0)
    assert len(states) == math.ceil(170.0 * math.pi / 2 / 10.0) + 1
    assert constant_speed_states(sm465_space, turn[:1], 10.0, 170.0).shape == (1, 6)


def test_rotations_follow_the_axis_without_spin_at_the_pole(sm465_space: MotionSpace) -> None:
    # Through the upright pole: the axis passes +z; the frame must not flip about it.
    through = sm465_space.from_poses(np.array([(0, 0, 0, 0.3, 0.0), (0, 0, 0, 0.3, math.pi)]))
    states = constant_speed_states(sm465_space, through, 2.0, 170.0)
    _, rots = display_frames(sm465_space, states)
    assert np.allclose(rots[:, :, 2], states[:, 3:6], atol=1e-9)
    turn_per_frame = np.arccos(np.clip((np.einsum("nij,nij->n", rots[1:], rots[:-1]) - 1) / 2,
                                       -1, 1))
    axis_turn = np.arccos(np.clip(np.sum(states[1:, 3:6] * states[:-1, 3:6], axis=1), -1, 1))
    assert np.allclose(turn_per_frame, axis_turn, atol=1e-6)


def test_frame_schedule_holds_both_ends() -> None:
    assert frame_schedule(3, 2).tolist() == [0, 0, 0, 1, 2, 2, 2]


def test_qpos_puts_the_body_where_the_pose_says(model: mujoco.MjModel, sm465: Assembly,
                                                sm465_space: MotionSpace) -> None:
    states = constant_speed_states(sm465_space, sm465_space.from_poses(WAYPOINTS), 20.0, 170.0)
    pos, rots = display_frames(sm465_space, states)
    qpos = display_qpos(sm465_space, states)
    body = MovingBody.of(model, sm465.moving.name)
    # Same roll as the space's own conversion where the motion starts (off the pole).
    assert np.allclose(qpos[0], body.qpos(sm465_space, states[:1])[0], atol=1e-12)
    data = mujoco.MjData(model)
    for q, p, r in zip(qpos[::5], pos[::5], rots[::5], strict=True):
        body.place(data, q)
        mujoco.mj_kinematics(model, data)
        assert np.allclose(data.xpos[body.body_id] * 1e3, p, atol=1e-9)
        assert np.allclose(data.xmat[body.body_id].reshape(3, 3), r, atol=1e-9)


def test_gl_backend_kept_when_set(monkeypatch: pytest.MonkeyPatch) -> None:
    assert os.environ["MUJOCO_GL"].lower() == glbackend.loaded_backend()
    monkeypatch.setattr(glbackend, "probe_backend", lambda name: pytest.fail("probed"))
    assert glbackend.choose_gl_backend() == os.environ["MUJOCO_GL"]


def test_gl_backend_mismatch_with_loaded_mujoco(monkeypatch: pytest.MonkeyPatch) -> None:
    other = "osmesa" if glbackend.loaded_backend() == "egl" else "egl"
    monkeypatch.setenv("MUJOCO_GL", other)
    with pytest.raises(RenderBackendError, match="before anything imports mujoco"):
        glbackend.choose_gl_backend()
    monkeypatch.delenv("MUJOCO_GL")
    with pytest.raises(RenderBackendError, match="imported before choose_gl_backend"):
        glbackend.choose_gl_backend()


def test_probe_reports_a_broken_backend() -> None:
    assert glbackend.probe_backend(os.environ["MUJOCO_GL"]) is None
    reason = glbackend.probe_backend("no-such-backend")
    assert reason is not None and "no-such-backend" in reason


def _choose_in_fresh_process(**env: str) -> subprocess.CompletedProcess[str]:
    code = ("import os, sys; from treemission.sim.gl import choose_gl_backend\n"
            "name = choose_gl_backend(); assert 'mujoco' not in sys.modules\n"
            "print(name, os.environ['MUJOCO_GL'])")
    clean = {k: v for k, v in os.environ.items() if k not in ("MUJOCO_GL", "PYOPENGL_PLATFORM")}
    return subprocess.run([sys.executable, "-c", code], env={**clean, **env},
                          capture_output=True, text=True, timeout=120, check=False)


def test_backend_is_probed_and_exported_when_unset() -> None:
    done = _choose_in_fresh_process()
    assert done.returncode == 0, done.stderr
    name, exported = done.stdout.split()
    assert name == exported and name in glbackend.CANDIDATES


def test_no_working_backend_names_what_to_install() -> None:
    # PyOpenGL pinned to a platform neither backend accepts: both probes fail.
    done = _choose_in_fresh_process(PYOPENGL_PLATFORM="nonexistent")
    assert done.returncode != 0
    last = done.stderr.strip().splitlines()[-1]
    assert last.startswith("treemission.errors.RenderBackendError")
    assert "apt-get install libegl1 libegl-mesa0 libgl1-mesa-dri" in last and "apt-get install libosmesa6" in last


# --- any path renders; the work is bounded (issue 6) ----------------------------------------

def _orange_pixels(image: np.ndarray) -> int:
    rgb = image.astype(int)
    return int(((rgb[..., 0] > 180) & (rgb[..., 1] > 60) & (rgb[..., 1] < 170) & (rgb[..., 2] < 80)).sum())


def test_a_path_of_20000_waypoints_renders(model: mujoco.MjModel, sm465: Assembly, sm465_space: MotionSpace,
                                           tmp_path: Path) -> None:
    """More waypoints than the scene has geoms (10 000): the line is drawn decimated."""
    sample = load_path(SAMPLE).plan  # a real smoothed path (an R3xS2 path of the SM-465)
    assert sample.space == sm465_space.name
    states = sample.smoothed
    sweep = float(segment_lengths(sm465_space, states, sm465_space.reach).sum())
    dense = sm465_space.to_poses(densify(sm465_space, states, sweep / 20_500))
    assert len(dense) > 20_000
    tiny = RenderSettings(width=160, height=120, fps=10, speed=400.0, hold_seconds=0.3)
    results = [_render(p, sm465, sm465_space, tmp_path / f"{name}.mp4", tiny, model=model)
               for name, p in (("dense", sm465_space.from_poses(dense)), ("sparse", states))]
    for result in results:
        frames = np.stack(list(iio.imiter(result.mp4, plugin="FFMPEG")))
        assert frames.shape == (result.frames, 120, 160, 3)
    dense_line, sparse_line = (_orange_pixels(iio.imread(r.still)) for r in results)
    assert sparse_line > 50 and abs(dense_line - sparse_line) < 0.25 * sparse_line  # the same line


def test_decimation_keeps_the_ends_and_stays_on_the_line() -> None:
    t = np.linspace(0.0, 1.0, 20_001)
    points = np.stack([1000 * t, 200 * np.sin(6 * t), np.zeros_like(t)], axis=1)
    kept = decimate_polyline(points, 1000)
    assert len(kept) <= 1001 and np.array_equal(kept[[0, -1]], points[[0, -1]])
    originals = {tuple(p) for p in points}
    assert all(tuple(k) in originals for k in kept)  # every kept point lies on the line
    steps = np.linalg.norm(np.diff(kept, axis=0), axis=1)
    assert steps.max() < 2.5 * steps.mean()  # spread evenly along the length
    few = points[:10]
    assert np.array_equal(decimate_polyline(few, 1000), few)
    assert np.array_equal(decimate_polyline(points[[0, 0, 1, 1]], 10), points[[0, 1]])


def test_a_polyline_longer_than_the_scene_still_draws(model: mujoco.MjModel) -> None:
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    points = np.stack([np.linspace(-150, 150, 30_000), np.full(30_000, -150.0), np.full(30_000, 32.5)], axis=1)
    with mujoco.Renderer(model, 120, 160) as renderer:
        renderer.update_scene(data, "overview")
        room = renderer.scene.maxgeom - renderer.scene.ngeom
        added = add_polyline(renderer.scene, points, 3.0, (0.0, 1.0, 0.0, 1.0))
        assert 0 < added <= room and renderer.scene.ngeom <= renderer.scene.maxgeom
        assert _green_pixels(renderer.render()) > 20


def test_the_frame_count_is_known_and_budgeted_before_anything_is_made(
        model: mujoco.MjModel, sm465: Assembly, sm465_space: MotionSpace, reach: float, tmp_path: Path) -> None:
    waypoints = sm465_space.from_poses(WAYPOINTS)
    ramp, hold = SMALL.closeup_frames
    assert video_frames(_path(WAYPOINTS), sm465_space, SMALL, reach) == len(constant_speed_states(
        sm465_space, waypoints, SMALL.step_mm, reach)) + 2 * SMALL.hold_frames + 2 * ramp + hold
    assert motion_frame_count(sm465_space, waypoints[:1], 1.0, reach) == 1
    long_hold = RenderSettings(fps=10, speed=400.0, hold_seconds=60.0, closeup_seconds=0.0)
    frames = video_frames(_path(WAYPOINTS), sm465_space, long_hold, reach)
    assert frames == motion_frame_count(sm465_space, waypoints, 40.0, reach) + 1200
    with pytest.raises(InputError, match=rf"takes {frames} frames at 10 frames/s and 400 mm/s, more than the "
                                         r"budget of 100 frames"):
        check_frame_budget(_path(WAYPOINTS), sm465_space, long_hold, reach, budget=100)
    with pytest.raises(InputError, match="more than the budget of 100000 frames"):
        _render(_path(WAYPOINTS), sm465, sm465_space, tmp_path / "x.mp4",
                     RenderSettings(width=320, height=240, hold_seconds=1e300), model=model)
    assert list(tmp_path.iterdir()) == []


def test_a_path_of_another_space_is_refused(sm465: Assembly, tmp_path: Path) -> None:
    from dataclasses import replace

    from treemission.planning.plan import Plan
    from treemission.workflow import Problem, film

    source = AssemblySource(builtin="sm465")
    se3 = Problem(source, replace(sm465, moving=replace(sm465.moving, axis=None)))
    plan = Plan(source, "R3xS2", 0, _path(WAYPOINTS), _path(WAYPOINTS))
    with pytest.raises(InputError, match="planned in the R3xS2 space, but mainshaft moves in SE3"):
        film(se3, plan, FolderSink(tmp_path), SMALL)
    assert list(tmp_path.iterdir()) == []


def test_video_and_still_are_mode_0644(rendered: tuple[RenderResult, list]) -> None:
    result, _ = rendered
    assert {stat.S_IMODE(f.stat().st_mode) for f in (result.mp4, result.still)} == {0o644}


@pytest.mark.parametrize(("name", "value", "message"), [
    ("fps", 241, "render fps must be from 1 to 240, got 241"),
    ("crf", 52, "render crf must be from 0 to 51, got 52"),
    ("width", 0, "render width must be at least 2, got 0"),
])
def test_settings_messages_state_the_true_range(name: str, value: int, message: str) -> None:
    with pytest.raises(InputError, match=message):
        RenderSettings(**{name: value})


def test_an_mp4_is_written_whatever_its_name_ends_in(model: mujoco.MjModel, sm465: Assembly,
                                                    sm465_space: MotionSpace, tmp_path: Path) -> None:
    tiny = RenderSettings(width=64, height=48, fps=5, speed=2000.0, hold_seconds=0.0)
    result = _render(_path(WAYPOINTS), sm465, sm465_space, tmp_path / "video", tiny,
                          model=model)  # FFMPEG refused it before
    frames = np.stack(list(iio.imiter(result.mp4, plugin="FFMPEG", extension=".mp4")))
    assert frames.shape == (result.frames, 48, 64, 3)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["video", "video_closeup.png", "video_still.png"]


# --- any assembly, any space (issue 7) -------------------------------------------------------

TINY = RenderSettings(width=96, height=64, fps=10, speed=150.0, hold_seconds=0.3)


def _se3_path(assembly: Assembly, space: MotionSpace) -> np.ndarray:
    """start -> goal of ``assembly`` in two waypoints: 60 mm along y and a quarter turn."""
    return np.stack([space.from_placement(assembly.start), space.from_placement(assembly.goal)])


def test_an_se3_part_of_another_assembly_renders(slot: Assembly, tmp_path: Path) -> None:
    space = space_for(slot)
    assert space.name == "SE3"
    model = build_model(slot)
    path = _se3_path(slot, space)
    result = _render(path, slot, space, tmp_path / "slot.mp4", TINY, model=model)
    frames = np.stack(list(iio.imiter(result.mp4, plugin="FFMPEG"))).astype(np.float64)
    body = MovingBody.of(model, slot.moving.name)
    assert frames.shape == (result.frames, 64, 96, 3)
    assert result.frames == video_frames(path, space, TINY, body.reach)
    diffs = np.abs(np.diff(frames, axis=0)).mean(axis=(1, 2, 3))
    hold = TINY.hold_frames
    held = np.concatenate([diffs[:hold], diffs[-hold:]])
    assert held.max() < 0.5, f"hold frames differ by {held.max():.2f} grey levels"  # one frame, repeated
    # Every frame of the main motion moves (less towards the end, where the part passes behind
    # the see-through wall); the close-up is cut out of it.
    ramp, close_hold = TINY.closeup_frames
    motion = np.ones(diffs.size, dtype=bool)
    motion[:hold] = motion[-hold:] = False
    if result.closeup_index is not None:
        motion[result.closeup_index - ramp - 1:result.closeup_index + close_hold + ramp] = False
    assert diffs[motion].min() > 2 * max(held.max(), 0.05)
    assert np.abs(frames[0] - frames[-1]).mean() > 2.0
    assert iio.imread(result.still).std() > 10
    # The last frame shows the part at the goal: the SE(3) orientation as it is, no transport.
    states = constant_speed_states(space, path, TINY.step_mm, body.reach)
    assert np.allclose(display_qpos(space, states)[-1], body.qpos(space, path[-1:])[0])


def test_without_a_camera_name_the_first_camera_or_a_free_one_films(slot: Assembly, tmp_path: Path) -> None:
    bare = dataclasses.replace(slot, cameras=())
    space = space_for(bare)
    model = build_model(bare)  # the scene adds a camera of its own for an assembly without one
    assert resolve_camera(model, None) == 0 and model.ncam >= 1
    result = _render(_se3_path(bare, space), bare, space, tmp_path / "free.mp4", TINY, model=model)
    assert iio.imread(result.still).std() > 10
    # A model without any camera is filmed by a free camera that frames the whole model.
    plain = mujoco.MjModel.from_xml_string('<mujoco><worldbody><geom size="0.1"/></worldbody></mujoco>')
    free = resolve_camera(plain, None)
    assert isinstance(free, mujoco.MjvCamera) and free.distance > 0


# --- issue 9: framing, the close-up, the caption, the encoder -------------------------------------


def _project(points: np.ndarray, view: View, lookat: np.ndarray, distance: float) -> np.ndarray:
    """Picture coordinates (n, 2) as fractions of width and height from the left and top."""
    right, up, forward = view.axes
    rel = points - (lookat - distance * forward)
    z = rel @ forward
    return np.stack([0.5 + (rel @ right) / z / (2 * view.tan_x), 0.5 - (rel @ up) / z / (2 * view.tan_y)], axis=1)


def test_fit_puts_every_point_in_the_window_and_touches_it() -> None:
    rng = np.random.default_rng(0)
    points = rng.normal(0.0, [0.3, 0.1, 0.2], (200, 3)) + np.array([1.0, 2.0, 0.5])
    view = View.looking((-1.0, 0.5, -0.4), 45.0, 16 / 9)
    window = Window(0.1, 0.9, 0.2, 0.95)
    lookat, distance = fit(points, view, window)
    uv = _project(points, view, lookat, distance)
    eps = 1e-9
    assert uv[:, 0].min() >= 0.1 - eps and uv[:, 0].max() <= 0.9 + eps
    assert uv[:, 1].min() >= 0.2 - eps and uv[:, 1].max() <= 0.95 + eps
    # The least distance: the points touch both sides of the window in one direction.
    assert (np.isclose(uv[:, 0].min(), 0.1) and np.isclose(uv[:, 0].max(), 0.9)) or \
           (np.isclose(uv[:, 1].min(), 0.2) and np.isclose(uv[:, 1].max(), 0.95))


def test_the_tracking_camera_keeps_the_part_in_view_and_glides() -> None:
    static = np.array(np.meshgrid([-0.1, 0.1], [-0.1, 0.1], [0.0, 0.2])).reshape(3, -1).T
    part = np.array([[-0.02, 0, 0], [0.02, 0, 0], [0, 0, 0.15]])
    heights = np.linspace(0.05, 0.6, 80)
    moving = [part + np.array([0.0, 0.0, h]) for h in heights]
    view = View.looking((0.0, 1.0, -0.3), 45.0, 16 / 9)
    window = Window(0.05, 0.95, 0.15, 0.95)
    lookat, distance = track(static, moving, view, window, smooth_frames=12)
    for i, pts in enumerate(moving):
        uv = _project(np.vstack([static, pts]), view, lookat[i], float(distance[i]))
        assert uv.min() >= -1e-9 and uv[:, 0].max() <= 1 + 1e-9 and uv[:, 1].min() >= 0.15 - 1e-6
        assert uv[:, 1].max() <= 0.95 + 1e-6
    assert np.all(np.abs(np.diff(distance, 2)) < 0.02)  # no jumps
    assert distance[-1] > 1.5 * distance[0]  # it pulls back as the part rises


def test_the_first_frame_fills_the_picture_with_the_assembly(rendered: tuple[RenderResult, list]) -> None:
    result, _ = rendered
    first = iio.imread(result.mp4, index=0, plugin="FFMPEG").astype(np.float64)
    last = iio.imread(result.mp4, index=result.frames - 1, plugin="FFMPEG").astype(np.float64)
    # The see-through blue case and the red part: well over a third of the picture at the start.
    blue = (first[..., 2] > first[..., 0] + 40) & (first[..., 2] > 120)
    rows, cols = np.nonzero(blue)
    assert np.ptp(cols) > 0.5 * SMALL.width or np.ptp(rows) > 0.5 * SMALL.height
    red = (last[..., 0] > 120) & (last[..., 0] > 2 * last[..., 1])
    assert red.mean() > 0.003  # the part at the goal is still in view


def test_the_tightest_moment_is_found_along_the_whole_path(model: mujoco.MjModel, sm465: Assembly,
                                                           sm465_space: MotionSpace, reach: float) -> None:
    body = MovingBody.of(model, sm465.moving.name)
    waypoints = sm465_space.from_poses(WAYPOINTS)
    states = constant_speed_states(sm465_space, waypoints, 20.0, reach)
    report = clearances(sm465_space, states, model, body)
    sweep = np.linspace(0.0, sweep_length(sm465_space, waypoints, reach), states.shape[0])
    tight = find_tightest(sm465_space, waypoints, model, body, sweep, report)
    dense = verify_states(densify(sm465_space, waypoints, 0.2), sm465_space, model)
    assert tight is not None
    assert tight.clearance_mm <= report.clearance_profile.min() + 1e-9
    assert abs(tight.clearance_mm - dense.min_clearance) < 0.2
    assert tight.parts[0] == sm465.moving.name and tight.parts[1] in sm465.obstacle_names


def test_the_closeup_looks_across_the_gap_from_a_free_line_of_sight(model: mujoco.MjModel) -> None:
    data = mujoco.MjData(model)
    mujoco.mj_kinematics(model, data)
    a, b = np.array([0.0, 0.0, 0.5125]), np.array([0.0, 0.0, 0.5145])
    groups = np.array([1, 1, 1, 0, 0, 0], dtype=np.uint8)
    view, lookat, distance = closeup_view(model, data, a, b, np.array([1.0, 0.0, 0.0]), 45.0, 16 / 9, 0.024, groups)
    _, _, forward = view.axes
    assert abs(forward @ (b - a) / np.linalg.norm(b - a)) < 1e-6  # perpendicular to the gap
    assert np.allclose(lookat, (a + b) / 2) and distance == pytest.approx(0.012 / math.tan(math.radians(22.5)))


def test_the_caption_is_drawn_and_leaves_the_rest_alone() -> None:
    frame = np.full((180, 320, 3), 90, dtype=np.uint8)
    painter = Painter(320, 180)
    out = painter.draw(frame, Caption(("a", "b", "clearance 1.86 mm to block"), progress=0.5, warn=True))
    assert out.shape == frame.shape and np.any(out != frame) and np.all(frame == 90)
    assert np.all(out[80:160, 200:] == 90)  # away from the panel and the bar
    bar = out[-1]
    assert np.all(bar[:150] == bar[0]) and np.any(bar[:150] != bar[-1])  # half the bar filled


def test_video_settings_are_validated() -> None:
    for bad in ({"framing": "orbit"}, {"preset": "placebo"}, {"multisamples": 3}, {"margin": 0.4},
                {"closeup_seconds": -1.0}, {"overlay": 1}):
        with pytest.raises(InputError):
            RenderSettings(**bad)
    assert RenderSettings(closeup_seconds=0.0).closeup_frames == (0, 0)
    assert RenderSettings(fps=24, closeup_seconds=2.0).closeup_frames == (8, 32)


def test_the_fixed_camera_framing_and_no_closeup_still_render(model: mujoco.MjModel, sm465: Assembly,
                                                              sm465_space: MotionSpace, tmp_path: Path) -> None:
    plain = dataclasses.replace(SMALL, framing="camera", closeup_seconds=0.0, overlay=False, multisamples=0)
    result = _render(_path(WAYPOINTS), sm465, sm465_space, tmp_path / "plain.mp4", plain, model=model)
    assert result.closeup is None and result.closeup_index is None
    assert sorted(p.name for p in tmp_path.iterdir()) == ["plain.mp4", "plain_still.png"]
    assert model.vis.global_.offwidth == 1920  # the model handed in is not changed


def test_keyframes_come_only_at_the_start_and_at_cuts(rendered: tuple[RenderResult, list]) -> None:
    """No keyframe inside a held picture (it would re-code it and show as a jump): the
    only keyframes are the first frame and, where the encoder chooses, the cuts to and
    from the close-up."""
    import imageio_ffmpeg

    result, _ = rendered
    probe = subprocess.run([imageio_ffmpeg.get_ffmpeg_exe(), "-hide_banner", "-i", str(result.mp4), "-vf",
                            "showinfo", "-f", "null", "-"], capture_output=True, text=True, check=True)
    keys = [int(n) for n, key in re.findall(r"n:\s*(\d+).*?iskey:(\d)", probe.stderr) if key == "1"]
    ramp, hold = SMALL.closeup_frames
    assert result.closeup_index is not None
    cuts = {0, result.closeup_index - ramp, result.closeup_index + hold + ramp}
    assert keys and keys[0] == 0 and set(keys) <= cuts, keys
