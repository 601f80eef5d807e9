"""Progress lines: shown on a terminal, silent elsewhere."""

from __future__ import annotations

import io

from treemission.cli.progress import ProgressLine, bar


class Tty(io.StringIO):
    def isatty(self) -> bool:
        return True


def test_progress_rewrites_one_line_on_a_terminal() -> None:
    out = Tty()
    line = ProgressLine(out, interval=0.0)
    line.update("planning: iteration 250")
    line.update("planning: iteration 500")
    line.done()
    text = out.getvalue()
    assert text.count("\r") == 2 and text.endswith("iteration 500\n")


def test_progress_is_silent_when_not_a_terminal() -> None:
    out = io.StringIO()
    line = ProgressLine(out)
    line.update("x", force=True)
    line.done()
    assert out.getvalue() == ""


def test_bar() -> None:
    assert bar(0, 10, width=10) == "[..........]   0%"
    assert bar(5, 10, width=10) == "[#####.....]  50%"
    assert bar(12, 10, width=10).startswith("[##########] 100%")
