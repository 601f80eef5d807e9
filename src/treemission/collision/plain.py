"""Plain, uncertified collision checks: the part's mesh against each obstacle's mesh with
``fcl.collide``, no margin and no containment test, and motions checked at discrete
states only. What a planner that knows nothing of certification would do; a peer planner
of the benchmark plans with it (``ompl-rrt-connect:checker=fcl``). Nothing such a check
passes is proven free: MuJoCo's replay says whether it is. Lengths in mm.
"""

from __future__ import annotations

import math

import fcl
import numpy as np
import trimesh

from ..errors import InputError
from ..model.assembly import Assembly
from ..spaces import MotionSpace, sweep_bound
from .checker import CheckCounters
from .world import obstacle_meshes

Array = np.ndarray


def _bvh(mesh: trimesh.Trimesh) -> fcl.BVHModel:
    model = fcl.BVHModel()
    model.beginModel(len(mesh.vertices), len(mesh.faces))
    model.addSubModel(np.asarray(mesh.vertices, dtype=np.float64), np.asarray(mesh.faces, dtype=np.int32))
    model.endModel()
    return model


class PlainFclChecker:
    """A :class:`~treemission.planning.ValidityChecker` on plain FCL: a state is valid
    when the part's collision mesh touches no obstacle's (the floor included); a motion
    is valid when every state on it at most ``resolution`` mm of any point's travel
    apart is (the start is taken as checked, as OMPL's discrete motion validator does).

    ``counters`` (those of :class:`~treemission.collision.CheckCounters`; its own ones
    when not given) count the states tested (``poses``), the FCL placements of the part
    (``fcl``, one per state) and the motions (``segments``); ``collides`` counts the
    ``fcl.collide`` calls (one per obstacle tested).
    """

    def __init__(self, assembly: Assembly, space: MotionSpace, resolution: float,
                 counters: CheckCounters | None = None) -> None:
        if not (math.isfinite(resolution) and resolution > 0):
            raise InputError(f"the motion resolution must be a positive number of mm, got {resolution}")
        self.space = space
        self.resolution = float(resolution)
        self.counters = counters if counters is not None else CheckCounters()
        self._part = fcl.CollisionObject(_bvh(assembly.moving.collision), fcl.Transform())
        self._obstacles = [fcl.CollisionObject(_bvh(m), fcl.Transform()) for m in obstacle_meshes(assembly).values()]
        self._request = fcl.CollisionRequest()
        self.collides = 0

    def is_valid(self, q: Array) -> bool:
        """True when the part's mesh at ``q`` (a state of the space) touches no obstacle's."""
        self.counters.poses += 1
        self.counters.fcl += 1
        self._part.setTransform(fcl.Transform(self.space.rotation(q), np.asarray(q[:3], dtype=np.float64)))
        for obstacle in self._obstacles:
            self.collides += 1
            if fcl.collide(self._part, obstacle, self._request, fcl.CollisionResult()):
                return False
        return True

    def is_motion_valid(self, a: Array, b: Array) -> bool:
        """True when every state of the motion a -> b at fractions k / n, k = 1..n, is
        valid, n the fewest steps in which no point moves more than the resolution."""
        self.counters.segments += 1
        n = max(1, math.ceil(sweep_bound(self.space, a, b) / self.resolution))
        states = self.space.interpolate(a, b, np.arange(1, n + 1) / n)
        return all(self.is_valid(q) for q in np.atleast_2d(states))


__all__ = ["PlainFclChecker"]
