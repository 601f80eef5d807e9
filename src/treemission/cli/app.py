"""The ``treemission`` command line.

``treemission`` alone (or ``treemission run``) plans, smooths, verifies in MuJoCo, draws
the figures and renders the video for an assembly: the built-in SM-465 by default,
another built-in one with ``--assembly``/``--set``, or a problem file with ``--problem``.
The stages are also subcommands: ``plan``, ``verify``, ``render``, ``figures``,
``export``, ``bench``.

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
from functools import partial
from pathlib import Path
from typing import TYPE_CHECKING, Any, NoReturn, TypeVar

# Only light modules at import: main() must install its SIGINT handler before the heavy
# ones load (numpy, trimesh, fcl, mujoco are imported by main() or the commands).
from ..errors import PlanningFailedError, RenderBackendError, TreemissionError, VerificationFailedError
from ..limits import MAX_ANGLE_RAD, MAX_FPS, OFFSCREEN_HEIGHT, OFFSCREEN_WIDTH
from .interrupt import EXIT_CODE as INTERRUPTED_EXIT_CODE
from .interrupt import InterruptGuard, forget_handled_interrupt

T = TypeVar("T")

if TYPE_CHECKING:  # the stages are imported when used, so `treemission plan` stays light
    import mujoco

    from ..assemblies.source import AssemblySource
    from ..io.manifest import RunManifest
    from ..io.pathfile import PathFile
    from ..model.assembly import Assembly
    from ..sim.replay import VerificationReport
    from ..spaces import MotionSpace
    from ..viz.figures import TreePair
    from ..viz.video import RenderResult, RenderSettings
    from ..workflow.plan import PlanOutcome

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


def _range_list(text: str) -> tuple[float | None, ...]:
    """An argparse type: OMPL ranges as ``default,100`` (mm)."""
    out: list[float | None] = []
    for item in text.split(","):
        item = item.strip()
        if item == "default":
            out.append(None)
            continue
        try:
            value = float(item)
        except ValueError:
            raise argparse.ArgumentTypeError(f"expected numbers of mm or 'default', got '{item}'") from None
        if not (math.isfinite(value) and value > 0):
            raise argparse.ArgumentTypeError(f"a range must be a positive number of mm, got '{item}'")
        out.append(value)
    return tuple(out)


def _checker_list(text: str) -> tuple[str, ...]:
    """An argparse type: ``own``, ``fcl`` or ``own,fcl``."""
    items = tuple(dict.fromkeys(item.strip() for item in text.split(",")))
    if not items or any(item not in ("own", "fcl") for item in items):
        raise argparse.ArgumentTypeError(f"expected own, fcl or own,fcl, got '{text}'")
    return items


_count = _number(int, 1)
_non_negative = _number(int, 0)
_seed = _number(int, 0, upper=2**63)
_positive_float = _number(float, 0.0, strict=True)
_finite = _number(float)


def _add_problem_args(p: argparse.ArgumentParser) -> None:
    g = p.add_argument_group("problem")
    g.add_argument("--assembly", default="sm465", metavar="NAME",
                   help="built-in assembly to take apart (default sm465)")
    g.add_argument("--set", action="append", default=[], metavar="KEY=VALUE", dest="settings",
                   help="a parameter of the built-in assembly, e.g. bearing_radius=26 (repeatable)")
    g.add_argument("--problem", type=_path, default=None, metavar="FILE",
                   help="a problem file instead: treemission TOML (.toml) or OMPL.app rigid-body (.cfg)")


def _add_plan_args(p: argparse.ArgumentParser) -> None:
    _add_problem_args(p)
    g = p.add_argument_group("planning")
    g.add_argument("--seed", type=_seed, default=None,
                   help="seed of the random generator (default: a random one, printed and saved)")
    g.add_argument("--iterations", type=_count, default=30_000, help="RRT-Connect iterations at most (default 30000)")
    g.add_argument("--start", type=_finite, nargs="+", metavar="N",
                   help="start pose in the space's layout: X Y Z THETA PHI (mm, rad) for a part with an axis of "
                        "symmetry, X Y Z QW QX QY QZ otherwise (default: the assembly's start; -v says why)")
    g.add_argument("--goal", type=_finite, nargs="+", metavar="N",
                   help="goal pose, as --start (default: the assembly's goal)")
    g.add_argument("--smooth-attempts", type=_non_negative, default=40,
                   help="random shortcut attempts after vertex reduction (default 40; 0 leaves only the reduction)")
    g.add_argument("--resolution", type=_positive_float, default=None,
                   help="mm any point of the part may move between collision samples; the planner keeps "
                        "min(1, half of it) mm of clearance (default: the problem's, 5 for the SM-465)")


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
    plan = sub.add_parser("plan", help="plan and smooth only; write path.json")
    _add_plan_args(plan)
    _add_output_args(plan)
    verify = sub.add_parser("verify", help="replay a path in MuJoCo and report penetration and clearance")
    verify.add_argument("path_json", type=_path, metavar="PATH_JSON")
    verify.add_argument("--resolution", type=_positive_float, default=0.5,
                        help="mm any point of the part may move between replay frames (default 0.5)")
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
    _add_problem_args(export)
    export.add_argument("--out-dir", type=_path, default=None,
                        help="folder (default models/NAME, NAME the assembly's)")
    export.add_argument("--no-thumbnail", action="store_true", help="do not render thumbnail.png")
    bench = sub.add_parser("bench", help="plan seeds 1..N (with peers, over a sweep) and report reliability and speed")
    _add_problem_args(bench)
    bench.add_argument("--seeds", type=_count, default=100, help="runs per planner, seeds 1..N (default 100)")
    bench.add_argument("--iterations", type=_count, default=None,
                       help="RRT-Connect iterations at most for treemission (default: the time budget alone)")
    bench.add_argument("--budget", type=_positive_float, default=30.0,
                       help="seconds of planning a run may take before it counts as failed (default 30)")
    bench.add_argument("--peer", action="append", default=[], choices=["ompl"],
                       help="also run this planner on the same problems, interleaved seed by seed (needs the "
                            "optional extra of that name)")
    bench.add_argument("--ompl-range", type=_range_list, default=None, metavar="R1,R2",
                       help="OMPL RRTConnect ranges in mm, 'default' for OMPL's own (default: default,100)")
    bench.add_argument("--ompl-checker", type=_checker_list, default=None, metavar="own,fcl",
                       help="OMPL's collision checks: own (the project's certified checks), fcl (plain FCL with "
                            "discrete motion checks), or both (default own,fcl)")
    bench.add_argument("--sweep", default=None, metavar="NAME=V1,V2,...",
                       help="run the benchmark once per value of a --set parameter, e.g. bearing_radius=40,34,30")
    bench.add_argument("--executor", default="local", metavar="SPEC",
                       help="where runs go: local (one process per core), local:N, serial, or dask://HOST:PORT")
    bench.add_argument("--no-verify", action="store_true", help="do not replay the smoothed paths in MuJoCo")
    bench.add_argument("--out-dir", type=_path, default=Path("renders") / "bench",
                       help="folder for runs.csv, summary.json and the plots (default renders/bench)")
    return parser


def _say(args: argparse.Namespace, text: str) -> None:
    if not getattr(args, "quiet", False):
        print(text, flush=True)


def _assembly(args: argparse.Namespace) -> tuple[Assembly, AssemblySource]:
    """The assembly the arguments name (built-in with settings, or a problem file), with
    --start/--goal put in its place; and where it came from."""
    from ..assemblies import parse_settings
    from ..assemblies.source import AssemblySource, load_assembly, problem_source
    from ..errors import InputError

    if args.problem is not None:
        if args.settings or args.assembly != "sm465":
            raise InputError("--problem takes the whole problem from its file; drop --assembly and --set")
        source = problem_source(args.problem)
    else:
        _advise(lambda: parse_settings(args.settings), "write each --set as KEY=VALUE")
        source = AssemblySource(builtin=args.assembly, settings=tuple(sorted(parse_settings(args.settings).items())))
    assembly = load_assembly(source)
    return _with_poses(args, assembly), source


def _with_poses(args: argparse.Namespace, assembly: Assembly) -> Assembly:
    """``assembly`` with the start and goal given by --start/--goal, if any."""
    if not (getattr(args, "start", None) or getattr(args, "goal", None)):
        return assembly
    from dataclasses import replace

    import numpy as np

    from ..errors import InputError
    from ..model.assembly import Placement
    from ..spaces import space_for

    space = space_for(assembly)
    layout = " ".join(name.upper() for name in space.pose_layout)
    changes: dict[str, Placement] = {}
    for option, values in (("--start", args.start), ("--goal", args.goal)):
        if not values:
            continue
        if len(values) != len(space.pose_layout):
            raise InputError(f"{option} needs {len(space.pose_layout)} numbers for the {space.name} space of "
                             f"{assembly.moving.name} ({layout}), got {len(values)}")
        if space.name == "R3xS2" and max(abs(values[3]), abs(values[4])) > MAX_ANGLE_RAD:
            raise InputError(f"{option} has an angle beyond +-{MAX_ANGLE_RAD:g} rad")
        if space.name == "SE3" and not np.linalg.norm(values[3:7]) > 0:
            raise InputError(f"{option} has a zero quaternion")
        state = space.from_poses(np.asarray([values], dtype=np.float64))[0]
        quat = space.quaternions(state[None, :])[0]
        changes[option[2:]] = Placement((float(state[0]), float(state[1]), float(state[2])),
                                        (float(quat[0]), float(quat[1]), float(quat[2]), float(quat[3])))
    return replace(assembly, start=changes.get("start", assembly.start), goal=changes.get("goal", assembly.goal))


def _path_problem(path_file: PathFile) -> tuple[Assembly, MotionSpace]:
    """The assembly a path file was planned for, and its space."""
    from ..assemblies.source import load_assembly
    from ..spaces import space_for

    assembly = load_assembly(path_file.assembly)
    return assembly, space_for(assembly, kind=path_file.space)


def check_manifest_slot(folder: Path) -> None:
    """:func:`treemission.io.manifest.check_manifest_slot`, imported when used."""
    from ..io.manifest import check_manifest_slot as check

    check(folder)


def _check_outputs(option: str, folder: Path | None = None, files: Sequence[Path] = (),
                   inputs: Sequence[Path] = ()) -> None:
    """Check every output location of a command before its work starts
    (:mod:`treemission.files`); the library says what is wrong, this adds the option."""
    from ..errors import InputError
    from ..files import check_file, check_folder

    try:
        if folder is not None:
            check_folder(folder)
        for file in files:
            check_file(file, inputs)
    except InputError as exc:
        raise InputError(f"{exc}; choose another {option}") from None


def _advised(work: Callable[[], T], advice: str) -> T:
    """Run a library call and return its result; an :class:`InputError` it raises gets
    ``advice`` appended."""
    from ..errors import InputError

    try:
        return work()
    except InputError as exc:
        raise InputError(f"{exc}; {advice}") from None


def _advise(check: Callable[[], object], advice: str) -> None:
    """Run a library check; an :class:`InputError` it raises gets ``advice`` appended."""
    from ..errors import InputError

    try:
        check()
    except InputError as exc:
        raise InputError(f"{exc}; {advice}") from None


PATH_FILE = "path.json"
VERIFICATION_FILE = "verification.json"
VIDEO_FILE = "removal.mp4"
PAGE_FILE = "index.html"
"""The run's report page (:data:`treemission.viz.report.PAGE_FILE`, spelled here so that
this module stays light to import)."""
MANIFEST_NAME = "manifest.json"
"""The manifest's file name (:data:`treemission.io.manifest.MANIFEST_FILE`, spelled here so
that this module stays light to import)."""
RUN_RESOLUTION = 0.5
"""mm: the replay resolution of ``run`` (``verify --resolution`` for other values)."""


def _planned(args: argparse.Namespace, assembly: Assembly, source: AssemblySource) -> PlanOutcome:
    """Plan and smooth for ``plan``/``run``: the work, after every check has passed."""
    import numpy as np

    from ..collision import MIN_RESOLUTION, CollisionSettings, check_resolution, max_resolution
    from ..planning import PlannerSettings
    from ..planning.smoothing import SmoothingSettings
    from ..spaces import space_for
    from ..workflow.plan import PlanSettings, plan_removal
    from .progress import ProgressLine

    seed = args.seed if args.seed is not None else int(np.random.SeedSequence().generate_state(1)[0])
    resolution = assembly.resolution if args.resolution is None else args.resolution
    advice = f"pass a --resolution from {MIN_RESOLUTION:g} to {max_resolution(assembly.moving):g} mm"
    _advise(lambda: CollisionSettings(resolution=resolution, fine_margin=min(1.0, resolution / 2)), advice)
    _advise(lambda: check_resolution(resolution, assembly.moving), advice)
    settings = PlanSettings(
        planner=PlannerSettings(max_iterations=args.iterations),
        collision=CollisionSettings(resolution=resolution, fine_margin=min(1.0, resolution / 2)),
        smoothing=SmoothingSettings(attempts=args.smooth_attempts),
    )
    space = space_for(assembly)
    if args.verbose:
        note = assembly.note("start")
        if note and not args.start:
            print(note)
        print(f"assembly {assembly.name}: {len(assembly.static)} static parts, moving part {assembly.moving.name} "
              f"in {space.name}")
    _say(args, f"seed {seed}")
    line = ProgressLine(enabled=None if not args.quiet else False)

    def progress(k: int, n_start: int, n_goal: int) -> None:
        line.update(f"planning: iteration {k}/{args.iterations}, trees {n_start} + {n_goal} nodes")

    try:
        outcome = plan_removal(assembly, space, seed, source, settings, progress=progress)
    finally:
        line.done()
    s = outcome.path.stats
    _say(args, (f"path found: {s['iterations']} iterations, {s['plan_collision_checks']} collision checks, "
                f"{s['plan_seconds'] * 1e3:.0f} ms; smoothed {s['raw_waypoints']} -> {s['smoothed_waypoints']} "
                f"waypoints, {s['raw_length_mm']:.0f} -> {s['smoothed_length_mm']:.0f} mm (planner metric) "
                f"in {s['smooth_seconds'] * 1e3:.0f} ms"))
    return outcome


def _write_path(outcome: PlanOutcome, out_dir: Path) -> tuple[RunManifest, PathFile]:
    """Start this run's output set in ``out_dir`` (the previous run's files go, see
    :class:`treemission.io.manifest.RunManifest`) and write its ``path.json`` first. Returns
    the manifest and the path as written (knowing its file and hash)."""
    from dataclasses import replace

    from ..files import sha256_file
    from ..io.manifest import RunManifest
    from ..io.pathfile import save_path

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


def _verify(path_file: PathFile, assembly: Assembly, space: MotionSpace, resolution: float, out: Path,
            quiet: bool, model: mujoco.MjModel) -> VerificationReport:
    from ..geometry.pieces import decomposition_error
    from ..sim.replay import ReplaySettings, verify_path, write_report
    from .progress import ProgressLine, bar

    line = ProgressLine(enabled=None if not quiet else False)
    try:
        report = verify_path(path_file, space, model=model, settings=ReplaySettings(resolution=resolution),
                             progress=lambda i, n: line.update(f"verifying {bar(i, n)} frame {i}/{n}"),
                             decomposition_error_mm=decomposition_error(assembly))
    finally:
        line.done()
    write_report(report, out, path_file)
    return report


def _render_settings(args: argparse.Namespace) -> RenderSettings:
    from ..viz.video import RenderSettings

    return RenderSettings(width=args.width, height=args.height, fps=args.fps, camera=args.camera,
                          multisamples=args.antialias)


def _check_video(model: mujoco.MjModel, settings: RenderSettings) -> None:
    """The camera and the size against the model that will film, before any work."""
    from ..viz.video.scene import check_image_size, resolve_camera

    _advise(lambda: resolve_camera(model, settings.camera), "choose one with --camera")
    _advise(lambda: check_image_size(model, settings.width, settings.height), "lower --width/--height")


def _check_video_frames(path_file: PathFile, space: MotionSpace, settings: RenderSettings) -> None:
    from ..viz.video.video import check_frame_budget

    _advise(lambda: check_frame_budget(path_file, space, settings), "lower --fps")


def _check_replay_frames(path_file: PathFile, space: MotionSpace, resolution: float) -> None:
    from ..sim.replay import ReplaySettings, check_budget

    _advise(lambda: check_budget(path_file, space, ReplaySettings(resolution=resolution)),
            "pass a larger --resolution")


def _render(path_file: PathFile, assembly: Assembly, space: MotionSpace, args: argparse.Namespace, out: Path,
            model: mujoco.MjModel | None = None) -> RenderResult:
    from ..viz.video import render_video
    from .progress import ProgressLine, bar

    settings = _render_settings(args)
    line = ProgressLine(enabled=None if not getattr(args, "quiet", False) else False)
    try:
        return render_video(path_file, assembly, space, out, settings, model=model,
                            progress=lambda i, n: line.update(f"rendering {bar(i, n)} frame {i}/{n}"))
    finally:
        line.done()


def _figures(path_file: PathFile, assembly: Assembly, space: MotionSpace, out_dir: Path,
             trees: TreePair | None = None, verification: dict[str, Any] | None = None) -> list[Path]:
    """The figures; ``clearance.png`` from ``verification`` (a report's JSON document)."""
    from ..viz.figures import ClearanceData, draw_figures

    clearance = None if verification is None else ClearanceData.from_json(verification)
    return draw_figures(assembly, space, path_file, out_dir, trees=trees, clearance=clearance)


def _verification_of(path_file: PathFile, assembly: Assembly, space: MotionSpace) -> dict[str, Any]:
    """The replay report of ``path_file`` for its figures: ``verification.json`` next to
    it when that file verified these very bytes (same SHA-256), else a replay run now
    (written nowhere)."""
    import json

    report_file = Path(path_file.source or ".").with_name(VERIFICATION_FILE)
    try:
        doc = json.loads(report_file.read_text(encoding="utf-8"))
    except (OSError, ValueError):
        doc = None
    if (isinstance(doc, dict) and isinstance(doc.get("path"), dict) and path_file.sha256
            and doc["path"].get("sha256") == path_file.sha256 and "per_frame" in doc):
        return doc
    from ..geometry.pieces import decomposition_error
    from ..sim.replay import ReplaySettings, verify_path

    _check_replay_frames(path_file, space, RUN_RESOLUTION)
    report = verify_path(path_file, space, model=_model(assembly), settings=ReplaySettings(resolution=RUN_RESOLUTION),
                         decomposition_error_mm=decomposition_error(assembly))
    return report.to_json()


def _page(out_dir: Path, path_file: PathFile, assembly: Assembly, space: MotionSpace, verdict: str,
          verification: dict[str, Any] | None, figures: Sequence[Path], video: RenderResult | None,
          timings: dict[str, float]) -> Path:
    """Write the run's ``index.html`` (:mod:`treemission.viz.report`)."""
    from ..viz.report import run_page, write_page

    stills: list[tuple[Path, str]] = []
    tightest = None
    if video is not None:
        stills.append((video.still, "The middle of the motion (a frame of the video, as rendered)."))
        if video.closeup is not None and video.tightest is not None:
            t = video.tightest
            tightest = (f"{t.clearance_mm:.2f} mm between {t.parts[0]} and {t.parts[1]} "
                        f"({t.geoms[0]} / {t.geoms[1]}), seen across the gap")
            stills.append((video.closeup, f"The tightest moment, seen across the gap: {tightest}."))
    links = [("path.json", out_dir / PATH_FILE)]
    if verification is not None:
        links.append(("verification.json", out_dir / VERIFICATION_FILE))
    if video is not None:
        links.append(("video (MP4)", video.mp4))
    page = run_page(out_dir, path_file, space, verdict, verification=verification, figures=figures,
                    video=None if video is None else video.mp4, stills=stills, links=links, timings=timings,
                    tightest=tightest, part=assembly.moving.name)
    return write_page(page, out_dir)


def _keyframes(assembly: Assembly) -> dict[str, Any]:
    """The keyframes of the assembly's MuJoCo model: the start, and the goal when it is
    one placement (a goal region has none)."""
    from ..model.assembly import Placement

    frames: dict[str, Any] = {"start": assembly.start}
    if isinstance(assembly.goal, Placement):
        frames["goal"] = assembly.goal
    return frames


def _model(assembly: Assembly) -> mujoco.MjModel:
    from ..sim.mjcf import build_model

    return build_model(assembly, _keyframes(assembly))


def _cmd_run(args: argparse.Namespace) -> int:
    t0 = time.perf_counter()
    out_dir: Path = args.out_dir
    files = [PATH_FILE, MANIFEST_NAME]
    settings = None
    if not args.no_verify:
        files.append(VERIFICATION_FILE)
    if not args.no_viz:
        from ..sim.gl import choose_gl_backend
        from ..viz.figures import figure_files
        from ..viz.video import closeup_path, still_path

        choose_gl_backend()
        settings = _render_settings(args)  # bad video settings fail now, not after planning
        files += [*figure_files(trees=True, clearance=not args.no_verify), VIDEO_FILE,
                  still_path(Path(VIDEO_FILE)).name, closeup_path(Path(VIDEO_FILE)).name]
    files.append(PAGE_FILE)
    _check_outputs("--out-dir", out_dir, [out_dir / name for name in files])
    _advise(lambda: check_manifest_slot(out_dir), "choose another --out-dir")
    assembly, source = _assembly(args)
    from ..spaces import space_for

    space = space_for(assembly)
    model = None
    if not (args.no_verify and args.no_viz):
        model = _model(assembly)  # one compiled model for the replay and the video
    if settings is not None and model is not None:
        _check_video(model, settings)
    outcome = _planned(args, assembly, source)
    if model is not None and not args.no_verify:
        _check_replay_frames(outcome.path, space, RUN_RESOLUTION)
    if settings is not None:
        _check_video_frames(outcome.path, space, settings)
    manifest, path_file = _write_path(outcome, out_dir)
    _say(args, f"path: {path_file.source}")
    verdict = "MuJoCo check skipped (--no-verify)"
    report = None
    doc = None
    timings: dict[str, float] = {}
    if not args.no_verify:
        assert model is not None
        report = _verify(path_file, assembly, space, RUN_RESOLUTION, out_dir / VERIFICATION_FILE, args.quiet, model)
        manifest.add(out_dir / VERIFICATION_FILE)
        verdict = report.summary_line()
        doc = report.to_json()
        _say(args, f"verification: {out_dir / VERIFICATION_FILE}")
    figures: list[Path] = []
    video = None
    if not args.no_viz:
        trees = (outcome.search.start_tree, outcome.search.goal_tree)
        started = time.perf_counter()
        figures = _figures(path_file, assembly, space, out_dir, trees, doc)
        timings["figures"] = time.perf_counter() - started
        for f in figures:
            manifest.add(f)
            _say(args, f"figure: {f}")
        video = _render(path_file, assembly, space, args, out_dir / VIDEO_FILE, model)
        timings["video"] = video.wall_seconds
        for out in (video.mp4, video.still, video.closeup):
            if out is not None:
                manifest.add(out)
        closeup = f"; close-up: {video.closeup}" if video.closeup is not None else ""
        _say(args, f"video: {video.mp4} ({video.frames} frames, {video.size_bytes / 1e6:.1f} MB); still: {video.still}"
                   f"{closeup}")
    timings["run in all, so far"] = time.perf_counter() - t0
    page = _page(out_dir, path_file, assembly, space, verdict, doc, figures, video, timings)
    manifest.add(page)
    _say(args, f"page: {page}")
    _say(args, f"manifest: {manifest.finish()}")
    print(f"{verdict} ({time.perf_counter() - t0:.1f} s in all)")
    if report is not None and not report.ok:
        raise VerificationFailedError(report.failure_message())
    return 0


def _cmd_plan(args: argparse.Namespace) -> int:
    out_dir: Path = args.out_dir
    _check_outputs("--out-dir", out_dir, [out_dir / PATH_FILE, out_dir / MANIFEST_NAME])
    _advise(lambda: check_manifest_slot(out_dir), "choose another --out-dir")
    assembly, source = _assembly(args)
    outcome = _planned(args, assembly, source)
    manifest, path_file = _write_path(outcome, out_dir)
    manifest.finish()
    print(_plan_summary(path_file), flush=True)  # the final summary, also with -q
    return 0


def _cmd_verify(args: argparse.Namespace) -> int:
    from ..io.manifest import update_manifest
    from ..io.pathfile import load_path

    path_file = load_path(args.path_json)
    out = args.out or args.path_json.with_name(VERIFICATION_FILE)
    _check_outputs("--out", files=[out], inputs=[args.path_json])
    assembly, space = _path_problem(path_file)
    _check_replay_frames(path_file, space, args.resolution)
    model = _model(assembly)
    report = _verify(path_file, assembly, space, args.resolution, out, quiet=False, model=model)
    update_manifest([out], path_file.sha256 or "")
    print(f"{report.summary_line()}; report: {out}")
    if not report.ok:
        raise VerificationFailedError(report.failure_message())
    return 0


def _cmd_render(args: argparse.Namespace) -> int:
    from ..sim.gl import choose_gl_backend

    choose_gl_backend()
    from ..io.manifest import update_manifest
    from ..io.pathfile import load_path
    from ..viz.video import closeup_path, still_path

    settings = _render_settings(args)
    path_file = load_path(args.path_json)
    out = args.out or args.path_json.with_name(VIDEO_FILE)
    _check_outputs("--out", files=[out], inputs=[args.path_json])
    _check_outputs("--out", files=[still_path(out), closeup_path(out)], inputs=[args.path_json])
    assembly, space = _path_problem(path_file)
    _check_video_frames(path_file, space, settings)
    model = _model(assembly)
    _check_video(model, settings)
    video = _render(path_file, assembly, space, args, out, model)
    written = [f for f in (video.mp4, video.still, video.closeup) if f is not None]
    update_manifest(written, path_file.sha256 or "")
    closeup = f"; close-up: {video.closeup}" if video.closeup is not None else ""
    print(f"video: {video.mp4} ({video.frames} frames, {video.seconds:.1f} s long, {video.size_bytes / 1e6:.2f} MB; "
          f"rendered in {video.wall_seconds:.1f} s, {video.rendered} pictures); still: {video.still}{closeup}")
    return 0


def _cmd_figures(args: argparse.Namespace) -> int:
    from ..io.manifest import update_manifest
    from ..io.pathfile import load_path
    from ..viz.figures import figure_files

    path_file = load_path(args.path_json)
    out_dir = args.out_dir or args.path_json.parent
    _check_outputs("--out-dir", out_dir, [out_dir / name for name in figure_files(trees=False)],
                   inputs=[args.path_json])
    assembly, space = _path_problem(path_file)
    written = _figures(path_file, assembly, space, out_dir, verification=_verification_of(path_file, assembly, space))
    update_manifest(written, path_file.sha256 or "")
    for f in written:
        print(f"figure: {f}")
    return 0


def _cmd_export(args: argparse.Namespace) -> int:
    from ..sim.mjcf.export import check_export_folder

    assembly, _ = _assembly(args)
    out_dir = args.out_dir or Path("models") / assembly.name
    _advise(lambda: check_export_folder(out_dir, assembly), "choose another --out-dir")
    from ..sim.mjcf import export_model

    t0 = time.perf_counter()
    files = export_model(out_dir, assembly, _keyframes(assembly), thumbnail=not args.no_thumbnail)
    print(f"model: {len(files)} files in {out_dir} ({time.perf_counter() - t0:.1f} s)")
    return 0


def _cmd_bench(args: argparse.Namespace) -> int:
    """Exit 0 when every treemission run found a path (in a sweep: whatever was found)
    and no path penetrates in MuJoCo; otherwise 1, after the summary, naming the seeds."""
    from ..assemblies.source import load_assembly
    from ..bench.campaign import BenchSettings, Variant, bench_jobs, parse_sweep, sweep_sources
    from ..bench.executors import executor_from_spec
    from ..bench.plots import write_plots
    from ..bench.report import OURS, summarize, sweep_table, table, write_csv
    from ..errors import InputError
    from ..files import check_folder, write_json_atomic

    assembly, source = _assembly(args)
    settings = BenchSettings(seeds=args.seeds, budget=args.budget, verify=not args.no_verify,
                             iterations=args.iterations,
                             peers=tuple(dict.fromkeys(args.peer)),
                             **({} if args.ompl_range is None else {"ompl_ranges": args.ompl_range}),
                             **({} if args.ompl_checker is None else {"ompl_checkers": args.ompl_checker}))
    if settings.peers:
        from ..bench.ompl_peer import ompl_available

        if not ompl_available():
            raise InputError("the OMPL peer needs the optional extra 'ompl' (PyPI ompl 2.x), which is not "
                             "installed")
    variants = [Variant(source, assembly.resolution)]
    if args.sweep is not None:
        name, values = parse_sweep(args.sweep)
        variants = []
        for variant_source, value in _advised(lambda: sweep_sources(source, name, values),
                                              "sweep a --set parameter of a built-in assembly"):
            variant = _advised(partial(load_assembly, variant_source), f"check the values given to --sweep {name}")
            variants.append(Variant(variant_source, variant.resolution, (name, value)))
    out_dir = _advised(lambda: check_folder(args.out_dir), "choose another --out-dir")
    executor = executor_from_spec(args.executor)
    check = getattr(executor, "check", None)
    if callable(check):
        check()  # a cluster that cannot be reached is refused before any work
    jobs = bench_jobs(variants, settings)
    planners = len(settings.planners())
    print(f"bench: {source.describe()}, {len(variants)} problem{'s' if len(variants) > 1 else ''} x "
          f"{settings.seeds} seeds x {planners} planner{'s' if planners > 1 else ''} = {len(jobs)} runs on "
          f"{executor.describe()}", flush=True)
    rows = executor.run(jobs, on_row=_bench_progress(len(jobs)))
    summary = summarize(rows, settings.budget)
    written = [write_csv(rows, out_dir / "runs.csv"), write_json_atomic(summary, out_dir / "summary.json")]
    print(table(summary), flush=True)
    if args.sweep is not None:
        print(sweep_table(summary), flush=True)
    title = f"{source.describe()}, seeds 1-{settings.seeds}"
    written += write_plots(rows, out_dir, settings.budget, title=title)
    for f in written:
        print(f"wrote {f}")
    ours = [r for r in rows if r.planner == OURS]
    failed = [r.seed for r in ours if not r.success]
    penetrating = sorted({r.seed for r in ours if r.verdict == "penetration"})
    problems = []
    if failed and args.sweep is None:
        limit = f"{settings.budget:g} s" + ("" if args.iterations is None else f" or {args.iterations} iterations")
        problems.append(f"{len(failed)} of {len(ours)} treemission runs found no path within {limit} "
                        f"(seeds {_seed_list(failed)}; a larger --budget or more --iterations may help)")
    if penetrating:
        problems.append(f"treemission paths penetrate in MuJoCo (seeds {_seed_list(penetrating)})")
    if problems:
        raise TreemissionError("bench: " + "; ".join(problems))
    return 0


def _bench_progress(total: int) -> Callable[[int, Any], None]:
    """Progress of a benchmark: a bar on a terminal, else a line every tenth of the runs."""
    from .progress import ProgressLine, bar

    line = ProgressLine()
    start = time.perf_counter()
    state = {"done": 0, "solved": 0, "said": 0}

    def report(index: int, row: Any) -> None:
        state["done"] += 1
        state["solved"] += bool(row.success)
        done = state["done"]
        elapsed = time.perf_counter() - start
        left = elapsed / done * (total - done)
        text = f"{done}/{total} runs, {state['solved']} solved, {_duration(left)} left"
        if line.enabled:
            line.update(f"bench {bar(done, total)} {text}", force=done == total)
            if done == total:
                line.done()
        elif done == total or done * 10 // total > state["said"]:
            state["said"] = done * 10 // total
            print(f"bench: {text}", flush=True)

    return report


def _duration(seconds: float) -> str:
    """E.g. '42 s', '3 min', '1.5 h'."""
    if seconds < 90:
        return f"{seconds:.0f} s"
    if seconds < 5400:
        return f"{seconds / 60:.0f} min"
    return f"{seconds / 3600:.1f} h"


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
        names = ["workflow.plan", "io.pathfile"]
        if not (args.no_verify and args.no_viz):
            names.append("sim.mjcf")
        if not args.no_verify:
            names.append("sim.replay")
        if not args.no_viz:
            names += ["viz.figures", "viz.video"]
        return [*names, "viz.report"]
    return {
        "plan": ["workflow.plan", "io.pathfile"],
        "verify": ["io.pathfile", "sim.replay"],
        "render": ["io.pathfile", "viz.video"],
        "figures": ["io.pathfile", "viz.figures", "sim.mjcf", "sim.replay"],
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
