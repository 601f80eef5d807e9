"""The ``treemission`` command line.

``treemission`` alone (or ``treemission run``) plans, smooths, verifies in MuJoCo, draws
the figures and renders the video for an assembly: the built-in SM-465 by default,
another built-in one with ``--assembly``/``--set``, or a problem file with ``--problem``.
The stages are also subcommands: ``plan``, ``verify``, ``drive``, ``render``, ``figures``,
``export``, ``bench`` (:mod:`.commands`; arguments in :mod:`.parser`).

Exit codes: 0 success; 1 the work failed (no path found, penetration found);
2 bad input (arguments, files, poses in collision).
"""

from __future__ import annotations

import argparse
import importlib
import sys
from collections.abc import Sequence

# Only light modules at import: main() must install its SIGINT handler before the heavy
# ones load (numpy, trimesh, fcl, mujoco are imported by main() or the commands).
from ..errors import PlanningFailedError, RenderBackendError, TreemissionError, WorkBudgetError
from .interrupt import EXIT_CODE as INTERRUPTED_EXIT_CODE
from .interrupt import InterruptGuard, forget_handled_interrupt
from .parser import SUBCOMMANDS, build_parser

_ADVICE: tuple[tuple[type[TreemissionError], str | None, str | None, str], ...] = (
    (PlanningFailedError, None, None, "try more --iterations or another --seed"),
    (RenderBackendError, "run", None, "or skip the figures and video with --no-viz"),
    (RenderBackendError, "sequence", None, "or skip the figures and videos with --no-viz"),
    (RenderBackendError, "export", None, "or export without the thumbnail (--no-thumbnail)"),
    (WorkBudgetError, "verify", "replay", "pass a larger --resolution"),
    (WorkBudgetError, "figures", "replay", "verify the path at a larger --resolution first"),
    (WorkBudgetError, "run", "replay", "or skip the replay with --no-verify"),
    (WorkBudgetError, None, "video", "lower --fps"),
)
"""What the CLI adds to a library error's message, by error type, command (None: any)
and budget (for a :class:`WorkBudgetError`): the library says what went wrong, the CLI
says which of its options to change."""


def _error_line(exc: TreemissionError, command: str | None = None) -> str:
    """The one line printed for a deliberate error: its message plus the CLI's advice."""
    budget = getattr(exc, "budget", None)
    advice = [text for kind, where, which, text in _ADVICE
              if isinstance(exc, kind) and where in (None, command) and which in (None, budget)]
    return "; ".join([f"treemission: error: {exc}", *advice])


def _renders(args: argparse.Namespace) -> bool:
    """Whether the command draws with OpenGL (MuJoCo's offscreen renderer)."""
    command: str = args.command
    if command in ("run", "sequence"):
        return not args.no_viz
    if command == "export":
        return not args.no_thumbnail
    return command == "render"


def _stage_modules(args: argparse.Namespace) -> list[str]:
    """The treemission modules the command will use, imported up front by :func:`main`
    so that an interrupt swallowed inside a third-party import is noticed before the work."""
    command = args.command
    if command == "run":
        names = ["workflow", "io.runfolder"]
        if not (args.no_verify and args.no_viz):
            names.append("sim.mjcf")
        if not args.no_verify:
            names.append("sim.replay")
        if not args.no_viz:
            names += ["viz.figures", "viz.video"]
        return [*names, "viz.report"]
    return {
        "plan": ["workflow", "io.runfolder"],
        "sequence": ["workflow.sequence", "workflow.teardown", "io.sequencefolder", "sim.mjcf", "sim.replay",
                     "viz.report", *([] if getattr(args, "no_viz", False) else ["viz.figures", "viz.video"])],
        "verify": ["io.pathfile", "workflow", "sim.replay"],
        "drive": ["io.pathfile", "io.drive", "workflow", "sim.mjcf", "sim.replay"],
        "render": ["io.pathfile", "workflow", "viz.video"],
        "figures": ["io.pathfile", "workflow", "viz.figures", "sim.mjcf", "sim.replay"],
        "export": ["sim.mjcf"],
        "bench": ["bench.campaign", "bench.report", "bench.executors",
                  *([] if getattr(args, "no_verify", False) else ["sim.mjcf", "sim.replay"])],
    }[command]


def _prepare(args: argparse.Namespace, guard: InterruptGuard) -> None:
    """Set up the process for the command before any work: the OpenGL backend (checked
    when the command renders, switched off when it does not, so verification never needs
    OpenGL), then the heavy imports, then a look for an interrupt they swallowed."""
    from ..sim.gl import choose_gl_backend, disable_rendering

    if _renders(args):
        choose_gl_backend()
    else:
        disable_rendering()
    guard.check()
    for name in _stage_modules(args):
        importlib.import_module(f"treemission.{name}")
    guard.check()


def _dispatch(args_list: list[str], guard: InterruptGuard) -> int:
    args = build_parser().parse_args(args_list)
    _prepare(args, guard)
    from .commands import COMMANDS

    code = COMMANDS[args.command](args)
    guard.check()  # an interrupt swallowed during the work still ends it with 130
    return code


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point of the ``treemission`` console script; returns the exit code.

    Deliberate errors (:class:`TreemissionError`) become one line on stderr and their
    exit code; any other exception is a bug and keeps its traceback. Ctrl-C (SIGINT) at
    any moment ends the command with exit 130 and ``treemission: interrupted``, also when
    a library swallowed the :class:`KeyboardInterrupt` (SIGTERM: 143, ``terminated``);
    files are written whole or not at all. With ``argv`` None (the console script) the
    process exits right after, so the signals are ignored once the outcome is decided.
    """
    guard = InterruptGuard().install()
    for stream in (sys.stdout, sys.stderr):  # a file name that is not valid text still prints
        reconfigure = getattr(stream, "reconfigure", None)
        if reconfigure is not None:
            reconfigure(errors="backslashreplace")
    try:
        args_list = list(sys.argv[1:] if argv is None else argv)
        if not args_list or (args_list[0] not in SUBCOMMANDS and args_list[0] not in ("-h", "--help")):
            args_list.insert(0, "run")
        error: TreemissionError | None = None
        try:
            code = _dispatch(args_list, guard)
        except KeyboardInterrupt:
            guard.disarm()
            code = INTERRUPTED_EXIT_CODE
        except TreemissionError as exc:
            guard.disarm()
            code, error = exc.exit_code, exc
        except BaseException:  # a bug, or argparse's SystemExit: it stands unless Ctrl-C caused it
            guard.disarm()
            if not guard.received:
                raise
            code = INTERRUPTED_EXIT_CODE
        guard.disarm()
        if guard.received or code == INTERRUPTED_EXIT_CODE:
            forget_handled_interrupt()  # else `python -m` may exit by SIGINT instead of 130
            print(f"treemission: {guard.outcome}", file=sys.stderr)
            return guard.exit_code
        if error is not None:
            print(_error_line(error, args_list[0]), file=sys.stderr)
        return code
    finally:
        guard.release(ignore_further=argv is None)


if __name__ == "__main__":
    sys.exit(main())
