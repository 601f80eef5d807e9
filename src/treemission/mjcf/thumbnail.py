"""Offscreen render of the model folder's ``thumbnail.png``."""

from __future__ import annotations

from pathlib import Path

import imageio.v3 as iio
import mujoco

from ..errors import RenderBackendError
from ..outputs import atomic_file
from .spec import KEY_ASSEMBLED

THUMBNAIL_FILE = "thumbnail.png"
THUMBNAIL_SIZE = (640, 480)
"""Width and height in pixels."""
THUMBNAIL_CAMERA = "overview"


def render_thumbnail(model: mujoco.MjModel, target: Path, camera: str = THUMBNAIL_CAMERA) -> Path:
    """Render the ``assembled`` keyframe from ``camera`` and write a PNG to ``target``.

    Raises :class:`RenderBackendError` when no offscreen OpenGL context can be made.
    """
    data = mujoco.MjData(model)
    mujoco.mj_resetDataKeyframe(model, data, model.key(KEY_ASSEMBLED).id)
    mujoco.mj_forward(model, data)
    width, height = THUMBNAIL_SIZE
    try:
        renderer = mujoco.Renderer(model, height=height, width=width)
    except (RuntimeError, ImportError, OSError, mujoco.FatalError) as exc:
        raise RenderBackendError(
            f"cannot open an offscreen OpenGL context for the thumbnail ({exc}); call "
            "treemission.glbackend.choose_gl_backend() before mujoco is imported (or set "
            "MUJOCO_GL=egl), or export without the thumbnail") from exc
    with renderer:
        renderer.update_scene(data, camera=camera)
        image = renderer.render()
    with atomic_file(Path(target)) as tmp:
        iio.imwrite(tmp, image, extension=".png")
    return Path(target)
