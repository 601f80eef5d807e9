"""Runs benchmark jobs: one :class:`BenchWorker` per process (or Dask worker).

A worker keeps, per assembly source, what a run only reads: the assembly, its MuJoCo
model and the decomposition error. Everything a run changes (collision checker and its
counters, random generator, trees) is made anew for each run, so runs share nothing
that could change their results, and a job gives the same row on any worker.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, field, replace
from typing import TYPE_CHECKING, Any

import numpy as np

from ..assemblies.source import AssemblySource, load_assembly
from ..collision import AssemblyChecker, CollisionSettings
from ..errors import PlanningFailedError
from ..model.assembly import Assembly
from ..spaces import MotionSpace, arc_lengths, path_length, space_for
from .rows import BenchJob, BenchRow

if TYPE_CHECKING:
    import mujoco


@dataclass
class World:
    """What runs on one assembly share, read only: the assembly, and (made when first
    needed) its MuJoCo model and the error of its collision pieces (mm)."""

    source: AssemblySource
    assembly: Assembly
    _model: Any = field(default=None, repr=False)
    _error: float | None = field(default=None, repr=False)
    _checkers: dict[tuple[str, CollisionSettings], AssemblyChecker] = field(default_factory=dict, repr=False)

    @property
    def model(self) -> mujoco.MjModel:
        """The scene model verification replays in."""
        if self._model is None:
            from ..sim.mjcf import build_model

            self._model = build_model(self.assembly)
        return self._model

    @property
    def decomposition_error(self) -> float:
        """How far MuJoCo's collision pieces may lie from the planning meshes, mm."""
        if self._error is None:
            from ..geometry.pieces import decomposition_error

            self._error = decomposition_error(self.assembly)
        return self._error

    def checker(self, space: MotionSpace, settings: CollisionSettings) -> AssemblyChecker:
        """A checker of this assembly in ``space`` with fresh counters; its geometry (FCL
        models, pre-check pieces, containment grids) is prepared once per space and
        settings and shared (see :meth:`AssemblyChecker.fresh`)."""
        key = (space.name, settings)
        if key not in self._checkers:
            self._checkers[key] = AssemblyChecker(self.assembly, space, settings)
        return self._checkers[key].fresh()

    def verify(self, space: MotionSpace, states: np.ndarray, seed: int) -> tuple[str, float, float]:
        """Replay states (k, dim) of ``space`` in MuJoCo: (verdict, min clearance mm, s)."""
        from ..io.pathfile import PathFile
        from ..sim.replay import verify_path

        t0 = time.perf_counter()
        poses = space.to_poses(states)
        path = PathFile(seed=seed, start=tuple(float(v) for v in poses[0]), goal=tuple(float(v) for v in poses[-1]),
                        raw=poses, smoothed=poses, space=space.name, assembly=self.source)
        report = verify_path(path, space, self.model, decomposition_error_mm=self.decomposition_error)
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
            self._worlds[source] = World(source, load_assembly(source))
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
    from ..planning import PlannerSettings
    from ..workflow.plan import PlanSettings, plan_removal

    assembly = world.assembly
    res = job.resolution
    iterations = 10**12 if job.iterations is None else job.iterations
    settings = PlanSettings(planner=PlannerSettings(max_iterations=iterations, max_seconds=job.budget),
                            collision=CollisionSettings(resolution=res, fine_margin=min(1.0, res / 2)))
    space = space_for(assembly)
    checker = world.checker(space, settings.collision)
    label = job.planner.label
    t0 = time.perf_counter()
    try:
        outcome = plan_removal(assembly, space, job.seed, world.source, settings, checker=checker)
    except PlanningFailedError:
        c = checker.counters
        spent = time.perf_counter() - t0
        return BenchRow(label, job.seed, False, spent, pose_checks=c.poses, motion_checks=c.segments,
                        fcl_queries=c.fcl, error="budget" if spent >= job.budget else "iterations")
    s = outcome.path.stats
    smoothed = space.from_poses(outcome.path.smoothed)
    row = BenchRow(
        label, job.seed, True, s["plan_seconds"], s["smooth_seconds"],
        pose_checks=s["plan_collision_checks"], motion_checks=s["plan_motion_checks"],
        fcl_queries=s["plan_fcl_queries"], start_tree_nodes=s["start_tree_nodes"],
        goal_tree_nodes=s["goal_tree_nodes"],
        **path_figures(space, space.from_poses(outcome.path.raw), smoothed))
    if job.verify:
        verdict, clearance, seconds = world.verify(space, smoothed, job.seed)
        row = replace(row, verdict=verdict, min_clearance_mm=clearance, verify_seconds=seconds)
    return row


__all__ = ["BenchWorker", "World", "path_figures"]
