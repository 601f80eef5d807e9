"""One video of a whole disassembly: each step's video (:func:`~.video.render_video`,
the parts still in place in its scene, those taken out gone) after a title card that
names the step, joined into one MP4 through a sink."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import imageio.v3 as iio
import numpy as np

from ...files import Sink
from .encode import mp4_writer
from .overlay import Caption, Painter, text_band

TITLE_DIM = 0.45
"""Brightness of the still behind a title card."""
TITLE_BAND_DIM = 0.05
"""Further brightness of the caption band behind the title (the step's own first caption
stays there otherwise)."""


@dataclass(frozen=True)
class Chapter:
    """One step of the teardown video: its MP4 (a file in the sink's folder) and the
    title card's lines."""

    mp4: Path
    title: tuple[str, ...]


def _title_card(painter: Painter, frame: np.ndarray, title: tuple[str, ...]) -> np.ndarray:
    """``frame`` dimmed, its caption band (where the step's own caption is) darkened to
    black, with ``title`` over it."""
    card = frame.astype(np.float32) * TITLE_DIM
    band = int(np.ceil(text_band(frame.shape[0]) * frame.shape[0]))
    card[:band] *= TITLE_BAND_DIM
    return painter.draw(card.astype(np.uint8), Caption(title))


def join_chapters(sink: Sink, name: str, chapters: Sequence[Chapter], fps: int, crf: int,
                  title_seconds: float = 1.5) -> int:
    """Write ``name`` through ``sink``: for each chapter a title card (its first frame,
    dimmed, with its title) for ``title_seconds``, then its frames. Every chapter must
    have the same picture size. Returns the frames written."""
    hold = max(1, round(title_seconds * fps))
    written = 0
    with sink.open(name) as tmp, mp4_writer(tmp, fps, crf, keyint=10 * fps) as append:
        painter: Painter | None = None
        for chapter in chapters:
            first = True
            for frame in iio.imiter(chapter.mp4, plugin="FFMPEG"):
                image = np.asarray(frame, dtype=np.uint8)
                if first:
                    painter = painter or Painter(image.shape[1], image.shape[0])
                    if (painter.width, painter.height) != (image.shape[1], image.shape[0]):
                        raise ValueError(f"{chapter.mp4.name} is {image.shape[1]} x {image.shape[0]} px, the "
                                         f"teardown video {painter.width} x {painter.height}")
                    card = _title_card(painter, image, chapter.title)
                    for _ in range(hold):
                        append(card)
                    written += hold
                    first = False
                append(image)
                written += 1
    return written


__all__ = ["Chapter", "join_chapters"]
