"""A removal problem prepared once: the assembly, its state space, its collision checker,
its MuJoCo model and its collision pieces' error, each made when first asked for and
kept. Every stage takes a :class:`Problem`; nothing rebuilds what it holds.
"""

from __future__ import annotations

import dataclasses
from functools import cached_property
from typing import TYPE_CHECKING, Any

import numpy as np

from ..assemblies.source import read_problem
from ..collision import AssemblyChecker, CollisionSettings, check_resolution
from ..model.assembly import Assembly, Placement
from ..model.source import AssemblySource
from ..spaces import MotionSpace, space_for

if TYPE_CHECKING:
    import mujoco


class Problem:
    """``assembly`` (from ``source``) with everything the stages need of it, prepared
    lazily and cached: :attr:`space`, :meth:`checker` (geometry built once per collision
    settings; each call hands out a checker with counters of its own), :attr:`model`
    (the MuJoCo scene the replay and the video use), :attr:`driven_model` (the scene
    with the driver, for :func:`~treemission.workflow.drive.drive`) and
    :attr:`decomposition_error`.
    Not for use from two threads at once."""

    def __init__(self, source: AssemblySource, assembly: Assembly) -> None:
        self.source = source
        self.assembly = assembly
        self._checkers: dict[tuple[str, CollisionSettings], AssemblyChecker] = {}

    @cached_property
    def space(self) -> MotionSpace:
        """The moving part's state space."""
        return space_for(self.assembly)

    def collision_settings(self, resolution: float | None = None, clearance: float | None = None
                           ) -> CollisionSettings:
        """The collision settings at ``resolution`` and ``clearance`` (mm; None: the
        problem's own defaults, the clearance at most half the resolution), checked
        against what the part's geometry can certify (:class:`InputError`)."""
        a = self.assembly
        resolution = a.default_resolution if resolution is None else resolution
        check_resolution(resolution, a.moving)
        if clearance is None:
            clearance = min(a.default_clearance, resolution / 2.0)
        return CollisionSettings(resolution=resolution, clearance=clearance)

    def checker(self, settings: CollisionSettings | None = None, space: MotionSpace | None = None) -> AssemblyChecker:
        """A collision checker with fresh counters (None: the default settings; the
        problem's own space, or ``space``, e.g. SE3 for a peer planner that has no
        other)."""
        settings = settings or self.collision_settings()
        space = space or self.space
        key = (space.name, settings)
        if key not in self._checkers:
            check_resolution(settings.resolution, self.assembly.moving)
            self._checkers[key] = AssemblyChecker(self.assembly, space, settings)
        return self._checkers[key].fresh()

    @cached_property
    def keyframes(self) -> dict[str, Any]:
        """The MuJoCo model's keyframes: the start, and the goal when it is one placement."""
        frames: dict[str, Any] = {"start": self.assembly.start}
        if isinstance(self.assembly.goal, Placement):
            frames["goal"] = self.assembly.goal
        return frames

    @cached_property
    def with_pieces(self) -> Assembly:
        """The assembly with every part's convex pieces for MuJoCo decided
        (:func:`~treemission.geometry.pieces.with_pieces`), once."""
        from ..geometry.pieces import with_pieces

        return with_pieces(self.assembly)

    @cached_property
    def model(self) -> mujoco.MjModel:
        """The MuJoCo scene of the assembly (built once; the replay and the video share it)."""
        from ..sim.mjcf import build_model

        return build_model(self.with_pieces, self.keyframes)

    @cached_property
    def driven_model(self) -> mujoco.MjModel:
        """The driven MuJoCo scene of the assembly (``scene_driven.xml``: the scene plus the
        driver, a mocap body welded to the moving part), built once when first asked for."""
        from ..sim.mjcf import build_model

        return build_model(self.with_pieces, self.keyframes, driven=True)

    @cached_property
    def mjx_model(self) -> mujoco.MjModel:
        """The MJX variant's scene (``scene_mjx.xml``: merged pieces, explicit pairs) as a
        MuJoCo model, built once; the replay takes it as it takes :attr:`model`."""
        from ..sim.mjcf import build_model

        return build_model(self.with_pieces, self.keyframes, mjx=True)

    @cached_property
    def mjx_piece_errors(self) -> dict[str, float]:
        """Each part's stated error (mm) of the MJX variant's merged pieces, by part name."""
        from ..sim.mjcf.spec import piece_errors

        return piece_errors(self.with_pieces, mjx=True)

    @cached_property
    def meshes(self) -> tuple[tuple[str, str, str], ...]:
        """Per part, the moving part last: (name, what its collision mesh holds, what a
        collision check guarantees for it) (:class:`~treemission.geometry.solids.MeshSolid`)."""
        from ..geometry.solids import MeshSolid

        parts = [(p.name, p.collision) for p in self.assembly.static]
        parts.append((self.assembly.moving.name, self.assembly.moving.collision))
        solids = [MeshSolid.from_mesh(mesh) for _, mesh in parts]
        return tuple((name, s.describe(), s.guarantee) for (name, _), s in zip(parts, solids, strict=True))

    @cached_property
    def decomposition_error(self) -> float:
        """How far MuJoCo's collision pieces may lie from the planning meshes, mm (0: exact)."""
        from ..geometry.pieces import decomposition_error

        return decomposition_error(self.with_pieces)

    def with_endpoints(self, start: Placement | None = None, goal: Placement | None = None) -> Problem:
        """The same problem with another start and/or goal (the source is unchanged: a
        path file records its own endpoints); :class:`InputError` for one outside the
        working volume, before anything is built."""
        if start is None and goal is None:
            return self
        from .endpoints import check_in_volume

        for placement, what in ((start, "start"), (goal, "goal")):
            if placement is not None:
                check_in_volume(np.asarray(placement.position, dtype=np.float64), self.assembly.volume, what)
        assembly = dataclasses.replace(self.assembly, start=start or self.assembly.start,
                                       goal=goal or self.assembly.goal)
        return Problem(self.source, assembly)


def load_problem(source: AssemblySource) -> Problem:
    """The problem ``source`` names (a built-in assembly with its settings, or a problem
    file whose bytes, and whose files' bytes, must match the recorded hashes); its source
    then records every file read (:func:`~treemission.assemblies.source.read_problem`).
    :class:`InputError` otherwise."""
    assembly, read = read_problem(source)
    return Problem(read, assembly)


__all__ = ["Problem", "load_problem"]
