"""Certified collision checks of an assembly's moving part against its obstacles.

FCL BVH models are built once, from the meshes as they are; a query only moves the
part's collision objects. States are the state space's; the space turns them into rigid
transforms. Lengths in mm.

A state is valid when the part keeps ``clearance`` from every obstacle (0 allowed: then
it must only touch nothing). Motions are checked by samples, and samples alone can miss
a graze between them, so each sample is tested with a margin: if the part keeps ``m``
at two samples between which no point of it moves more than ``2 m``, it is free all
along (each point stays within ``m`` of where it was at one of the two). The bound on
point travel comes from the space (:func:`sweep_bound`). The margins form levels
(:meth:`CollisionSettings.levels`): samples ``resolution`` apart are tested at
``resolution / 2``; next to a sample that comes nearer than that, the stretch is
sampled again twice as densely at half the margin, and so on down to the last level,
the clearance (at clearance 0 a smallest margin), where a sample that comes nearer
rejects the motion. So a motion is accepted only with a proof, and every sample the
proof rests on keeps the clearance.

"Free" means disjoint as solids, not only as surfaces: FCL's mesh collide reports
crossing surfaces only, so each query also asks whether a piece of one solid lies
wholly inside the other (:mod:`treemission.geometry.solids`: a closed component of a
mesh is a solid, by winding number, so overlapping shells are one solid; an open surface
is only a surface). A margin is tested either on a grown
copy of the part (exact, from the part's own grower, when it has one) or, for any other
mesh, as FCL's exact mesh-to-mesh distance. Measured distances bound the clearance of
the motion's other samples (:mod:`treemission.collision.anchors`): a sample they prove
beyond its margin is not queried, so the verdicts are those of querying every one.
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
from ..geometry.solids import MeshSolid, Nesting
from ..model.assembly import Assembly, MovingPart, Region
from ..spaces import MAX_MOTION_TURN, MotionSpace, sweep_bound
from .anchors import Anchors
from .cylinders import CylinderStack, enclosing_stack
from .separation import MAY, SURE, PieceSet, hull_vertices
from .world import FLOOR, obstacle_meshes, placed

Array = np.ndarray


MIN_RESOLUTION_FRACTION = 1e-3
"""The finest collision resolution accepted, as a fraction of the part's reach. Finer
sampling makes the check no sounder (the margins certify any spacing) and the work
grows without bound."""

KNOWN_PLACEMENTS = 1 << 14
"""How many exact distances by placement the checker keeps at most (see
``AssemblyChecker._known``)."""

FLOOR_FRACTION = 1.0 / 128.0
"""At clearance 0 the levels of margins end at this fraction of the resolution: a motion
that passes nearer to an obstacle than that is rejected (sound, if less complete)."""


@dataclass(frozen=True)
class CollisionSettings:
    """Motion checking, lengths in mm.

    ``resolution`` bounds how far any point of the part moves between the first
    samples of a motion; ``clearance`` is what every valid state and every sample a
    motion's proof rests on keep from every obstacle (0: touching nothing is enough);
    ``min_samples`` is a floor on the first samples per motion.
    """

    resolution: float = 5.0
    clearance: float = 1.0
    min_samples: int = 2

    def __post_init__(self) -> None:
        if not (math.isfinite(self.resolution) and self.resolution > 0):
            raise InputError(f"collision resolution must be a finite number above 0 mm, got {self.resolution}")
        if not (math.isfinite(self.clearance) and 0 <= self.clearance <= self.resolution / 2):
            raise InputError(f"the clearance must be at least 0 and at most half the resolution "
                             f"({self.resolution / 2:g} mm), got {self.clearance}")
        if self.min_samples < 1:
            raise InputError(f"min_samples must be at least 1, got {self.min_samples}")

    @classmethod
    def for_resolution(cls, resolution: float, clearance: float | None = None) -> CollisionSettings:
        """The settings at ``resolution`` (mm) and ``clearance`` (default min(1 mm, half
        the resolution))."""
        return cls(resolution=resolution, clearance=min(1.0, resolution / 2.0) if clearance is None else clearance)

    def describe(self) -> str:
        """E.g. ``"resolution 5 mm, clearance 1 mm"``."""
        return f"resolution {self.resolution:g} mm, clearance {self.clearance:g} mm"

    @property
    def floor(self) -> float:
        """mm: the last level's margin: the clearance, or at clearance 0 a small
        fraction of the resolution (:data:`FLOOR_FRACTION`)."""
        return self.clearance if self.clearance > 0 else self.resolution * FLOOR_FRACTION

    def levels(self) -> tuple[float, ...]:
        """The margins (mm) motion samples are tested at, level by level: half the
        resolution, halved while half of it is still twice the floor, then the floor.
        Samples of a level are twice its margin apart."""
        margins = [self.resolution / 2.0]
        while margins[-1] / 2.0 >= 2.0 * self.floor:
            margins.append(margins[-1] / 2.0)
        return (*margins, self.floor) if margins[-1] > self.floor else tuple(margins)


def max_resolution(part: MovingPart) -> float:
    """The largest collision resolution (mm) the checker accepts for this part: half its
    reach (rounded down to a whole mm for a part that reaches 2 mm or more). The first
    samples of a motion test the part at a margin of half the resolution; beyond this
    the margin approaches the part's own size and nearly every sample needs the next
    level. Soundness does not depend on it: containment is tested at any margin."""
    half = part.reach / 2.0
    return float(math.floor(half)) if half >= 1.0 else half


def min_resolution(part: MovingPart) -> float:
    """The smallest collision resolution (mm) the checker accepts for this part:
    :data:`MIN_RESOLUTION_FRACTION` of its reach, rounded up to three significant digits,
    so that the figure a message prints (``:.3g``) is itself accepted."""
    exact = MIN_RESOLUTION_FRACTION * part.reach
    if not exact > 0:
        return exact
    unit = 10.0 ** (math.floor(math.log10(exact)) - 2)
    return float(f"{math.ceil(exact / unit - 1e-9) * unit:.3g}")


def check_resolution(resolution: float, part: MovingPart) -> None:
    """Raise :class:`InputError` when ``resolution`` (mm) lies outside
    :func:`min_resolution` .. :func:`max_resolution`."""
    if resolution < min_resolution(part) * (1 - 1e-12):
        raise InputError(f"a collision resolution of {resolution:g} mm is finer than the {part.name} needs: at "
                         f"least {min_resolution(part):.3g} mm (a thousandth of its reach)")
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
    inferred: int = 0
    """Motion samples known to pass from the clearances measured nearby on the same
    motion, so not queried (:mod:`treemission.collision.anchors`)."""


def _bvh(mesh: trimesh.Trimesh) -> fcl.BVHModel:
    """The FCL BVH of a mesh as it is (triangles not split: splitting to a fixed edge
    length made large scenes slow to build and distance queries slower)."""
    vertices, faces = np.asarray(mesh.vertices, dtype=np.float64), np.asarray(mesh.faces, dtype=np.int64)
    model = fcl.BVHModel()
    model.beginModel(len(vertices), len(faces))
    model.addSubModel(np.asarray(vertices, dtype=np.float64), np.asarray(faces, dtype=np.int32))
    model.endModel()
    return model


class _Probe:
    """One copy of the moving part that answers "does it hit anything here?".

    With ``margin`` > 0 and no grown mesh, a hit is a distance below ``margin``. A copy
    at a margin of the part's own mesh shares the part's BVH, solid, stack and hull
    (``like``)."""

    def __init__(self, mesh: trimesh.Trimesh, obstacles: dict[str, MeshSolid], margin: float = 0.0,
                 axis: Array | None = None, like: _Probe | None = None) -> None:
        self.margin = margin
        self.bvh: fcl.BVHModel = like.bvh if like is not None else _bvh(mesh)
        self.obj = fcl.CollisionObject(self.bvh, fcl.Transform())
        self.solid: MeshSolid = like.solid if like is not None else MeshSolid.from_mesh(mesh)
        self.stack: CylinderStack | None = None
        """For a part with an axis: cylinders enclosing this copy (grown by ``margin``)."""
        if axis is not None:
            own = like.stack if like is not None and like.stack is not None else enclosing_stack(
                mesh, np.asarray(axis, dtype=np.float64), self.solid)
            self.stack = own.grown(margin)
        self.nesting: dict[str, Nesting]
        self.hull: Array
        """Vertices (k, 3) of the mesh's convex hull, part frame: its lowest point."""
        if like is not None:
            self.nesting, self.hull = like.nesting, like.hull
        else:
            tests = {name: Nesting(self.solid, ob) for name, ob in obstacles.items()}
            self.nesting = {name: test for name, test in tests.items() if test.possible}
            self.hull = hull_vertices(np.asarray(mesh.vertices))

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
        self._obstacles = {name: fcl.CollisionObject(_bvh(m), fcl.Transform()) for name, m in meshes.items()}
        # The floor slab reaches farther to every side and below than the part can go
        # in the working volume, so the part meets it exactly when its lowest point is
        # at or below the floor's top: tested from the part's convex hull, not by FCL.
        self._floor_top = None if assembly.floor is None else float(assembly.floor.height)
        self._queried = {name: o for name, o in self._obstacles.items() if name != FLOOR}
        self._queried_names = tuple(self._queried)
        solids = {name: MeshSolid.from_mesh(m) for name, m in meshes.items() if name != FLOOR}
        self._axis = None if part.axis is None else np.asarray(part.axis, dtype=np.float64)
        # Obstacles with exact convex pieces get the cylinder pre-check (a part with an
        # axis only); FCL judges what it cannot settle, and every other obstacle.
        exact = {p.name: [placed(piece.mesh, p.placement) for piece in p.pieces.pieces]
                 for p in assembly.static if p.pieces is not None and p.pieces.exact and p.pieces.pieces}
        self._pieces = PieceSet(exact) if self._axis is not None and exact else None
        covered = set(self._pieces.names) if self._pieces is not None else set()
        self._always = tuple(name for name in self._queried if name not in covered)
        self._true = _Probe(part.collision, solids, axis=self._axis)
        self._solids = solids
        self._levels = s.levels()
        self._probes: dict[float, _Probe] = {}
        """Copies of the part grown by each margin in use, made when first needed."""
        self._memo: dict[tuple[bytes, str], float] = {}
        """Distances found during the motion being checked (emptied at each motion)."""
        self._known: dict[tuple[bytes, bytes, str], float] = {}
        """Distances by the exact placement they were computed at (state, rotation and
        obstacle): FCL's answer is a function of these, so a placement met again (a tree
        node that starts many motions) is answered from here with the same number.
        Emptied when it holds :data:`KNOWN_PLACEMENTS`."""
        self._regions = {p.name: (p.placement, p.regions) for p in assembly.static if p.regions}
        self._request = fcl.CollisionRequest()
        self._distance_request = fcl.DistanceRequest()
        self._orders: dict[int, NDArray[np.int64]] = {}
        self.reach = space.reach
        self._anchored = part.grow is None and self._pieces is None
        """Every margin is tested as exact FCL distances to every obstacle (no grown copy,
        no pre-check), so a sample that passes has a known clearance: the samples near it
        on the same motion can be judged from it (:mod:`~treemission.collision.anchors`)."""

    def fresh(self) -> AssemblyChecker:
        """A checker on the same prepared geometry with counters of its own.

        What the two share is read only, or caches of exact answers (the containment
        grids, the distances by placement) that never depend on the order of queries:
        so a query through one never changes an answer of the other. Not for use from two threads at once."""
        twin = copy.copy(self)
        twin.counters = CheckCounters()
        return twin

    def _probe(self, margin: float) -> _Probe:
        """The copy of the part that answers "does the part come within ``margin``?": the
        part itself at 0; an exact grown copy where the part has a grower; else the part
        with a distance test. Made when first asked for and kept."""
        if margin <= 0.0:
            return self._true
        probe = self._probes.get(margin)
        if probe is None:
            part = self.assembly.moving
            if part.grow is not None:
                probe = _Probe(part.grow(margin), self._solids, axis=self._axis)
            else:
                probe = _Probe(part.collision, self._solids, margin=margin, axis=self._axis, like=self._true)
            self._probes[margin] = probe
        return probe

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

    def _first_hit(self, probe: _Probe, states: Array, ts: Array | None = None, anchors: Anchors | None = None
                   ) -> int:
        """Index of the first of ``states`` (n, dim) at which ``probe`` touches anything,
        in order, or -1. States after it are not tested. The pre-check runs over the
        states in one call until it meets one it cannot settle. With ``anchors``, the
        states lie on the anchors' motion at parameters ``ts`` (n,)."""
        if probe.stack is None or self._pieces is None:
            turns = self.space.rotations(states)  # one batch, not a call per state
            if anchors is not None and ts is not None:
                return next((k for k, q in enumerate(states)
                             if self._tested(probe, q, float(ts[k]), anchors, turns[k])), -1)
            return next((k for k, q in enumerate(states) if self._hits(probe, q, rotation=turns[k])), -1)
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

    def _hits(self, probe: _Probe, q: Array, answers: NDArray[np.int8] | None = None,
              rotation: Array | None = None, apart: bool = False) -> bool:
        """Does the copy ``probe`` at ``q`` touch anything? ``answers``: the pre-check's
        row for ``q`` (made here when None and the part has one); ``rotation``: the
        state's rotation (3, 3), when the caller has it already; ``apart``: the part
        itself is proved to touch nothing at ``q`` (see :meth:`_distance`)."""
        self.counters.fcl += 1
        if answers is None and probe.stack is not None and self._pieces is not None:
            batch = self._answers(probe, q[None, :])
            answers = None if batch is None else batch[0]
        names: tuple[str, ...] = self._queried_names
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
        rotation = self.space.rotation(q) if rotation is None else rotation
        if floor and probe.lowest(rotation, float(q[2])) <= self._floor_top + probe.margin:  # type: ignore[operator]
            return True
        if not names:
            return False
        self.counters.exact += 1
        obj = probe.obj
        obj.setTransform(fcl.Transform(rotation, q[:3]))
        if probe.margin > 0.0:  # the part's own mesh at a distance: exact distances, kept per state
            return any(self._distance(probe, q, rotation, name, apart) < probe.margin for name in names)
        req = self._request
        for name in names:
            if fcl.collide(obj, self._queried[name], req, fcl.CollisionResult()):
                return True
        for name in names:
            test = probe.nesting.get(name)
            if test is not None and test.nested(rotation, q[:3]):
                return True
        return False

    def _test(self, probe: _Probe, q: Array, t: float, anchors: Anchors | None) -> bool:
        """:meth:`_hits`, judged from ``anchors`` where they settle it (``q``: the state
        at parameter ``t`` of their motion)."""
        return self._hits(probe, q) if anchors is None else self._tested(probe, q, t, anchors)

    def _tested(self, probe: _Probe, q: Array, t: float, anchors: Anchors, rotation: Array | None = None,
                low: float | None = None) -> bool:
        """Does ``probe`` at ``q`` (parameter ``t`` of the anchors' motion) touch
        anything? Not queried when the clearances measured on the motion prove that it
        keeps more than the probe's margin; when queried and free, its clearance joins
        the anchors. ``low``: the anchors' bound at ``t``, when the caller has it."""
        low = anchors.bound(t) if low is None else low
        if anchors.proves(low, probe.margin):
            self.counters.inferred += 1
            return False
        rotation = self.space.rotation(q) if rotation is None else rotation
        if self._hits(probe, q, rotation=rotation, apart=low > 0.0):
            return True
        if probe.margin > 0.0:  # every obstacle was measured: the state's clearance is known
            key = q.tobytes()
            clearance = min((self._memo[(key, name)] for name in self._queried_names), default=math.inf)
            if self._floor_top is not None:
                clearance = min(clearance, self._true.lowest(rotation, float(q[2])) - self._floor_top)
            anchors.add(t, clearance)
        return False

    def _distance(self, probe: _Probe, q: Array, rotation: Array, name: str, apart: bool = False) -> float:
        """The part's distance (mm) from obstacle ``name`` at ``q`` (0 when they touch or
        one lies inside the other), with ``probe`` (the part's own mesh) placed there.
        Kept for the motion being checked: its levels test a state at several margins.

        ``apart``: the part is proved to touch nothing at ``q``, and to be joined to a
        state where it lay inside nothing by a stretch of motion on which it touches
        nothing (a measured clearance on the same motion proves both,
        :mod:`~treemission.collision.anchors`). A solid cannot pass into or around
        another without their surfaces meeting, so neither lies inside the other here
        either: FCL's distance alone answers, without its collide or the containment
        test."""
        key = (q.tobytes(), name)
        found = self._memo.get(key)
        if found is not None:
            return found
        placement = (key[0], rotation.tobytes(), name)
        found = self._known.get(placement)
        if found is not None:
            self._memo[key] = found
            return found
        obstacle = self._queried[name]
        if apart:
            found = float(fcl.distance(probe.obj, obstacle, self._distance_request, fcl.DistanceResult()))
        elif fcl.collide(probe.obj, obstacle, self._request, fcl.CollisionResult()):
            found = 0.0
        else:
            test = probe.nesting.get(name)
            if test is not None and test.nested(rotation, q[:3]):
                found = 0.0
            else:
                # A request is only settings, so one serves every query; a result keeps
                # the least distance it was given, so each query needs its own.
                found = float(fcl.distance(probe.obj, obstacle, self._distance_request, fcl.DistanceResult()))
        self._memo[key] = found
        if len(self._known) >= KNOWN_PLACEMENTS:
            self._known.clear()
        self._known[placement] = found
        return found

    def is_free(self, q: Array) -> bool:
        """True when the part itself (no margin) at ``q`` touches no obstacle."""
        return not self._hits(self._true, np.asarray(q, dtype=np.float64))

    def is_valid(self, q: Array) -> bool:
        """True when the part at ``q`` keeps ``clearance`` from every obstacle."""
        self.counters.poses += 1
        return not self._hits(self._probe(self.settings.clearance), np.asarray(q, dtype=np.float64))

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
        """True when the whole motion a -> b, both ends included, is proven free, every
        sample the proof rests on keeping ``clearance``.

        The first samples (``resolution`` apart) are checked in bisection order (a
        blocked motion fails early); the stretches next to a sample that comes within
        the first level's margin are sampled again, level by level (see the module
        docstring). An anchored checker makes and queries only the samples its measured
        clearances do not settle (:meth:`_anchored_motion`).
        """
        self._memo = {}
        c = self.counters
        c.segments += 1
        space = self.space
        if space.turn(a, b) > MAX_MOTION_TURN:
            return False  # SLERP turns no defined way between (nearly) opposite orientations
        sweep = sweep_bound(space, a, b)
        n = self._coarse_samples(sweep)
        c.poses += n + 1
        if self._anchored:
            return self._anchored_motion(a, b, sweep, n)
        states = space.interpolate(a, b, np.arange(n + 1) / n)
        levels = self._levels
        deepest, first = self._probe(levels[-1]), self._probe(levels[0])
        near = np.zeros(n + 1, dtype=bool)  # the sample comes within the first level's margin
        rest = self._order(n)
        while len(rest):
            k = self._first_hit(first, states[rest])
            if k < 0:
                break
            i = int(rest[k])
            if self._hits(deepest, states[i]):
                return False
            near[i] = True
            rest = rest[k + 1:]
        near[0] = self._hits(first, states[0])
        if near[0] and self._hits(deepest, states[0]):
            # ``a`` need not be a checked state (smoothing cuts segments anywhere), and
            # the stretch next to it is certified by its own samples only.
            return False
        if not near.any():
            return True
        known = np.where(near, len(levels) - 1, 0)  # the first level each sample is known to pass
        for j in np.flatnonzero(near[:-1] | near[1:]).tolist():
            ends = (states[j], states[j + 1]), (int(known[j]), int(known[j + 1]))
            if not self._refine(a, b, j / n, (j + 1) / n, sweep / n, 1, *ends):
                return False
        return True

    def _anchored_motion(self, a: Array, b: Array, sweep: float, n: int) -> bool:
        """:meth:`is_motion_valid` of an anchored checker, over its ``n`` first samples
        (``sweep``: mm, the motion's bound on point travel): the same samples in the same
        order, judged the same way, but a sample is made (interpolated and turned) only
        when the clearances measured so far do not settle it."""
        levels = self._levels
        deepest, first = self._probe(levels[-1]), self._probe(levels[0])
        anchors = Anchors(sweep)
        made: dict[int, Array] = {}

        def state(i: int) -> Array:
            q = made.get(i)
            if q is None:
                q = made[i] = a if i == 0 else b if i == n else self.space.interpolate(a, b, i / n)
            return q

        near = [False] * (n + 1)  # the sample comes within the first level's margin
        for i in self._order(n).tolist():
            t = i / n
            low = anchors.bound(t)
            if anchors.proves(low, first.margin):  # settled before the sample is even made
                self.counters.inferred += 1
                continue
            if self._tested(first, state(i), t, anchors, low=low):
                if self._tested(deepest, state(i), t, anchors):
                    return False
                near[i] = True
        near[0] = self._tested(first, a, 0.0, anchors)
        if near[0] and self._tested(deepest, a, 0.0, anchors):
            return False  # as in is_motion_valid: ``a`` need not be a checked state
        last = len(levels) - 1
        for j in range(n):
            if near[j] or near[j + 1]:
                ends = (state(j), state(j + 1)), (last if near[j] else 0, last if near[j + 1] else 0)
                if not self._refine(a, b, j / n, (j + 1) / n, sweep / n, 1, *ends, anchors):
                    return False
        return True

    def _refine(self, a: Array, b: Array, t0: float, t1: float, length: float, level: int,
                ends: tuple[Array, Array], known: tuple[int, int], anchors: Anchors | None = None) -> bool:
        """Prove the stretch t0..t1 of the motion a -> b free, its samples tested at the
        margin of ``level`` (``length``: the stretch's bound on point travel, mm).
        ``ends``: its end states; ``known``: the first level each end is known to pass
        (both pass the last). False when a sample comes nearer than the last level's
        margin. ``anchors``: the clearances measured on the motion, when the checker
        keeps them."""
        levels = self._levels
        last = len(levels) - 1
        margin = levels[level]
        per = max(1, math.ceil(length / (2.0 * margin)))
        ts = t0 + (t1 - t0) * np.arange(1, per) / per
        inner = self.space.interpolate(a, b, ts)
        self.counters.poses += len(inner)
        probe = self._probe(margin)
        if level == last:
            return not (len(inner) and self._first_hit(probe, inner, ts, anchors) >= 0)
        deepest = self._probe(levels[-1])
        points = [ends[0], *inner, ends[1]]
        passes = [known[0], *([level] * len(inner)), known[1]]
        for k, t in ((0, t0), (len(points) - 1, t1)):
            if passes[k] > level and not self._test(probe, points[k], t, anchors):
                passes[k] = level
        rest = np.arange(len(inner), dtype=np.int64)
        while len(rest):
            k = self._first_hit(probe, inner[rest], ts[rest], anchors)
            if k < 0:
                break
            i = int(rest[k])
            if self._test(deepest, inner[i], float(ts[i]), anchors):
                return False
            passes[i + 1] = last
            rest = rest[k + 1:]
        for j in range(per):
            if passes[j] > level or passes[j + 1] > level:
                span = (t0 + (t1 - t0) * j / per, t0 + (t1 - t0) * (j + 1) / per)
                if not self._refine(a, b, *span, length / per, level + 1, (points[j], points[j + 1]),
                                    (passes[j], passes[j + 1]), anchors):
                    return False
        return True


def _nearest(regions: tuple[Region, ...], point: Array) -> Region:
    """The region whose box is nearest to ``point`` (part frame)."""
    def gap(r: Region) -> float:
        lo, hi = np.asarray(r.lower), np.asarray(r.upper)
        return float(np.linalg.norm(np.maximum(0.0, np.maximum(lo - point, point - hi))))
    return min(regions, key=gap)


__all__ = ["MIN_RESOLUTION_FRACTION", "AssemblyChecker", "CheckCounters", "CollisionSettings", "bisection_order",
           "check_resolution", "max_resolution", "min_resolution"]
