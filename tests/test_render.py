"""Offscreen rendering: real MuJoCo frames, real H.264 MP4s decoded back."""

from __future__ import annotations

import dataclasses
import math
import os
import stat
import subprocess
import sys
from pathlib import Path

import imageio.v3 as iio
import mujoco
import numpy as np
import pytest

from treemission import glbackend
from treemission.assembly.record import Assembly
from treemission.assembly.source import AssemblySource
from treemission.errors import InputError, RenderBackendError
from treemission.mjcf import build_model
from treemission.path import PathFile, load_path
from treemission.render import RenderResult, RenderSettings, render_video, still_path
from treemission.render.scene import add_polyline, decimate_polyline, resolve_camera
from treemission.render.trajectory import (
    constant_speed_states,
    display_frames,
    display_qpos,
    frame_schedule,
    motion_frame_count,
)
from treemission.render.video import check_frame_budget, video_frames
from treemission.space import MotionSpace, densify, segment_lengths, space_for
from treemission.verify.body import MovingBody

START = (80.0, 0.0, 237.5, math.pi / 2, 0.0)
WAYPOINTS = np.array([START, (40.0, 0.0, 300.0, 1.2, 0.0), (0.0, 0.0, 400.0, 0.3, 0.5)])
SMALL = RenderSettings(width=320, height=240, fps=10, speed=400.0, hold_seconds=0.3)


SAMPLE = Path(__file__).parents[1] / "renders" / "sample_path.json"


def _path(poses: np.ndarray) -> PathFile:
    return PathFile(seed=0, start=tuple(poses[0]), goal=tuple(poses[-1]), raw=poses,
                    smoothed=poses)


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
    result = render_video(_path(WAYPOINTS), sm465, sm465_space, out, SMALL, model=model,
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
    assert result.frames == math.ceil(travel / SMALL.step_mm) + 1 + 2 * SMALL.hold_frames


def test_the_part_moves_between_frames_and_holds_at_the_ends(
    rendered: tuple[RenderResult, list],
) -> None:
    result, _ = rendered
    frames = np.stack(list(iio.imiter(result.mp4, plugin="FFMPEG"))).astype(np.float64)
    diffs = np.abs(np.diff(frames, axis=0)).mean(axis=(1, 2, 3))
    hold = SMALL.hold_frames
    assert hold >= 2
    held = np.concatenate([diffs[: hold], diffs[-hold:]])
    moving = diffs[hold : -hold]
    assert held.max() < 0.5, f"hold frames differ by {held.max():.2f} grey levels"
    assert moving.min() > 5 * max(held.max(), 0.05), f"frames {moving.argmin()} do not move"


def test_still_is_the_middle_frame(rendered: tuple[RenderResult, list]) -> None:
    result, _ = rendered
    assert result.still == still_path(result.mp4) == result.mp4.with_name("removal_still.png")
    still = iio.imread(result.still)
    assert still.shape == (SMALL.height, SMALL.width, 3)
    middle = iio.imread(result.mp4, index=result.frames // 2, plugin="FFMPEG")
    assert np.abs(still.astype(float) - middle).mean() < 3.0
    assert still.std() > 10, "the still is blank"


def test_progress_counts_every_frame_and_no_temporaries_remain(
    rendered: tuple[RenderResult, list],
) -> None:
    result, calls = rendered
    assert calls == [(i, result.frames) for i in range(1, result.frames + 1)]
    assert sorted(p.name for p in result.mp4.parent.iterdir()) == [
        "removal.mp4", "removal_still.png"]


def test_interrupted_render_leaves_no_file(model: mujoco.MjModel, sm465: Assembly, sm465_space: MotionSpace,
                                           tmp_path: Path) -> None:
    def stop(done: int, total: int) -> None:
        if done == 3:
            raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        render_video(_path(WAYPOINTS), sm465, sm465_space, tmp_path / "cut.mp4", SMALL, model=model,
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
        render_video(_path(WAYPOINTS), sm465, sm465_space, tmp_path / "x.mp4",
                     RenderSettings(width=320, height=240, camera="nope"), model=model)
    assert all(name in str(info.value) for name in names)
    assert list(tmp_path.iterdir()) == []


def test_size_beyond_the_offscreen_buffer_names_the_maximum(
    model: mujoco.MjModel, sm465: Assembly, sm465_space: MotionSpace, tmp_path: Path,
) -> None:
    w, h = int(model.vis.global_.offwidth), int(model.vis.global_.offheight)
    with pytest.raises(InputError, match=f"maximum is {w}x{h}"):
        render_video(_path(WAYPOINTS), sm465, sm465_space, tmp_path / "x.mp4",
                     RenderSettings(width=w + 2, height=h), model=model)


def _green_pixels(image: np.ndarray) -> int:
    rgb = image.astype(int)
    return int(((rgb[..., 1] > 180) & (rgb[..., 0] < 80) & (rgb[..., 2] < 80)).sum())


def test_path_line_is_drawn_into_the_scene(model: mujoco.MjModel) -> None:
    # In front of the case, in the overview camera's view; the repeated point is skipped.
    points = np.array([(-150, -150, 20), (150, -150, 20), (150, -150, 20), (150, -150, 250)])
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
    code = ("import os, sys; from treemission.glbackend import choose_gl_backend\n"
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
    sample = load_path(SAMPLE)  # a real smoothed path (an R3xS2 path of the SM-465)
    assert sample.space == sm465_space.name
    states = sm465_space.from_poses(sample.smoothed)
    sweep = float(segment_lengths(sm465_space, states, sm465_space.reach).sum())
    dense = sm465_space.to_poses(densify(sm465_space, states, sweep / 20_500))
    assert len(dense) > 20_000
    tiny = RenderSettings(width=160, height=120, fps=10, speed=400.0, hold_seconds=0.3)
    results = [render_video(PathFile(seed=1, start=sample.start, goal=sample.goal, raw=p, smoothed=p),
                            sm465, sm465_space, tmp_path / f"{name}.mp4", tiny, model=model)
               for name, p in (("dense", dense), ("sparse", sample.smoothed))]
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
    points = np.stack([np.linspace(-150, 150, 30_000), np.full(30_000, -150.0), np.full(30_000, 20.0)], axis=1)
    with mujoco.Renderer(model, 120, 160) as renderer:
        renderer.update_scene(data, "overview")
        room = renderer.scene.maxgeom - renderer.scene.ngeom
        added = add_polyline(renderer.scene, points, 3.0, (0.0, 1.0, 0.0, 1.0))
        assert 0 < added <= room and renderer.scene.ngeom <= renderer.scene.maxgeom
        assert _green_pixels(renderer.render()) > 20


def test_the_frame_count_is_known_and_budgeted_before_anything_is_made(
        model: mujoco.MjModel, sm465: Assembly, sm465_space: MotionSpace, reach: float, tmp_path: Path) -> None:
    waypoints = sm465_space.from_poses(WAYPOINTS)
    assert video_frames(_path(WAYPOINTS), sm465_space, SMALL, reach) == len(constant_speed_states(
        sm465_space, waypoints, SMALL.step_mm, reach)) + 2 * SMALL.hold_frames
    assert motion_frame_count(sm465_space, waypoints[:1], 1.0, reach) == 1
    long_hold = RenderSettings(fps=10, speed=400.0, hold_seconds=60.0)
    frames = video_frames(_path(WAYPOINTS), sm465_space, long_hold, reach)
    assert frames == motion_frame_count(sm465_space, waypoints, 40.0, reach) + 1200
    with pytest.raises(InputError, match=rf"takes {frames} frames at 10 frames/s and 400 mm/s, more than the "
                                         r"budget of 100 frames"):
        check_frame_budget(_path(WAYPOINTS), sm465_space, long_hold, reach, budget=100)
    with pytest.raises(InputError, match="more than the budget of 100000 frames"):
        render_video(_path(WAYPOINTS), sm465, sm465_space, tmp_path / "x.mp4",
                     RenderSettings(width=320, height=240, hold_seconds=1e300), model=model)
    assert list(tmp_path.iterdir()) == []


def test_a_path_of_another_space_is_refused(model: mujoco.MjModel, sm465: Assembly, sm465_space: MotionSpace,
                                            tmp_path: Path) -> None:
    se3 = space_for(sm465, kind="SE3")
    with pytest.raises(InputError, match="R3xS2 path but the part moves in SE3"):
        render_video(_path(WAYPOINTS), sm465, se3, tmp_path / "x.mp4", SMALL, model=model)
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
    result = render_video(_path(WAYPOINTS), sm465, sm465_space, tmp_path / "video", tiny,
                          model=model)  # FFMPEG refused it before
    frames = np.stack(list(iio.imiter(result.mp4, plugin="FFMPEG", extension=".mp4")))
    assert frames.shape == (result.frames, 48, 64, 3)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["video", "video_still.png"]


# --- any assembly, any space (issue 7) -------------------------------------------------------

TINY = RenderSettings(width=96, height=64, fps=10, speed=150.0, hold_seconds=0.3)


def _se3_path(assembly: Assembly, space: MotionSpace) -> PathFile:
    """start -> goal of ``assembly`` in two waypoints: 60 mm along y and a quarter turn."""
    poses = space.to_poses(np.stack([space.from_placement(assembly.start), space.from_placement(assembly.goal)]))
    return PathFile(seed=0, start=tuple(poses[0]), goal=tuple(poses[-1]), raw=poses, smoothed=poses,
                    space=space.name, assembly=AssemblySource(problem=Path("slot.toml")))


def test_an_se3_part_of_another_assembly_renders(slot: Assembly, tmp_path: Path) -> None:
    space = space_for(slot)
    assert space.name == "SE3"
    model = build_model(slot)
    path = _se3_path(slot, space)
    result = render_video(path, slot, space, tmp_path / "slot.mp4", TINY, model=model)
    frames = np.stack(list(iio.imiter(result.mp4, plugin="FFMPEG"))).astype(np.float64)
    body = MovingBody.of(model, slot.moving.name)
    assert frames.shape == (result.frames, 64, 96, 3)
    assert result.frames == video_frames(path, space, TINY, body.reach)
    diffs = np.abs(np.diff(frames, axis=0)).mean(axis=(1, 2, 3))
    hold = TINY.hold_frames
    held = np.concatenate([diffs[:hold], diffs[-hold:]])
    assert held.max() < 0.5, f"hold frames differ by {held.max():.2f} grey levels"  # one frame, repeated
    # Every frame moves (less towards the end, where the part passes behind the see-through wall).
    assert diffs[hold:-hold].min() > 2 * max(held.max(), 0.05)
    assert np.abs(frames[0] - frames[-1]).mean() > 2.0
    assert iio.imread(result.still).std() > 10
    # The last frame shows the part at the goal: the SE(3) orientation as it is, no transport.
    states = constant_speed_states(space, space.from_poses(path.smoothed), TINY.step_mm, body.reach)
    assert np.allclose(display_qpos(space, states)[-1], body.qpos(space, space.from_poses(path.smoothed[-1:]))[0])


def test_without_a_camera_name_the_first_camera_or_a_free_one_films(slot: Assembly, tmp_path: Path) -> None:
    bare = dataclasses.replace(slot, cameras=())
    space = space_for(bare)
    model = build_model(bare)  # the scene adds a camera of its own for an assembly without one
    assert resolve_camera(model, None) == 0 and model.ncam >= 1
    result = render_video(_se3_path(bare, space), bare, space, tmp_path / "free.mp4", TINY, model=model)
    assert iio.imread(result.still).std() > 10
    # A model without any camera is filmed by a free camera that frames the whole model.
    plain = mujoco.MjModel.from_xml_string('<mujoco><worldbody><geom size="0.1"/></worldbody></mujoco>')
    free = resolve_camera(plain, None)
    assert isinstance(free, mujoco.MjvCamera) and free.distance > 0
