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

"Free" means disjoint as solids, not only as surfaces. FCL's mesh-against-mesh collide
reports crossing surfaces only, so each query also asks whether a piece of one solid lies
wholly inside the other (:mod:`treemission.containment`): a thin plate swallowed by the
grown shaft, or the shaft buried in a thick block, is a collision. The obstacles are the
countershaft, the case and the floor, the same set MuJoCo's scene holds.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import fcl
import numpy as np
import trimesh

from .containment import NestingTest, Solid
from .errors import InputError
from .geometry import PLATE_LABELS, Transmission, planning_shaft, plate_boxes
from .path import sweep_bound
from .pose import Array, interpolate, rotation_from_axis, to_axis_form

OBSTACLES = ("countershaft", "case", "floor")
"""Names of the static obstacles, as MuJoCo's scene names their bodies (the floor: its geom)."""


MIN_RESOLUTION = 1.0
"""mm: the finest collision resolution accepted. Finer sampling makes the check no
sounder (the margins certify any spacing) and the work grows without bound."""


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
        if not (math.isfinite(self.resolution) and self.resolution >= MIN_RESOLUTION):
            raise InputError(f"collision resolution must be a finite number of at least {MIN_RESOLUTION:g} mm, "
                             f"got {self.resolution}")
        if not 0 < self.fine_margin <= self.resolution / 2:
            raise InputError(f"fine margin must be above 0 and at most half the resolution "
                             f"({self.resolution / 2:g} mm), got {self.fine_margin}")
        if self.min_samples < 1:
            raise InputError(f"min_samples must be at least 1, got {self.min_samples}")


def max_resolution(transmission: Transmission) -> float:
    """The largest collision resolution (mm) the checker accepts for this geometry.

    Coarse samples test the shaft grown by half the resolution. Twice the shaft core's
    radius is the bound: beyond it the margin is more than the thinnest part of the
    shaft itself, every coarse sample near anything falls back to fine sampling, and the
    grown copy no longer resembles the part it stands for. (Soundness does not depend on
    it: containment is tested at any margin.)
    """
    return 2.0 * transmission.spec.mainshaft.core_radius


def check_resolution(resolution: float, transmission: Transmission) -> None:
    """Raise :class:`InputError` when ``resolution`` (mm) exceeds :func:`max_resolution`."""
    limit = max_resolution(transmission)
    if resolution > limit:
        raise InputError(f"a collision resolution of {resolution:g} mm is more than this geometry can certify: "
                         f"at most {limit:g} mm (twice the mainshaft core's radius)")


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


class _Body:
    """One copy of the moving part (true size or grown): its FCL object and, for each
    obstacle that could lie inside it or hold it, the test for that nesting."""

    def __init__(self, mesh: trimesh.Trimesh, obstacles: dict[str, Solid]) -> None:
        self.obj = fcl.CollisionObject(_bvh(mesh), fcl.Transform())
        solid = Solid(mesh)
        tests = {name: NestingTest(solid, ob) for name, ob in obstacles.items()}
        self.nesting = {name: t for name, t in tests.items() if t.possible}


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
        check_resolution(s.resolution, tr)
        self.counters = CheckCounters()
        spec = tr.spec
        obstacles = {
            "countershaft": _world_mesh(tr.countershaft, spec.countershaft_pose),
            "case": tr.case,
            "floor": tr.floor,
        }
        self._obstacles = {name: fcl.CollisionObject(_bvh(mesh), fcl.Transform()) for name, mesh in obstacles.items()}
        solids = {name: Solid(mesh) for name, mesh in obstacles.items()}
        self._true = _Body(tr.mainshaft, solids)
        self._fine = _Body(planning_shaft(spec.mainshaft, spec.tessellation, s.fine_margin), solids)
        self._coarse = _Body(planning_shaft(spec.mainshaft, spec.tessellation, s.resolution / 2), solids)
        self._request = fcl.CollisionRequest()
        # Largest distance of any shaft point from the axis midpoint: bounds how far a
        # point moves when the axis turns by an angle (arc = radius * angle).
        self.reach = tr.mainshaft_reach

    @property
    def obstacle_names(self) -> tuple[str, ...]:
        """Names of the static obstacles every query tests against."""
        return tuple(self._obstacles)

    def _place(self, body: _Body, q: Array) -> Array:
        """Move ``body`` to axis-form state ``q``; returns its rotation (3, 3)."""
        rotation = rotation_from_axis(q[3:6])
        body.obj.setTransform(fcl.Transform(rotation, q[:3]))
        return rotation

    def _hits(self, body: _Body, q: Array) -> bool:
        self.counters.fcl += 1
        rotation = self._place(body, q)
        req = self._request
        if any(fcl.collide(body.obj, o, req, fcl.CollisionResult()) for o in self._obstacles.values()):
            return True
        return any(test.nested(rotation, q[:3]) for test in body.nesting.values())

    def is_free(self, q: Array) -> bool:
        """True when the shaft itself (no margin) at ``q`` touches neither obstacle."""
        return not self._hits(self._true, np.asarray(q, dtype=np.float64))

    def is_valid(self, q: Array) -> bool:
        """True when the shaft grown by ``fine_margin`` at ``q`` touches nothing."""
        self.counters.poses += 1
        return not self._hits(self._fine, np.asarray(q, dtype=np.float64))

    def colliding_parts(self, q: Array) -> list[str]:
        """Readable names of what the shaft (no margin) at ``q`` touches or lies inside
        of (or swallows), e.g. ``"countershaft"``, ``"case (end wall +x)"`` or
        ``"floor"``; empty when free."""
        q = np.asarray(q, dtype=np.float64)
        rotation = self._place(self._true, q)
        request = fcl.CollisionRequest(num_max_contacts=64, enable_contact=True)
        hits: list[str] = []
        for name, obstacle in self._obstacles.items():
            result = fcl.CollisionResult()
            if fcl.collide(self._true.obj, obstacle, request, result):
                points = [np.asarray(c.pos) for c in result.contacts]
            elif name in self._true.nesting and self._true.nesting[name].nested(rotation, q[:3]):
                points = [q[:3]]
            else:
                continue
            labels = [name] if name != "case" else [self._plate_at(p) for p in points]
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
        """True when the whole motion a -> b, both ends included, is free with
        ``fine_margin`` of clearance at every sample.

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
        if near[0] and self._hits(self._fine, states[0]):
            # ``a`` need not be a checked state (smoothing cuts segments anywhere), and
            # the stretch next to it is certified by its own fine copy only.
            return False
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
