"""The commands of ``treemission``: each turns its arguments into a problem and settings,
checks every output location and budget it can before any work, calls the workflow
(:mod:`treemission.workflow`) and prints what it made. The library says what went
wrong; these functions add which option to change."""

from __future__ import annotations

import argparse
import time
from collections.abc import Callable, Collection, Sequence
from pathlib import Path
from typing import TYPE_CHECKING

from ..errors import InputError, TreemissionError, VerificationFailedError
from .common import (
    DRIVE_FILE,
    MANIFEST_NAME,
    PAGE_FILE,
    PATH_FILE,
    RUNS_FILE,
    SUMMARY_FILE,
    VERIFICATION_FILE,
    VIDEO_FILE,
    advised,
    check_manifest_slot,
    check_outputs,
    problem_inputs,
    problem_source,
    render_settings,
    say,
    seed_of,
)

if TYPE_CHECKING:  # the stages are imported when used, so the parser stays light
    from ..io.pathfile import PathFile
    from ..model.assembly import Placement
    from ..planning.plan import Plan
    from ..sim.replay import VerificationReport
    from ..viz.video import RenderResult, RenderSettings
    from ..workflow import PlanSettings, Problem

def load(args: argparse.Namespace) -> Problem:
    """The problem the arguments name, with ``--start``/``--goal`` put in place."""
    from ..workflow import load_problem

    problem = load_problem(problem_source(args))
    start = _pose(args, problem, "--start")
    goal = _pose(args, problem, "--goal")
    return problem.with_endpoints(start, goal)


def _pose(args: argparse.Namespace, problem: Problem, option: str) -> Placement | None:
    """The placement ``--start``/``--goal`` gives in the layout of the problem's space."""
    values = getattr(args, option[2:], None)
    if not values:
        return None
    import numpy as np

    from ..model.assembly import Placement

    space = problem.space
    layout = " ".join(name.upper() for name in space.pose_layout)
    if len(values) != len(space.pose_layout):
        raise InputError(f"{option} needs {len(space.pose_layout)} numbers for the {space.name} space of "
                         f"{problem.assembly.moving.name} ({layout}), got {len(values)}")
    poses = np.asarray([values], dtype=np.float64)
    fault = space.pose_fault(poses, unit=False)
    if fault is not None:
        raise InputError(f"{option} holds {fault[1]}")
    state = space.from_poses(poses)[0]
    quat = space.quaternions(state[None, :])[0]
    return Placement((float(state[0]), float(state[1]), float(state[2])),
                     (float(quat[0]), float(quat[1]), float(quat[2]), float(quat[3])))


def plan_settings(args: argparse.Namespace, problem: Problem) -> PlanSettings:
    """The planning settings of ``plan``/``run``; a resolution the part cannot certify
    is refused with the range that it can."""
    from ..collision import max_resolution, min_resolution
    from ..planning import Budget
    from ..planning.smoothing import SmoothingSettings
    from ..workflow import PlanSettings

    part = problem.assembly.moving
    advice = f"pass a --resolution from {min_resolution(part):.3g} to {max_resolution(part):g} mm"
    resolution = problem.assembly.default_resolution if args.resolution is None else args.resolution
    if args.clearance is not None and args.clearance > resolution / 2:
        raise InputError(f"a clearance of {args.clearance:g} mm is more than half the resolution ({resolution:g} mm); "
                         f"pass a larger --resolution or a smaller --clearance")
    collision = advised(lambda: problem.collision_settings(args.resolution, args.clearance), advice)
    return PlanSettings(planner=planner_spec(args, problem), budget=Budget(iterations=args.iterations),
                        collision=collision, smoothing=SmoothingSettings(attempts=args.smooth_attempts))


def planner_spec(args: argparse.Namespace, problem: Problem) -> str:
    """``--planner`` (default :data:`~treemission.planning.DEFAULT_PLANNER`), checked: a
    known planner, options it takes, and one that plans in the problem's space."""
    from ..planning import DEFAULT_PLANNER, make_planner, planner_traits

    spec: str = args.planner or DEFAULT_PLANNER
    planner = advised(lambda: make_planner(spec), "check --planner")
    space = planner_traits(planner).space
    if space is not None and space != problem.space.name:
        raise InputError(f"--planner {spec} plans in {space} only, and {problem.assembly.moving.name} is planned in "
                         f"{problem.space.name}; choose another --planner, or compare it with 'treemission bench', "
                         f"which plans the problem in {space} for it")
    return spec


def explain(args: argparse.Namespace, problem: Problem) -> None:
    """With ``-v``: why the start is where it is, and what the problem holds."""
    if not args.verbose:
        return
    note = problem.assembly.note("start")
    if note and not args.start:
        print(note)
    print(f"assembly {problem.assembly.name}: {len(problem.assembly.static)} static parts, moving part "
          f"{problem.assembly.moving.name} in {problem.space.name}")


def plan_line(plan: Plan) -> str:
    """What ``plan``/``run`` say when a path is found."""
    s = plan.stats
    kept = "" if plan.clearance is None else f", keeping {plan.clearance:.3g} mm of clearance"
    return (f"path found{kept}: {s.iterations} iterations, {s.plan_collision_checks} collision checks, "
            f"{s.plan_seconds * 1e3:.0f} ms; smoothed {len(plan.raw)} -> {len(plan.smoothed)} waypoints, "
            f"{s.raw_length_mm:.0f} -> {s.smoothed_length_mm:.0f} mm (planner metric) in "
            f"{s.smooth_seconds * 1e3:.0f} ms")


def planning_progress(args: argparse.Namespace) -> tuple[Callable[[int, int], None], Callable[[], None]]:
    """A progress callback for the search and the function that ends its line."""
    from .progress import ProgressLine

    line = ProgressLine(enabled=None if not args.quiet else False)
    limit = args.iterations

    def progress(k: int, vertices: int) -> None:
        line.update(f"planning: iteration {k}/{limit}, {vertices} nodes")

    return progress, line.done


def _check_video(problem: Problem, settings: RenderSettings) -> None:
    from ..viz.video.scene import check_image_size, resolve_camera

    advised(lambda: resolve_camera(problem.model, settings.camera), "choose one with --camera")
    advised(lambda: check_image_size(problem.model, settings.width, settings.height), "lower --width/--height")


def _plan_shown(args: argparse.Namespace, problem: Problem) -> Plan:
    """Plan ``problem`` with the arguments' settings and seed, saying the seed, showing
    the search's progress and the path found."""
    from ..workflow import plan

    settings = plan_settings(args, problem)
    seed = seed_of(args)
    explain(args, problem)
    say(args, f"seed {seed}")
    progress, done = planning_progress(args)
    try:
        planned = plan(problem, seed, settings, progress=progress)
    finally:
        done()
    say(args, plan_line(planned))
    return planned


def cmd_plan(args: argparse.Namespace) -> int:
    """``plan``: plan and smooth; write ``path.json``."""
    from ..io.runfolder import RunFolder

    out_dir: Path = args.out_dir
    outputs = [out_dir / PATH_FILE, out_dir / MANIFEST_NAME]
    check_outputs("--out-dir", out_dir, outputs)
    check_manifest_slot(out_dir)
    problem = load(args)
    inputs = problem_inputs(problem.source)
    check_outputs("--out-dir", out_dir, outputs, inputs)
    planned = _plan_shown(args, problem)
    seed = planned.seed
    folder = RunFolder(out_dir, seed, keep=inputs)
    folder.plan(planned)
    folder.finish()
    s = planned.stats
    print(f"path: {out_dir / PATH_FILE} (seed {seed}, {len(planned.smoothed)} waypoints, "
          f"{s.smoothed_length_mm:.0f} mm)", flush=True)  # the final summary, also with -q
    return 0


class _RunLines:
    """What ``run`` prints as the workflow goes (a :class:`RunObserver`)."""

    def __init__(self, args: argparse.Namespace, folder: Path) -> None:
        from .progress import ProgressLine

        self.args, self.folder = args, folder
        self.line = ProgressLine(enabled=None if not args.quiet else False)

    def planning(self, iteration: int, vertices: int) -> None:
        self.line.update(f"planning: iteration {iteration}/{self.args.iterations}, {vertices} nodes")

    def planned(self, plan: Plan, name: str) -> None:
        self.line.done()
        say(self.args, plan_line(plan))
        say(self.args, f"path: {self.folder / name}")

    def replaying(self, done: int, total: int) -> None:
        from .progress import bar

        self.line.update(f"verifying {bar(done, total)} frame {done}/{total}")

    def verified(self, report: VerificationReport, name: str) -> None:
        self.line.done()
        say(self.args, f"verification: {self.folder / name}")

    def drawn(self, names: list[str]) -> None:
        for name in names:
            say(self.args, f"figure: {self.folder / name}")

    def rendering(self, done: int, total: int) -> None:
        from .progress import bar

        self.line.update(f"rendering {bar(done, total)} frame {done}/{total}")

    def filmed(self, video: RenderResult) -> None:
        self.line.done()
        closeup = f"; close-up: {self.folder / video.closeup}" if video.closeup is not None else ""
        say(self.args, f"video: {self.folder / video.mp4} ({video.frames} frames, {video.size_bytes / 1e6:.1f} MB); "
                       f"still: {self.folder / video.still}{closeup}")


def cmd_run(args: argparse.Namespace) -> int:
    """``run``: plan, verify, draw, film, write the page."""
    from ..io.runfolder import RunFolder
    from ..sim.replay import ReplaySettings
    from ..workflow import RunObserver, RunSettings, replay_resolution, run

    t0 = time.perf_counter()
    out_dir: Path = args.out_dir
    files = [PATH_FILE, MANIFEST_NAME]
    render = None
    if not args.no_verify:
        files.append(VERIFICATION_FILE)
    if not args.no_viz:
        from ..viz.figures import figure_files
        from ..viz.video import closeup_name, still_name

        render = render_settings(args)  # bad video settings fail now, not after planning
        files += [*figure_files(trees=True, clearance=not args.no_verify), VIDEO_FILE, still_name(VIDEO_FILE),
                  closeup_name(VIDEO_FILE)]
    files.append(PAGE_FILE)
    check_outputs("--out-dir", out_dir, [out_dir / name for name in files])
    check_manifest_slot(out_dir)
    problem = load(args)
    inputs = problem_inputs(problem.source)
    check_outputs("--out-dir", out_dir, [out_dir / name for name in files], inputs)
    planning = plan_settings(args, problem)
    assert planning.collision is not None  # plan_settings always gives them
    settings = RunSettings(plan=planning, verify=not args.no_verify,
                           replay=ReplaySettings(resolution=replay_resolution(planning.collision.clearance)),
                           viz=not args.no_viz)
    if render is not None:
        _check_video(problem, render)
    seed = seed_of(args)
    explain(args, problem)
    say(args, f"seed {seed}")
    folder = RunFolder(out_dir, seed, keep=inputs)
    lines = _RunLines(args, out_dir)
    observer: RunObserver = lines  # type: ignore[assignment]
    try:
        result = run(problem, seed, folder, settings, render, observer)
    finally:
        lines.line.done()
    say(args, f"page: {out_dir / (result.page or PAGE_FILE)}")
    say(args, f"manifest: {folder.finish()}")
    print(f"{result.verdict} ({time.perf_counter() - t0:.1f} s in all)")
    if result.verification is not None and not result.verification.ok:
        raise VerificationFailedError(result.verification.failure_message())
    return 0


def _path_problem(path: PathFile, option: str, outputs: Sequence[Path], own: Collection[str]) -> Problem:
    """The problem a path file was planned for (its files' bytes checked), in the file's
    space, with every waypoint in its working volume; ``outputs`` (of ``option``) are
    checked against every file it read. A path file that did not record the problem's
    files (``treemission.path/2``) says so: its meshes are taken as they are now."""
    from ..workflow import check_plan, load_problem

    source = path.plan.source
    check_outputs(option, files=outputs, inputs=[path.file or Path(), *problem_inputs(source)], own=own)
    problem = load_problem(source)
    check_outputs(option, files=outputs, inputs=[path.file or Path(), *problem_inputs(problem.source)], own=own)
    if source.problem is not None and source.files is None:
        print(f"note: {path.file} records only the SHA-256 of the problem file (an older path file); its meshes are "
              "read as they are now, unchecked (plan again to record them)", flush=True)
    check_plan(problem, path.plan)
    return problem


def _is_sequence(path: Path) -> bool:
    from ..io.sequencefile import is_sequence_file

    return is_sequence_file(path)


def cmd_sequence(args: argparse.Namespace) -> int:
    """``sequence``: see :mod:`treemission.cli.sequence`."""
    from .sequence import cmd_sequence as sequence

    return sequence(args)


def cmd_verify(args: argparse.Namespace) -> int:
    """``verify PATH``: replay in MuJoCo; write ``verification.json``."""
    from ..io.manifest import update_manifest
    from ..io.pathfile import load_path
    from ..io.verification import write_verification
    from ..sim.replay import ReplaySettings
    from ..workflow import check_replay, verify
    from .progress import ProgressLine, bar

    if args.backend == "warp":  # before any work
        from ..sim.batch import check_warp

        check_warp()
    if _is_sequence(args.path_json):
        from .sequence import cmd_verify_sequence

        return cmd_verify_sequence(args)
    path = load_path(args.path_json)
    out = args.out or args.path_json.with_name(VERIFICATION_FILE)
    check_outputs("--out", files=[out], inputs=[args.path_json])
    problem = _path_problem(path, "--out", [out], {VERIFICATION_FILE})
    from ..workflow import replay_resolution

    if args.resolution is None:  # by the path's clearance, within the frame budget
        from ..workflow.stages import fitted_replay

        settings = fitted_replay(problem, path.plan, ReplaySettings(resolution=replay_resolution(path.plan.clearance)))
    else:
        settings = ReplaySettings(resolution=args.resolution)
    check_replay(problem, path.plan, settings)
    line = ProgressLine()
    try:
        report = verify(problem, path.plan, settings,
                        progress=lambda i, n: line.update(f"verifying {bar(i, n)} frame {i}/{n}"),
                        backend=args.backend)
    finally:
        line.done()
    write_verification(report, out, path)
    update_manifest([out], path.sha256 or "")
    print(f"{report.summary_line()}; report: {out}")
    if not report.ok:
        raise VerificationFailedError(report.failure_message())
    return 0


_PLAN_OPTIONS = (("problem", "--problem"), ("settings", "--set"), ("seed", "--seed"), ("planner", "--planner"),
                 ("start", "--start"), ("goal", "--goal"), ("resolution", "--resolution"), ("clearance", "--clearance"))
"""The options of ``drive`` that make a plan, which a path file given with ``--path`` already fixes."""


def _drive_plan(args: argparse.Namespace, outputs: Sequence[Path]) -> tuple[Problem, Plan, PathFile | None]:
    """The problem and plan ``drive`` plays: the path file's (``--path``), or one planned
    now from the problem and planning options."""
    if args.path is not None:
        from ..io.pathfile import load_path

        given = [option for name, option in _PLAN_OPTIONS if getattr(args, name, None) not in (None, [], False)]
        if args.assembly != "sm465":
            given.insert(0, "--assembly")
        if given:
            raise InputError(f"--path drives the path file's own plan of its own problem; drop {', '.join(given)}")
        path = load_path(args.path)
        check_outputs("--out-dir", files=outputs, inputs=[args.path])
        return _path_problem(path, "--out-dir", outputs, {DRIVE_FILE}), path.plan, path

    problem = load(args)
    check_outputs("--out-dir", files=outputs, inputs=problem_inputs(problem.source), own={DRIVE_FILE})
    planned = _plan_shown(args, problem)
    return problem, planned, None


def cmd_drive(args: argparse.Namespace) -> int:
    """``drive``: play a path through the driven scene; write ``drive.json``. Exit 1 when
    the part lagged more than the driver's stated error or went into an obstacle."""
    from ..io.drive import write_drive
    from ..io.manifest import update_manifest
    from ..sim.replay.dynamic import DriveSettings
    from ..workflow import check_drive, drive
    from .progress import ProgressLine, bar

    settings = advised(lambda: DriveSettings(speed=args.speed), "choose another --speed")
    out_dir: Path = args.out_dir or (args.path.parent if args.path is not None else Path("renders"))
    out = out_dir / DRIVE_FILE
    check_outputs("--out-dir", out_dir, [out], inputs=[args.path] if args.path is not None else [], own={DRIVE_FILE})
    problem, planned, path = _drive_plan(args, [out])
    steps = advised(lambda: check_drive(problem, planned, settings), "pass a larger --speed")
    say(args, f"driving {len(planned.smoothed)} waypoints at {settings.speed:g} mm/s: {steps} steps of "
              f"{problem.driven_model.opt.timestep:g} s")
    line = ProgressLine(enabled=None if not args.quiet else False)
    try:
        report = drive(problem, planned, settings,
                       progress=lambda i, n: line.update(f"driving {bar(i, n)} step {i}/{n}"))
    finally:
        line.done()
    write_drive(report, out, planned, path)
    if path is not None:
        update_manifest([out], path.sha256 or "")
    print(f"{report.summary_line()}; report: {out}", flush=True)
    if not report.ok:
        raise VerificationFailedError(report.failure_message())
    return 0


def cmd_render(args: argparse.Namespace) -> int:
    """``render PATH``: the MP4, its still and close-up."""
    from ..files import FolderSink
    from ..io.manifest import update_manifest
    from ..io.pathfile import load_path
    from ..sim.gl import choose_gl_backend
    from ..workflow import check_film, film
    from .progress import ProgressLine, bar

    choose_gl_backend()
    from ..viz.video import closeup_name, still_name

    if _is_sequence(args.path_json):
        from .sequence import cmd_render_sequence

        return cmd_render_sequence(args)
    settings = render_settings(args)
    path = load_path(args.path_json)
    out = args.out or args.path_json.with_name(VIDEO_FILE)
    check_outputs("--out", files=[out], inputs=[args.path_json])  # a file name, before its stills' names
    outputs = [out, out.with_name(still_name(out.name)), out.with_name(closeup_name(out.name))]
    check_outputs("--out", files=outputs, inputs=[args.path_json])
    problem = _path_problem(path, "--out", outputs, {VIDEO_FILE, still_name(VIDEO_FILE), closeup_name(VIDEO_FILE)})
    from ..viz.video.video import check_frame_budget

    check_frame_budget(path.plan.smoothed, problem.space, settings)  # the numbers first, before the model
    _check_video(problem, settings)
    check_film(problem, path.plan, settings)
    sink = FolderSink(out.parent)
    line = ProgressLine()
    try:
        video = film(problem, path.plan, sink, settings, name=out.name,
                     progress=lambda i, n: line.update(f"rendering {bar(i, n)} frame {i}/{n}"))
    finally:
        line.done()
    update_manifest(sink.written, path.sha256 or "")
    closeup = f"; close-up: {out.parent / video.closeup}" if video.closeup is not None else ""
    print(f"video: {out} ({video.frames} frames, {video.seconds:.1f} s long, {video.size_bytes / 1e6:.2f} MB; "
          f"rendered in {video.wall_seconds:.1f} s, {video.rendered} pictures); still: "
          f"{out.parent / video.still}{closeup}")
    return 0


def cmd_figures(args: argparse.Namespace) -> int:
    """``figures PATH``: the figures; the clearance from ``verification.json`` when it
    verified these very bytes, else from a replay now."""
    from ..files import FolderSink
    from ..io.manifest import update_manifest
    from ..io.pathfile import load_path
    from ..io.verification import matching_verification
    from ..viz.figures import ClearanceData, figure_files
    from ..workflow import RUN_RESOLUTION, check_replay, draw, verify

    path = load_path(args.path_json)
    out_dir = args.out_dir or args.path_json.parent
    names = figure_files(trees=False)
    check_outputs("--out-dir", out_dir, [out_dir / name for name in names], inputs=[args.path_json])
    problem = _path_problem(path, "--out-dir", [out_dir / name for name in names], set(names))
    doc = matching_verification(path)
    sink = FolderSink(out_dir)
    if doc is not None:
        draw(problem, path.plan, sink, clearance=ClearanceData.from_json(doc))
    else:
        from ..sim.replay import ReplaySettings

        replay = ReplaySettings(resolution=RUN_RESOLUTION)
        check_replay(problem, path.plan, replay)
        draw(problem, path.plan, sink, verification=verify(problem, path.plan, replay))
    update_manifest(sink.written, path.sha256 or "")
    for f in sink.written:
        print(f"figure: {f}")
    return 0


def cmd_export(args: argparse.Namespace) -> int:
    """``export``: the MJCF model folder."""
    from ..sim.mjcf.export import check_export_folder
    from ..workflow import load_problem

    problem = load_problem(problem_source(args))
    out_dir = args.out_dir or Path("models") / problem.assembly.name
    inputs = problem_inputs(problem.source)
    advised(lambda: check_export_folder(out_dir, problem.assembly, inputs), "choose another --out-dir")
    from ..sim.mjcf import export_model

    t0 = time.perf_counter()
    files = export_model(out_dir, problem.assembly, problem.keyframes, thumbnail=not args.no_thumbnail, inputs=inputs)
    print(f"model: {len(files)} files in {out_dir} ({time.perf_counter() - t0:.1f} s)")
    return 0


def seed_list(seeds: list[int], shown: int = 10) -> str:
    """E.g. '3, 7, 12' or '1, 2, ..., 10 and 5 more'."""
    text = ", ".join(str(s) for s in seeds[:shown])
    return text + (f" and {len(seeds) - shown} more" if len(seeds) > shown else "")


def cmd_bench(args: argparse.Namespace) -> int:
    """``bench``: exit 0 when every run of the reference planner (the first of
    treemission's own, by default rrt-connect) found a path (in a sweep: whatever was
    found) and none of its paths penetrates in MuJoCo; otherwise 1, after the summary,
    naming the seeds."""
    if args.sequence:
        from .sequence import cmd_bench_sequence

        return cmd_bench_sequence(args)
    from functools import partial

    from ..assemblies.source import load_assembly, read_problem
    from ..bench.campaign import BenchSettings, Variant, bench_jobs, parse_sweep, sweep_sources
    from ..bench.executors import executor_from_spec
    from ..bench.plots import PLAN_TIMES_FILE, SUCCESS_FILE, SWEEP_FILE, write_plots
    from ..bench.report import summarize, sweep_table, table, write_csv
    from ..files import write_json_atomic
    from ..planning import DEFAULT_PLANNER
    from .progress import bench_progress

    outputs = [args.out_dir / name for name in (RUNS_FILE, SUMMARY_FILE, PLAN_TIMES_FILE, SUCCESS_FILE)]
    if args.sweep is not None:
        outputs.append(args.out_dir / SWEEP_FILE)
    check_outputs("--out-dir", args.out_dir, outputs)
    assembly, source = read_problem(problem_source(args))
    check_outputs("--out-dir", args.out_dir, outputs, problem_inputs(source))
    settings = advised(lambda: BenchSettings(seeds=args.seeds, budget=args.budget, verify=not args.no_verify,
                                             iterations=args.iterations,
                                             planners=tuple(args.planners or (DEFAULT_PLANNER,))),
                       "choose another --planner")
    variants = [Variant(source, assembly.default_resolution)]
    if args.sweep is not None:
        name, values = parse_sweep(args.sweep)
        variants = []
        for variant_source, value in advised(lambda: sweep_sources(source, name, values),
                                             "sweep a --set parameter of a built-in assembly"):
            variant = advised(partial(load_assembly, variant_source), f"check the values given to --sweep {name}")
            variants.append(Variant(variant_source, variant.default_resolution, (name, value)))
    out_dir: Path = args.out_dir
    executor = executor_from_spec(args.executor)
    check = getattr(executor, "check", None)
    if callable(check):
        check()  # a cluster that cannot be reached is refused before any work
    jobs = bench_jobs(variants, settings)
    planners = settings.ordered_planners()
    print(f"bench: {source.describe()}, {len(variants)} problem{'s' if len(variants) > 1 else ''} x "
          f"{settings.seeds} seeds x {len(planners)} planner{'s' if len(planners) > 1 else ''} = {len(jobs)} runs on "
          f"{executor.describe()}", flush=True)
    rows = executor.run(jobs, on_row=bench_progress(len(jobs)))
    summary = summarize(rows, settings.budget)
    written = [write_csv(rows, out_dir / RUNS_FILE), write_json_atomic(summary, out_dir / SUMMARY_FILE)]
    print(table(summary), flush=True)
    if args.sweep is not None:
        print(sweep_table(summary), flush=True)
    title = f"{source.describe()}, seeds 1-{settings.seeds}"
    written += write_plots(rows, out_dir, settings.budget, title=title)
    for f in written:
        print(f"wrote {f}")
    reference = jobs[0].label
    ours = [r for r in rows if r.planner == reference]
    failed = [r.seed for r in ours if not r.success]
    penetrating = sorted({r.seed for r in ours if r.verdict == "penetration"})
    problems = []
    if failed and args.sweep is None:
        limit = f"{settings.budget:g} s" + ("" if args.iterations is None else f" or {args.iterations} iterations")
        problems.append(f"{len(failed)} of {len(ours)} {reference} runs found no path within {limit} "
                        f"(seeds {seed_list(failed)}; a larger --budget or more --iterations may help)")
    if penetrating:
        problems.append(f"{reference} paths penetrate in MuJoCo (seeds {seed_list(penetrating)})")
    if problems:
        raise TreemissionError("bench: " + "; ".join(problems))
    return 0


COMMANDS: dict[str, Callable[[argparse.Namespace], int]] = {
    "run": cmd_run, "plan": cmd_plan, "sequence": cmd_sequence, "verify": cmd_verify, "drive": cmd_drive,
    "render": cmd_render, "figures": cmd_figures, "export": cmd_export, "bench": cmd_bench}
"""The command functions by subcommand."""

__all__ = ["COMMANDS", "load", "plan_settings"]

