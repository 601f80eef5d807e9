"""Runs benchmark jobs: one :class:`BenchWorker` per process (or Dask worker).

A worker keeps, per assembly source, what a run only reads: the assembly, its MuJoCo
model and the decomposition error. Everything a run changes (collision checker and its
counters, random generator, trees) is made anew for each run, so runs share nothing
that could change their results, and a job gives the same row on any worker.
"""

from __future__ import annotations

import math
import time
from dataclasses import replace
from typing import Any

import numpy as np

from ..collision import AssemblyChecker, CollisionSettings
from ..errors import PlanningFailedError
from ..model.source import AssemblySource
from ..planning.plan import PlanStats
from ..spaces import MotionSpace, arc_lengths, path_length
from ..workflow.problem import Problem, load_problem
from .rows import BenchJob, BenchRow


class World:
    """What runs on one problem share, read only: the :class:`Problem` (its assembly,
    checkers' prepared geometry, MuJoCo model and piece error, each made when first
    needed)."""

    def __init__(self, problem: Problem) -> None:
        self.problem = problem
        self.source = problem.source
        self.assembly = problem.assembly

    def checker(self, space: MotionSpace, settings: CollisionSettings) -> AssemblyChecker:
        """A checker of this problem in ``space`` with fresh counters; its geometry is
        prepared once per space and settings and shared (:meth:`AssemblyChecker.fresh`)."""
        return self.problem.checker(settings, space)

    def verify(self, space: MotionSpace, states: np.ndarray) -> tuple[str, float, float]:
        """Replay waypoints (k, dim) of ``space`` in MuJoCo: (verdict, min clearance mm, s)."""
        from ..sim.replay import verify_path

        t0 = time.perf_counter()
        report = verify_path(states, space, self.problem.model,
                             decomposition_error_mm=self.problem.decomposition_error)
        return report.verdict, float(report.min_clearance), time.perf_counter() - t0


def path_figures(space: MotionSpace, raw: np.ndarray, smoothed: np.ndarray) -> dict[str, Any]:
    """Lengths of a raw and a smoothed path (k, dim): metric mm, travel mm, turn degrees."""
    travel, turn = arc_lengths(space, smoothed)
    return {"raw_length_mm": path_length(space, raw), "smoothed_length_mm": path_length(space, smoothed),
            "smoothed_travel_mm": float(travel[-1]), "smoothed_turn_deg": math.degrees(float(turn[-1])),
            "smoothed_waypoints": len(smoothed)}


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
        """Plan, smooth and (``job.verify``) verify one run."""
        world = self.world(job.source)
        if job.planner.name == "ompl":
            from .ompl_peer import run_ompl

            row = run_ompl(world, job)
        elif job.planner.name == "treemission":
            row = _run_treemission(world, job)
        else:
            raise ValueError(f"unknown planner {job.planner.name!r}")
        if job.sweep:
            row = replace(row, sweep_name=job.sweep[0], sweep_value=job.sweep[1])
        return row


def _run_treemission(world: World, job: BenchJob) -> BenchRow:
    from ..planning import Budget
    from ..workflow import PlanSettings, plan

    problem = world.problem
    settings = PlanSettings(budget=Budget(iterations=job.iterations, seconds=job.budget),
                            collision=problem.collision_settings(job.resolution))
    label = job.planner.label
    t0 = time.perf_counter()
    try:
        planned = plan(problem, job.seed, settings)
    except PlanningFailedError as exc:
        spent = time.perf_counter() - t0
        done = exc.stats if isinstance(exc.stats, PlanStats) else PlanStats()
        return BenchRow(label, job.seed, False, spent, pose_checks=done.plan_collision_checks,
                        motion_checks=done.plan_motion_checks, fcl_queries=done.plan_fcl_queries,
                        error="budget" if spent >= job.budget else "iterations")
    s = planned.stats
    row = BenchRow(
        label, job.seed, True, s.plan_seconds, s.smooth_seconds,
        pose_checks=s.plan_collision_checks, motion_checks=s.plan_motion_checks,
        fcl_queries=s.plan_fcl_queries, start_tree_nodes=int(s.extra.get("start_tree_nodes", 0)),
        goal_tree_nodes=int(s.extra.get("goal_tree_nodes", 0)),
        **path_figures(problem.space, planned.raw, planned.smoothed))
    if job.verify:
        verdict, clearance, seconds = world.verify(problem.space, planned.smoothed)
        row = replace(row, verdict=verdict, min_clearance_mm=clearance, verify_seconds=seconds)
    return row


__all__ = ["BenchWorker", "World", "path_figures"]
