"""The ``treemission`` command line.

``treemission`` alone (or ``treemission run``) plans, smooths, verifies in MuJoCo, draws
the figures and renders the video for the built-in SM-465 problem. The stages are also
subcommands: ``plan``, ``verify``, ``render``, ``figures``, ``export``.

Exit codes: 0 success; 1 the work failed (no path found, penetration found);
2 bad input (arguments, files, poses in collision).
"""

from __future__ import annotations

import argparse
import difflib
import importlib
import math
import sys
import time
from collections.abc import Callable, Iterable, Sequence
from pathlib import Path
from typing import TYPE_CHECKING, Any, NoReturn

# Only light modules at import: main() must install its SIGINT handler before the heavy
# ones load (numpy, trimesh, fcl, mujoco are imported by main() or the commands).
from .errors import PlanningFailedError, RenderBackendError, TreemissionError, VerificationFailedError
from .interrupt import EXIT_CODE as INTERRUPTED_EXIT_CODE
from .interrupt import InterruptGuard, forget_handled_interrupt
from .limits import MAX_ANGLE_RAD, MAX_FPS, OFFSCREEN_HEIGHT, OFFSCREEN_WIDTH

if TYPE_CHECKING:  # the stages are imported when used, so `treemission plan` stays light
    import mujoco

    from .figures import TreePair
    from .outputs import RunManifest
    from .path import PathFile
    from .pipeline import PlanOutcome
    from .problem import RemovalProblem
    from .render import RenderResult, RenderSettings
    from .replay import VerificationReport

SUBCOMMANDS = ("run", "plan", "verify", "render", "figures", "export", "bench")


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
            upper: float | None = None) -> Callable[[str], float]:
    """An argparse type: ``cast`` the text, demand a finite value above (``strict``) or
    at least ``minimum`` and below ``upper``; the message says what was wrong."""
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
        return value

    return parse


def _path(text: str) -> Path:
    """An argparse type: a file or folder name, not empty."""
    if not text.strip():
        raise argparse.ArgumentTypeError("expected a file or folder name, got an empty one")
    return Path(text)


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
    p.add_argument("--out-dir", type=_path, default=Path(default_dir), help=f"output folder (default {default_dir}/)")
    p.add_argument("-v", "--verbose", action="store_true", help="explain the defaults and show more detail")
    p.add_argument("-q", "--quiet", action="store_true", help="print only errors and the final summary")


def _add_render_args(p: argparse.ArgumentParser) -> None:
    g = p.add_argument_group("video")
    g.add_argument("--width", type=_int_range(2, OFFSCREEN_WIDTH, even=True), default=1280,
                   help=f"video width in pixels, even, 2 to {OFFSCREEN_WIDTH} (default 1280)")
    g.add_argument("--height", type=_int_range(2, OFFSCREEN_HEIGHT, even=True), default=720,
                   help=f"video height in pixels, even, 2 to {OFFSCREEN_HEIGHT} (default 720)")
    g.add_argument("--fps", type=_int_range(1, MAX_FPS), default=30,
                   help=f"frames per second, 1 to {MAX_FPS} (default 30)")
    g.add_argument("--camera", default="overview", help="camera of the model to film with (default overview)")


def build_parser() -> argparse.ArgumentParser:
    """The argument parser with all subcommands."""
    parser = _TopParser(prog="treemission", description=(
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
    verify.add_argument("path_json", type=_path, metavar="PATH_JSON")
    verify.add_argument("--resolution", type=_positive_float, default=0.5,
                        help="mm any shaft point may move between replay frames (default 0.5)")
    verify.add_argument("--out", type=_path, default=None,
                        help="report file (default: verification.json next to the path)")
    render = sub.add_parser("render", help="render a path as an MP4 video and a still")
    render.add_argument("path_json", type=_path, metavar="PATH_JSON")
    render.add_argument("--out", type=_path, default=None, help="MP4 file (default: removal.mp4 next to the path)")
    _add_render_args(render)
    figures = sub.add_parser("figures", help="draw the figures of a path")
    figures.add_argument("path_json", type=_path, metavar="PATH_JSON")
    figures.add_argument("--out-dir", type=_path, default=None, help="folder (default: next to the path)")
    export = sub.add_parser("export", help="write the MJCF model folder (Menagerie layout)")
    export.add_argument("--out-dir", type=_path, default=Path("models/sm465"), help="folder (default models/sm465)")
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
    for option, pose in (("--start", start), ("--goal", goal)):
        worst = max(abs(pose[3]), abs(pose[4]))
        if worst > MAX_ANGLE_RAD:  # the path file could not hold it (treemission.path)
            from .errors import InputError

            raise InputError(f"{option} has an angle of {worst:g} rad; THETA and PHI must lie within "
                             f"+-{MAX_ANGLE_RAD:g} rad")
    if args.verbose and not args.start:
        print(START_REASON.format(lift=START_LIFT))
    return RemovalProblem(start=start, goal=goal)


def check_manifest_slot(folder: Path) -> None:
    """:func:`treemission.outputs.check_manifest_slot`, imported when used."""
    from .outputs import check_manifest_slot as check

    check(folder)


def _check_outputs(option: str, folder: Path | None = None, files: Sequence[Path] = (),
                   inputs: Sequence[Path] = ()) -> None:
    """Check every output location of a command before its work starts
    (:mod:`treemission.outputs`); the library says what is wrong, this adds the option."""
    from .errors import InputError
    from .outputs import check_file, check_folder

    try:
        if folder is not None:
            check_folder(folder)
        for file in files:
            check_file(file, inputs)
    except InputError as exc:
        raise InputError(f"{exc}; choose another {option}") from None


def _advise(check: Callable[[], object], advice: str) -> None:
    """Run a library check; an :class:`InputError` it raises gets ``advice`` appended."""
    from .errors import InputError

    try:
        check()
    except InputError as exc:
        raise InputError(f"{exc}; {advice}") from None


PATH_FILE = "path.json"
VERIFICATION_FILE = "verification.json"
VIDEO_FILE = "removal.mp4"
MANIFEST_NAME = "manifest.json"
"""The manifest's file name (:data:`treemission.outputs.MANIFEST_FILE`, spelled here so
that this module stays light to import)."""
RUN_RESOLUTION = 0.5
"""mm: the replay resolution of ``run`` (``verify --resolution`` for other values)."""


def _planned(args: argparse.Namespace) -> PlanOutcome:
    """Plan and smooth for ``plan``/``run``: the work, after every check has passed."""
    from .collision import CollisionSettings
    from .pipeline import PlanSettings, plan_removal
    from .planner import PlannerSettings
    from .progress import ProgressLine
    from .smoothing import SmoothingSettings

    problem = _problem(args)
    import numpy as np

    from .collision import MIN_RESOLUTION, check_resolution, max_resolution
    from .geometry import Transmission

    seed = args.seed if args.seed is not None else int(np.random.SeedSequence().generate_state(1)[0])
    advice = f"pass a --resolution from {MIN_RESOLUTION:g} to {max_resolution(Transmission()):g} mm"
    _advise(lambda: CollisionSettings(resolution=args.resolution, fine_margin=min(1.0, args.resolution / 2)), advice)
    _advise(lambda: check_resolution(args.resolution, Transmission()), advice)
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
    return outcome


def _write_path(outcome: PlanOutcome, out_dir: Path) -> tuple[RunManifest, PathFile]:
    """Start this run's output set in ``out_dir`` (the previous run's files go, see
    :class:`treemission.outputs.RunManifest`) and write its ``path.json`` first. Returns
    the manifest and the path as written (knowing its file and hash)."""
    from dataclasses import replace

    from .outputs import RunManifest, sha256_file
    from .path import save_path

    manifest = RunManifest(out_dir, PATH_FILE, outcome.path.seed)
    manifest.begin()
    target = save_path(outcome.path, out_dir / PATH_FILE)
    manifest.add(target)
    return manifest, replace(outcome.path, source=target, sha256=sha256_file(target))


def _plan_summary(path: PathFile) -> str:
    """The final line of ``plan``, printed even with ``-q``."""
    s = path.stats
    return (f"path: {path.source} (seed {path.seed}, {s.get('smoothed_waypoints', len(path.smoothed))} waypoints, "
            f"{s.get('smoothed_length_mm', float('nan')):.0f} mm)")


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
    write_report(report, out, path_file)
    return report


def _render_settings(args: argparse.Namespace) -> RenderSettings:
    from .render import RenderSettings

    return RenderSettings(width=args.width, height=args.height, fps=args.fps, camera=args.camera)


def _check_video(model: mujoco.MjModel, settings: RenderSettings) -> None:
    """The camera and the size against the model that will film, before any work."""
    from .render.scene import camera_id, check_image_size

    _advise(lambda: camera_id(model, settings.camera), "choose one with --camera")
    _advise(lambda: check_image_size(model, settings.width, settings.height), "lower --width/--height")


def _check_video_frames(path_file: PathFile, settings: RenderSettings, model: mujoco.MjModel) -> None:
    from .mjcf import body_reach_mm
    from .render.video import check_frame_budget

    _advise(lambda: check_frame_budget(path_file, settings, body_reach_mm(model)), "lower --fps")


def _check_replay_frames(path_file: PathFile, resolution: float, model: mujoco.MjModel) -> None:
    from .replay import ReplaySettings, check_budget

    _advise(lambda: check_budget(path_file, ReplaySettings(resolution=resolution), model),
            "pass a larger --resolution")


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
    out_dir: Path = args.out_dir
    files = [PATH_FILE, MANIFEST_NAME]
    settings = None
    if not args.no_verify:
        files.append(VERIFICATION_FILE)
    if not args.no_viz:
        from .figures import figure_files
        from .glbackend import choose_gl_backend
        from .render import still_path

        choose_gl_backend()
        settings = _render_settings(args)  # bad video settings fail now, not after planning
        files += [*figure_files(trees=True), VIDEO_FILE, still_path(Path(VIDEO_FILE)).name]
    _check_outputs("--out-dir", out_dir, [out_dir / name for name in files])
    _advise(lambda: check_manifest_slot(out_dir), "choose another --out-dir")
    model = None
    if not (args.no_verify and args.no_viz):
        from .mjcf import build_model

        model = build_model()  # one compiled model for the replay and the video
    if settings is not None and model is not None:
        _check_video(model, settings)
    outcome = _planned(args)
    if model is not None and not args.no_verify:
        _check_replay_frames(outcome.path, RUN_RESOLUTION, model)
    if model is not None and settings is not None:
        _check_video_frames(outcome.path, settings, model)
    manifest, path_file = _write_path(outcome, out_dir)
    _say(args, f"path: {path_file.source}")
    verdict = "MuJoCo check skipped (--no-verify)"
    report = None
    if not args.no_verify:
        report = _verify(path_file, RUN_RESOLUTION, out_dir / VERIFICATION_FILE, args.quiet, model)
        manifest.add(out_dir / VERIFICATION_FILE)
        verdict = report.summary_line()
        _say(args, f"verification: {out_dir / VERIFICATION_FILE}")
    if not args.no_viz:
        trees = (outcome.search.start_tree, outcome.search.goal_tree)
        for f in _figures(path_file, out_dir, trees):
            manifest.add(f)
            _say(args, f"figure: {f}")
        video = _render(path_file, args, out_dir / VIDEO_FILE, model)
        manifest.add(video.mp4)
        manifest.add(video.still)
        _say(args, f"video: {video.mp4} ({video.frames} frames, {video.size_bytes / 1e6:.1f} MB); still: {video.still}")
    _say(args, f"manifest: {manifest.finish()}")
    print(f"{verdict} ({time.perf_counter() - t0:.1f} s in all)")
    if report is not None and not report.ok:
        raise VerificationFailedError(report.failure_message())
    return 0


def _cmd_plan(args: argparse.Namespace) -> int:
    out_dir: Path = args.out_dir
    _check_outputs("--out-dir", out_dir, [out_dir / PATH_FILE, out_dir / MANIFEST_NAME])
    _advise(lambda: check_manifest_slot(out_dir), "choose another --out-dir")
    outcome = _planned(args)
    manifest, path_file = _write_path(outcome, out_dir)
    manifest.finish()
    print(_plan_summary(path_file), flush=True)  # the final summary, also with -q
    return 0


def _cmd_verify(args: argparse.Namespace) -> int:
    from .mjcf import build_model
    from .outputs import update_manifest
    from .path import load_path

    path_file = load_path(args.path_json)
    out = args.out or args.path_json.with_name(VERIFICATION_FILE)
    _check_outputs("--out", files=[out], inputs=[args.path_json])
    model = build_model()
    _check_replay_frames(path_file, args.resolution, model)
    report = _verify(path_file, args.resolution, out, quiet=False, model=model)
    update_manifest([out], path_file.sha256 or "")
    print(f"{report.summary_line()}; report: {out}")
    if not report.ok:
        raise VerificationFailedError(report.failure_message())
    return 0


def _cmd_render(args: argparse.Namespace) -> int:
    from .glbackend import choose_gl_backend

    choose_gl_backend()
    from .mjcf import build_model
    from .outputs import update_manifest
    from .path import load_path
    from .render import still_path

    settings = _render_settings(args)
    path_file = load_path(args.path_json)
    out = args.out or args.path_json.with_name(VIDEO_FILE)
    _check_outputs("--out", files=[out], inputs=[args.path_json])
    _check_outputs("--out", files=[still_path(out)], inputs=[args.path_json])
    model = build_model()
    _check_video(model, settings)
    _check_video_frames(path_file, settings, model)
    video = _render(path_file, args, out, model)
    update_manifest([video.mp4, video.still], path_file.sha256 or "")
    print(f"video: {video.mp4} ({video.frames} frames, {video.seconds:.1f} s long, {video.size_bytes / 1e6:.2f} MB; "
          f"rendered in {video.wall_seconds:.1f} s, {video.fps_achieved:.1f} frames/s); still: {video.still}")
    return 0


def _cmd_figures(args: argparse.Namespace) -> int:
    from .figures import figure_files
    from .outputs import update_manifest
    from .path import load_path

    path_file = load_path(args.path_json)
    out_dir = args.out_dir or args.path_json.parent
    _check_outputs("--out-dir", out_dir, [out_dir / name for name in figure_files(trees=False)],
                   inputs=[args.path_json])
    written = _figures(path_file, out_dir)
    update_manifest(written, path_file.sha256 or "")
    for f in written:
        print(f"figure: {f}")
    return 0


def _cmd_export(args: argparse.Namespace) -> int:
    from .mjcf.export import check_export_folder

    _advise(lambda: check_export_folder(args.out_dir), "choose another --out-dir")
    if not args.no_thumbnail:
        from .glbackend import choose_gl_backend

        choose_gl_backend()
    from .mjcf import export_model

    t0 = time.perf_counter()
    files = export_model(args.out_dir, thumbnail=not args.no_thumbnail)
    print(f"model: {len(files)} files in {args.out_dir} ({time.perf_counter() - t0:.1f} s)")
    return 0


def _cmd_bench(args: argparse.Namespace) -> int:
    """Exit 0 when every seed found a path (and, with --verify, MuJoCo found no
    penetration along any); otherwise 1, after the summary, naming the seeds."""
    from .bench import run_bench, summary
    from .pipeline import PlanSettings
    from .planner import PlannerSettings

    settings = PlanSettings(planner=PlannerSettings(max_iterations=args.iterations))
    rows = run_bench(range(1, args.seeds + 1), settings, report=lambda r: print(
        f"seed {r.seed:3d}: {'ok    ' if r.success else 'FAILED'} plan {r.plan_seconds * 1e3:7.1f} ms, "
        f"smooth {r.smooth_seconds * 1e3:7.1f} ms, {r.checks:5d} checks, {r.fcl_queries:5d} FCL queries, "
        f"{r.smoothed_length:6.0f} mm", flush=True), verify=args.verify)
    print(summary(rows), flush=True)
    failed = [r.seed for r in rows if not r.success]
    penetrating = [r.seed for r in rows if r.verify_frames and r.penetrating_contacts]
    problems = []
    if failed:
        problems.append(f"{len(failed)} of {len(rows)} seeds found no path in {args.iterations} iterations "
                        f"(seeds {_seed_list(failed)}; more --iterations may help)")
    if penetrating:
        problems.append(f"{len(penetrating)} paths penetrate in MuJoCo (seeds {_seed_list(penetrating)})")
    if problems:
        raise TreemissionError("bench: " + "; ".join(problems))
    return 0


def _seed_list(seeds: list[int], shown: int = 10) -> str:
    """E.g. '3, 7, 12' or '1, 2, ..., 10 and 5 more'."""
    text = ", ".join(str(s) for s in seeds[:shown])
    return text + (f" and {len(seeds) - shown} more" if len(seeds) > shown else "")


_COMMANDS = {"run": _cmd_run, "plan": _cmd_plan, "verify": _cmd_verify, "render": _cmd_render,
             "figures": _cmd_figures, "export": _cmd_export,
             "bench": _cmd_bench}


_ADVICE: tuple[tuple[type[TreemissionError], str | None, str], ...] = (
    (PlanningFailedError, None, "try more --iterations or another --seed"),
    (RenderBackendError, "run", "or skip the figures and video with --no-viz"),
    (RenderBackendError, "export", "or export without the thumbnail (--no-thumbnail)"),
)
"""What the CLI adds to a library error's message, by error type and command (None: any):
the library says what went wrong, the CLI says which of its options to change."""


def _error_line(exc: TreemissionError, command: str | None = None) -> str:
    """The one line printed for a deliberate error: its message plus the CLI's advice."""
    advice = [text for kind, where, text in _ADVICE
              if isinstance(exc, kind) and where in (None, command)]
    return "; ".join([f"treemission: error: {exc}", *advice])


def _renders(args: argparse.Namespace) -> bool:
    """Whether the command draws with OpenGL (MuJoCo's offscreen renderer)."""
    command: str = args.command
    if command == "run":
        return not args.no_viz
    if command == "export":
        return not args.no_thumbnail
    return command == "render"


def _stage_modules(args: argparse.Namespace) -> list[str]:
    """The treemission modules the command will use, imported up front by :func:`main`
    so that an interrupt swallowed inside a third-party import is noticed before the work."""
    command = args.command
    if command == "run":
        names = ["pipeline", "path"]
        if not (args.no_verify and args.no_viz):
            names.append("mjcf")
        if not args.no_verify:
            names.append("replay")
        if not args.no_viz:
            names += ["figures", "render"]
        return names
    return {
        "plan": ["pipeline", "path"],
        "verify": ["path", "replay"],
        "render": ["path", "render"],
        "figures": ["path", "figures"],
        "export": ["mjcf"],
        "bench": ["bench", *(["mjcf", "replay"] if getattr(args, "verify", False) else [])],
    }[command]


def _prepare(args: argparse.Namespace, guard: InterruptGuard) -> None:
    """Set up the process for the command before any work: the OpenGL backend (checked
    when the command renders, switched off when it does not, so verification never needs
    OpenGL), then the heavy imports, then a look for an interrupt they swallowed."""
    from .glbackend import choose_gl_backend, disable_rendering

    if _renders(args):
        choose_gl_backend()
    else:
        disable_rendering()
    guard.check()
    for name in _stage_modules(args):
        importlib.import_module(f"{__package__}.{name}")
    guard.check()


def _dispatch(args_list: list[str], guard: InterruptGuard) -> int:
    args = build_parser().parse_args(args_list)
    _prepare(args, guard)
    code = _COMMANDS[args.command](args)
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
