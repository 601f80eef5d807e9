"""Pick a headless OpenGL backend for MuJoCo's offscreen renderer, or none at all.

MuJoCo reads ``MUJOCO_GL`` once, when ``mujoco`` is first imported, and a broken or
unknown backend makes that import itself fail. So these functions must run **before
anything in the process imports mujoco** (the CLI calls one of them first thing;
``tests/conftest.py`` calls :func:`choose_gl_backend` at import):

* :func:`choose_gl_backend` for work that renders: it probes the backend (the one
  ``MUJOCO_GL`` names, or each candidate in turn) in a short subprocess, so the current
  process never loads a backend that does not work, and fails in one line naming what
  to install.
* :func:`disable_rendering` for work that renders nothing (planning, verification):
  mujoco is then imported without any OpenGL, whatever ``MUJOCO_GL`` says.
"""

from __future__ import annotations

import os
import platform
import subprocess
import sys
from collections.abc import Mapping
from types import MappingProxyType

from ..errors import RenderBackendError

CANDIDATES: tuple[str, ...] = ("egl", "osmesa")
"""Headless backends tried, in order, when ``MUJOCO_GL`` is not set."""

INSTALL_HINTS: dict[str, str] = {
    "egl": "apt-get install libegl1 libegl-mesa0 libgl1-mesa-dri",
    "osmesa": "apt-get install libosmesa6",
}
"""What to install to make each backend work (Debian/Ubuntu)."""

_DISPLAY = {"egl": "EGL", "osmesa": "OSMesa"}
_REASON_CHARS = 120

DISABLED = "disable"
"""The ``MUJOCO_GL`` value that makes mujoco import with rendering off."""

DISABLED_VALUES: tuple[str, ...] = ("disable", "disabled", "off", "false", "0")
"""``MUJOCO_GL`` values mujoco reads as "no rendering" (mujoco.rendering.classic.gl_context)."""

_WINDOWED_VALUES: tuple[str, ...] = ("enable", "enabled", "on", "true", "1", "glfw")
_PLATFORM_VALUES: Mapping[str, tuple[str, ...]] = MappingProxyType({
    "Linux": ("glx", "egl", "osmesa"), "Windows": ("wgl",), "Darwin": ("cgl",),
})

PROBE_TIMEOUT_S = 60.0
"""Seconds one probe subprocess may take before the backend counts as broken."""

_PROBE = (
    "import mujoco\n"
    "r = mujoco.Renderer(mujoco.MjModel.from_xml_string('<mujoco/>'), 8, 8)\n"
    "r.update_scene(mujoco.MjData(r.model))\n"
    "r.render()\n"
    "r.close()\n"
)


def probe_backend(name: str, timeout: float = PROBE_TIMEOUT_S) -> str | None:
    """Try backend ``name`` in a fresh Python process that renders an 8x8 image.

    Returns None when it works, else a one-line reason (the probe's last stderr line).
    """
    env = {**os.environ, "MUJOCO_GL": name}
    try:
        done = subprocess.run(
            [sys.executable, "-c", _PROBE],
            env=env, capture_output=True, text=True, timeout=timeout, check=False,
        )
    except subprocess.TimeoutExpired:
        return f"the probe did not finish within {timeout:g} s"
    if done.returncode == 0:
        return None
    lines = [ln.strip() for ln in done.stderr.splitlines() if ln.strip()]
    reason = lines[-1] if lines else f"the probe exited with code {done.returncode}"
    return reason if len(reason) <= _REASON_CHARS else reason[: _REASON_CHARS - 3] + "..."


def loaded_backend() -> str | None:
    """The backend of the ``mujoco`` already imported in this process, or None if
    mujoco has not been imported. 'glfw' is MuJoCo's windowed default."""
    mujoco = sys.modules.get("mujoco")
    if mujoco is None:
        return None
    context = getattr(mujoco, "GLContext", None)
    module = getattr(context, "__module__", "") or ""
    tail = module.rsplit(".", 1)[-1]
    return tail if tail in ("egl", "osmesa", "glfw", "cgl") else "unavailable"


def _expected_module(requested: str) -> str:
    """The GLContext module name MuJoCo picks on Linux for a ``MUJOCO_GL`` value."""
    value = requested.strip().lower()
    if value in DISABLED_VALUES:
        return "unavailable"
    return value if value in ("egl", "osmesa") else "glfw"


def known_values(system: str | None = None) -> tuple[str, ...]:
    """The ``MUJOCO_GL`` values mujoco accepts on ``system`` (default: this one) other
    than the ones that turn rendering off; any other value makes ``import mujoco`` fail."""
    system = platform.system() if system is None else system
    return _WINDOWED_VALUES + _PLATFORM_VALUES.get(system, ())


def _headless_advice() -> str:
    """What to do instead: the headless backends and the packages each needs."""
    options = " or ".join(f"MUJOCO_GL={n} ('{INSTALL_HINTS[n]}')" for n in CANDIDATES)
    return f"set {options}, or unset MUJOCO_GL to pick a working one"


def _has_display() -> bool:
    return bool(os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY"))


def check_requested(requested: str) -> None:
    """Raise :class:`RenderBackendError` unless ``MUJOCO_GL=requested`` renders here.

    Unknown names, the values that turn rendering off, and a windowed backend without a
    display are refused without starting anything; otherwise the backend is probed in
    a subprocess. The message names the packages to install.
    """
    value = requested.strip().lower()
    if value in DISABLED_VALUES:
        raise RenderBackendError(f"MUJOCO_GL={requested} turns MuJoCo's rendering off; {_headless_advice()}")
    if value not in known_values():
        names = ", ".join(v for v in known_values() if v not in _WINDOWED_VALUES[:-1])
        raise RenderBackendError(f"MUJOCO_GL={requested} is not an OpenGL backend MuJoCo knows "
                                 f"(it takes {names}); {_headless_advice()}")
    if value in CANDIDATES:
        pinned = os.environ.get("PYOPENGL_PLATFORM", "")
        if pinned and pinned.strip().lower() != value:
            raise RenderBackendError(f"MUJOCO_GL={requested} cannot load while PYOPENGL_PLATFORM={pinned} pins "
                                     f"PyOpenGL to another platform; unset PYOPENGL_PLATFORM (or set it to {value})")
        reason = probe_backend(value)
        if reason is not None:
            raise RenderBackendError(f"MUJOCO_GL={requested}: {_DISPLAY[value]} cannot render here ({reason}); "
                                     f"run '{INSTALL_HINTS[value]}', or unset MUJOCO_GL to pick a working backend")
        return
    if not _has_display():
        raise RenderBackendError(f"MUJOCO_GL={requested} opens a window and needs a display, but neither DISPLAY "
                                 f"nor WAYLAND_DISPLAY is set; for headless rendering {_headless_advice()}")
    reason = probe_backend(value)
    if reason is not None:
        raise RenderBackendError(f"MUJOCO_GL={requested} cannot render here ({reason}); {_headless_advice()}")


def disable_rendering() -> bool:
    """Make mujoco import with OpenGL rendering turned off, for work that renders nothing.

    Sets ``MUJOCO_GL=disable`` (mujoco then skips loading any GL backend, so an unknown or
    broken ``MUJOCO_GL`` cannot break the import). Returns True if it did; False, changing
    nothing, if mujoco is already imported (its GL state is fixed by then, and work that
    renders nothing does not use it).
    """
    if "mujoco" in sys.modules:
        return False
    os.environ["MUJOCO_GL"] = DISABLED
    return True


def choose_gl_backend() -> str:
    """Make sure ``MUJOCO_GL`` names a working backend; return its name.

    If ``MUJOCO_GL`` is set it is kept: when mujoco is already imported with that
    backend nothing is checked, otherwise the value is checked (:func:`check_requested`:
    a known name that renders in a probe subprocess). If it is unset, 'egl' then
    'osmesa' are probed in subprocesses and the first that renders is written to
    ``os.environ["MUJOCO_GL"]``.

    Call this before mujoco is imported anywhere in the process. Raises
    :class:`RenderBackendError` if mujoco was already imported with another
    backend, if the requested backend cannot render, or if no candidate works (the
    message names what to install).
    """
    requested = os.environ.get("MUJOCO_GL")
    loaded = loaded_backend()
    if requested:
        if loaded is None or requested.strip().lower() in DISABLED_VALUES:
            check_requested(requested)
        elif loaded != _expected_module(requested):
            raise RenderBackendError(
                f"mujoco was imported with the '{loaded}' GL backend but MUJOCO_GL="
                f"{requested}; call choose_gl_backend() before anything imports mujoco"
            )
        return requested
    if loaded is not None:
        raise RenderBackendError(
            f"mujoco was imported before choose_gl_backend() and picked the '{loaded}' "
            "GL backend; set MUJOCO_GL=egl (or osmesa) or call choose_gl_backend() "
            "before anything imports mujoco"
        )
    reasons = []
    for name in CANDIDATES:
        reason = probe_backend(name)
        if reason is None:
            os.environ["MUJOCO_GL"] = name
            return name
        reasons.append(f"{name}: {reason}")
    hints = " or ".join(f"'{INSTALL_HINTS[n]}' for {_DISPLAY[n]}" for n in CANDIDATES)
    raise RenderBackendError(
        f"no headless OpenGL backend works ({'; '.join(reasons)}); run {hints}"
    )


__all__ = [
    "CANDIDATES",
    "DISABLED",
    "DISABLED_VALUES",
    "INSTALL_HINTS",
    "check_requested",
    "choose_gl_backend",
    "disable_rendering",
    "known_values",
    "loaded_backend",
    "probe_backend",
]
