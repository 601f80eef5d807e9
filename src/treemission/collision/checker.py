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

import copy
import math
from dataclasses import dataclass

import fcl
import numpy as np
import trimesh
from numpy.typing import NDArray

from ..errors import InputError
from ..geometry.containment import NestingTest, Solid
from ..model.assembly import Assembly, MovingPart, Region
from ..spaces import MotionSpace, sweep_bound
from .cylinders import CylinderStack, enclosing_stack
from .separation import MAY, SURE, PieceSet, hull_vertices
from .world import FLOOR, obstacle_meshes, placed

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

    @classmethod
    def for_resolution(cls, resolution: float) -> CollisionSettings:
        """The settings at ``resolution`` (mm): the fine margin min(1 mm, half of it)."""
        return cls(resolution=resolution, fine_margin=min(1.0, resolution / 2.0))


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
    exact: int = 0
    """Queries the cylinder pre-check could not settle, judged by FCL."""


EDGE_FRACTION = 1.0 / 16.0
"""FCL models are built from meshes whose triangles are split (in their own planes, so
the surface is the same) until no edge is longer than this times the moving part's
reach: long thin triangles (the fans of a plate with a hole, the sides of a cylinder)
make poor bounding volumes, and a query against them visits far more of them. For the
SM-465 (reach 166 mm) that is 10 mm; its case query then takes 18 instead of 41 us."""


def _bvh(mesh: trimesh.Trimesh, max_edge: float | None = None) -> fcl.BVHModel:
    vertices, faces = np.asarray(mesh.vertices, dtype=np.float64), np.asarray(mesh.faces, dtype=np.int64)
    if max_edge is not None and len(faces):
        vertices, faces = trimesh.remesh.subdivide_to_size(vertices, faces, max_edge=max_edge)
    model = fcl.BVHModel()
    model.beginModel(len(vertices), len(faces))
    model.addSubModel(np.asarray(vertices, dtype=np.float64), np.asarray(faces, dtype=np.int32))
    model.endModel()
    return model


class _Probe:
    """One copy of the moving part that answers "does it hit anything here?".

    With ``margin`` > 0 and no grown mesh, a hit is a distance below ``margin``."""

    def __init__(self, mesh: trimesh.Trimesh, solids: dict[str, Solid], margin: float = 0.0,
                 max_edge: float | None = None, axis: Array | None = None) -> None:
        self.obj = fcl.CollisionObject(_bvh(mesh, max_edge), fcl.Transform())
        self.stack: CylinderStack | None = None
        """For a part with an axis: cylinders enclosing this copy (grown by ``margin``)."""
        if axis is not None:
            self.stack = enclosing_stack(mesh, np.asarray(axis, dtype=np.float64)).grown(margin)
        solid = Solid(mesh)
        tests = {name: NestingTest(solid, ob) for name, ob in solids.items()}
        self.nesting = {name: t for name, t in tests.items() if t.possible}
        self.margin = margin
        self.hull = hull_vertices(np.asarray(mesh.vertices))
        """Vertices (k, 3) of the mesh's convex hull, part frame: its lowest point."""

    def lowest(self, rotation: Array, z: float) -> float:
        """World height (mm) of the copy's lowest point, placed at (rotation, z of the origin)."""
        return z + float(np.min(self.hull @ rotation[2]))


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
        self._max_edge = EDGE_FRACTION * part.reach
        self._obstacles = {name: fcl.CollisionObject(_bvh(m, None if name == FLOOR else self._max_edge),
                                                     fcl.Transform())
                           for name, m in meshes.items()}
        # The floor slab reaches farther to every side and below than the part can go
        # in the working volume, so the part meets it exactly when its lowest point is
        # at or below the floor's top: tested from the part's convex hull, not by FCL.
        self._floor_top = None if assembly.floor is None else float(assembly.floor.height)
        self._queried = {name: o for name, o in self._obstacles.items() if name != FLOOR}
        solids = {name: Solid(m) for name, m in meshes.items() if name != FLOOR}
        self._axis = None if part.axis is None else np.asarray(part.axis, dtype=np.float64)
        # Obstacles with exact convex pieces get the cylinder pre-check (a part with an
        # axis only); FCL judges what it cannot settle, and every other obstacle.
        exact = {p.name: [placed(piece.mesh, p.placement) for piece in p.pieces.pieces]
                 for p in assembly.static if p.pieces is not None and p.pieces.exact and p.pieces.pieces}
        self._pieces = PieceSet(exact) if self._axis is not None and exact else None
        covered = set(self._pieces.names) if self._pieces is not None else set()
        self._always = tuple(name for name in self._queried if name not in covered)
        self._true = _Probe(part.collision, solids, max_edge=self._max_edge, axis=self._axis)
        self._fine = self._grown(part, solids, s.fine_margin)
        self._coarse = self._grown(part, solids, s.resolution / 2.0)
        self._regions = {p.name: (p.placement, p.regions) for p in assembly.static if p.regions}
        self._request = fcl.CollisionRequest()
        self._orders: dict[int, NDArray[np.int64]] = {}
        self.reach = space.reach

    def fresh(self) -> AssemblyChecker:
        """A checker on the same prepared geometry with counters of its own.

        What the two share is read only, or caches of exact answers (the containment
        grids) that never depend on the order of queries: so a query through one never
        changes an answer of the other. Not for use from two threads at once."""
        twin = copy.copy(self)
        twin.counters = CheckCounters()
        return twin

    def _grown(self, part: MovingPart, solids: dict[str, Solid], margin: float) -> _Probe:
        if part.grow is not None:
            return _Probe(part.grow(margin), solids, max_edge=self._max_edge, axis=self._axis)
        return _Probe(part.collision, solids, margin=margin, max_edge=self._max_edge, axis=self._axis)

    @property
    def obstacle_names(self) -> tuple[str, ...]:
        """Names of the obstacles every query tests against."""
        return tuple(self._obstacles)

    def _place(self, probe: _Probe, q: Array) -> Array:
        rotation = self.space.rotation(q)
        probe.obj.setTransform(fcl.Transform(rotation, q[:3]))
        return rotation

    def _answers(self, probe: _Probe, states: Array) -> NDArray[np.int8] | None:
        """The cylinder pre-check's answers (n, n_covered + 1) for states (n, dim), the
        floor last; None when the part or its obstacles have no pre-check."""
        if probe.stack is None or self._pieces is None:
            return None
        axes = self.space.world_axes(states, probe.stack.axis)
        return self._pieces.classify_many(probe.stack, states[:, :3], axes, self._floor_top)[0]

    def _first_hit(self, probe: _Probe, states: Array) -> int:
        """Index of the first of ``states`` (n, dim) at which ``probe`` touches anything,
        in order, or -1. States after it are not tested. The pre-check runs over the
        states in one call until it meets one it cannot settle."""
        if probe.stack is None or self._pieces is None:
            return next((k for k, q in enumerate(states) if self._hits(probe, q)), -1)
        axes = self.space.world_axes(states, probe.stack.axis)
        k = 0
        while k < len(states):
            rows, filled = self._pieces.classify_many(probe.stack, states[k:, :3], axes[k:], self._floor_top,
                                                      until_unsettled=True)
            # Every row but the last filled one is settled apart: free.
            self.counters.fcl += filled - 1
            last = k + filled - 1
            if self._hits(probe, states[last], rows[filled - 1]):
                return last
            k += filled
        return -1

    def _hits(self, probe: _Probe, q: Array, answers: NDArray[np.int8] | None = None) -> bool:
        """Does the copy ``probe`` at ``q`` touch anything? ``answers``: the pre-check's
        row for ``q`` (made here when None and the part has one)."""
        self.counters.fcl += 1
        if answers is None:
            batch = self._answers(probe, q[None, :])
            answers = None if batch is None else batch[0]
        names: tuple[str, ...] = tuple(self._queried)
        floor = self._floor_top is not None
        if answers is not None and self._pieces is not None:
            if (answers == SURE).any():
                return True  # a point inside the copy (grown by its margin) lies in an obstacle
            # An obstacle whose every piece is apart from the enclosing cylinders (grown
            # by the copy's margin) is apart from the copy, solid from solid.
            floor = floor and answers[-1] == MAY
            names = self._always + tuple(n for n, a in zip(self._pieces.names, answers[:-1], strict=True) if a == MAY)
            if not names and not floor:
                return False
        rotation = self.space.rotation(q)
        if floor and probe.lowest(rotation, float(q[2])) <= self._floor_top + probe.margin:  # type: ignore[operator]
            return True
        if not names:
            return False
        self.counters.exact += 1
        obj = probe.obj
        obj.setTransform(fcl.Transform(rotation, q[:3]))
        req = self._request
        for name in names:
            if fcl.collide(obj, self._queried[name], req, fcl.CollisionResult()):
                return True
        for name in names:
            test = probe.nesting.get(name)
            if test is not None and test.nested(rotation, q[:3]):
                return True
        if probe.margin > 0.0:
            dreq = fcl.DistanceRequest()
            return any(fcl.distance(obj, self._queried[name], dreq, fcl.DistanceResult()) < probe.margin
                       for name in names)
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
            if name == FLOOR:
                if self._floor_top is not None and self._true.lowest(rotation, float(q[2])) <= self._floor_top:
                    hits.append(FLOOR)
                continue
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

    def _order(self, n: int) -> NDArray[np.int64]:
        """Coarse sample indices n, then 1..n-1 in bisection order (kept per n)."""
        order = self._orders.get(n)
        if order is None:
            order = self._orders[n] = np.array([n, *bisection_order(n - 1)] if n > 1 else [n], dtype=np.int64)
        return order

    def sample_count(self, a: Array, b: Array) -> int:
        """Coarse samples on the motion a -> b: no point of the part moves more than the
        resolution between two of them."""
        return self._coarse_samples(sweep_bound(self.space, a, b))

    def _coarse_samples(self, sweep: float) -> int:
        """Coarse samples on a motion whose points move at most ``sweep`` mm."""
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
        sweep = sweep_bound(space, a, b)
        n = self._coarse_samples(sweep)
        states = space.interpolate(a, b, np.arange(n + 1) / n)
        c.poses += n + 1
        near = np.zeros(n + 1, dtype=bool)  # the coarse copy touches at this sample
        rest = self._order(n)
        while len(rest):
            k = self._first_hit(self._coarse, states[rest])
            if k < 0:
                break
            i = int(rest[k])
            if self._hits(self._fine, states[i]):
                return False
            near[i] = True
            rest = rest[k + 1:]
        near[0] = self._hits(self._coarse, states[0])
        if near[0] and self._hits(self._fine, states[0]):
            # ``a`` need not be a checked state (smoothing cuts segments anywhere), and
            # the stretch next to it is certified by its own fine copy only.
            return False
        if not near.any():
            return True
        per_interval = math.ceil(sweep / n / (2.0 * self.settings.fine_margin))
        for j in np.flatnonzero(near[:-1] | near[1:]).tolist():
            fine = space.interpolate(a, b, (j + np.arange(1, per_interval) / per_interval) / n)
            c.poses += len(fine)
            if len(fine) and self._first_hit(self._fine, fine) >= 0:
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
