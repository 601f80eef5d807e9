"""Progress lines on a terminal: one line rewritten in place, nothing when not a TTY."""

from __future__ import annotations

import sys
import time
from collections.abc import Callable
from typing import Any, TextIO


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


def bench_progress(total: int) -> Callable[[int, Any], None]:
    """Progress of a benchmark: a bar on a terminal, else a line every tenth of the runs."""
    line = ProgressLine()
    start = time.perf_counter()
    state = {"done": 0, "solved": 0, "said": 0}

    def report(index: int, row: Any) -> None:
        state["done"] += 1
        state["solved"] += bool(row.success)
        done = state["done"]
        elapsed = time.perf_counter() - start
        left = elapsed / done * (total - done)
        text = f"{done}/{total} runs, {state['solved']} solved, {duration(left)} left"
        if line.enabled:
            line.update(f"bench {bar(done, total)} {text}", force=done == total)
            if done == total:
                line.done()
        elif done == total or done * 10 // total > state["said"]:
            state["said"] = done * 10 // total
            print(f"bench: {text}", flush=True)

    return report


def duration(seconds: float) -> str:
    """E.g. '42 s', '3 min', '1.5 h'."""
    if seconds < 90:
        return f"{seconds:.0f} s"
    if seconds < 5400:
        return f"{seconds / 60:.0f} min"
    return f"{seconds / 3600:.1f} h"
