"""Writing frames to H.264 MP4 and a still to PNG, never leaving half a file behind.

Both write to a hidden temporary file in the target folder and rename it at the end,
so an interrupted render leaves no partial MP4 or PNG under the target name.
"""

from __future__ import annotations

import os
import tempfile
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from pathlib import Path

import imageio.v2 as imageio
import imageio.v3 as iio
import numpy as np
from numpy.typing import NDArray

Frame = NDArray[np.uint8]
"""An RGB image, (height, width, 3) uint8."""


def _temporary_sibling(target: Path, suffix: str) -> Path:
    target.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{target.stem}.", suffix=f".partial{suffix}",
                               dir=target.parent)
    os.fchmod(fd, 0o644)  # mkstemp makes 0600; a video is for others to watch
    os.close(fd)
    return Path(tmp)


@contextmanager
def mp4_writer(target: Path, fps: int, crf: int) -> Iterator[Callable[[Frame], None]]:
    """Context giving a function that appends one frame; on a clean exit the video is
    renamed to ``target``, on an exception the temporary file is removed.

    H.264 (libx264), yuv420p, constant rate factor ``crf``; frame sizes must be even.
    """
    target = Path(target)
    tmp = _temporary_sibling(target, ".mp4")
    try:
        writer = imageio.get_writer(
            tmp, format="FFMPEG", mode="I", fps=fps, codec="libx264", quality=None,
            pixelformat="yuv420p", macro_block_size=2, ffmpeg_log_level="error",
            output_params=["-crf", str(crf), "-movflags", "+faststart"],
        )
        try:
            yield writer.append_data
        finally:
            writer.close()
        os.replace(tmp, target)
    finally:
        tmp.unlink(missing_ok=True)


def write_png(image: Frame, target: Path) -> Path:
    """Write an RGB image (h, w, 3) uint8 to ``target`` as PNG, atomically."""
    target = Path(target)
    tmp = _temporary_sibling(target, ".png")
    try:
        iio.imwrite(tmp, image, extension=".png")
        os.replace(tmp, target)
    finally:
        tmp.unlink(missing_ok=True)
    return target
