"""The ``treemission`` command line.

``treemission`` alone (or ``treemission run``) plans, smooths, verifies in MuJoCo, draws
the figures and renders the video for the built-in SM-465 problem. The stages are also
subcommands: ``plan``, ``verify``, ``render``, ``figures``, ``export``.

Exit codes: 0 success; 1 the work failed (no path found, penetration found);
2 bad input (arguments, files, poses in collision).
"""

from __future__ import annotations

import argparse
import math
import sys
import time
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import TYPE_CHECKING, NoReturn

import numpy as np

from .errors import InputError, TreemissionError, VerificationFailedError

if TYPE_CHECKING:  # the stages are imported when used, so `treemission plan` stays light
    import mujoco

    from .figures import TreePair
    from .path import PathFile
    from .pipeline import PlanOutcome
    from .problem import RemovalProblem
    from .render import RenderResult, RenderSettings
    from .replay import VerificationReport

SUBCOMMANDS = ("run", "plan", "verify", "render", "figures", "export", "bench")


class _Parser(argparse.ArgumentParser):
    """argparse that reports a bad argument in one line and exits with code 2."""

    def error(self, message: str) -> NoReturn:
        self.exit(2, f"{self.prog}: error: {message} (see '{self.prog} --help')\n")


def _number(cast: type, minimum: float | None = None, strict: bool = False,
            upper: float | None = None) -> Callable[[str], float]:
    """An argparse type: ``cast`` the text, demand a finite value above (``strict``) or
    at least ``minimum`` and below ``upper``; the message says what was wrong."""
    kind = "a whole number" if cast is int else "a number"

    def parse(text: str) -> float | int:
        try:
            value = cast(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"expected {kind}, got '{text}'") from None
        if not math.isfinite(value):
            raise argparse.ArgumentTypeError(f"expected a finite number, got '{text}'")
        if minimum is not None and (value <= minimum if strict else value < minimum):
            bound = f"more than {minimum:g}" if strict else f"at least {minimum:g}"
            raise argparse.ArgumentTypeError(f"must be {bound}, got {text}")
        if upper is not None and value >= upper:
            raise argparse.ArgumentTypeError(f"must be below {upper:g}, got {text}")
        return value

    return parse


_count = _number(int, 1)
_non_negative = _number(int, 0)
_seed = _number(int, 0, upper=2**63)
_positive_float = _number(float, 0.0, strict=True)
_finite = _number(float)


def _add_plan_args(p: argparse.ArgumentParser) -> None:
    g = p.add_argument_group("planning")
    g.add_argument("--seed", type=_seed, default=None,
                   help="seed of the random generator (default: a random one, printed and saved)")
    g.add_argument("--iterations", type=_count, default=30_000, help="RRT-Connect iterations at most (default 30000)")
    g.add_argument("--start", type=_finite, nargs=5, metavar=("X", "Y", "Z", "THETA", "PHI"),
                   help="start pose, mm and rad (default: assembled pose lifted 10 mm: 80 0 237.5 1.5708 0)")
    g.add_argument("--goal", type=_finite, nargs=5, metavar=("X", "Y", "Z", "THETA", "PHI"),
                   help="goal pose, mm and rad (default: upright above the open top: 0 0 500 0 0)")
    g.add_argument("--smooth-attempts", type=_non_negative, default=200,
                   help="shortcut attempts when smoothing (default 200; 0 turns smoothing off)")
    g.add_argument("--resolution", type=_positive_float, default=5.0,
                   help="mm any shaft point may move between collision samples (default 5)")


def _add_output_args(p: argparse.ArgumentParser, default_dir: str = "renders") -> None:
    p.add_argument("--out-dir", type=Path, default=Path(default_dir), help=f"output folder (default {default_dir}/)")
    p.add_argument("-v", "--verbose", action="store_true", help="explain the defaults and show more detail")
    p.add_argument("-q", "--quiet", action="store_true", help="print only errors and the final summary")


def _add_render_args(p: argparse.ArgumentParser) -> None:
    g = p.add_argument_group("video")
    g.add_argument("--width", type=_count, default=1280, help="video width in pixels (default 1280)")
    g.add_argument("--height", type=_count, default=720, help="video height in pixels (default 720)")
    g.add_argument("--fps", type=_count, default=30, help="frames per second (default 30)")
    g.add_argument("--camera", default="overview", help="camera of the model to film with (default overview)")


def build_parser() -> argparse.ArgumentParser:
    """The argument parser with all subcommands."""
    parser = _Parser(prog="treemission", description=(
        "Plan the removal of the SM-465 mainshaft and prove it in MuJoCo. "
        "Without a subcommand: run (plan, verify, figures, video)."))
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", parser_class=_Parser)
    run = sub.add_parser("run", help="plan, smooth, verify in MuJoCo, draw figures, render the video (default)")
    _add_plan_args(run)
    _add_output_args(run)
    run.add_argument("--no-viz", action="store_true", help="skip figures and video")
    run.add_argument("--no-verify", action="store_true", help="skip the MuJoCo replay check")
    _add_render_args(run)
    plan = sub.add_parser("plan", help="plan and smooth only; write path.json")
    _add_plan_args(plan)
    _add_output_args(plan)
    verify = sub.add_parser("verify", help="replay a path in MuJoCo and report penetration and clearance")
    verify.add_argument("path_json", type=Path, metavar="PATH_JSON")
    verify.add_argument("--resolution", type=_positive_float, default=0.5,
                        help="mm any shaft point may move between replay frames (default 0.5)")
    verify.add_argument("--out", type=Path, default=None,
                        help="report file (default: verification.json next to the path)")
    render = sub.add_parser("render", help="render a path as an MP4 video and a still")
    render.add_argument("path_json", type=Path, metavar="PATH_JSON")
    render.add_argument("--out", type=Path, default=None, help="MP4 file (default: removal.mp4 next to the path)")
    _add_render_args(render)
    figures = sub.add_parser("figures", help="draw the figures of a path")
    figures.add_argument("path_json", type=Path, metavar="PATH_JSON")
    figures.add_argument("--out-dir", type=Path, default=None, help="folder (default: next to the path)")
    export = sub.add_parser("export", help="write the MJCF model folder (Menagerie layout)")
    export.add_argument("--out-dir", type=Path, default=Path("models/sm465"), help="folder (default models/sm465)")
    export.add_argument("--no-thumbnail", action="store_true", help="do not render thumbnail.png")
    bench = sub.add_parser("bench", help="plan seeds 1..N and print success rate, times and checks")
    bench.add_argument("--seeds", type=_count, default=20, help="how many seeds, from 1 (default 20)")
    bench.add_argument("--iterations", type=_count, default=30_000, help="RRT-Connect iterations at most")
    bench.add_argument("--verify", action="store_true", help="also replay each path in MuJoCo")
    return parser


def _say(args: argparse.Namespace, text: str) -> None:
    if not getattr(args, "quiet", False):
        print(text, flush=True)


def _problem(args: argparse.Namespace) -> RemovalProblem:
    from .problem import (
        START_LIFT,
        START_REASON,
        RemovalProblem,
        default_goal,
        default_start,
        parse_pose,
    )

    start = parse_pose(args.start, "--start") if args.start else default_start()
    goal = parse_pose(args.goal, "--goal") if args.goal else default_goal()
    if args.verbose and not args.start:
        print(START_REASON.format(lift=START_LIFT))
    return RemovalProblem(start=start, goal=goal)


def _plan(args: argparse.Namespace) -> PlanOutcome:
    from .collision import CollisionSettings
    from .path import save_path
    from .pipeline import PlanSettings, plan_removal
    from .planner import PlannerSettings
    from .progress import ProgressLine
    from .smoothing import SmoothingSettings

    problem = _problem(args)
    seed = args.seed if args.seed is not None else int(np.random.SeedSequence().generate_state(1)[0])
    settings = PlanSettings(
        planner=PlannerSettings(max_iterations=args.iterations),
        collision=CollisionSettings(resolution=args.resolution, fine_margin=min(1.0, args.resolution / 2)),
        smoothing=SmoothingSettings(attempts=args.smooth_attempts),
    )
    _say(args, f"seed {seed}")
    line = ProgressLine(enabled=None if not args.quiet else False)

    def progress(k: int, n_start: int, n_goal: int) -> None:
        line.update(f"planning: iteration {k}/{args.iterations}, trees {n_start} + {n_goal} nodes")

    try:
        outcome = plan_removal(problem, seed, settings, progress=progress)
    finally:
        line.done()
    s = outcome.path.stats
    _say(args, (f"path found: {s['iterations']} iterations, {s['plan_collision_checks']} collision checks, "
                f"{s['plan_seconds'] * 1e3:.0f} ms; smoothed {s['raw_waypoints']} -> {s['smoothed_waypoints']} "
                f"waypoints, {s['raw_length_mm']:.0f} -> {s['smoothed_length_mm']:.0f} mm "
                f"in {s['smooth_seconds'] * 1e3:.0f} ms"))
    target = save_path(outcome.path, args.out_dir / "path.json")
    _say(args, f"path: {target}")
    return outcome


def _verify(path_file: PathFile, resolution: float, out: Path, quiet: bool,
            model: mujoco.MjModel | None = None) -> VerificationReport:
    from .progress import ProgressLine, bar
    from .replay import ReplaySettings, verify_path, write_report

    line = ProgressLine(enabled=None if not quiet else False)
    try:
        report = verify_path(path_file, ReplaySettings(resolution=resolution), model=model,
                             progress=lambda i, n: line.update(f"verifying {bar(i, n)} frame {i}/{n}"))
    finally:
        line.done()
    write_report(report, out)
    return report


def _render_settings(args: argparse.Namespace) -> RenderSettings:
    from .render import RenderSettings

    return RenderSettings(width=args.width, height=args.height, fps=args.fps, camera=args.camera)


def _render(path_file: PathFile, args: argparse.Namespace, out: Path,
            model: mujoco.MjModel | None = None) -> RenderResult:
    from .progress import ProgressLine, bar
    from .render import render_video

    settings = _render_settings(args)
    line = ProgressLine(enabled=None if not getattr(args, "quiet", False) else False)
    try:
        return render_video(path_file, out, settings, model=model,
                            progress=lambda i, n: line.update(f"rendering {bar(i, n)} frame {i}/{n}"))
    finally:
        line.done()


def _figures(path_file: PathFile, out_dir: Path, trees: TreePair | None = None) -> list[Path]:
    from .figures import draw_figures

    return draw_figures(out_dir, path_file, trees=trees)


def _cmd_run(args: argparse.Namespace) -> int:
    t0 = time.perf_counter()
    if not args.no_viz:
        from .glbackend import choose_gl_backend

        choose_gl_backend()
        _render_settings(args)  # bad video settings fail now, not after planning
    outcome = _plan(args)
    verdict = "MuJoCo check skipped (--no-verify)"
    report = None
    model = None
    if not (args.no_verify and args.no_viz):
        from .mjcf import build_model

        model = build_model()  # one compiled model for the replay and the video
    if not args.no_verify:
        report = _verify(outcome.path, 0.5, args.out_dir / "verification.json", args.quiet, model)
        verdict = report.summary_line()
        _say(args, f"verification: {args.out_dir / 'verification.json'}")
    if not args.no_viz:
        trees = (outcome.search.start_tree, outcome.search.goal_tree)
        for f in _figures(outcome.path, args.out_dir, trees):
            _say(args, f"figure: {f}")
        video = _render(outcome.path, args, args.out_dir / "removal.mp4", model)
        _say(args, f"video: {video.mp4} ({video.frames} frames, {video.size_bytes / 1e6:.1f} MB); still: {video.still}")
    print(f"{verdict} ({time.perf_counter() - t0:.1f} s in all)")
    if report is not None and not report.ok:
        raise VerificationFailedError(report.failure_message())
    return 0


def _cmd_plan(args: argparse.Namespace) -> int:
    _plan(args)
    return 0


def _cmd_verify(args: argparse.Namespace) -> int:
    from .path import load_path

    path_file = load_path(args.path_json)
    out = args.out or args.path_json.with_name("verification.json")
    report = _verify(path_file, args.resolution, out, quiet=False)
    print(f"{report.summary_line()}; report: {out}")
    if not report.ok:
        raise VerificationFailedError(report.failure_message())
    return 0


def _cmd_render(args: argparse.Namespace) -> int:
    from .glbackend import choose_gl_backend
    from .path import load_path

    choose_gl_backend()
    path_file = load_path(args.path_json)
    out = args.out or args.path_json.with_name("removal.mp4")
    video = _render(path_file, args, out)
    print(f"video: {video.mp4} ({video.frames} frames, {video.seconds:.1f} s long, {video.size_bytes / 1e6:.2f} MB; "
          f"rendered in {video.wall_seconds:.1f} s, {video.fps_achieved:.1f} frames/s); still: {video.still}")
    return 0


def _cmd_figures(args: argparse.Namespace) -> int:
    from .path import load_path

    path_file = load_path(args.path_json)
    for f in _figures(path_file, args.out_dir or args.path_json.parent):
        print(f"figure: {f}")
    return 0


def _cmd_export(args: argparse.Namespace) -> int:
    if not args.no_thumbnail:
        from .glbackend import choose_gl_backend

        choose_gl_backend()
    from .mjcf import export_model

    t0 = time.perf_counter()
    files = export_model(args.out_dir, thumbnail=not args.no_thumbnail)
    print(f"model: {len(files)} files in {args.out_dir} ({time.perf_counter() - t0:.1f} s)")
    return 0


def _cmd_bench(args: argparse.Namespace) -> int:
    from .bench import run_bench, summary
    from .pipeline import PlanSettings
    from .planner import PlannerSettings

    settings = PlanSettings(planner=PlannerSettings(max_iterations=args.iterations))
    rows = run_bench(range(1, args.seeds + 1), settings, report=lambda r: print(
        f"seed {r.seed:3d}: {'ok    ' if r.success else 'FAILED'} plan {r.plan_seconds * 1e3:7.1f} ms, "
        f"smooth {r.smooth_seconds * 1e3:7.1f} ms, {r.checks:5d} checks, {r.fcl_queries:5d} FCL queries, "
        f"{r.smoothed_length:6.0f} mm", flush=True), verify=args.verify)
    print(summary(rows))
    return 0


_COMMANDS = {"run": _cmd_run, "plan": _cmd_plan, "verify": _cmd_verify, "render": _cmd_render,
             "figures": _cmd_figures, "export": _cmd_export,
             "bench": _cmd_bench}


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point of the ``treemission`` console script; returns the exit code."""
    args_list = list(sys.argv[1:] if argv is None else argv)
    if not args_list or (args_list[0] not in SUBCOMMANDS and args_list[0] not in ("-h", "--help")):
        args_list.insert(0, "run")
    args = build_parser().parse_args(args_list)
    try:
        return _COMMANDS[args.command](args)
    except TreemissionError as exc:
        print(f"treemission: error: {exc}", file=sys.stderr)
        return exc.exit_code
    except ValueError as exc:  # settings rejected by a dataclass check
        print(f"treemission: error: {exc}", file=sys.stderr)
        return InputError.exit_code
    except KeyboardInterrupt:
        print("treemission: interrupted", file=sys.stderr)
        return 130


if __name__ == "__main__":
    sys.exit(main())
