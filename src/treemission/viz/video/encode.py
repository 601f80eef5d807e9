"""Writing frames to H.264 MP4 and a still to PNG.

Both write to the temporary file a sink (:class:`treemission.files.Sink`) hands out,
which the sink renames into place only when it is complete, so an interrupted render
leaves no partial MP4 or PNG under the target name.
"""

from __future__ import annotations

import os
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from pathlib import Path

import imageio.v2 as imageio
import imageio.v3 as iio
import numpy as np
from numpy.typing import NDArray

Frame = NDArray[np.uint8]
"""An RGB image, (height, width, 3) uint8."""


@contextmanager
def mp4_writer(target: Path, fps: int, crf: int, keyint: int = 250,
               preset: str = "medium") -> Iterator[Callable[[Frame], None]]:
    """Context giving a function that appends one frame to the MP4 written to ``target``
    (a sink's temporary file: the sink makes it appear whole or not at all).

    H.264 (libx264), yuv420p, constant rate factor ``crf``, libx264 ``preset``; frame
    sizes must be even. ``keyint``: most frames between keyframes (pass at least the
    video's length for a single one: a keyframe inside a held picture re-codes it and
    shows as a jump in its noise). Browsers play it (``+faststart``: the index first).
    """
    target = Path(target)
    # FFMPEG goes by the extension: write an .mp4 beside the target and rename it.
    out = target if target.suffix.lower() == ".mp4" else target.with_name(target.name + ".mp4")
    writer = imageio.get_writer(
        out, format="FFMPEG", mode="I", fps=fps, codec="libx264", quality=None,
        pixelformat="yuv420p", macro_block_size=2, ffmpeg_log_level="error",
        output_params=["-crf", str(crf), "-preset", preset, "-g", str(max(int(keyint), 1)),
                       "-movflags", "+faststart"],
    )
    try:
        try:
            yield writer.append_data
        finally:
            writer.close()
        if out != target:
            os.replace(out, target)
    finally:
        if out != target:
            out.unlink(missing_ok=True)


def write_png(image: Frame, target: Path) -> Path:
    """Write an RGB image (h, w, 3) uint8 to ``target`` as PNG (a sink's temporary file)."""
    iio.imwrite(Path(target), image, extension=".png")
    return Path(target)
