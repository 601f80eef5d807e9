"""The ``treemission`` command line's arguments: the parser, its subcommands and the
argument types, which refuse a bad value in one line (exit code 2) while parsing."""

from __future__ import annotations

import argparse
import difflib
import math
import sys
from collections.abc import Callable, Iterable
from pathlib import Path
from typing import Any, NoReturn

from ..limits import (
    MAX_BUDGET_S,
    MAX_DRIVE_SPEED,
    MAX_FPS,
    MAX_ITERATIONS,
    MAX_SEEDS,
    MAX_SMOOTH_ATTEMPTS,
    OFFSCREEN_HEIGHT,
    OFFSCREEN_WIDTH,
)

SUBCOMMANDS = ("run", "plan", "sequence", "verify", "drive", "render", "figures", "export", "bench")


class _Parser(argparse.ArgumentParser):
    """argparse that reports a bad argument in one line and exits with code 2."""

    def error(self, message: str) -> NoReturn:
        # A typed argument may hold a line break or another control character: escaped, so
        # the message stays one line.
        message = "".join(c if c.isprintable() else repr(c)[1:-1] for c in message)
        self.exit(2, f"{self.prog}: error: {message} (see '{self.prog} --help')\n")


def unknown_command_message(word: str) -> str:
    """E.g. "unknown command 'plna' (did you mean 'plan'?); known commands: run, plan, ..."."""
    close = difflib.get_close_matches(word, SUBCOMMANDS, n=1)
    hint = f" (did you mean '{close[0]}'?)" if close else ""
    return f"unknown command '{word}'{hint}; known commands: {', '.join(SUBCOMMANDS)}"


class _TopParser(_Parser):
    """The top-level parser. :func:`main` puts ``run`` in front of arguments that do not
    start with a command; ``run`` takes no word of its own, so a bare word right after
    it is a mistyped command, and is reported as one rather than as unrecognized."""

    def parse_known_args(self, args: Iterable[str] | None = None, namespace: Any = None) -> Any:
        words = list(sys.argv[1:] if args is None else args)
        if len(words) >= 2 and words[0] == "run" and not words[1].startswith("-") and words[1] not in SUBCOMMANDS:
            self.error(unknown_command_message(words[1]))
        return super().parse_known_args(words, namespace)


def _int_range(low: int, high: int, even: bool = False) -> Callable[[str], int]:
    """An argparse type: a whole number from ``low`` to ``high`` (even, with ``even``);
    the message states exactly that range."""
    kind = f"an even whole number from {low} to {high}" if even else f"a whole number from {low} to {high}"

    def parse(text: str) -> int:
        try:
            value = int(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"expected {kind}, got '{text}'") from None
        if not low <= value <= high or (even and value % 2):
            raise argparse.ArgumentTypeError(f"must be {kind}, got {text}")
        return value

    return parse


def _number(cast: type, minimum: float | None = None, strict: bool = False,
            upper: float | None = None, at_most: float | None = None) -> Callable[[str], float]:
    """An argparse type: ``cast`` the text, demand a finite value above (``strict``) or
    at least ``minimum``, below ``upper`` and at most ``at_most``; the message says what
    was wrong."""
    kind = "a whole number" if cast is int else "a number"

    def parse(text: str) -> float | int:
        try:
            value: float | int = cast(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"expected {kind}, got '{text}'") from None
        if not math.isfinite(value):
            raise argparse.ArgumentTypeError(f"expected a finite number, got '{text}'")
        if minimum is not None and (value <= minimum if strict else value < minimum):
            bound = f"more than {minimum:g}" if strict else f"at least {minimum:g}"
            raise argparse.ArgumentTypeError(f"must be {bound}, got {text}")
        if upper is not None and value >= upper:
            raise argparse.ArgumentTypeError(f"must be below {upper:g}, got {text}")
        if at_most is not None and value > at_most:
            raise argparse.ArgumentTypeError(f"must be at most {at_most:g}, got {text}")
        return value

    return parse


def _path(text: str) -> Path:
    """An argparse type: a file or folder name, not empty."""
    if not text.strip():
        raise argparse.ArgumentTypeError("expected a file or folder name, got an empty one")
    return Path(text)


def _planner_spec(text: str) -> str:
    """An argparse type: a planner spec, ``NAME`` or ``NAME:KEY=VALUE,...`` (the name and
    the options are checked against the planners when the bench starts)."""
    if not text.strip() or text.strip().startswith(":"):
        raise argparse.ArgumentTypeError(f"expected a planner as NAME or NAME:KEY=VALUE,..., got '{text}'")
    return text.strip()


_iterations = _number(int, 1, at_most=MAX_ITERATIONS)
_seeds = _number(int, 1, at_most=MAX_SEEDS)
_attempts = _number(int, 0, at_most=MAX_SMOOTH_ATTEMPTS)
_budget = _number(float, 0.0, strict=True, at_most=MAX_BUDGET_S)
_seed = _number(int, 0, upper=2**63)
_positive_float = _number(float, 0.0, strict=True)
_speed = _number(float, 0.0, strict=True, at_most=MAX_DRIVE_SPEED)
_non_negative_float = _number(float, 0.0)
_finite = _number(float)


def _add_problem_args(p: argparse.ArgumentParser) -> None:
    g = p.add_argument_group("problem")
    g.add_argument("--assembly", default="sm465", metavar="NAME",
                   help="built-in assembly to take apart (default sm465)")
    g.add_argument("--set", action="append", default=[], metavar="KEY=VALUE", dest="settings",
                   help="a parameter of the built-in assembly, e.g. bearing_radius=26 (repeatable)")
    g.add_argument("--problem", type=_path, default=None, metavar="FILE",
                   help="a problem file instead: treemission TOML (.toml) or OMPL.app rigid-body (.cfg)")


def _add_seed_planner_args(g: argparse._ArgumentGroup, planner_help: str) -> None:
    g.add_argument("--seed", type=_seed, default=None,
                   help="seed of the random generator (default: a random one, printed and saved)")
    g.add_argument("--planner", type=_planner_spec, default=None, metavar="NAME[:KEY=VALUE,...]", help=planner_help)


def _add_plan_args(p: argparse.ArgumentParser) -> None:
    _add_problem_args(p)
    g = p.add_argument_group("planning")
    _add_seed_planner_args(g, "the planner and its options, e.g. lazy-prm:neighbours=15 (default rrt-connect; "
                              "'treemission bench --help' lists them)")
    g.add_argument("--iterations", type=_iterations, default=30_000,
                   help=f"iterations of the planner at most, up to {MAX_ITERATIONS:g} (default 30000)")
    g.add_argument("--start", type=_finite, nargs="+", metavar="N",
                   help="start pose in the space's layout: X Y Z THETA PHI (mm, rad) for a part with an axis of "
                        "symmetry, X Y Z QW QX QY QZ otherwise (default: the assembly's start; -v says why)")
    g.add_argument("--goal", type=_finite, nargs="+", metavar="N",
                   help="goal pose, as --start (default: the assembly's goal)")
    g.add_argument("--smooth-attempts", type=_attempts, default=40,
                   help="random shortcut attempts after vertex reduction (default 40; 0 leaves only the reduction)")
    g.add_argument("--resolution", type=_positive_float, default=None,
                   help="mm any point of the part may move between the first collision samples of a motion "
                        "(default: the problem's, 5 for the SM-465)")
    g.add_argument("--clearance", type=_non_negative_float, default=None,
                   help="mm the path keeps from every obstacle at every state its proof rests on, 0 allowed, at "
                        "most half the resolution (default: the problem's, 1 for the SM-465)")


def _add_output_args(p: argparse.ArgumentParser, default_dir: str = "renders") -> None:
    p.add_argument("--out-dir", type=_path, default=Path(default_dir), help=f"output folder (default {default_dir}/)")
    p.add_argument("-v", "--verbose", action="store_true", help="explain the defaults and show more detail")
    p.add_argument("-q", "--quiet", action="store_true", help="print only errors and the final summary")


def _add_render_args(p: argparse.ArgumentParser) -> None:
    g = p.add_argument_group("video")
    g.add_argument("--width", type=_int_range(2, OFFSCREEN_WIDTH, even=True), default=1280,
                   help=f"video width in pixels, even, 2 to {OFFSCREEN_WIDTH} (default 1280)")
    g.add_argument("--height", type=_int_range(2, OFFSCREEN_HEIGHT, even=True), default=720,
                   help=f"video height in pixels, even, 2 to {OFFSCREEN_HEIGHT} (default 720)")
    g.add_argument("--fps", type=_int_range(1, MAX_FPS), default=24,
                   help=f"frames per second, 1 to {MAX_FPS} (default 24)")
    g.add_argument("--camera", default=None,
                   help="camera of the model to film with (default: the assembly's first camera)")
    g.add_argument("--antialias", type=int, choices=(0, 2, 4, 8), default=4, metavar="SAMPLES",
                   help="anti-aliasing samples per pixel, 0, 2, 4 or 8 (default 4; 0 renders about 2.5 times "
                        "faster on a software renderer, with jagged edges)")


def build_parser() -> argparse.ArgumentParser:
    """The argument parser with all subcommands."""
    parser = _TopParser(prog="treemission", description=(
        "Plan how to take a rigid part out of an assembly (by default the built-in SM-465) and prove it in "
        "MuJoCo. "
        "Without a subcommand: run (plan, verify, figures, video)."))
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", parser_class=_Parser)
    run = sub.add_parser("run", help="plan, smooth, verify in MuJoCo, draw figures, render the video (default)")
    _add_plan_args(run)
    _add_output_args(run)
    run.add_argument("--no-viz", action="store_true", help="skip figures and video")
    run.add_argument("--no-verify", action="store_true", help="skip the MuJoCo replay check")
    _add_render_args(run)
    sequence = sub.add_parser("sequence", help="take every removable part out, one at a time: plan each step, verify "
                                               "it in MuJoCo, draw the precedence, film the teardown")
    _add_problem_args(sequence)
    g = sequence.add_argument_group("planning")
    _add_seed_planner_args(g, "the planner of every step (default rrt-connect:escapes=true, which tries straight "
                              "lines out first)")
    g.add_argument("--iterations", type=_iterations, default=10_000,
                   help="iterations of the planner at most, per attempt at a part (default 10000)")
    g.add_argument("--step-budget", type=_budget, default=None, metavar="SECONDS",
                   help="seconds an attempt at a part may take at most (default: the iterations alone, so the "
                        "result depends on the seed alone)")
    g.add_argument("--strategy", choices=("first", "cheapest", "random"), default="first",
                   help="which part leaves at each stage: the first that comes out in the problem's order (default), "
                        "the one with the shortest path of all, or the first in a random order")
    g.add_argument("--smooth-attempts", type=_attempts, default=40,
                   help="random shortcut attempts per step after vertex reduction (default 40)")
    _add_output_args(sequence, str(Path("renders") / "sequence"))
    sequence.add_argument("--no-viz", action="store_true", help="skip figures and videos")
    sequence.add_argument("--no-verify", action="store_true", help="skip the MuJoCo replay of the steps")
    _add_render_args(sequence)
    plan = sub.add_parser("plan", help="plan and smooth only; write path.json")
    _add_plan_args(plan)
    _add_output_args(plan)
    verify = sub.add_parser("verify", help="replay a path (or every step of a sequence file) in MuJoCo and report "
                                           "penetration and clearance")
    verify.add_argument("path_json", type=_path, metavar="PATH_JSON",
                        help="a path file, or a sequence file (its steps' reports go next to it)")
    verify.add_argument("--resolution", type=_positive_float, default=None,
                        help="mm any point of the part may move between replay frames (default 0.5, or half the "
                             "clearance the path keeps when that is less)")
    verify.add_argument("--out", type=_path, default=None,
                        help="report file (default: verification.json next to the path)")
    verify.add_argument("--backend", choices=["c", "warp"], default="c",
                        help="replay on MuJoCo's C library frame by frame (default) or on MuJoCo Warp's CPU device "
                             "in batches of worlds (optional extra 'warp')")
    drive = sub.add_parser("drive", help="play a path dynamically in MuJoCo, pulled by the driver (a mocap body welded "
                                         "to the part), and report tracking error and penetration; writes drive.json")
    drive.add_argument("--path", type=_path, default=None, metavar="PATH_JSON",
                       help="the path file to drive (default: plan one now, from the problem and planning options; "
                            "it is not written)")
    _add_plan_args(drive)
    drive.add_argument("--speed", type=_speed, default=100.0, metavar="MM_PER_S",
                       help=f"mm/s any point of the part moves at most along the commanded path, up to "
                            f"{MAX_DRIVE_SPEED:g} (default 100)")
    drive.add_argument("--out-dir", type=_path, default=None,
                       help="folder for drive.json (default: the path file's folder, or renders/ without --path)")
    drive.add_argument("-q", "--quiet", action="store_true", help="print only errors and the final summary")
    drive.add_argument("-v", "--verbose", action="store_true", help="explain the defaults and show more detail")
    render = sub.add_parser("render", help="render a path (or a sequence file's teardown) as an MP4 video and a still")
    render.add_argument("path_json", type=_path, metavar="PATH_JSON",
                        help="a path file, or a sequence file (its steps' videos and teardown.mp4 go next to it)")
    render.add_argument("--out", type=_path, default=None, help="MP4 file (default: removal.mp4 next to the path)")
    _add_render_args(render)
    figures = sub.add_parser("figures", help="draw the figures of a path")
    figures.add_argument("path_json", type=_path, metavar="PATH_JSON")
    figures.add_argument("--out-dir", type=_path, default=None, help="folder (default: next to the path)")
    export = sub.add_parser("export", help="write the MJCF model folder (Menagerie layout)")
    _add_problem_args(export)
    export.add_argument("--out-dir", type=_path, default=None,
                        help="folder (default models/NAME, NAME the assembly's)")
    export.add_argument("--no-thumbnail", action="store_true", help="do not render thumbnail.png")
    bench = sub.add_parser("bench", help="plan seeds 1..N with one or more planners (over a sweep) and report "
                                         "reliability and speed")
    _add_problem_args(bench)
    bench.add_argument("--seeds", type=_seeds, default=100,
                       help=f"runs per planner, seeds 1..N, N up to {MAX_SEEDS} (default 100)")
    bench.add_argument("--iterations", type=_iterations, default=None,
                       help="iterations at most per run, in each planner's own unit (default: the time budget alone)")
    bench.add_argument("--budget", type=_budget, default=30.0,
                       help=f"seconds of planning a run may take before it counts as failed, up to {MAX_BUDGET_S:g} "
                            "(default 30)")
    bench.add_argument("--planner", action="append", type=_planner_spec, default=None, dest="planners",
                       metavar="NAME[:KEY=VALUE,...]",
                       help="a planner to run, with its options (repeatable; runs interleave seed by seed): "
                            "rrt-connect (treemission's, the default), lazy-prm, ompl-rrt-connect (optional extra "
                            "'ompl'; options range=MM|default, checker=own|fcl, simplify=true|false), e.g. "
                            "ompl-rrt-connect:range=100,checker=fcl; treemission's planners come first, the first "
                            "of them is the reference of the ratios and the exit code")
    bench.add_argument("--sweep", default=None, metavar="NAME=V1,V2,...",
                       help="run the benchmark once per value of a --set parameter, e.g. bearing_radius=40,34,30")
    bench.add_argument("--executor", default="local", metavar="SPEC",
                       help="where runs go: local (one process per core), local:N (N up to 4 per core), serial, or "
                            "dask://HOST:PORT")
    bench.add_argument("--no-verify", action="store_true", help="do not replay the smoothed paths in MuJoCo")
    bench.add_argument("--sequence", action="store_true",
                       help="bench whole disassembly sequences instead: the problem's order against a random order, "
                            "seed by seed (--budget and --iterations then bound each attempt at a part)")
    bench.add_argument("--out-dir", type=_path, default=Path("renders") / "bench",
                       help="folder for runs.csv, summary.json and the plots (default renders/bench)")
    return parser
