"""Writing frames to H.264 MP4 and a still to PNG, never leaving half a file behind.

Both go through :func:`treemission.files.atomic_file`: a hidden temporary file in the
target folder renamed at the end, so an interrupted render leaves no partial MP4 or PNG
under the target name.
"""

from __future__ import annotations

from collections.abc import Callable, Iterator
from contextlib import contextmanager
from pathlib import Path

import imageio.v2 as imageio
import imageio.v3 as iio
import numpy as np
from numpy.typing import NDArray

from ...files import atomic_file

Frame = NDArray[np.uint8]
"""An RGB image, (height, width, 3) uint8."""


@contextmanager
def mp4_writer(target: Path, fps: int, crf: int, keyint: int = 250,
               preset: str = "medium") -> Iterator[Callable[[Frame], None]]:
    """Context giving a function that appends one frame; on a clean exit the video is
    renamed to ``target``, on an exception the temporary file is removed.

    H.264 (libx264), yuv420p, constant rate factor ``crf``, libx264 ``preset``; frame
    sizes must be even. ``keyint``: most frames between keyframes (pass at least the
    video's length for a single one: a keyframe inside a held picture re-codes it and
    shows as a jump in its noise). Browsers play it (``+faststart``: the index first).
    """
    with atomic_file(Path(target), suffix=".mp4") as tmp:  # an MP4 whatever the name says
        writer = imageio.get_writer(
            tmp, format="FFMPEG", mode="I", fps=fps, codec="libx264", quality=None,
            pixelformat="yuv420p", macro_block_size=2, ffmpeg_log_level="error",
            output_params=["-crf", str(crf), "-preset", preset, "-g", str(max(int(keyint), 1)),
                           "-movflags", "+faststart"],
        )
        try:
            yield writer.append_data
        finally:
            writer.close()


def write_png(image: Frame, target: Path) -> Path:
    """Write an RGB image (h, w, 3) uint8 to ``target`` as PNG, atomically."""
    target = Path(target)
    with atomic_file(target) as tmp:
        iio.imwrite(tmp, image, extension=".png")
    return target
