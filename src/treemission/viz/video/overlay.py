"""Text and a progress bar drawn over video frames (Pillow, DejaVu Sans from matplotlib).

A frame's overlay is a :class:`Caption`: up to three lines in a dark, see-through panel
at the top left (a heading, the arc length so far, the live clearance) and a progress
bar along the bottom edge. Sizes follow the frame's height (720 px: 20 px text).
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import matplotlib
import numpy as np
from numpy.typing import NDArray
from PIL import Image, ImageDraw, ImageFont

Frame = NDArray[np.uint8]
"""An RGB image, (height, width, 3) uint8."""

FONT_FILE = Path(matplotlib.get_data_path()) / "fonts" / "ttf" / "DejaVuSans.ttf"
"""The overlay's typeface (shipped with matplotlib, so no system font is needed)."""
PANEL_ALPHA = 0.72
"""Opacity of the dark panel behind the text."""
TEXT_RGB = (240, 240, 240)
WARN_RGB = (255, 200, 60)
BAR_RGB = (255, 140, 30)


@dataclass(frozen=True)
class Caption:
    """What one frame shows over the picture: ``lines`` of text (the last one in the
    warning colour when ``warn``), and ``progress`` in [0, 1] for the bar (None: no bar)."""

    lines: tuple[str, ...]
    progress: float | None = None
    warn: bool = False


def text_band(height: int) -> float:
    """Fraction of the frame's height, from the top, that a three-line caption covers."""
    size = font_size(height)
    return min(0.5, (3 * 1.3 * size + 2.2 * size) / height)


def font_size(height: int) -> int:
    """Text size in pixels for a frame ``height`` pixels high (20 at 720)."""
    return max(6, round(height / 36))


class Painter:
    """Draws captions onto frames of one size (the font is loaded once)."""

    def __init__(self, width: int, height: int) -> None:
        self.width, self.height = width, height
        self.size = font_size(height)
        self.font = ImageFont.truetype(str(FONT_FILE), self.size)

    def draw(self, frame: Frame, caption: Caption) -> Frame:
        """A copy of ``frame`` (height, width, 3) with ``caption`` drawn over it."""
        out = frame.copy()
        if caption.lines:
            self._panel(out, caption)
        if caption.progress is not None:
            self._bar(out, float(np.clip(caption.progress, 0.0, 1.0)))
        return out

    def _panel(self, out: Frame, caption: Caption) -> None:
        pad, line_h = round(0.55 * self.size), round(1.3 * self.size)
        widths = [self.font.getlength(line) for line in caption.lines]
        w = min(self.width, round(max(widths) + 2 * pad))
        h = min(self.height, line_h * len(caption.lines) + 2 * pad)
        x0 = y0 = min(pad, max(self.width - w, 0))
        region = out[y0:y0 + h, x0:x0 + w].astype(np.float32)
        text = Image.new("L", (region.shape[1], region.shape[0]), 0)
        warn = Image.new("L", text.size, 0)
        for k, line in enumerate(caption.lines):
            target = warn if caption.warn and k == len(caption.lines) - 1 else text
            ImageDraw.Draw(target).text((pad, pad + k * line_h), line, font=self.font, fill=255)
        dark = region * (1.0 - PANEL_ALPHA)
        for mask, rgb in ((text, TEXT_RGB), (warn, WARN_RGB)):
            m = np.asarray(mask, dtype=np.float32)[:, :, None] / 255.0
            dark = dark * (1.0 - m) + m * np.asarray(rgb, dtype=np.float32)
        out[y0:y0 + h, x0:x0 + w] = np.clip(dark, 0, 255).astype(np.uint8)

    def _bar(self, out: Frame, progress: float) -> None:
        h = max(2, round(self.height / 120))
        out[-h:, :] = (out[-h:, :].astype(np.float32) * 0.35).astype(np.uint8)
        filled = round(progress * self.width)
        out[-h:, :filled] = BAR_RGB


__all__ = ["FONT_FILE", "Caption", "Painter", "font_size", "text_band"]
