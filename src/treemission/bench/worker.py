"""Runs benchmark jobs: one :class:`BenchWorker` per process (or Dask worker).

Every job, whatever its planner, goes through the workflow's
:func:`~treemission.workflow.plan` (which checks start and goal, plans and smooths), then
(``verify``) the MuJoCo replay. A planner that plans in one state space only
(:class:`~treemission.planning.PlannerTraits` ``space``, e.g. OMPL's SE3) gets the
problem seen in that space (:class:`SpaceView`); a planner that simplifies its own path
(``simplifies``) gets no smoothing of treemission's on top, so its row measures its own.

A worker keeps, per assembly source, what a run only reads: the problem (its assembly,
checkers' prepared geometry, MuJoCo model and decomposition error). Everything a run
changes (the collision checker's counters, the random generator, the planner's graph) is
made anew for each run, so runs share nothing that could change their results, and a
job gives the same row on any worker.
"""

from __future__ import annotations

import dataclasses
import math
import time
from dataclasses import replace
from typing import Any

import numpy as np

from ..collision import AssemblyChecker, CollisionSettings
from ..errors import PlanningFailedError
from ..geometry import rotations as rot
from ..model.assembly import Assembly, Placement
from ..model.source import AssemblySource
from ..planning import SIMPLIFY_SECONDS, Budget, make_planner, planner_traits
from ..planning.plan import Plan, PlanStats
from ..planning.smoothing import SmoothingSettings
from ..spaces import MotionSpace, arc_lengths, path_length, space_for
from ..workflow import PlanSettings, plan, replay_resolution
from ..workflow.endpoints import goal_state
from ..workflow.problem import Problem, load_problem
from .rows import BenchJob, BenchRow

LEAVE_AS_IS = SmoothingSettings(attempts=0, reduce=False)
"""The smoothing of a planner that simplifies its own path: none."""


class SpaceView(Problem):
    """``base`` seen in another state space ``space`` (e.g. SE3 for a planner that plans
    in no other): the same source and obstacles, and ``base``'s prepared checker
    geometry, MuJoCo model and decomposition error; ``assembly`` may differ from
    ``base``'s in its endpoints only."""

    def __init__(self, base: Problem, space: MotionSpace, assembly: Assembly | None = None) -> None:
        super().__init__(base.source, base.assembly if assembly is None else assembly)
        self.base = base
        self._space = space

    @property
    def space(self) -> MotionSpace:
        """The state space this view plans in."""
        return self._space

    def checker(self, settings: CollisionSettings | None = None, space: MotionSpace | None = None) -> AssemblyChecker:
        """``base``'s checker (its geometry is shared: only the endpoints may differ) in
        this view's space, or ``space``."""
        return self.base.checker(settings, space or self._space)

    @property
    def model(self) -> Any:
        """``base``'s MuJoCo model."""
        return self.base.model

    @property
    def decomposition_error(self) -> float:
        """``base``'s."""
        return self.base.decomposition_error


class World:
    """What runs on one problem share, read only: the :class:`Problem` (its assembly,
    checkers' prepared geometry, MuJoCo model and piece error, each made when first
    needed) and its views in other spaces."""

    def __init__(self, problem: Problem) -> None:
        self.problem = problem
        self.source = problem.source
        self.assembly = problem.assembly
        self._views: dict[str, SpaceView] = {}

    def problem_for(self, space: str | None, seed: int, resolution: float) -> Problem:
        """The problem a planner that plans in ``space`` (None: any) plans for ``seed``:
        the problem itself, or its :class:`SpaceView` in ``space``. A goal region is then
        the state the problem's own run of ``seed`` draws first (``default_rng(seed)``,
        in the part's own space, at ``resolution``), turned into ``space`` (the same
        position and rotation), so every planner of a seed has the same goal."""
        own = self.problem
        if space is None or space == own.space.name:
            return own
        if space not in self._views:
            self._views[space] = SpaceView(own, space_for(self.assembly, kind=space))
        view = self._views[space]
        if isinstance(self.assembly.goal, Placement):
            return view
        checker = own.checker(own.collision_settings(resolution))
        g = goal_state(self.assembly, own.space, checker, np.random.default_rng(seed))
        quat = rot.from_matrix(own.space.rotation(g))
        goal = Placement(tuple(float(v) for v in g[:3]), tuple(float(v) for v in quat))  # type: ignore[arg-type]
        return SpaceView(own, view.space, dataclasses.replace(self.assembly, goal=goal))

    def verify(self, space: MotionSpace, states: np.ndarray, collision: CollisionSettings
               ) -> tuple[str, float, float]:
        """Replay waypoints (k, dim) of ``space`` in MuJoCo, frames as far apart as a path
        planned with ``collision`` needs (:func:`~treemission.workflow.replay_resolution`):
        (verdict, min clearance mm, s)."""
        from ..sim.replay import ReplaySettings, verify_path

        t0 = time.perf_counter()
        report = verify_path(states, space, self.problem.model,
                             ReplaySettings(resolution=replay_resolution(collision.clearance)),
                             decomposition_error_mm=self.problem.decomposition_error)
        return report.verdict, float(report.min_clearance), time.perf_counter() - t0


def path_figures(space: MotionSpace, raw: np.ndarray, smoothed: np.ndarray) -> dict[str, Any]:
    """Lengths of a raw and a smoothed path (k, dim): metric mm, travel mm, turn degrees."""
    travel, turn = arc_lengths(space, smoothed)
    return {"raw_length_mm": path_length(space, raw), "smoothed_length_mm": path_length(space, smoothed),
            "smoothed_travel_mm": float(travel[-1]), "smoothed_turn_deg": math.degrees(float(turn[-1])),
            "smoothed_waypoints": len(smoothed)}


def plan_settings(problem: Problem, job: BenchJob, simplifies: bool) -> PlanSettings:
    """The workflow settings of ``job``: its planner, budget and resolution; no smoothing
    for a planner that ``simplifies`` its own path."""
    return PlanSettings(planner=job.planner, budget=Budget(iterations=job.iterations, seconds=job.budget),
                        collision=problem.collision_settings(job.resolution),
                        smoothing=LEAVE_AS_IS if simplifies else SmoothingSettings())


def _failure(stats: PlanStats, job: BenchJob) -> str:
    if stats.plan_seconds >= job.budget:
        return "budget"
    if job.iterations is not None and stats.iterations >= job.iterations:
        return "iterations"
    return "no path"


class BenchWorker:
    """Runs :class:`BenchJob` s; keeps one :class:`World` per assembly source."""

    def __init__(self) -> None:
        self._worlds: dict[AssemblySource, World] = {}

    def world(self, source: AssemblySource) -> World:
        """The world of ``source``, loaded on first use."""
        if source not in self._worlds:
            self._worlds[source] = World(load_problem(source))
        return self._worlds[source]

    def run(self, job: BenchJob) -> BenchRow:
        """Plan (the workflow's :func:`~treemission.workflow.plan`, any planner), smooth
        and (``job.verify``) verify one run. Raises :class:`InputError` for a planner
        spec that names no planner (or a missing optional extra), as the workflow does."""
        world = self.world(job.source)
        traits = planner_traits(make_planner(job.planner))
        problem = world.problem_for(traits.space, job.seed, job.resolution)
        t0 = time.perf_counter()
        try:
            planned = plan(problem, job.seed, plan_settings(problem, job, traits.simplifies))
        except PlanningFailedError as exc:
            done = exc.stats if isinstance(exc.stats, PlanStats) else PlanStats(plan_seconds=time.perf_counter() - t0)
            row = BenchRow(job.label, job.seed, False, done.plan_seconds, pose_checks=done.plan_collision_checks,
                           motion_checks=done.plan_motion_checks, fcl_queries=done.plan_fcl_queries,
                           error=_failure(done, job), figures=dict(done.extra))
        else:
            row = _solved(job, problem.space, planned)
            if job.verify:
                verdict, clearance, seconds = world.verify(problem.space, planned.smoothed,
                                                           problem.collision_settings(job.resolution))
                row = replace(row, verdict=verdict, min_clearance_mm=clearance, verify_seconds=seconds)
        if job.sweep:
            row = replace(row, sweep_name=job.sweep[0], sweep_value=job.sweep[1])
        return row


def _solved(job: BenchJob, space: MotionSpace, planned: Plan) -> BenchRow:
    s = planned.stats
    return BenchRow(job.label, job.seed, True, s.plan_seconds, s.smooth_seconds + s.extra.get(SIMPLIFY_SECONDS, 0.0),
                    pose_checks=s.plan_collision_checks, motion_checks=s.plan_motion_checks,
                    fcl_queries=s.plan_fcl_queries, figures=dict(s.extra),
                    **path_figures(space, planned.raw, planned.smoothed))


__all__ = ["LEAVE_AS_IS", "BenchWorker", "SpaceView", "World", "path_figures", "plan_settings"]
