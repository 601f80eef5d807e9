"""Certified collision checks of an assembly's moving part against its obstacles.

FCL BVH models are built once; a query only moves the part's collision objects. States
are the state space's; the space turns them into rigid transforms. Lengths in mm.

Motions are checked by samples, and samples alone can miss a graze between them. So the
checker tests copies of the part grown by a margin: if the copy grown by ``m`` is free
at two samples between which no point of the part moves more than ``2 m``, the part is
free all along (each point stays within ``m`` of where it was at one of the two).
Coarse samples (``resolution`` apart) are tested with the margin ``resolution / 2``;
where that touches, the stretch is resampled ``2 * fine_margin`` apart with the margin
``fine_margin``. A state counts as valid when the part keeps ``fine_margin`` of
clearance. The bound on point travel comes from the space (:func:`sweep_bound`).

"Free" means disjoint as solids, not only as surfaces: FCL's mesh collide reports
crossing surfaces only, so each query also asks whether a piece of one solid lies
wholly inside the other (:mod:`.containment`). A margin is tested either on a grown
copy of the part (exact, from the part's own grower, when it has one) or, for any other
mesh, as FCL's exact mesh-to-mesh distance.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import fcl
import numpy as np
import trimesh

from ..assembly.record import Assembly, MovingPart, Region
from ..errors import InputError
from ..space import MotionSpace, sweep_bound
from .containment import NestingTest, Solid
from .world import FLOOR, obstacle_meshes

Array = np.ndarray


MIN_RESOLUTION = 1.0
"""mm: the finest collision resolution accepted. Finer sampling makes the check no
sounder (the margins certify any spacing) and the work grows without bound."""


@dataclass(frozen=True)
class CollisionSettings:
    """Motion checking, lengths in mm.

    ``resolution`` bounds how far any point of the part moves between coarse samples;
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


def max_resolution(part: MovingPart) -> float:
    """The largest collision resolution (mm) the checker accepts for this part: half its
    reach, rounded down to a whole mm (at least 1 mm). Coarse samples test the part grown
    by half the resolution; beyond this the margin approaches the part's own size and
    nearly every coarse sample falls back to fine sampling. Soundness does not depend on
    it: containment is tested at any margin."""
    return float(max(1, math.floor(part.reach / 2.0)))


def check_resolution(resolution: float, part: MovingPart) -> None:
    """Raise :class:`InputError` when ``resolution`` (mm) exceeds :func:`max_resolution`."""
    limit = max_resolution(part)
    if resolution > limit + 1e-9:
        raise InputError(f"a collision resolution of {resolution:g} mm is more than the {part.name}'s geometry can "
                         f"certify: at most {limit:g} mm (half its reach)")


@dataclass
class CheckCounters:
    """Work done: states tested (``poses``), FCL queries of the part (``fcl``: a state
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


class _Probe:
    """One copy of the moving part that answers "does it hit anything here?".

    With ``margin`` > 0 and no grown mesh, a hit is a distance below ``margin``."""

    def __init__(self, mesh: trimesh.Trimesh, solids: dict[str, Solid], margin: float = 0.0) -> None:
        self.obj = fcl.CollisionObject(_bvh(mesh), fcl.Transform())
        solid = Solid(mesh)
        tests = {name: NestingTest(solid, ob) for name, ob in solids.items()}
        self.nesting = {name: t for name, t in tests.items() if t.possible}
        self.margin = margin


def bisection_order(n: int) -> np.ndarray:
    """Indices 1..n ordered so that the gaps between checked indices halve first."""
    idx = np.arange(1, n + 1)
    bits = max(1, math.ceil(math.log2(n + 1)))
    rev = np.zeros(n, dtype=np.int64)
    for b in range(bits):
        rev |= ((idx >> b) & 1) << (bits - 1 - b)
    return idx[np.argsort(rev, kind="stable")]


class AssemblyChecker:
    """Is the moving part of an assembly free of every obstacle (the floor included)?

    ``is_valid`` and ``is_motion_valid`` take the space's states: they are the validity
    interface of the planner and the smoother. ``is_free`` tests the part itself,
    without margin.
    """

    def __init__(self, assembly: Assembly, space: MotionSpace, settings: CollisionSettings | None = None) -> None:
        self.assembly = assembly
        self.space = space
        self.settings = s = settings or CollisionSettings()
        part = assembly.moving
        check_resolution(s.resolution, part)
        self.counters = CheckCounters()
        meshes = obstacle_meshes(assembly)
        self._obstacles = {name: fcl.CollisionObject(_bvh(m), fcl.Transform()) for name, m in meshes.items()}
        solids = {name: Solid(m) for name, m in meshes.items()}
        self._true = _Probe(part.collision, solids)
        self._fine = self._grown(part, solids, s.fine_margin)
        self._coarse = self._grown(part, solids, s.resolution / 2.0)
        self._regions = {p.name: (p.placement, p.regions) for p in assembly.static if p.regions}
        self._request = fcl.CollisionRequest()
        self.reach = space.reach

    def _grown(self, part: MovingPart, solids: dict[str, Solid], margin: float) -> _Probe:
        if part.grow is not None:
            return _Probe(part.grow(margin), solids)
        return _Probe(part.collision, solids, margin=margin)

    @property
    def obstacle_names(self) -> tuple[str, ...]:
        """Names of the obstacles every query tests against."""
        return tuple(self._obstacles)

    def _place(self, probe: _Probe, q: Array) -> Array:
        rotation = self.space.rotation(q)
        probe.obj.setTransform(fcl.Transform(rotation, q[:3]))
        return rotation

    def _hits(self, probe: _Probe, q: Array) -> bool:
        self.counters.fcl += 1
        rotation = self._place(probe, q)
        req = self._request
        obj = probe.obj
        if any(fcl.collide(obj, o, req, fcl.CollisionResult()) for o in self._obstacles.values()):
            return True
        if any(test.nested(rotation, q[:3]) for test in probe.nesting.values()):
            return True
        if probe.margin > 0.0:
            dreq = fcl.DistanceRequest()
            return any(fcl.distance(obj, o, dreq, fcl.DistanceResult()) < probe.margin
                       for o in self._obstacles.values())
        return False

    def is_free(self, q: Array) -> bool:
        """True when the part itself (no margin) at ``q`` touches no obstacle."""
        return not self._hits(self._true, np.asarray(q, dtype=np.float64))

    def is_valid(self, q: Array) -> bool:
        """True when the part at ``q`` keeps ``fine_margin`` of clearance."""
        self.counters.poses += 1
        return not self._hits(self._fine, np.asarray(q, dtype=np.float64))

    def colliding_parts(self, q: Array) -> list[str]:
        """Readable names of what the part (no margin) at ``q`` touches, lies inside or
        swallows, e.g. ``"case (end wall +x)"`` or ``"floor"``; empty when free."""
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
            for label in (self._label(name, p) for p in points):
                if label not in hits:
                    hits.append(label)
        return hits

    def _label(self, name: str, point: Array) -> str:
        """``name``, or ``"name (region)"`` for the region nearest to a world point."""
        if name == FLOOR or name not in self._regions:
            return name
        placement, regions = self._regions[name]
        local = placement.rotation().T @ (point - np.asarray(placement.position))
        return f"{name} ({_nearest(regions, local).label})"

    def sample_count(self, a: Array, b: Array) -> int:
        """Coarse samples on the motion a -> b: no point of the part moves more than the
        resolution between two of them."""
        sweep = sweep_bound(self.space, a, b)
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
        space = self.space
        n = self.sample_count(a, b)
        states = space.interpolate(a, b, np.arange(n + 1) / n)
        c.poses += n + 1
        near = np.zeros(n + 1, dtype=bool)  # the coarse copy touches at this sample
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
        sweep = sweep_bound(space, a, b)
        per_interval = math.ceil(sweep / n / (2.0 * self.settings.fine_margin))
        for i in np.flatnonzero(near[:-1] | near[1:]):
            fine = space.interpolate(a, b, (i + np.arange(1, per_interval) / per_interval) / n)
            c.poses += len(fine)
            if any(self._hits(self._fine, q) for q in fine):
                return False
        return True


def _nearest(regions: tuple[Region, ...], point: Array) -> Region:
    """The region whose box is nearest to ``point`` (part frame)."""
    def gap(r: Region) -> float:
        lo, hi = np.asarray(r.lower), np.asarray(r.upper)
        return float(np.linalg.norm(np.maximum(0.0, np.maximum(lo - point, point - hi))))
    return min(regions, key=gap)


__all__ = ["MIN_RESOLUTION", "AssemblyChecker", "CheckCounters", "CollisionSettings", "bisection_order",
           "check_resolution", "max_resolution"]
