"""Convex decomposition of imported meshes for engines that collide meshes as convex
hulls (MuJoCo), and how faithful it is.

MuJoCo collides every mesh geom as its convex hull, so a part whose collision mesh is
not convex needs convex pieces. Parametric assemblies bring exact pieces of their own
(:attr:`StaticPart.pieces`, :attr:`MovingPart.pieces`); for a part without them
:func:`decompose` makes them: a convex mesh is its own single, exact piece, any other
is split by CoACD (approximate convex decomposition, https://github.com/SarahWeiii/CoACD)
and its error is bounded (:func:`error_bound`, never sampled). Pieces a part brings count
as exact only when manifold booleans prove them so (:func:`proven`). FCL keeps planning
on the original meshes; the pieces are what MuJoCo proves a plan with, and what the
planner's pre-check rests on where they are exact.

Lengths mm. Deterministic: CoACD runs with a fixed seed, and the same mesh gives the same
pieces and the same error.
"""

from __future__ import annotations

import dataclasses
import hashlib
from collections import OrderedDict
from dataclasses import dataclass

import numpy as np
import trimesh
from numpy.typing import NDArray
from scipy.spatial import ConvexHull

from ..errors import InputError
from ..model.assembly import Assembly, ConvexPiece, Decomposition, MovingPart, StaticPart
from .fidelity import hausdorff_bound, merge_cost, merged_error_lower, prove_exact
from .solids import MeshSolid

Array = NDArray[np.float64]

THRESHOLD = 0.05
"""CoACD's concavity threshold (its default): it keeps splitting until every piece is
within this concavity of its hull, measured with the mesh scaled to unit size, so for a
part of largest extent L the hulls stray about THRESHOLD * L at most."""

SEED = 0
"""Seed of CoACD."""

_CONVEX_RTOL = 1e-9
"""A closed mesh whose volume is its hull's to this relative tolerance is convex."""

_INSIDE_RTOL = 1e-9
"""Points within this fraction of a mesh's size of a hull face count as on it."""

_CACHE_SIZE = 32


@dataclass(frozen=True)
class Options:
    """How :func:`decompose` splits a mesh and measures the result.

    ``threshold``: CoACD's concavity threshold (smaller: more pieces, closer fit);
    ``max_pieces``: CoACD's limit on the number of pieces (-1: none); ``seed``: CoACD's
    seed.
    """

    threshold: float = THRESHOLD
    max_pieces: int = -1
    seed: int = SEED
    slab: float | None = None
    """mm an open surface's slab pieces reach to each side of it (None:
    :data:`SLAB_FRACTION` of the mesh's size)."""

    def __post_init__(self) -> None:
        if not (0.0 < self.threshold <= 1.0):
            raise InputError(f"the decomposition threshold must be in (0, 1], got {self.threshold}")
        if self.max_pieces == 0 or self.max_pieces < -1:
            raise InputError(f"max_pieces must be -1 (no limit) or at least 1, got {self.max_pieces}")
        if self.slab is not None and not (0 < self.slab < float("inf")):
            raise InputError(f"an open surface's slab thickness must be a positive number of mm, got {self.slab}")


_cache: OrderedDict[tuple[str, str, Options], Decomposition] = OrderedDict()
_merged: OrderedDict[tuple[str, ...], Decomposition] = OrderedDict()


def _fingerprint(mesh: trimesh.Trimesh) -> str:
    """SHA-256 of a mesh's vertices and faces (what the decomposition depends on)."""
    digest = hashlib.sha256()
    digest.update(np.ascontiguousarray(mesh.vertices, dtype=np.float64).tobytes())
    digest.update(np.ascontiguousarray(mesh.faces, dtype=np.int64).tobytes())
    return digest.hexdigest()


def hull_of(points: Array) -> trimesh.Trimesh | None:
    """The convex hull of ``points`` (n, 3) as a closed, outward-facing mesh, or None when
    they span no volume (fewer than four, or all on one plane, line or point, to within
    1e-12 of their extent)."""
    pts = np.asarray(points, dtype=np.float64).reshape(-1, 3)
    if len(pts) < 4:
        return None
    spread = np.linalg.svd(pts - pts.mean(axis=0), compute_uv=False)
    if not spread[2] > 1e-12 * spread[0]:
        return None
    from scipy.spatial import QhullError

    try:
        hull: trimesh.Trimesh = trimesh.convex.convex_hull(pts)
    except QhullError:
        return None
    return hull if float(hull.volume) > 0 else None


def hull_volume(mesh: trimesh.Trimesh) -> float:
    """The volume of ``mesh``'s convex hull, mm^3 (0 for a flat mesh)."""
    hull = hull_of(mesh.vertices)
    return 0.0 if hull is None else float(hull.volume)


def is_convex(mesh: trimesh.Trimesh, rtol: float = _CONVEX_RTOL) -> bool:
    """True when ``mesh`` is closed and bounds its own convex hull: its volume equals the
    hull's (relative tolerance ``rtol``, 1e-9 by default), so MuJoCo's hull of it is
    exactly it."""
    if len(mesh.faces) < 4 or not mesh.is_watertight:
        return False
    volume = hull_volume(mesh)
    return volume > 0 and abs(float(mesh.volume) - volume) <= rtol * volume


def fills_box(mesh: trimesh.Trimesh, rtol: float = _CONVEX_RTOL) -> bool:
    """True when a convex mesh fills its axis-aligned bounding box (volumes equal within
    ``rtol``, relative)."""
    box_volume = float(np.prod(np.ptp(np.asarray(mesh.vertices), axis=0)))
    return box_volume > 0 and abs(float(mesh.volume) - box_volume) <= rtol * box_volume


def _hull_mesh(points: Array) -> trimesh.Trimesh:
    """The convex hull of ``points`` (n, 3) spanning a volume, as a closed,
    outward-facing mesh."""
    hull = hull_of(points)
    if hull is None:
        raise ValueError("the points of a convex piece span no volume")
    return hull


def _coacd_pieces(mesh: trimesh.Trimesh, options: Options) -> list[Array]:
    """CoACD's pieces of ``mesh``: the vertices (k, 3) of each convex piece, mm."""
    import coacd  # imported here: only meshes without pieces of their own need it

    coacd.set_log_level("error")
    parts = coacd.run_coacd(
        coacd.Mesh(np.asarray(mesh.vertices, dtype=np.float64), np.asarray(mesh.faces, dtype=np.int64)),
        threshold=options.threshold, max_convex_hull=options.max_pieces, seed=options.seed)
    return [np.asarray(vertices, dtype=np.float64) for vertices, _faces in parts]


def _sample(mesh: trimesh.Trimesh, count: int, seed: int) -> Array:
    """``count`` area-uniform points on ``mesh`` and all its vertices; (count + v, 3)."""
    points, _ = trimesh.sample.sample_surface(mesh, count, seed=seed)
    return np.vstack([np.asarray(points, dtype=np.float64), np.asarray(mesh.vertices, dtype=np.float64)])


BOUND_FRACTION = 1e-3
"""An error bound is refined until its upper and lower ends are within this fraction of
the mesh's bounding-box diagonal of each other."""


def error_bound(mesh: trimesh.Trimesh, pieces: tuple[ConvexPiece, ...]) -> float:
    """A rigorous upper bound (mm) of the two-sided surface Hausdorff distance between the
    closed ``mesh`` and the convex hulls of ``pieces``
    (:func:`~treemission.geometry.fidelity.hausdorff_bound`): how far a point of the
    pieces' surface lies outside the mesh's solid, and a point of the mesh's surface
    outside every piece (a surface point inside the other solid counts 0)."""
    if not pieces:
        raise ValueError("a decomposition needs at least one piece")
    bound = hausdorff_bound(mesh, [np.asarray(p.mesh.vertices, dtype=np.float64) for p in pieces],
                            tolerance=BOUND_FRACTION * _diagonal(mesh))
    return float(bound.upper)


def proven(mesh: trimesh.Trimesh, pieces: tuple[ConvexPiece, ...]) -> Decomposition:
    """``pieces`` standing for the closed ``mesh``, exact only when manifold booleans prove
    it (:func:`~treemission.geometry.fidelity.prove_exact`: the union of the pieces and the
    mesh's solid differ by no volume); otherwise carrying a rigorous bound of their error
    (:func:`error_bound`)."""
    proof = prove_exact(mesh, [np.asarray(p.mesh.vertices, dtype=np.float64) for p in pieces])
    if proof.exact:
        return Decomposition(pieces, exact=True)
    return Decomposition(pieces, exact=False, error_mm=error_bound(mesh, pieces))


def decompose(mesh: trimesh.Trimesh, name_prefix: str, options: Options | None = None) -> Decomposition:
    """Convex pieces standing for ``mesh`` (mm, any kind: :class:`MeshSolid` sorts it
    into closed solids and open surfaces), named ``{name_prefix}_00``, ...

    Each closed solid that is convex (:func:`is_convex`) is one exact piece, itself (a
    scene of overlapping closed boxes is its boxes). Any other solid is split by CoACD
    (``options``: threshold, piece limit, seed) into convex hulls, with its error
    bounded (:func:`error_bound`). An open surface is a surface with no inside; MuJoCo
    needs solids, so each of its triangles becomes a slab ``options.slab`` mm thick to
    each side, and the slabs' half thickness counts in the error. The result is exact
    only when every solid was convex and there is no open surface. Results are cached by
    the mesh's bytes, prefix and options.
    """
    options = options or Options()
    key = (_fingerprint(mesh), name_prefix, options)
    if key in _cache:
        _cache.move_to_end(key)
        return _cache[key]
    if is_convex(mesh):  # one convex closed mesh: its own exact piece, as it is
        result = Decomposition((ConvexPiece(f"{name_prefix}_00", mesh.copy(), is_box=fills_box(mesh)),), exact=True)
        _cache[key] = result
        return result
    solid = MeshSolid.from_mesh(mesh)
    found: list[tuple[trimesh.Trimesh, bool]] = []
    error = 0.0
    for k in range(solid.solid_count):
        body = trimesh.Trimesh(solid.vertices, solid.solid_faces(k), process=False)
        body.remove_unreferenced_vertices()
        if is_convex(body):
            found.append((body, fills_box(body)))
            continue
        parts = _coacd_pieces(body, options)
        if not parts:
            raise InputError(f"CoACD returned no convex pieces for {name_prefix!r}")
        hulls = tuple(ConvexPiece("", _hull_mesh(v)) for v in parts)
        error = max(error, error_bound(body, hulls))
        found += [(h.mesh, False) for h in hulls]
    if len(solid.open_faces):
        half = options.slab if options.slab is not None else SLAB_FRACTION * _diagonal(mesh)
        slabs = surface_slabs(solid.vertices, solid.open_faces, half)
        found += [(slab, False) for slab in slabs]
        error = max(error, half) if slabs else error
    if not found:
        raise InputError(f"the collision mesh of {name_prefix!r} holds no triangle with area; nothing to collide")
    width = max(2, len(str(len(found) - 1)))
    pieces = tuple(ConvexPiece(f"{name_prefix}_{i:0{width}d}", m, is_box=box) for i, (m, box) in enumerate(found))
    result = Decomposition(pieces, exact=error == 0.0, error_mm=error)
    _cache[key] = result
    if len(_cache) > _CACHE_SIZE:
        _cache.popitem(last=False)
    return result


SLAB_FRACTION = 1e-4
"""Without a stated slab thickness, an open surface's slabs reach this fraction of the
mesh's bounding-box diagonal to each side."""


def _diagonal(mesh: trimesh.Trimesh) -> float:
    return float(np.linalg.norm(np.ptp(np.asarray(mesh.vertices), axis=0)))


def surface_slabs(vertices: Array, faces: NDArray[np.int64], half: float) -> list[trimesh.Trimesh]:
    """A closed convex slab (a triangular prism) for each triangle of an open surface,
    reaching ``half`` mm to each side of it; triangles without area give none (they have
    no side to thicken, and the slabs of their neighbours hold them)."""
    tri = np.asarray(vertices, dtype=np.float64)[np.asarray(faces, dtype=np.int64)]
    normal = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
    length = np.linalg.norm(normal, axis=1)
    scale = max(float(np.ptp(tri.reshape(-1, 3), axis=0).max()), 1e-300)
    slabs = []
    for k in np.flatnonzero(length > 1e-12 * scale * scale):
        n = normal[k] / length[k] * half
        slabs.append(_hull_mesh(np.vstack([tri[k] + n, tri[k] - n])))
    return slabs


def part_pieces(part: StaticPart | MovingPart, options: Options | None = None) -> Decomposition:
    """The part's own pieces, or :func:`decompose` of its collision mesh (prefix: its name)."""
    return part.pieces if part.pieces is not None else decompose(part.collision, part.name, options)


def pieces_options(assembly: Assembly) -> Options:
    """The decomposition options for ``assembly``'s parts: open surfaces thickened by a
    quarter of the problem's clearance (so that a path keeping the clearance stays clear
    of the slabs), or, at clearance 0, by :data:`SLAB_FRACTION` of the part's reach."""
    clearance = assembly.default_clearance
    return Options(slab=0.25 * clearance if clearance > 0 else SLAB_FRACTION * assembly.moving.reach)


def with_pieces(assembly: Assembly, options: Options | None = None) -> Assembly:
    """``assembly`` with every part's ``pieces`` filled in (:func:`part_pieces`; default
    options: :func:`pieces_options`)."""
    options = options or pieces_options(assembly)
    static = tuple(dataclasses.replace(p, pieces=part_pieces(p, options)) for p in assembly.static)
    moving = dataclasses.replace(assembly.moving, pieces=part_pieces(assembly.moving, options))
    return dataclasses.replace(assembly, static=static, moving=moving)


def decomposition_errors(assembly: Assembly, options: Options | None = None) -> dict[str, float]:
    """Each part's decomposition error (mm) by part name: 0 for exact pieces (default
    options: :func:`pieces_options`)."""
    options = options or pieces_options(assembly)
    parts: list[StaticPart | MovingPart] = [*assembly.static, assembly.moving]
    out = {}
    for part in parts:
        pieces = part_pieces(part, options)
        out[part.name] = 0.0 if pieces.exact else float(pieces.error_mm)
    return out


def decomposition_error(assembly: Assembly, options: Options | None = None) -> float:
    """How far (mm) MuJoCo's distance between the moving part's pieces and an obstacle's
    may differ from the distance between their meshes: the moving part's error plus the
    largest static part's (both may err towards each other); 0 when every part's pieces
    are exact. Decomposes (and caches) the parts that bring no pieces."""
    errors = decomposition_errors(assembly, options)
    moving = errors.pop(assembly.moving.name, 0.0)
    return moving + max(errors.values(), default=0.0)


def _touching(vertices: list[Array], hulls: list[ConvexHull], alive: list[int], i: int, tol: float) -> list[int]:
    """The alive pieces (other than ``i``) that share a point with piece ``i``: a vertex of
    one lies in (or within ``tol`` of) the other."""
    out = []
    for j in alive:
        if j == i:
            continue
        a = np.max(vertices[j] @ hulls[i].equations[:, :3].T + hulls[i].equations[:, 3], axis=1)
        b = np.max(vertices[i] @ hulls[j].equations[:, :3].T + hulls[j].equations[:, 3], axis=1)
        if np.min(a) <= tol or np.min(b) <= tol:
            out.append(j)
    return out


MERGE_REFINE = 0.02
"""A merge's error bound is refined until its ends are within this fraction of the merge
tolerance (or :data:`MERGE_WORK` triangle bounds) of each other."""

MERGE_WORK = 100_000
"""Work cap of one merge's bound (:func:`~treemission.geometry.fidelity.merge_cost`):
past it the bound is looser, still rigorous."""

_EXACT_MERGE_RTOL = 1e-7
"""A merge whose rigorous bound is within this fraction of the pieces' size counts as
costing nothing (the bound's float slack is 1e-9 of it); the result is exact only if
:func:`~treemission.geometry.fidelity.prove_exact` then proves it."""


def merge_pieces(solid: trimesh.Trimesh, decomposition: Decomposition, tolerance: float, name_prefix: str,
                 seed: int = SEED) -> Decomposition:
    """Fewer convex pieces for ``solid`` (closed, mm): touching pieces of
    ``decomposition`` are merged into their common convex hull, cheapest first, while the
    merged pieces stay within ``tolerance`` mm of ``solid``.

    A merge is priced by a rigorous bound
    (:func:`~treemission.geometry.fidelity.merge_cost`) of how far the merged hull's
    surface reaches outside the union of the ORIGINAL pieces (not the vertices: the hull
    of an L's two arms reaches farthest at the middle of the face bridging the corner,
    where no vertex is). A point there lies within that bound of the union's boundary,
    which lies within the decomposition's own error of the solid, so the merged pieces'
    error (two-sided surface Hausdorff distance to the solid, as
    :func:`error_bound`) is at most the decomposition's ``error_mm`` plus the largest
    accepted bound; a merge is accepted only while that sum stays within ``tolerance``,
    and ``error_mm`` states it. Like :func:`error_bound`, this counts the hulls'
    surfaces: a pocket the solid encloses and a merged hull fills is not error.

    The greedy loop keys new candidate pairs by a cheap lower bound
    (:func:`~treemission.geometry.fidelity.merged_error_lower`), prices a pair when it
    comes up and pushes it back keyed by its bound, and merges a priced pair when it
    comes up again; every entry carries the versions of its two pieces, and one whose
    piece has grown since is dropped (the grown piece's pairs are priced anew).

    For simulators that pay per geom pair (MJX, MuJoCo Warp), not for proofs. The
    result is exact only when the decomposition was and every merge cost nothing, proved
    by :func:`~treemission.geometry.fidelity.prove_exact`. Pieces are named
    ``{name_prefix}_00``, ... in order; a merged piece keeps the place of its first
    member. ``seed`` is kept for callers; the result no longer depends on it. Raises
    :class:`InputError` for a negative tolerance.
    """

    if not tolerance >= 0.0:
        raise InputError(f"the merge tolerance must be at least 0 mm, got {tolerance}")
    key = (_fingerprint(solid), *(_fingerprint(p.mesh) for p in decomposition.pieces), repr(tolerance), name_prefix,
           repr(decomposition.exact), repr(decomposition.error_mm))
    if key in _merged:
        _merged.move_to_end(key)
        return _merged[key]
    result = _merge(solid, decomposition, tolerance, name_prefix)
    _merged[key] = result
    if len(_merged) > _CACHE_SIZE:
        _merged.popitem(last=False)
    return result


@dataclass(frozen=True)
class _Entry:
    """A candidate merge on the heap: ordered by ``key`` (a lower bound before it is
    priced, its rigorous bound after), stamped with its pieces' versions."""

    key: float
    priced: bool
    i: int
    j: int
    stamp: tuple[int, int]

    def __lt__(self, other: _Entry) -> bool:
        return (self.key, not self.priced, self.i, self.j) < (other.key, not other.priced, other.i, other.j)


def _merge(solid: trimesh.Trimesh, decomposition: Decomposition, tolerance: float, name_prefix: str) -> Decomposition:
    """:func:`merge_pieces` without its cache."""
    import heapq

    scale = float(np.linalg.norm(np.ptp(np.asarray(solid.vertices), axis=0)))
    tol = _INSIDE_RTOL * scale
    vertices = [np.asarray(_hull_mesh(np.asarray(p.mesh.vertices)).vertices, dtype=np.float64)
                for p in decomposition.pieces]
    originals = list(vertices)
    scale = max(scale, _scale_of(originals))
    free = _EXACT_MERGE_RTOL * scale
    base = 0.0 if decomposition.exact else float(decomposition.error_mm)
    budget = tolerance - base if base < tolerance else 0.0
    budget = max(budget, free)  # merges costing nothing are always allowed
    refine = max(MERGE_REFINE * tolerance, free)
    hulls = [ConvexHull(v) for v in vertices]
    boxes = [p.is_box for p in decomposition.pieces]
    version = [0] * len(vertices)
    alive = list(range(len(vertices)))
    heap: list[_Entry] = []

    def push(i: int) -> None:
        for j in _touching(vertices, hulls, alive, i, tol):
            a, b = min(i, j), max(i, j)
            low = merged_error_lower(originals, np.vstack([vertices[a], vertices[b]]))
            if low <= budget:
                heapq.heappush(heap, _Entry(low, False, a, b, (version[a], version[b])))

    for i in list(alive):
        push(i)
    worst = 0.0
    while heap:
        entry = heapq.heappop(heap)
        i, j = entry.i, entry.j
        if i not in alive or j not in alive or entry.stamp != (version[i], version[j]):
            continue  # a piece has grown or gone since: its new pairs are on the heap
        if not entry.priced:
            bound = merge_cost(originals, vertices[i], vertices[j], refine, max_triangles=MERGE_WORK)
            if bound.upper <= budget:
                heapq.heappush(heap, _Entry(float(bound.upper), True, i, j, entry.stamp))
            continue
        merged = np.vstack([vertices[i], vertices[j]])
        hull = ConvexHull(merged)
        vertices[i] = merged[hull.vertices]
        hulls[i] = ConvexHull(vertices[i])
        boxes[i] = False
        version[i] += 1
        alive.remove(j)
        worst = max(worst, entry.key)
        push(i)
    width = max(2, len(str(len(alive) - 1)))
    pieces = []
    for n, i in enumerate(alive):
        mesh = _hull_mesh(vertices[i])
        pieces.append(ConvexPiece(f"{name_prefix}_{n:0{width}d}", mesh, is_box=boxes[i] or fills_box(mesh)))
    if len(alive) == len(vertices):  # nothing merged: the decomposition as it was, renamed
        return Decomposition(tuple(pieces), exact=decomposition.exact, error_mm=decomposition.error_mm)
    if decomposition.exact and worst <= free and prove_exact(solid, [p.mesh for p in pieces]).exact:
        return Decomposition(tuple(pieces), exact=True)
    return Decomposition(tuple(pieces), exact=False, error_mm=base + worst)


def _scale_of(point_sets: list[Array]) -> float:
    points = np.vstack(point_sets)
    return float(np.linalg.norm(np.ptp(points, axis=0)))


def simplify_piece(piece: ConvexPiece, angle: float) -> tuple[ConvexPiece, float]:
    """A convex piece with fewer faces that holds ``piece``, and how far (mm) it reaches
    beyond it.

    The piece's face normals are thinned by farthest-point selection (from the largest
    face's, each next one the normal farthest from those kept) until every face normal is
    within ``angle`` / 2 (rad) of a kept one; each kept plane is moved out to the piece's
    farthest vertex along its normal, so their intersection holds the piece (a 64-gon
    prism with ``angle`` = 2 pi / 16 becomes the 16-gon prism around it).
    The overshoot is exact: the distance from a convex piece is convex, so it is largest
    at a vertex of the new piece. Boxes are returned as they are."""
    from scipy.spatial import HalfspaceIntersection

    if piece.is_box:
        return piece, 0.0
    points = np.asarray(piece.mesh.vertices, dtype=np.float64)
    hull = ConvexHull(points)
    normals = hull.equations[:, :3]
    areas = np.zeros(len(normals))
    keys = np.round(normals, 9)
    unique, inverse = np.unique(keys, axis=0, return_inverse=True)
    tri = points[hull.simplices]
    np.add.at(areas, np.arange(len(normals)), np.linalg.norm(np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0]),
                                                              axis=1) / 2)
    group_area = np.bincount(inverse.ravel(), weights=areas, minlength=len(unique))
    dirs = unique / np.linalg.norm(unique, axis=1, keepdims=True)
    kept = [int(np.argmax(group_area))]
    gap = np.arccos(np.clip(dirs @ dirs[kept[0]], -1.0, 1.0))
    while np.max(gap) > angle / 2.0 + 1e-9:
        far = np.flatnonzero(gap >= np.max(gap) - 1e-9)
        pick = int(far[np.argmax(group_area[far])])
        kept.append(pick)
        gap = np.minimum(gap, np.arccos(np.clip(dirs @ dirs[pick], -1.0, 1.0)))
    planes = dirs[kept]
    offsets = np.max(points @ planes.T, axis=0)
    centre = points.mean(axis=0)
    corners = HalfspaceIntersection(np.column_stack([planes, -offsets]), centre).intersections
    mesh = _hull_mesh(np.asarray(corners, dtype=np.float64))
    _, dist, _ = trimesh.proximity.closest_point(piece.mesh, np.asarray(mesh.vertices))
    inside = np.max(np.asarray(mesh.vertices) @ hull.equations[:, :3].T + hull.equations[:, 3], axis=1) <= 1e-9
    overshoot = float(np.max(np.where(inside, 0.0, dist)))
    return ConvexPiece(piece.name, mesh, is_box=fills_box(mesh)), overshoot


def largest_face(piece: ConvexPiece) -> int:
    """How many vertices the piece's planar face with the most of them has."""
    points = np.asarray(piece.mesh.vertices, dtype=np.float64)
    hull = ConvexHull(points)
    _, inverse = np.unique(np.round(hull.equations, 9), axis=0, return_inverse=True)
    inverse = inverse.ravel()
    return max(len(np.unique(hull.simplices[inverse == g])) for g in np.unique(inverse))


def simplify_pieces(decomposition: Decomposition, angle: float, max_face_vertices: int) -> Decomposition:
    r"""The pieces with a planar face of more than ``max_face_vertices`` vertices
    :func:`simplify_piece`\ d, the others kept: exact only if no piece grew; the error
    grows by the largest overshoot (mm)."""
    results = [simplify_piece(p, angle) if largest_face(p) > max_face_vertices else (p, 0.0)
               for p in decomposition.pieces]
    grown = max((o for _, o in results), default=0.0)
    exact = decomposition.exact and grown == 0.0
    return Decomposition(tuple(p for p, _ in results), exact=exact,
                         error_mm=0.0 if exact else decomposition.error_mm + grown)


__all__ = [
    "SEED",
    "THRESHOLD",
    "Options",
    "decompose",
    "decomposition_error",
    "decomposition_errors",
    "error_bound",
    "fills_box",
    "hull_of",
    "hull_volume",
    "is_convex",
    "largest_face",
    "merge_pieces",
    "part_pieces",
    "pieces_options",
    "proven",
    "simplify_piece",
    "simplify_pieces",
    "surface_slabs",
    "with_pieces",
]
