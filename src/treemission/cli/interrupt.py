"""Ctrl-C (and SIGTERM) that always ends the command, even when a library swallows it.

Python turns SIGINT into a :class:`KeyboardInterrupt` raised wherever the program
happens to be. Some third-party code catches :class:`BaseException` (trimesh wraps its
optional imports, scipy and rtree among them, in ``except BaseException``), so an
interrupt that lands there is lost and the command runs on. :class:`InterruptGuard`
records every SIGINT before raising, so the CLI can look at the record at fixed points
(after the heavy imports, before reporting success) and still end with exit 130.
SIGTERM is handled the same way (exit 143), so a killed command also unwinds through
the cleanup that removes its temporary files.

The guard is an object made by the CLI's ``main()``; nothing here is module state.
"""

from __future__ import annotations

import signal
import threading
from collections.abc import Callable
from types import FrameType
from typing import Any

Handler = Callable[[int, FrameType | None], Any] | int | signal.Handlers | None
"""What :func:`signal.getsignal` returns: a callable, SIG_DFL / SIG_IGN, or None."""

EXIT_CODE = 130
"""Exit code of an interrupted command (128 + SIGINT, what shells report)."""

SIGNALS: tuple[signal.Signals, ...] = (signal.SIGINT, signal.SIGTERM)
"""Handled: Ctrl-C, and the polite kill (``kill``, ``timeout``), so both clean up."""


class InterruptGuard:
    """Records SIGINT and SIGTERM and raises :class:`KeyboardInterrupt` for them while armed.

    Use :meth:`install` at the start, :meth:`check` at the points where a swallowed
    interrupt must still stop the work, :meth:`disarm` once the outcome is decided
    (a late signal is then only recorded, so reporting it cannot be interrupted), and
    :meth:`release` at the end. Outside the main thread (where Python allows no signal
    handlers) the guard installs nothing and records nothing.
    """

    def __init__(self) -> None:
        self.signum: int | None = None
        """The first signal that arrived while installed (whether or not it was swallowed)."""
        self._armed = True
        self._previous: dict[signal.Signals, Handler] = {}

    @property
    def received(self) -> bool:
        """True once a handled signal arrived."""
        return self.signum is not None

    @property
    def exit_code(self) -> int:
        """128 + the signal number (130 for Ctrl-C, 143 for SIGTERM)."""
        return 128 + int(self.signum if self.signum is not None else signal.SIGINT)

    @property
    def outcome(self) -> str:
        """What happened, for the one line on stderr: 'interrupted' or 'terminated'."""
        return "terminated" if self.signum == signal.SIGTERM else "interrupted"

    def install(self) -> InterruptGuard:
        """Handle :data:`SIGNALS` with this guard (main thread only); returns self."""
        if threading.current_thread() is threading.main_thread():
            for sig in SIGNALS:
                self._previous[sig] = signal.signal(sig, self._handle)
        return self

    def _handle(self, signum: int, frame: FrameType | None) -> None:
        if self.signum is None:
            self.signum = signum
        if self._armed and not _in_import_machinery(frame):
            raise KeyboardInterrupt

    def check(self) -> None:
        """Raise :class:`KeyboardInterrupt` if a signal arrived, even one swallowed since."""
        if self.received:
            raise KeyboardInterrupt

    def disarm(self) -> None:
        """From now on a signal is recorded but raises nothing."""
        self._armed = False

    def release(self, ignore_further: bool = False) -> None:
        """Stop handling the signals: put the previous handlers back, or, with
        ``ignore_further`` (the process is about to exit), ignore them from now on."""
        previous, self._previous = self._previous, {}
        for sig, handler in previous.items():
            if ignore_further:
                signal.signal(sig, signal.SIG_IGN)
            else:
                signal.signal(sig, handler if handler is not None else signal.SIG_DFL)


def _in_import_machinery(frame: FrameType | None) -> bool:
    """True when the signal arrived inside importlib's own frames (a module lock's weakref
    callback among them): an exception raised there is printed as "Exception ignored"
    with its traceback and then dropped. The signal is only recorded then; the next
    :meth:`InterruptGuard.check` ends the command."""
    return frame is not None and frame.f_code.co_filename.startswith("<frozen importlib")


def forget_handled_interrupt() -> None:
    """Clear CPython's record of a KeyboardInterrupt that ended a string ``exec``.

    When code run by ``exec(<str>)`` ends in KeyboardInterrupt (``dataclasses`` builds
    every ``__init__`` that way, so a Ctrl-C during an import often lands there), CPython
    sets a flag that ``python -m`` reads at exit to kill the process with SIGINT, even
    though the interrupt was caught and handled since: the exit code 130 would be lost.
    The flag is reset at the start of every string evaluation; evaluating an empty one
    resets it and sets nothing.
    """
    exec("", {})  # a constant, empty program


__all__ = ["EXIT_CODE", "SIGNALS", "Handler", "InterruptGuard", "forget_handled_interrupt"]
