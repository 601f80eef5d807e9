"""The stages over a :class:`~treemission.workflow.problem.Problem`: :func:`plan`,
:func:`verify`, :func:`draw`, :func:`film` and :func:`run`, which strings them together.

Stages take and return objects in memory (:class:`~treemission.planning.plan.Plan`,
:class:`~treemission.sim.replay.VerificationReport`, :class:`RunResult`); files are
written only through a sink (:class:`~treemission.files.Sink`, and for ``run`` a
:class:`RunSink` that also records the plan and the report, implemented by
:mod:`treemission.io`). The only randomness is the ``np.random.Generator`` made from the
seed: first a goal drawn from a goal region (if the assembly has one), then the planner,
then the smoother.
"""

from __future__ import annotations

import dataclasses
import time
from dataclasses import asdict, dataclass, field
from typing import TYPE_CHECKING, Protocol

import numpy as np

from ..collision import AssemblyChecker
from ..errors import InputError, PlanningFailedError
from ..files import Sink, write_data
from ..model.assembly import Placement
from ..planning import ProgressFn, make_planner, split_spec
from ..planning.plan import Plan, PlanStats
from ..planning.smoothing import shortcut
from ..sim.replay import ReplaySettings, VerificationReport
from ..spaces import path_length
from .endpoints import check_free, check_in_volume, goal_state, pose_text
from .problem import Problem
from .settings import RUN_RESOLUTION, PlanSettings, RunSettings

if TYPE_CHECKING:
    from ..viz.video import RenderResult, RenderSettings



def plan(problem: Problem, seed: int, settings: PlanSettings | None = None,
         progress: ProgressFn | None = None, checker: AssemblyChecker | None = None) -> Plan:
    """Check start and goal, search with the settings' planner, smooth by shortcutting.

    ``checker``: the validity checker to plan with (default: the problem's, at the
    settings' collision settings).

    Raises :class:`PoseInCollisionError` for a start or goal in collision (the floor
    included), :class:`InputError` for one outside the working volume or a bad setting,
    and :class:`PlanningFailedError` when the budget runs out.
    """
    settings = settings or PlanSettings()
    name, _ = split_spec(settings.planner)
    planner = make_planner(settings.planner)
    collision = settings.collision or problem.collision_settings()
    assembly, space = problem.assembly, problem.space
    start = space.from_placement(assembly.start)
    # What the numbers alone refuse, before the checker is built.
    check_in_volume(start, assembly.volume, "start")
    if isinstance(assembly.goal, Placement):
        check_in_volume(space.from_placement(assembly.goal), assembly.volume, "goal")
    checker = checker or problem.checker(collision)
    rng = np.random.default_rng(seed)
    goal = goal_state(assembly, space, checker, rng)
    for state, what in ((start, "start"), (goal, "goal")):
        check_in_volume(state, assembly.volume, what)
        check_free(checker, state, what, pose_text(space, state))
    c = checker.counters
    checks0, fcl0, motions0 = c.poses, c.fcl, c.segments
    solution = planner.solve(space, checker, start, goal, rng, settings.budget, progress)
    plan_checks, plan_fcl, plan_motions = c.poses - checks0, c.fcl - fcl0, c.segments - motions0
    if solution.path is None:
        graph = solution.graph
        sizes = ", ".join(f"{name} of {graph.count(name)} nodes" for name in graph.component_names)
        failed = PlanStats(planner=name, iterations=solution.stats.iterations, plan_seconds=solution.stats.seconds,
                           plan_collision_checks=int(plan_checks), plan_fcl_queries=int(plan_fcl),
                           plan_motion_checks=int(plan_motions), extra=dict(solution.stats.extra))
        raise PlanningFailedError(f"no path found in {solution.stats.iterations} iterations"
                                  f"{f' ({sizes})' if sizes else ''}", stats=failed, graph=solution.graph)
    smooth = shortcut(space, checker, solution.path, rng, settings.smoothing)
    stats = PlanStats(
        planner=name, iterations=solution.stats.iterations, plan_seconds=solution.stats.seconds,
        smooth_seconds=smooth.seconds, shortcuts=smooth.shortcuts, plan_collision_checks=int(plan_checks),
        plan_fcl_queries=int(plan_fcl), plan_motion_checks=int(plan_motions),
        smooth_collision_checks=int(c.poses - checks0 - plan_checks), smooth_fcl_queries=int(c.fcl - fcl0 - plan_fcl),
        raw_length_mm=path_length(space, solution.path), smoothed_length_mm=path_length(space, smooth.path),
        extra=dict(solution.stats.extra))
    recorded = {"planner": settings.planner, "budget": asdict(settings.budget), "collision": asdict(collision),
                "smoothing": asdict(settings.smoothing), "space": asdict(space.settings)}
    return Plan(source=problem.source, space=space.name, seed=seed, raw=solution.path, smoothed=smooth.path,
                stats=stats, settings=recorded, graph=solution.graph)


TIMING_KEYS = ("plan_seconds", "smooth_seconds")
"""Stats that vary from run to run; everything else is fixed by the seed."""


VOLUME_TOLERANCE = 1e-9
"""A waypoint's position may lie this far outside the working volume, relative to the
volume's extent (at least 1 mm): the rounding of an interpolation between two states on
its boundary. The planner itself never leaves the volume (it samples in it, and the
volume is convex)."""


def check_plan(problem: Problem, plan: Plan) -> None:
    """:class:`InputError` unless ``plan`` was planned in this problem's space and every
    waypoint's position (raw and smoothed) lies in the problem's working volume."""
    if plan.space != problem.space.name:
        raise InputError(f"the path was planned in the {plan.space} space, but {problem.assembly.moving.name} "
                         f"moves in {problem.space.name}")
    volume = problem.assembly.volume
    lower, upper = np.asarray(volume.lower), np.asarray(volume.upper)
    slack = VOLUME_TOLERANCE * max(1.0, float(np.max(upper - lower)))
    for key, states in (("smoothed", plan.smoothed), ("raw", plan.raw)):
        if len(states) == 0:
            continue
        positions = np.asarray(states, dtype=np.float64)[:, :3]
        outside = np.flatnonzero(np.any((positions < lower - slack) | (positions > upper + slack), axis=1))
        if outside.size:
            i = int(outside[0])
            shown = ", ".join(f"{v:g}" for v in positions[i])
            box = ", ".join(f"{axis} {lo:g}..{hi:g}" for axis, lo, hi in zip("xyz", lower, upper, strict=True))
            raise InputError(f"the path's '{key}'[{i}] position ({shown}) mm lies outside the working volume of "
                             f"{problem.assembly.name} ({box} mm): it was not planned for this problem")


def check_replay(problem: Problem, plan: Plan, settings: ReplaySettings) -> int:
    """The replay's frame count; :class:`InputError` when it is beyond its budget
    (counted without building the model)."""
    from ..sim.replay import check_budget

    check_plan(problem, plan)
    return check_budget(plan.smoothed, problem.space, settings)


def fitted_replay(problem: Problem, plan: Plan, settings: ReplaySettings,
                  coarsest: float = RUN_RESOLUTION) -> ReplaySettings:
    """``settings``, with frames spaced farther apart, up to ``coarsest`` mm, where the
    replay of ``plan`` would exceed its frame budget at their resolution (a path that
    keeps very little clearance asks for very fine frames): where its frames are then too
    far apart to prove the path free the verdict says "inconclusive", not an error after
    the planning is done. A path beyond the budget even at ``coarsest`` is left to
    :func:`check_replay` to refuse."""
    from ..sim.replay import replay_frames

    limit = max(coarsest, settings.resolution)
    for _ in range(8):
        frames = replay_frames(plan.smoothed, problem.space, settings)
        if frames <= settings.max_frames or settings.resolution >= limit:
            break
        wider = settings.resolution * 1.05 * frames / settings.max_frames
        settings = dataclasses.replace(settings, resolution=min(limit, wider))
    return settings


VERIFY_BACKENDS = ("c", "warp")
"""What :func:`verify` replays on: MuJoCo's C library frame by frame, or MuJoCo Warp's CPU
device in batches of worlds (:mod:`treemission.sim.batch`, the optional extra ``warp``)."""


def verify(problem: Problem, plan: Plan, settings: ReplaySettings | None = None,
           progress: ProgressFn | None = None, backend: str = "c") -> VerificationReport:
    """Replay ``plan``'s smoothed path in the problem's MuJoCo model: penetration and
    clearance, and the verdict (see :mod:`treemission.sim.replay`), on ``backend`` (one
    of :data:`VERIFY_BACKENDS`; Warp reports no progress)."""
    from ..sim.replay import verify_path

    if backend not in VERIFY_BACKENDS:
        raise InputError(f"unknown replay backend {backend!r}; choose one of {', '.join(VERIFY_BACKENDS)}")
    settings = settings or ReplaySettings()
    check_replay(problem, plan, settings)
    if backend == "warp":
        from ..sim.batch import check_warp
        from ..sim.batch import verify_path as verify_on_warp

        check_warp()
        report = verify_on_warp(plan.smoothed, problem.space, problem.model, settings,
                                decomposition_error_mm=problem.decomposition_error)
    else:
        report = verify_path(plan.smoothed, problem.space, problem.model, settings, progress,
                             decomposition_error_mm=problem.decomposition_error)
    return dataclasses.replace(report, meshes=problem.meshes)


def draw(problem: Problem, plan: Plan, sink: Sink, verification: VerificationReport | None = None,
         clearance: object = None) -> list[str]:
    """Write the figures of ``plan`` through ``sink``; returns their names. ``trees.png``
    needs the planner's graph (a plan read from a file has none); ``clearance.png`` a
    verification (or ``clearance``, a :class:`~treemission.viz.figures.ClearanceData`)."""
    from ..viz.figures import ClearanceData, draw_figures

    check_plan(problem, plan)
    data = ClearanceData.of(verification) if verification is not None else clearance
    assert data is None or isinstance(data, ClearanceData)
    return draw_figures(problem.assembly, problem.space, plan, sink, clearance=data)


def check_film(problem: Problem, plan: Plan, settings: RenderSettings) -> None:
    """The camera, the picture size and the frame count against the model that films,
    :class:`InputError` before any work."""
    from ..viz.video.scene import check_image_size, resolve_camera
    from ..viz.video.video import check_frame_budget

    check_plan(problem, plan)
    resolve_camera(problem.model, settings.camera)
    check_image_size(problem.model, settings.width, settings.height)
    check_frame_budget(plan.smoothed, problem.space, settings)


def film(problem: Problem, plan: Plan, sink: Sink, settings: RenderSettings | None = None,
         verification: VerificationReport | None = None, name: str = "removal.mp4",
         progress: ProgressFn | None = None) -> RenderResult:
    """Render the MP4 of ``plan`` (and its still and close-up) through ``sink``. With
    ``verification`` the captions and the tightest moment come from its frames (no
    second replay)."""
    from ..viz.video import RenderSettings, render_video

    settings = settings or RenderSettings()
    check_plan(problem, plan)
    return render_video(plan.smoothed, problem.assembly, problem.space, sink, name, settings,
                        model=problem.model, progress=progress, verification=verification)


class RunSink(Sink, Protocol):
    """Where :func:`run` writes: a :class:`~treemission.files.Sink` that also writes the
    plan (the path file) and the verification report; each returns the file's name."""

    def plan(self, plan: Plan) -> str:
        """Write the path file of ``plan``."""
        ...

    def verification(self, report: VerificationReport) -> str:
        """Write the report of the plan written last."""
        ...


class RunObserver:
    """What :func:`run` tells while it works (every method does nothing here)."""

    def planning(self, iteration: int, vertices: int) -> None:
        """The search's progress."""

    def planned(self, plan: Plan, name: str) -> None:
        """The plan is found and written as ``name``."""

    def replaying(self, done: int, total: int) -> None:
        """The replay's progress, in frames."""

    def verified(self, report: VerificationReport, name: str) -> None:
        """The replay's report is written as ``name``."""

    def drawn(self, names: list[str]) -> None:
        """The figures are written."""

    def rendering(self, done: int, total: int) -> None:
        """The video's progress, in pictures."""

    def filmed(self, video: RenderResult) -> None:
        """The video, its still and its close-up are written."""


@dataclass(frozen=True)
class RunResult:
    """What :func:`run` made: the plan, the report (None without ``verify``), the
    figures' and the page's names, the video, and the time each stage took (s)."""

    plan: Plan
    verification: VerificationReport | None
    figures: tuple[str, ...] = ()
    video: RenderResult | None = None
    page: str | None = None
    timings: dict[str, float] = field(default_factory=dict)

    @property
    def verdict(self) -> str:
        """The verification's one-line summary, or that it was skipped."""
        return "MuJoCo check skipped (--no-verify)" if self.verification is None else \
            self.verification.summary_line()


def run(problem: Problem, seed: int, sink: RunSink, settings: RunSettings | None = None,
        render: RenderSettings | None = None, observer: RunObserver | None = None) -> RunResult:
    """Plan, then verify, draw, film and write the report page, through ``sink``.

    ``render``: the video's settings (with ``settings.viz``); its camera and size are
    checked against the model before planning, the replay's and the video's frame
    budgets after planning, before anything is written. The replay runs once: the
    figures and the video use its report.
    """
    settings = settings or RunSettings()
    observer = observer or RunObserver()
    t0 = time.perf_counter()
    if settings.viz:
        from ..viz.video import RenderSettings

        render = render or RenderSettings()
        from ..viz.video.scene import check_image_size, resolve_camera

        resolve_camera(problem.model, render.camera)
        check_image_size(problem.model, render.width, render.height)
    planned = plan(problem, seed, settings.plan, progress=observer.planning)
    replay = fitted_replay(problem, planned, settings.replay)
    if settings.verify:
        check_replay(problem, planned, replay)
    if settings.viz:
        assert render is not None
        check_film(problem, planned, render)
    observer.planned(planned, sink.plan(planned))
    timings: dict[str, float] = {}
    report = None
    if settings.verify:
        report = verify(problem, planned, replay, progress=observer.replaying)
        observer.verified(report, sink.verification(report))
    figures: list[str] = []
    video = None
    page = None
    if settings.viz:
        started = time.perf_counter()
        figures = draw(problem, planned, sink, verification=report)
        timings["figures"] = time.perf_counter() - started
        observer.drawn(figures)
        video = film(problem, planned, sink, render, verification=report, progress=observer.rendering)
        timings["video"] = video.wall_seconds
        observer.filmed(video)
    timings["run in all, so far"] = time.perf_counter() - t0
    page = write_page(problem, planned, sink, report, figures, video, timings)
    return RunResult(planned, report, tuple(figures), video, page, timings)


def write_page(problem: Problem, planned: Plan, sink: RunSink, report: VerificationReport | None,
               figures: list[str], video: RenderResult | None, timings: dict[str, float]) -> str:
    """Write the run's ``index.html`` (:mod:`treemission.viz.report`) through ``sink``."""
    from ..viz.report import PAGE_FILE, run_page

    stills: list[tuple[str, str]] = []
    tightest = None
    if video is not None:
        stills.append((video.still, "The middle of the motion (a frame of the video, as rendered)."))
        if video.closeup is not None and video.tightest is not None:
            t = video.tightest
            tightest = (f"{t.clearance_mm:.2f} mm between {t.parts[0]} and {t.parts[1]} "
                        f"({t.geoms[0]} / {t.geoms[1]}), seen across the gap")
            stills.append((video.closeup, f"The tightest moment, seen across the gap: {tightest}."))
    links = [("path.json", "path.json")]
    if report is not None:
        links.append(("verification.json", "verification.json"))
    if video is not None:
        links.append(("video (MP4)", video.mp4))
    verdict = "MuJoCo check skipped (--no-verify)" if report is None else report.summary_line()
    page = run_page(planned, problem.space, verdict, verification=report, figures=figures,
                    video=None if video is None else video.mp4, stills=stills, links=links, timings=timings,
                    tightest=tightest, part=problem.assembly.moving.name)
    from ..viz.report import page_html

    with sink.open(PAGE_FILE) as tmp:
        write_data(tmp, page_html(page).encode("utf-8"))
    return PAGE_FILE


__all__ = ["TIMING_KEYS", "VERIFY_BACKENDS", "VOLUME_TOLERANCE", "RunObserver", "RunResult", "RunSink", "check_film",
           "check_plan", "check_replay", "draw", "film", "fitted_replay", "plan", "run", "verify", "write_page"]
