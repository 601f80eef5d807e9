"""Progress lines on a terminal: one line rewritten in place, nothing when not a TTY."""

from __future__ import annotations

import sys
import time
from typing import TextIO


class ProgressLine:
    """Rewrites one status line on ``stream`` at most every ``interval`` seconds.

    Silent when the stream is not a terminal (logs and CI stay clean).
    """

    def __init__(self, stream: TextIO | None = None, interval: float = 0.1,
                 enabled: bool | None = None) -> None:
        self.stream = stream or sys.stderr
        self.enabled = self.stream.isatty() if enabled is None else enabled
        self.interval = interval
        self._last = 0.0
        self._shown = False

    def update(self, text: str, force: bool = False) -> None:
        """Show ``text`` unless the previous update was under ``interval`` ago."""
        if not self.enabled:
            return
        now = time.monotonic()
        if not force and now - self._last < self.interval:
            return
        self._last = now
        self.stream.write("\r\x1b[2K" + text)
        self.stream.flush()
        self._shown = True

    def done(self) -> None:
        """End the line so later output starts on a fresh one."""
        if self.enabled and self._shown:
            self.stream.write("\n")
            self.stream.flush()
            self._shown = False


def bar(done: int, total: int, width: int = 28) -> str:
    """A text progress bar like ``[#######.....]  42%``."""
    frac = 0.0 if total <= 0 else min(1.0, done / total)
    full = round(frac * width)
    return f"[{'#' * full}{'.' * (width - full)}] {frac * 100:3.0f}%"
