"""``treemission sequence``, and ``verify`` / ``render`` of a sequence file: a thin client
of :mod:`treemission.workflow.sequence` and :mod:`treemission.workflow.teardown`."""

from __future__ import annotations

import argparse
import time
from pathlib import Path
from typing import TYPE_CHECKING

from ..errors import InputError, SequenceIncompleteError, VerificationFailedError
from .common import (
    MANIFEST_NAME,
    PAGE_FILE,
    advised,
    check_manifest_slot,
    check_outputs,
    problem_inputs,
    problem_source,
    render_settings,
    say,
    seed_of,
)

if TYPE_CHECKING:
    from ..io.sequencefile import SequenceFile
    from ..sim.replay import VerificationReport
    from ..workflow.sequence import Attempt, DisassemblyProblem, SequenceResult, SequenceSettings

SEQUENCE_FILE = "sequence.json"
TEARDOWN_VIDEO = "teardown.mp4"
PRECEDENCE_FIGURE = "precedence.png"
"""File names of a sequence's set (spelled here so that this module stays light to import)."""


def sequence_settings(args: argparse.Namespace, dp: DisassemblyProblem) -> SequenceSettings:
    """The planning settings of ``sequence``; a planner that cannot plan some part's
    space is refused before any work."""
    from ..planning import Budget, make_planner, planner_traits
    from ..planning.smoothing import SmoothingSettings
    from ..workflow import PlanSettings
    from ..workflow.sequence import SEQUENCE_PLANNER, SequenceSettings

    spec: str = args.planner or SEQUENCE_PLANNER
    planner = advised(lambda: make_planner(spec), "check --planner")
    only = planner_traits(planner).space
    if only is not None:
        names = dp.disassembly.part_names
        for name in names:
            space = dp.stage(name, names).space.name
            if space != only:
                raise InputError(f"--planner {spec} plans in {only} only, and {name} is planned in {space}; choose "
                                 f"another --planner")
    budget = Budget(iterations=args.iterations, seconds=args.step_budget)
    plan = PlanSettings(planner=spec, budget=budget, smoothing=SmoothingSettings(attempts=args.smooth_attempts))
    return SequenceSettings(plan=plan, strategy=args.strategy)


class _SequenceLines:
    """What ``sequence`` prints as the workflow goes (a :class:`SequenceObserver`)."""

    def __init__(self, args: argparse.Namespace, folder: Path) -> None:
        from .progress import ProgressLine

        self.args, self.folder = args, folder
        self.line = ProgressLine(enabled=None if not args.quiet else False)

    def attempted(self, attempt: Attempt) -> None:
        state = "came out" if attempt.success else "did not come out"
        detail = f"{attempt.iterations} iterations, {attempt.seconds:.2f} s"
        if not attempt.success:
            touched = ", ".join(f"{name} ({n})" for name, n in attempt.touched[:3])
            detail += f"; ran into {touched}" if touched else f"; {attempt.reason}"
        say(self.args, f"stage {attempt.stage + 1}: {attempt.part} {state} ({detail})")

    def planned(self, result: SequenceResult, name: str) -> None:
        order = " -> ".join(result.order) or "(none)"
        stuck = "" if result.complete else "; did not come out: " + ", ".join(result.stuck)
        say(self.args, f"order: {order}{stuck} (planned in {result.seconds:.1f} s)")
        say(self.args, f"sequence: {self.folder / name}")

    def replaying(self, index: int, done: int, total: int) -> None:
        from .progress import bar

        self.line.update(f"verifying step {index + 1} {bar(done, total)} frame {done}/{total}")

    def verified(self, index: int, report: VerificationReport, name: str) -> None:
        self.line.done()
        say(self.args, f"step {index + 1}: {report.summary_line()}" + (f"; {self.folder / name}" if name else ""))

    def filmed(self, index: int | None, name: str) -> None:
        say(self.args, f"{'teardown video' if index is None else f'step {index + 1} video'}: {self.folder / name}")


def _stuck_error(result: SequenceResult, where: Path) -> SequenceIncompleteError:
    parts = []
    for part in result.stuck:
        blockers = ", ".join(f"{name} ({n})" for name, n in result.blockers(part)[:3])
        parts.append(f"{part}{f' (its searches ran into {blockers})' if blockers else ''}")
    done = f"the {len(result.steps)} steps that came out are" if result.steps else "no part came out; the attempts are"
    return SequenceIncompleteError(f"did not come out: {'; '.join(parts)}; {done} in {where}")


def cmd_sequence(args: argparse.Namespace) -> int:
    """``sequence``: plan every step, verify, draw, film, write the page."""
    from ..io.sequencefolder import SequenceFolder
    from ..sim.replay import ReplaySettings
    from ..workflow.sequence import load_disassembly
    from ..workflow.settings import RUN_RESOLUTION
    from ..workflow.teardown import SequenceObserver, SequenceRunSettings, run_sequence

    t0 = time.perf_counter()
    out_dir: Path = args.out_dir
    names = [SEQUENCE_FILE, MANIFEST_NAME, PAGE_FILE]
    render = None
    if not args.no_viz:
        render = render_settings(args)
        names += [PRECEDENCE_FIGURE, TEARDOWN_VIDEO]
    check_outputs("--out-dir", out_dir, [out_dir / n for n in names])
    check_manifest_slot(out_dir)
    dp = load_disassembly(problem_source(args))
    inputs = problem_inputs(dp.source)
    check_outputs("--out-dir", out_dir, [out_dir / n for n in names], inputs)
    planning = sequence_settings(args, dp)
    settings = SequenceRunSettings(sequence=planning, verify=not args.no_verify,
                                   replay=ReplaySettings(resolution=RUN_RESOLUTION), viz=not args.no_viz)
    seed = seed_of(args)
    say(args, f"seed {seed}")
    d = dp.disassembly
    say(args, f"{d.name}: {len(d.removable)} removable parts ({', '.join(d.part_names)}), "
              f"{len(d.fixed)} fixed ({', '.join(p.name for p in d.fixed) or 'none'})")
    folder = SequenceFolder(out_dir, seed, keep=inputs)
    lines = _SequenceLines(args, out_dir)
    observer: SequenceObserver = lines  # type: ignore[assignment]
    try:
        result = advised(lambda: run_sequence(dp, seed, folder, settings, render, observer),
                         "check the parts' places in the problem")
    finally:
        lines.line.done()
    say(args, f"page: {out_dir / (result.page or PAGE_FILE)}")
    say(args, f"manifest: {folder.finish()}")
    s = result.sequence
    checked = [r for r in result.verifications if r is not None]
    proof = ("every step verified in MuJoCo" if checked and result.verified else
             "MuJoCo check skipped (--no-verify)" if not checked else "not every step verified in MuJoCo")
    print(f"{d.name}: {len(s.steps)} of {len(s.parts)} parts out ({' -> '.join(s.order) or 'none'}), {proof} "
          f"({time.perf_counter() - t0:.1f} s in all)", flush=True)
    if not s.complete:
        raise _stuck_error(s, out_dir / SEQUENCE_FILE)
    if checked and not result.verified:
        bad = next(r for r in checked if r.verdict != "verified")
        raise VerificationFailedError(bad.failure_message())
    return 0


def _sequence_problem(sequence: SequenceFile) -> DisassemblyProblem:
    """The disassembly a sequence file was planned for, its files' bytes checked."""
    from ..workflow.sequence import load_disassembly

    return load_disassembly(sequence.source)


def cmd_verify_sequence(args: argparse.Namespace) -> int:
    """``verify SEQUENCE``: replay every step; write each step's report next to the file."""
    from ..io.manifest import update_manifest
    from ..io.sequencefile import load_sequence
    from ..sim.replay import ReplaySettings
    from ..workflow.settings import RUN_RESOLUTION
    from ..workflow.teardown import SequenceObserver, step_name, verify_sequence

    if args.out is not None:
        raise InputError("a sequence file's reports are written next to it, one per step; drop --out")
    if getattr(args, "backend", "c") != "c":
        raise InputError("a sequence file's steps are replayed by MuJoCo's C library; drop --backend")
    sequence = load_sequence(args.path_json)
    folder = args.path_json.parent
    outputs = [folder / f"{step_name(i, s.part)}_verification.json" for i, s in enumerate(sequence.steps)]
    check_outputs("--out", files=outputs, inputs=[args.path_json])
    dp = _sequence_problem(sequence)
    check_outputs("--out", files=outputs, inputs=[args.path_json, *problem_inputs(dp.source)])
    resolution = RUN_RESOLUTION if args.resolution is None else args.resolution
    from ..files import FolderSink, json_bytes, write_data

    sink = FolderSink(folder)

    class Lines(SequenceObserver):
        def verified(self, index: int, report: VerificationReport, name: str) -> None:
            step = sequence.steps[index]
            doc = report.to_json()
            doc["sequence"] = {"file": args.path_json.name, "sha256": sequence.sha256, "step": index + 1,
                               "part": step.part}
            with sink.open(outputs[index].name) as tmp:
                write_data(tmp, json_bytes(doc))
            print(f"step {index + 1} ({step.part}): {report.summary_line()}; report: {outputs[index]}", flush=True)

    reports = verify_sequence(dp, sequence.steps, ReplaySettings(resolution=resolution), Lines())
    update_manifest(sink.written, sequence.sha256 or "")
    bad = [r for r in reports if not r.ok]
    print(f"{len(reports) - len(bad)} of {len(reports)} steps verified", flush=True)
    if bad:
        raise VerificationFailedError(bad[0].failure_message())
    return 0


def cmd_render_sequence(args: argparse.Namespace) -> int:
    """``render SEQUENCE``: each step's video and the teardown video, next to the file."""
    from ..files import FolderSink
    from ..io.manifest import update_manifest
    from ..io.sequencefile import load_sequence
    from ..viz.video import closeup_name, still_name
    from ..viz.video.teardown import Chapter, join_chapters
    from ..workflow import check_film, film
    from ..workflow.teardown import step_name

    settings = render_settings(args)
    sequence = load_sequence(args.path_json)
    folder = args.path_json.parent
    target = args.out or folder / TEARDOWN_VIDEO
    if target.parent != folder:
        raise InputError("a sequence's videos are written next to its file; --out may only rename teardown.mp4")
    videos = [f"{step_name(i, s.part)}.mp4" for i, s in enumerate(sequence.steps)]
    outputs = [target] + [folder / n for v in videos for n in (v, still_name(v), closeup_name(v))]
    check_outputs("--out", files=outputs, inputs=[args.path_json])
    dp = _sequence_problem(sequence)
    check_outputs("--out", files=outputs, inputs=[args.path_json, *problem_inputs(dp.source)])
    if not sequence.steps:
        raise InputError(f"{args.path_json} holds no step to film")
    for step in sequence.steps:
        check_film(dp.stage(step.part, step.present), step.plan, settings)
    sink = FolderSink(folder)
    chapters = []
    for i, (step, name) in enumerate(zip(sequence.steps, videos, strict=True)):
        video = film(dp.stage(step.part, step.present), step.plan, sink, settings, name=name)
        print(f"step {i + 1} video: {folder / video.mp4}", flush=True)
        present = ", ".join(step.present) or "no other removable part"
        chapters.append(Chapter(folder / video.mp4, (f"Step {i + 1} of {len(sequence.steps)}: {step.part} comes out",
                                                     f"still in place: {present}")))
    frames = join_chapters(sink, target.name, chapters, settings.fps, settings.crf)
    update_manifest(sink.written, sequence.sha256 or "")
    print(f"teardown video: {target} ({frames} frames)", flush=True)
    return 0


SEQUENCE_RUNS = "sequence_runs.csv"
SEQUENCE_SUMMARY = "sequence_summary.json"


def cmd_bench_sequence(args: argparse.Namespace) -> int:
    """``bench --sequence``: seeds 1..N of the problem's order against a random order;
    exit 1 when some sequence of the problem's order did not take every part out."""
    from ..bench.sequences import bench_sequences, sequence_table, summarize_sequences, write_sequence_rows
    from ..files import write_json_atomic
    from ..planning import Budget
    from ..sim.replay import ReplaySettings
    from ..workflow import PlanSettings
    from ..workflow.sequence import SEQUENCE_PLANNER, SequenceSettings, load_disassembly
    from ..workflow.settings import RUN_RESOLUTION

    if args.sweep is not None or (args.planners and len(args.planners) > 1):
        raise InputError("bench --sequence takes one --planner and no --sweep")
    out_dir: Path = args.out_dir
    outputs = [out_dir / SEQUENCE_RUNS, out_dir / SEQUENCE_SUMMARY]
    check_outputs("--out-dir", out_dir, outputs)
    dp = load_disassembly(problem_source(args))
    check_outputs("--out-dir", out_dir, outputs, problem_inputs(dp.source))
    spec = args.planners[0] if args.planners else SEQUENCE_PLANNER
    budget = Budget(iterations=args.iterations or 10_000, seconds=args.budget)
    settings = SequenceSettings(plan=PlanSettings(planner=spec, budget=budget), probes=0)
    replay = None if args.no_verify else ReplaySettings(resolution=RUN_RESOLUTION)
    print(f"bench: {dp.source.describe()} taken apart, seeds 1-{args.seeds}, the problem's order against a random "
          f"one", flush=True)

    def shown(row: object) -> None:
        from ..bench.sequences import SequenceRow

        assert isinstance(row, SequenceRow)
        print(f"  seed {row.seed} {row.strategy}: {row.parts_out}/{row.parts} parts out in {row.seconds:.2f} s, "
              f"{row.attempts} attempts ({' -> '.join(row.order)})", flush=True)

    rows = bench_sequences(dp, args.seeds, settings, replay=replay, on_row=shown)
    summary = summarize_sequences(rows)
    print(sequence_table(summary), flush=True)
    out_dir.mkdir(parents=True, exist_ok=True)
    written = [write_sequence_rows(rows, out_dir / SEQUENCE_RUNS),
               write_json_atomic(summary, out_dir / SEQUENCE_SUMMARY)]
    for f in written:
        print(f"wrote {f}")
    failed = [r.seed for r in rows if r.strategy == "first" and not r.success]
    if failed:
        raise SequenceIncompleteError(f"{len(failed)} of {args.seeds} sequences in the problem's order left parts in "
                                      f"place (seeds {', '.join(map(str, failed[:10]))})")
    return 0


__all__ = ["cmd_bench_sequence", "cmd_render_sequence", "cmd_sequence", "cmd_verify_sequence"]
