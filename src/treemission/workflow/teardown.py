"""A whole disassembly, planned, proved and shown: :func:`run_sequence` plans the
sequence (:func:`~.sequence.plan_sequence`), replays every step in MuJoCo against the
parts still in place, draws the precedence figure and each step's clearance, films each
step and the whole teardown, and writes the report page, through a sink.
:func:`verify_sequence` replays the steps of a sequence read back from its file.
"""

from __future__ import annotations

import time
from collections.abc import Sequence
from contextlib import AbstractContextManager
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Protocol

from ..files import Sink, write_data
from ..sim.replay import ReplaySettings, VerificationReport
from .sequence import Attempt, DisassemblyProblem, SequenceResult, SequenceSettings, Step, plan_sequence
from .settings import RUN_RESOLUTION
from .stages import check_film, check_replay, film, fitted_replay, verify

if TYPE_CHECKING:
    from ..viz.video import RenderSettings

TEARDOWN_VIDEO = "teardown.mp4"
PRECEDENCE_FIGURE = "precedence.png"


@dataclass(frozen=True)
class SequenceRunSettings:
    """``sequence``: the planning; ``verify``: replay every step in MuJoCo; ``viz``:
    figures, videos and the page; ``replay``: the replay's settings (each step's frames
    are spaced to fit its budget, as ``run`` spaces them)."""

    sequence: SequenceSettings = field(default_factory=SequenceSettings)
    verify: bool = True
    replay: ReplaySettings = field(default_factory=lambda: ReplaySettings(resolution=RUN_RESOLUTION))
    viz: bool = True


def step_name(index: int, part: str) -> str:
    """The stem of step ``index``'s (0 first) files, e.g. ``"step1_lid"``."""
    return f"step{index + 1}_{part}"


class SequenceSink(Sink, Protocol):
    """Where :func:`run_sequence` writes: a :class:`~treemission.files.Sink` that also
    writes the sequence file and each step's verification; each returns the file's name."""

    def sequence(self, result: SequenceResult) -> str:
        """Write the sequence file of ``result``."""
        ...

    def step_verification(self, index: int, step: Step, report: VerificationReport) -> str:
        """Write the verification of step ``index`` (0 first)."""
        ...


class SequenceObserver:
    """What :func:`run_sequence` tells while it works (every method does nothing here)."""

    def attempted(self, attempt: Attempt) -> None:
        """One attempt at a part ended."""

    def planned(self, result: SequenceResult, name: str) -> None:
        """The sequence is planned and written as ``name``."""

    def replaying(self, index: int, done: int, total: int) -> None:
        """Step ``index``'s replay progress, in frames."""

    def verified(self, index: int, report: VerificationReport, name: str) -> None:
        """Step ``index``'s replay is written as ``name``."""

    def filmed(self, index: int | None, name: str) -> None:
        """Step ``index``'s video (None: the whole teardown's) is written as ``name``."""


@dataclass(frozen=True)
class SequenceRunResult:
    """What :func:`run_sequence` made: the sequence, each step's verification (None
    without ``verify``), the files written by kind, and the time each stage took (s)."""

    sequence: SequenceResult
    verifications: tuple[VerificationReport | None, ...]
    figures: tuple[str, ...] = ()
    videos: tuple[str, ...] = ()
    teardown: str | None = None
    page: str | None = None
    timings: dict[str, float] = field(default_factory=dict)

    @property
    def verified(self) -> bool:
        """True when every step was replayed and each replay is verified."""
        return bool(self.verifications) and all(r is not None and r.verdict == "verified"
                                                for r in self.verifications)


class _Prefixed:
    """A sink that writes ``name`` as ``prefix + name`` through another."""

    def __init__(self, sink: Sink, prefix: str) -> None:
        self.sink, self.prefix, self.folder = sink, prefix, sink.folder

    def open(self, name: str) -> AbstractContextManager[Path]:
        return self.sink.open(self.prefix + name)


def _replays(dp: DisassemblyProblem, steps: Sequence[Step], settings: ReplaySettings) -> list[ReplaySettings]:
    """Each step's replay settings, fitted to its budget and checked before any work."""
    out = []
    for step in steps:
        problem = dp.stage(step.part, step.present)
        replay = fitted_replay(problem, step.plan, settings)
        check_replay(problem, step.plan, replay)
        out.append(replay)
    return out


def verify_sequence(dp: DisassemblyProblem, steps: Sequence[Step], settings: ReplaySettings | None = None,
                    observer: SequenceObserver | None = None, sink: SequenceSink | None = None
                    ) -> list[VerificationReport]:
    """Replay each step's path in the MuJoCo scene of its stage (the fixed parts and the
    parts still in place; the removed ones gone). Every step's budget is checked first."""
    observer = observer or SequenceObserver()
    replays = _replays(dp, steps, settings or ReplaySettings(resolution=RUN_RESOLUTION))
    reports = []
    for i, (step, replay) in enumerate(zip(steps, replays, strict=True)):
        problem = dp.stage(step.part, step.present)
        report = verify(problem, step.plan, replay,
                        progress=lambda done, total, i=i: observer.replaying(i, done, total))  # type: ignore[misc]
        name = sink.step_verification(i, step, report) if sink is not None else ""
        observer.verified(i, report, name)
        reports.append(report)
    return reports


def run_sequence(dp: DisassemblyProblem, seed: int, sink: SequenceSink, settings: SequenceRunSettings | None = None,
                 render: RenderSettings | None = None, observer: SequenceObserver | None = None) -> SequenceRunResult:
    """Plan the sequence, write its file, then verify, draw, film and write the page.

    The camera and picture size are checked against the first step's model before
    planning; each step's replay and video budgets after planning, before anything is
    written."""
    settings = settings or SequenceRunSettings()
    observer = observer or SequenceObserver()
    t0 = time.perf_counter()
    names = dp.disassembly.part_names
    if settings.viz:
        from ..viz.video import RenderSettings
        from ..viz.video.scene import check_image_size, resolve_camera

        render = render or RenderSettings()
        first = dp.stage(names[0], names)
        resolve_camera(first.model, render.camera)
        check_image_size(first.model, render.width, render.height)
    result = plan_sequence(dp, seed, settings.sequence, progress=observer.attempted)
    timings = {"planning": result.seconds}
    replays = _replays(dp, result.steps, settings.replay) if settings.verify else []
    if settings.viz:
        assert render is not None
        for step in result.steps:
            check_film(dp.stage(step.part, step.present), step.plan, render)
    sequence_file = sink.sequence(result)
    observer.planned(result, sequence_file)
    reports: list[VerificationReport | None] = [None] * len(result.steps)
    if settings.verify:
        started = time.perf_counter()
        for i, (step, replay) in enumerate(zip(result.steps, replays, strict=True)):
            problem = dp.stage(step.part, step.present)
            found = verify(problem, step.plan, replay,
                           progress=lambda done, total, i=i: observer.replaying(i, done, total))  # type: ignore[misc]
            observer.verified(i, found, sink.step_verification(i, step, found))
            reports[i] = found
        timings["verification"] = time.perf_counter() - started
    figures: list[str] = []
    videos: list[str] = []
    teardown = None
    if settings.viz:
        assert render is not None
        started = time.perf_counter()
        figures.append(draw_precedence(result, sink))
        for i, (step, checked) in enumerate(zip(result.steps, reports, strict=True)):
            if checked is not None:
                figures.append(_step_clearance(dp, i, step, checked, sink))
        timings["figures"] = time.perf_counter() - started
        started = time.perf_counter()
        chapters = []
        from ..viz.video.teardown import Chapter, join_chapters

        for i, (step, checked) in enumerate(zip(result.steps, reports, strict=True)):
            problem = dp.stage(step.part, step.present)
            video = film(problem, step.plan, sink, render, verification=checked, name=f"{step_name(i, step.part)}.mp4")
            videos.append(video.mp4)
            observer.filmed(i, video.mp4)
            verdict = "" if checked is None else checked.summary_line()
            chapters.append(Chapter(sink.folder / video.mp4, _title(i, len(result.steps), step, verdict)))
        if chapters:
            join_chapters(sink, TEARDOWN_VIDEO, chapters, render.fps, render.crf)
            teardown = TEARDOWN_VIDEO
            observer.filmed(None, TEARDOWN_VIDEO)
        timings["video"] = time.perf_counter() - started
    timings["run in all, so far"] = time.perf_counter() - t0
    page = write_sequence_page(result, reports, sink, sequence_file, figures, videos, teardown, timings)
    return SequenceRunResult(result, tuple(reports), tuple(figures), tuple(videos), teardown, page, timings)


def _title(index: int, total: int, step: Step, verdict: str) -> tuple[str, ...]:
    present = ", ".join(step.present) if step.present else "no other removable part"
    lines = [f"Step {index + 1} of {total}: {step.part} comes out", f"still in place: {present}"]
    if verdict:
        lines.append(verdict.split(";")[0])
    return tuple(lines)


def draw_precedence(result: SequenceResult, sink: Sink) -> str:
    """Write ``precedence.png`` of ``result``; returns its name."""
    from ..viz.figures.canvas import save_png
    from ..viz.figures.precedence import PartNode, precedence_figure
    from ..viz.figures.settings import FigureSettings

    seconds = {a.part: a.seconds for a in result.attempts if a.success}
    nodes = []
    gone: list[str] = []
    for i, step in enumerate(result.steps):
        note = ""
        if result.blocking is not None:
            free = len(result.blocking.free_directions(step.part, gone))
            note = f"{free} of {len(result.blocking.directions)} straight lines out"
        nodes.append(PartNode(step.part, i + 1, seconds.get(step.part), note))
        gone.append(step.part)
    for part in result.stuck:
        blockers = ", ".join(name for name, _ in result.blockers(part)[:3])
        nodes.append(PartNode(part, None, None, f"blocked by {blockers}" if blockers else ""))
    state = "taken apart" if result.complete else f"{len(result.stuck)} part(s) did not come out"
    title = f"{result.name}: {state}, order {' -> '.join(result.order) or '(none)'}"
    fig = precedence_figure(nodes, result.precedence(), title, FigureSettings())
    return save_png(fig, sink, PRECEDENCE_FIGURE)


def _step_clearance(dp: DisassemblyProblem, index: int, step: Step, report: VerificationReport, sink: Sink) -> str:
    from ..viz.figures import ClearanceData, draw_clearance

    problem = dp.stage(step.part, step.present)
    prefixed = _Prefixed(sink, f"{step_name(index, step.part)}_")
    name = draw_clearance(problem.assembly, problem.space, step.plan, prefixed, ClearanceData.of(report))
    return prefixed.prefix + name


def sequence_rows(result: SequenceResult, reports: Sequence[VerificationReport | None]) -> list[tuple[str, ...]]:
    """The sequence table: per step (and per part that did not come out) its number,
    part, the parts still in place, planning time, path length and MuJoCo's verdict."""
    seconds = {a.part: a.seconds for a in result.attempts if a.success}
    rows: list[tuple[str, ...]] = []
    for i, (step, report) in enumerate(zip(result.steps, reports, strict=True)):
        verdict = "not replayed" if report is None else report.summary_line()
        rows.append((str(i + 1), step.part, ", ".join(step.present) or "-", f"{seconds.get(step.part, 0.0):.2f} s",
                     f"{step.plan.stats.smoothed_length_mm:.0f}", verdict))
    for part in result.stuck:
        blockers = ", ".join(f"{name} ({n})" for name, n in result.blockers(part)[:4]) or "-"
        rows.append(("-", part, ", ".join(p for p in result.stuck if p != part) or "-", "-", "-",
                     f"did not come out; its searches ran into {blockers}"))
    return rows


SEQUENCE_HEADERS = ("step", "part", "still in place", "planned in", "path (metric, mm)", "MuJoCo")


def write_sequence_page(result: SequenceResult, reports: Sequence[VerificationReport | None], sink: Sink,
                        sequence_file: str, figures: Sequence[str], videos: Sequence[str], teardown: str | None,
                        timings: dict[str, float]) -> str:
    """Write the sequence's ``index.html`` through ``sink``: the sequence table at the
    top, then the timings, the teardown video, the precedence figure and each step's
    clearance."""
    from ..viz.report import PAGE_FILE, Page, Table, page_html

    checked = [r for r in reports if r is not None]
    if not result.complete:
        verdict, kind = f"{', '.join(result.stuck)} did not come out: see the table", "bad"
    elif checked and len(checked) == len(reports) and all(r.verdict == "verified" for r in checked):
        verdict, kind = f"taken apart in {len(result.steps)} steps, every step verified in MuJoCo", "ok"
    elif any(r.verdict == "penetration" for r in checked):
        verdict, kind = "taken apart, but MuJoCo found penetration in a step: see the table", "bad"
    else:
        verdict, kind = f"taken apart in {len(result.steps)} steps; not every step verified", "unknown"
    numbers = tuple((k, f"{v:.2f} s") for k, v in timings.items())
    captions = {PRECEDENCE_FIGURE: "The order the parts came out in, and which part must leave before which."}
    shown = [(f, captions.get(f, f"MuJoCo's clearance along {f.split('_clearance')[0]}.")) for f in figures]
    links = [(sequence_file, sequence_file)] + [(v, v) for v in videos]
    page = Page(title=f"{result.name}: disassembly sequence", verdict=verdict, verdict_class=kind,
                tables=(Table("Sequence", SEQUENCE_HEADERS, tuple(sequence_rows(result, reports))),),
                numbers=numbers, figures=tuple(shown), video=teardown, links=tuple(links))
    with sink.open(PAGE_FILE) as tmp:
        write_data(tmp, page_html(page).encode("utf-8"))
    return PAGE_FILE


__all__ = ["PRECEDENCE_FIGURE", "TEARDOWN_VIDEO", "SequenceObserver", "SequenceRunResult", "SequenceRunSettings",
           "SequenceSink", "run_sequence", "sequence_rows", "step_name", "verify_sequence", "write_sequence_page"]
