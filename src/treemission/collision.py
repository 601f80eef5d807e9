"""FCL collision checks of the mainshaft against the countershaft and the case.

FCL BVH models are built once from the planning meshes; a query only moves the
mainshaft's collision objects by setting their transforms. States are in axis form
(x, y, z, ux, uy, uz), mm (see :mod:`treemission.pose`).

Motions are checked by samples, and samples alone can miss a graze between them. So
the checker keeps the shaft's copies grown by a margin: if a copy grown by ``m`` is free
at two samples no shaft point moves more than ``2 m`` between, the true shaft is free
all along (each point stays within ``m`` of where it was at one of the two samples).
Coarse samples (``resolution`` apart, default 5 mm) are tested with the shaft grown by
``resolution / 2``; where that touches, the stretch is resampled ``2 * fine_margin``
apart with the shaft grown by ``fine_margin`` (1 mm). A state counts as valid when the
shaft grown by ``fine_margin`` is free: the planner keeps at least that clearance.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import fcl
import numpy as np
import trimesh

from .geometry import PLATE_LABELS, Transmission, planning_shaft, plate_boxes
from .path import sweep_bound
from .pose import Array, interpolate, rotation_from_axis, to_axis_form


@dataclass(frozen=True)
class CollisionSettings:
    """Motion checking, lengths in mm.

    ``resolution`` bounds how far any shaft point moves between coarse samples;
    ``fine_margin`` is the clearance a valid state keeps (fine samples are twice that
    apart); ``min_samples`` is a floor on coarse samples per motion.
    """

    resolution: float = 5.0
    fine_margin: float = 1.0
    min_samples: int = 2

    def __post_init__(self) -> None:
        if not self.resolution > 0:
            raise ValueError(f"segment resolution must be > 0 mm, got {self.resolution}")
        if not 0 < self.fine_margin <= self.resolution / 2:
            raise ValueError(f"fine_margin must be in (0, resolution/2] mm, got {self.fine_margin}")
        if self.min_samples < 1:
            raise ValueError(f"min_samples must be >= 1, got {self.min_samples}")


@dataclass
class CheckCounters:
    """Work done: states tested (``poses``), FCL shaft queries made (``fcl``: a state
    near an obstacle costs two, coarse then fine), and motion checks (``segments``)."""

    poses: int = 0
    fcl: int = 0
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


def bisection_order(n: int) -> np.ndarray:
    """Indices 1..n ordered so that the gaps between checked indices halve first."""
    idx = np.arange(1, n + 1)
    bits = max(1, math.ceil(math.log2(n + 1)))
    rev = np.zeros(n, dtype=np.int64)
    for b in range(bits):
        rev |= ((idx >> b) & 1) << (bits - 1 - b)
    return idx[np.argsort(rev, kind="stable")]


class TransmissionCollisionChecker:
    """Is the mainshaft (planning model) free of the countershaft and the case?

    ``is_valid`` and ``is_motion_valid`` take axis-form states (6,), mm: they are the
    validity interface of the planner and the smoother. ``is_free`` tests the shaft
    itself, without margin.
    """

    def __init__(self, transmission: Transmission | None = None,
                 settings: CollisionSettings | None = None) -> None:
        self.transmission = tr = transmission or Transmission()
        self.settings = s = settings or CollisionSettings()
        self.counters = CheckCounters()
        spec = tr.spec
        self._true = fcl.CollisionObject(_bvh(tr.mainshaft), fcl.Transform())
        self._fine = fcl.CollisionObject(
            _bvh(planning_shaft(spec.mainshaft, spec.tessellation, s.fine_margin)), fcl.Transform())
        self._coarse = fcl.CollisionObject(
            _bvh(planning_shaft(spec.mainshaft, spec.tessellation, s.resolution / 2)), fcl.Transform())
        counter_world = _world_mesh(tr.countershaft, spec.countershaft_pose)
        self._obstacles = {
            "countershaft": fcl.CollisionObject(_bvh(counter_world), fcl.Transform()),
            "case": fcl.CollisionObject(_bvh(tr.case), fcl.Transform()),
        }
        self._request = fcl.CollisionRequest()
        # Largest distance of any shaft point from the axis midpoint: bounds how far a
        # point moves when the axis turns by an angle (arc = radius * angle).
        self.reach = tr.mainshaft_reach

    def _hits(self, shaft: fcl.CollisionObject, q: Array) -> bool:
        self.counters.fcl += 1
        shaft.setTransform(fcl.Transform(rotation_from_axis(q[3:6]), q[:3]))
        req = self._request
        return any(fcl.collide(shaft, o, req, fcl.CollisionResult()) for o in self._obstacles.values())

    def is_free(self, q: Array) -> bool:
        """True when the shaft itself (no margin) at ``q`` touches neither obstacle."""
        return not self._hits(self._true, np.asarray(q, dtype=np.float64))

    def is_valid(self, q: Array) -> bool:
        """True when the shaft grown by ``fine_margin`` at ``q`` touches nothing."""
        self.counters.poses += 1
        return not self._hits(self._fine, np.asarray(q, dtype=np.float64))

    def colliding_parts(self, q: Array) -> list[str]:
        """Readable names of what the shaft (no margin) at ``q`` touches, e.g.
        ``"countershaft"`` or ``"case (end wall +x)"``; empty when free."""
        q = np.asarray(q, dtype=np.float64)
        self._true.setTransform(fcl.Transform(rotation_from_axis(q[3:6]), q[:3]))
        request = fcl.CollisionRequest(num_max_contacts=64, enable_contact=True)
        hits: list[str] = []
        for name, obstacle in self._obstacles.items():
            result = fcl.CollisionResult()
            if not fcl.collide(self._true, obstacle, request, result):
                continue
            labels = [name] if name != "case" else [self._plate_at(np.asarray(c.pos)) for c in result.contacts]
            for label in labels:
                if label not in hits:
                    hits.append(label)
        return hits

    def _plate_at(self, point: Array) -> str:
        """Name of the case plate nearest to a contact point (mm, world)."""
        best, best_d = "case", np.inf
        for key, (lo, hi) in plate_boxes(self.transmission.spec.case).items():
            gap = float(np.linalg.norm(np.maximum(0.0, np.maximum(np.subtract(lo, point), np.subtract(point, hi)))))
            if gap < best_d:
                best, best_d = f"case ({PLATE_LABELS[key]})", gap
        return best

    def sample_count(self, a: Array, b: Array) -> int:
        """Coarse samples on the motion a -> b: no shaft point moves more than the
        resolution between two of them."""
        sweep = sweep_bound(a, b, self.reach)
        return max(self.settings.min_samples, math.ceil(sweep / self.settings.resolution))

    def is_motion_valid(self, a: Array, b: Array) -> bool:
        """True when the whole motion a -> b is free with ``fine_margin`` of clearance
        at every sample; ``a`` is assumed valid, ``b`` is checked.

        Coarse samples are checked in bisection order (a blocked motion fails early);
        stretches next to a coarse sample that touches with the coarse margin are
        resampled finely.
        """
        c = self.counters
        c.segments += 1
        n = self.sample_count(a, b)
        states = interpolate(a, b, np.arange(n + 1) / n)
        c.poses += n + 1
        near = np.zeros(n + 1, dtype=bool)  # coarse-grown shaft touches at this sample
        for i in (n, *bisection_order(n - 1)) if n > 1 else (n,):
            if not self._hits(self._coarse, states[i]):
                continue
            if self._hits(self._fine, states[i]):
                return False
            near[i] = True
        near[0] = self._hits(self._coarse, states[0])
        if not near.any():
            return True
        sweep = sweep_bound(a, b, self.reach)
        per_interval = math.ceil(sweep / n / (2.0 * self.settings.fine_margin))
        for i in np.flatnonzero(near[:-1] | near[1:]):
            fine = interpolate(a, b, (i + np.arange(1, per_interval) / per_interval) / n)
            c.poses += len(fine)
            if any(self._hits(self._fine, q) for q in fine):
                return False
        return True
