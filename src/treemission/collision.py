"""FCL collision checks of the mainshaft against the countershaft and the case.

FCL BVH models are built once from the planning meshes; a query only moves the
mainshaft's collision object by setting its transform. States are in axis form
(x, y, z, ux, uy, uz), mm (see :mod:`treemission.pose`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import fcl
import numpy as np
import trimesh

from .geometry import Transmission
from .path import sweep_bound
from .pose import Array, interpolate, rotation_from_axis, to_axis_form


@dataclass(frozen=True)
class CollisionSettings:
    """Segment checking: ``resolution`` (mm) bounds how far any point of the shaft moves
    between two checked samples; ``min_samples`` is a floor on samples per segment."""

    resolution: float = 5.0
    min_samples: int = 2

    def __post_init__(self) -> None:
        if not self.resolution > 0:
            raise ValueError(f"segment resolution must be > 0 mm, got {self.resolution}")
        if self.min_samples < 1:
            raise ValueError(f"min_samples must be >= 1, got {self.min_samples}")


@dataclass
class CheckCounters:
    """How much work a checker did: single-pose FCL queries and segment queries."""

    poses: int = 0
    segments: int = 0


def _bvh(mesh: trimesh.Trimesh) -> fcl.BVHModel:
    model = fcl.BVHModel()
    model.beginModel(len(mesh.vertices), len(mesh.faces))
    model.addSubModel(np.asarray(mesh.vertices, dtype=np.float64), np.asarray(mesh.faces, dtype=np.int32))
    model.endModel()
    return model


def _world_mesh(mesh: trimesh.Trimesh, pose: tuple[float, ...]) -> trimesh.Trimesh:
    """A shaft-frame mesh placed at a 5-number pose, as a new world-frame mesh."""
    q = to_axis_form(pose)
    tf = np.eye(4)
    tf[:3, :3] = rotation_from_axis(q[3:6])
    tf[:3, 3] = q[:3]
    return mesh.copy().apply_transform(tf)


def van_der_corput_order(n: int) -> np.ndarray:
    """Indices 1..n in an order that halves the gaps first (bisection order)."""
    idx = np.arange(1, n + 1)
    bits = max(1, int(math.ceil(math.log2(n + 1))))
    rev = np.zeros(n, dtype=np.int64)
    for b in range(bits):
        rev |= ((idx >> b) & 1) << (bits - 1 - b)
    return idx[np.argsort(rev, kind="stable")]


class TransmissionCollisionChecker:
    """Is the mainshaft (planning model) free of the countershaft and the case?

    ``is_valid`` and ``is_motion_valid`` take axis-form states (6,), mm; they are the
    validity interface the planner and the smoother use. ``counters`` records the
    number of FCL pose queries made.
    """

    def __init__(self, transmission: Transmission | None = None,
                 settings: CollisionSettings | None = None) -> None:
        self.transmission = transmission or Transmission()
        self.settings = settings or CollisionSettings()
        self.counters = CheckCounters()
        tr = self.transmission
        self._shaft = fcl.CollisionObject(_bvh(tr.mainshaft), fcl.Transform())
        counter_world = _world_mesh(tr.countershaft, tr.spec.countershaft_pose)
        self._obstacles = {
            "countershaft": fcl.CollisionObject(_bvh(counter_world), fcl.Transform()),
            "case": fcl.CollisionObject(_bvh(tr.case), fcl.Transform()),
        }
        self._request = fcl.CollisionRequest()
        # Largest distance of any shaft point from the axis midpoint: bounds how far a
        # point moves when the axis turns by an angle (arc = radius * angle).
        self.reach = tr.mainshaft_reach

    def _place(self, q: Array) -> None:
        self._shaft.setTransform(fcl.Transform(rotation_from_axis(q[3:6]), q[:3]))

    def is_valid(self, q: Array) -> bool:
        """True when the shaft at axis-form state ``q`` touches neither obstacle."""
        self.counters.poses += 1
        self._place(q)
        for obstacle in self._obstacles.values():
            if fcl.collide(self._shaft, obstacle, self._request, fcl.CollisionResult()):
                return False
        return True

    def colliding_parts(self, q: Array) -> list[str]:
        """Names of the obstacles the shaft at ``q`` touches (empty when free)."""
        self._place(np.asarray(q, dtype=np.float64))
        return [name for name, obstacle in self._obstacles.items()
                if fcl.collide(self._shaft, obstacle, self._request, fcl.CollisionResult())]

    def sample_count(self, a: Array, b: Array) -> int:
        """Samples needed on the motion a -> b so no shaft point moves more than the
        resolution between two of them."""
        sweep = sweep_bound(a, b, self.reach)
        return max(self.settings.min_samples, math.ceil(sweep / self.settings.resolution))

    def is_motion_valid(self, a: Array, b: Array) -> bool:
        """True when every sample of the motion a -> b (excluding a, including b) is free.

        Samples are checked in bisection order so a blocked motion fails early.
        """
        self.counters.segments += 1
        n = self.sample_count(a, b)
        ts = van_der_corput_order(n) / n
        states = interpolate(a, b, ts)
        return all(self.is_valid(q) for q in states)
