"""Pick a headless OpenGL backend for MuJoCo's offscreen renderer.

MuJoCo reads ``MUJOCO_GL`` once, when ``mujoco`` is first imported, and a broken
backend can make that import itself fail. So :func:`choose_gl_backend` must run
**before anything in the process imports mujoco** (the CLI calls it first thing;
``tests/conftest.py`` calls it at import). It probes each candidate in a short
subprocess, so the current process never loads a backend that does not work.
"""

from __future__ import annotations

import os
import subprocess
import sys

from .errors import RenderBackendError

CANDIDATES: tuple[str, ...] = ("egl", "osmesa")
"""Headless backends tried, in order, when ``MUJOCO_GL`` is not set."""

INSTALL_HINTS: dict[str, str] = {
    "egl": "apt-get install libegl1 libegl-mesa0 libgl1-mesa-dri",
    "osmesa": "apt-get install libosmesa6",
}
"""What to install to make each backend work (Debian/Ubuntu)."""

_DISPLAY = {"egl": "EGL", "osmesa": "OSMesa"}
_REASON_CHARS = 120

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
    return value if value in ("egl", "osmesa") else "glfw"


def choose_gl_backend() -> str:
    """Make sure ``MUJOCO_GL`` names a working headless backend; return its name.

    If ``MUJOCO_GL`` is set it is kept as is (no probing, so this is cheap).
    Otherwise 'egl' then 'osmesa' are probed in subprocesses and the first that
    renders is written to ``os.environ["MUJOCO_GL"]``.

    Call this before mujoco is imported anywhere in the process. Raises
    :class:`RenderBackendError` if mujoco was already imported with another
    backend, or if no candidate works (the message names what to install).
    """
    requested = os.environ.get("MUJOCO_GL")
    loaded = loaded_backend()
    if requested:
        if loaded is not None and loaded != _expected_module(requested):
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


__all__ = ["CANDIDATES", "INSTALL_HINTS", "choose_gl_backend", "loaded_backend", "probe_backend"]
