"""Offscreen render of the model folder's ``thumbnail.png``."""

from __future__ import annotations

from pathlib import Path

import imageio.v3 as iio
import mujoco

from ...errors import ModelError, RenderBackendError
from ...files import atomic_file

THUMBNAIL_FILE = "thumbnail.png"
"""What exports before the thumbnail was named after the model called it (an export
replaces it)."""
THUMBNAIL_SIZE = (640, 480)
"""Width and height in pixels."""
THUMBNAIL_KEY = "start"
"""The keyframe the thumbnail shows, when the model has it (else qpos0, which is the start too)."""


def thumbnail_file(model_name: str) -> str:
    """The thumbnail's file name, named after the model as Menagerie's: ``{model_name}.png``."""
    return f"{model_name}.png"


def render_thumbnail(model: mujoco.MjModel, target: Path, camera: str, keyframe: str = THUMBNAIL_KEY) -> Path:
    """Render ``keyframe`` (qpos0 if the model has no such keyframe) from the model's
    camera ``camera`` and write a PNG to ``target``.

    Raises :class:`RenderBackendError` when no offscreen OpenGL context can be made and
    :class:`ModelError` when the model has no camera ``camera``.
    """
    if mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_CAMERA, camera) < 0:
        raise ModelError(f"the model has no camera {camera!r} to render the thumbnail from")
    data = mujoco.MjData(model)
    key = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_KEY, keyframe)
    if key >= 0:
        mujoco.mj_resetDataKeyframe(model, data, key)
    mujoco.mj_forward(model, data)
    width, height = THUMBNAIL_SIZE
    try:
        renderer = mujoco.Renderer(model, height=height, width=width)
    except (RuntimeError, ImportError, OSError, mujoco.FatalError) as exc:
        raise RenderBackendError(
            f"cannot open an offscreen OpenGL context for the thumbnail ({exc}); call "
            "treemission.sim.gl.choose_gl_backend() before mujoco is imported (or set "
            "MUJOCO_GL=egl), or export without the thumbnail") from exc
    with renderer:
        renderer.update_scene(data, camera=camera)
        image = renderer.render()
    with atomic_file(Path(target)) as tmp:
        iio.imwrite(tmp, image, extension=".png")
    return Path(target)


__all__ = ["THUMBNAIL_FILE", "THUMBNAIL_KEY", "THUMBNAIL_SIZE", "render_thumbnail", "thumbnail_file"]
