"""MUJOCO_GL through the real CLI: commands that render nothing never need OpenGL; those
that render refuse an unusable backend in one line naming the packages to install."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest

from treemission.errors import RenderBackendError
from treemission.io.pathfile import load_path
from treemission.sim import gl as glbackend

EGL_PACKAGES = glbackend.INSTALL_HINTS["egl"]
OSMESA_PACKAGES = glbackend.INSTALL_HINTS["osmesa"]

BROKEN_GL: dict[str, dict[str, str]] = {
    "unknown name": {"MUJOCO_GL": "nosuch"},
    "osmesa, as this machine has it": {"MUJOCO_GL": "osmesa"},
    "osmesa with PyOpenGL pinned to egl": {"MUJOCO_GL": "osmesa", "PYOPENGL_PLATFORM": "egl"},
    "egl with PyOpenGL pinned to osmesa": {"MUJOCO_GL": "egl", "PYOPENGL_PLATFORM": "osmesa"},
    "glfw without a display": {"MUJOCO_GL": "glfw"},
    "rendering off": {"MUJOCO_GL": "disable"},
}
"""Environments in which MuJoCo cannot render (OSMesa as installed may work: see below)."""

_DISPLAY_VARS = ("MUJOCO_GL", "PYOPENGL_PLATFORM", "DISPLAY", "WAYLAND_DISPLAY")


def run_cli(*args: str, env: dict[str, str]) -> subprocess.CompletedProcess[str]:
    """The real CLI in a fresh process, with no display and ``env`` on top."""
    clean = {k: v for k, v in os.environ.items() if k not in _DISPLAY_VARS}
    return subprocess.run([sys.executable, "-m", "treemission.cli", *args], env={**clean, **env},
                          capture_output=True, text=True, timeout=300, check=False)


@pytest.fixture(scope="module")
def path_json(tmp_path_factory: pytest.TempPathFactory) -> Path:
    out = tmp_path_factory.mktemp("plan")
    done = run_cli("plan", "--seed", "1", "--out-dir", str(out), "-q", env={"MUJOCO_GL": "nosuch"})
    assert done.returncode == 0, done.stderr
    return out / "path.json"


@pytest.mark.slow
@pytest.mark.parametrize("case", list(BROKEN_GL))
def test_verify_needs_no_opengl(case: str, path_json: Path, tmp_path: Path) -> None:
    before = path_json.read_bytes()
    done = run_cli("verify", str(path_json), "--out", str(tmp_path / "v.json"), env=BROKEN_GL[case])
    assert done.returncode == 0, done.stderr
    assert "0 penetrating contacts" in done.stdout and "Traceback" not in done.stderr
    assert (tmp_path / "v.json").stat().st_size > 0 and path_json.read_bytes() == before


def _osmesa_works() -> bool:
    clean = {k: v for k, v in os.environ.items() if k != "PYOPENGL_PLATFORM"}
    done = subprocess.run([sys.executable, "-c", "from treemission.sim.gl import probe_backend as p; "
                           "print(p('osmesa') is None)"], env=clean, capture_output=True, text=True,
                          timeout=120, check=False)
    return done.stdout.strip() == "True"


def _assert_one_line_install_message(done: subprocess.CompletedProcess[str], *packages: str) -> None:
    assert done.returncode == 2, done.stderr
    lines = done.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("treemission: error: MUJOCO_GL="), done.stderr
    for p in packages:
        assert p in lines[0]
    for developer_advice in ("choose_gl_backend", "Traceback"):
        assert developer_advice not in lines[0]


@pytest.mark.parametrize("case", list(BROKEN_GL))
def test_render_refuses_an_unusable_backend_in_one_line(case: str, path_json: Path, tmp_path: Path) -> None:
    env = BROKEN_GL[case]
    if case == "osmesa, as this machine has it" and _osmesa_works():
        pytest.skip("libOSMesa is installed here, so MUJOCO_GL=osmesa renders")
    out = tmp_path / "v.mp4"
    done = run_cli("render", str(path_json), "--out", str(out), "--width", "64", "--height", "48", env=env)
    if "PYOPENGL_PLATFORM" in env:
        named: tuple[str, ...] = ("unset PYOPENGL_PLATFORM",)
    else:
        named = {"osmesa": (OSMESA_PACKAGES,), "egl": (EGL_PACKAGES,)}.get(env["MUJOCO_GL"],
                                                                            (EGL_PACKAGES, OSMESA_PACKAGES))
    _assert_one_line_install_message(done, *named)
    assert list(tmp_path.iterdir()) == []
    if case == "glfw without a display":
        assert "display" in done.stderr


@pytest.mark.slow
def test_run_refuses_before_planning_and_run_without_video_needs_no_opengl(tmp_path: Path) -> None:
    done = run_cli("run", "--seed", "1", "--out-dir", str(tmp_path / "a"), env={"MUJOCO_GL": "nosuch"})
    _assert_one_line_install_message(done, EGL_PACKAGES, OSMESA_PACKAGES, "--no-viz")
    assert not (tmp_path / "a").exists()
    done = run_cli("run", "--seed", "1", "--no-viz", "--out-dir", str(tmp_path / "b"), env={"MUJOCO_GL": "nosuch"})
    assert done.returncode == 0, done.stderr
    assert "0 penetrating contacts" in done.stdout
    load_path(tmp_path / "b" / "path.json")


@pytest.mark.slow
def test_export_needs_opengl_only_for_the_thumbnail(tmp_path: Path) -> None:
    done = run_cli("export", "--out-dir", str(tmp_path / "a"), env={"MUJOCO_GL": "nosuch"})
    _assert_one_line_install_message(done, EGL_PACKAGES, OSMESA_PACKAGES, "--no-thumbnail")
    assert not (tmp_path / "a").exists()
    done = run_cli("export", "--no-thumbnail", "--out-dir", str(tmp_path / "b"), env={"MUJOCO_GL": "nosuch"})
    assert done.returncode == 0, done.stderr
    assert (tmp_path / "b" / "scene.xml").exists()


def test_known_values_follow_mujoco() -> None:
    linux = glbackend.known_values("Linux")
    assert {"egl", "osmesa", "glfw", "glx"} <= set(linux)
    assert "cgl" in glbackend.known_values("Darwin") and "egl" not in glbackend.known_values("Darwin")
    assert not set(linux) & set(glbackend.DISABLED_VALUES)


def test_a_disabled_backend_is_refused_even_when_mujoco_is_loaded(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv("MUJOCO_GL", "disable")
    with pytest.raises(RenderBackendError, match="turns MuJoCo's rendering off"):
        glbackend.choose_gl_backend()


def test_disable_rendering_leaves_an_imported_mujoco_alone() -> None:
    assert "mujoco" in sys.modules  # conftest imports it
    before = os.environ["MUJOCO_GL"]
    assert glbackend.disable_rendering() is False
    assert os.environ["MUJOCO_GL"] == before


def test_disable_rendering_makes_mujoco_import_without_opengl() -> None:
    code = ("import os, sys; from treemission.sim.gl import disable_rendering, loaded_backend\n"
            "assert disable_rendering(); import mujoco\n"
            "print(os.environ['MUJOCO_GL'], loaded_backend())")
    clean = {k: v for k, v in os.environ.items() if k not in _DISPLAY_VARS}
    done = subprocess.run([sys.executable, "-c", code], env={**clean, "MUJOCO_GL": "nosuch"},
                          capture_output=True, text=True, timeout=120, check=False)
    assert done.returncode == 0, done.stderr
    assert done.stdout.split() == [glbackend.DISABLED, "unavailable"]
