"""Proved fidelity of convex pieces: whether they are exactly a part's solid, and certified
bounds of how far they are from it.

MuJoCo collides every mesh as its convex hull, so a part is proved with convex pieces, and
the proof is only as good as what is known about how far those pieces lie from the part's
collision mesh. Three questions are answered, each with a guarantee:

* :func:`prove_exact`: is the union of the pieces' hulls the mesh's solid? Decided with
  manifold3d booleans in double precision: the volume the pieces add to the solid and the
  volume they leave out of it, each compared with a fraction of the solid's volume.
* :func:`hausdorff_bound`: the two-sided surface Hausdorff distance between the pieces and
  the mesh as an interval: ``lower`` is attained at an evaluated point, ``upper`` is a
  rigorous upper bound.
* :func:`merged_error_bound`: how far the hull of merged pieces reaches outside the union
  of the original pieces, as the same kind of interval (to price merges with).

Inputs are plain data: the part's closed mesh (:class:`trimesh.Trimesh`) and the pieces as
vertex arrays (k, 3) or meshes, each standing for its convex hull. Lengths in mm.

The bounds are a branch and bound over surface triangles. Each triangle gets an upper
bound of the distance function ``d`` over it; the largest value attained at a vertex so
far, over both sides, is the lower bound ``L``; a triangle whose bound is within the
tolerance of ``L`` is settled, any other is split, the largest bounds first. A triangle's
bound is the least of:

* convexity: where ``d <= dist(., K)`` with ``K`` convex (a piece, for points of the mesh's
  surface; a mesh face, for points of a piece), ``sup_T d <= max_v dist(v, K)`` over the
  triangle's vertices, the distance to a convex set being convex;
* Lipschitz: the signed distance ``s`` (negative inside) is 1-Lipschitz, so ``sup_T d <=
  max(0, min(min_j (s(v_j) + max_k |v_j - v_k|), max_j s(v_j) + R))``, ``R`` the largest
  distance from a point of the triangle to its nearest vertex;
* for a piece's triangle, the local polyhedral bound (:meth:`_ToSolid.local_bound`): near
  the triangle the solid contains the intersection of the half-spaces behind nearby mesh
  faces that the triangle is behind, so ``d`` is at most the distance to it (convex again).

A triangle of the mesh's surface is split along the facet plane of its best piece that its
worst vertex is outside of, when that plane separates its vertices (a triangle across the
seam of two pieces becomes one in each: exact covers need no refinement along seams);
other triangles are halved across their longest edge, or, if needles, cut across their
length. Needles are avoided from the start: planar facets and pairs of triangles making a
rectangle are cut into well-shaped cells first.

Floating point: every upper bound is raised by a slack of ``SLACK_RTOL`` times the inputs'
size, which covers the rounding of the distances, of the split points and of the facet
planes (all of order 1e-16 relative); points closer than the slack to the mesh's surface
are not given to the inside test (their distance to the surface bounds ``d`` either way).
"""

from __future__ import annotations

import itertools
from collections.abc import Callable, Sequence
from dataclasses import dataclass

import manifold3d
import numpy as np
import trimesh
from numpy.typing import NDArray
from scipy.spatial import ConvexHull, QhullError, cKDTree

from ..errors import InputError

Array = NDArray[np.float64]
IntArray = NDArray[np.int64]
BoolArray = NDArray[np.bool_]
Piece = NDArray[np.floating] | trimesh.Trimesh
"""A convex piece: its vertices (k, 3) or a mesh; the piece is their convex hull."""
InsideTest = Callable[[Array], BoolArray]
"""An inside test of a mesh's solid: points (n, 3) -> (n,) True where inside."""

EXACT_RTOL = 1e-6
"""Pieces are exact when the volume they add to the mesh's solid and the volume they
leave out of it are each at most this fraction of the solid's volume."""

MAX_TRIANGLES = 500_000
"""Default work cap of the bounds: how many triangles' bounds may be evaluated (the
surfaces' own triangles included) before the refinement stops and returns the looser,
still rigorous, upper bound with ``converged=False``."""

SLACK_RTOL = 1e-9
"""Floating-point slack: every upper bound is raised by this fraction of the inputs'
size (their largest coordinate magnitude plus their extent), and distances below it from
the mesh's surface are not trusted to an inside test."""

_BATCH = 16_384
"""Triangles split per refinement step (at most)."""

_BALL_FACES = 96
"""The polyhedral bound of a triangle takes at most this many mesh faces near it (more:
the triangle is left to refinement), out of at most 16 times as many candidates."""

_CHUNK = 1 << 22
"""Largest number of (point, face) products formed at once."""


# --- results ---------------------------------------------------------------------------


@dataclass(frozen=True)
class ExactProof:
    """Whether convex pieces are exactly a mesh's solid (:func:`prove_exact`).

    ``volume``: the mesh's (mm^3); ``excess``: volume of the union of the pieces outside
    the mesh; ``missing``: volume of the mesh outside every piece (mm^3, NaN when they
    could not be computed); ``rtol``: the relative tolerance applied; ``reason``: why the
    pieces are not exact (empty when they are).
    """

    exact: bool
    volume: float
    excess: float
    missing: float
    rtol: float
    reason: str = ""


@dataclass(frozen=True)
class SideBound:
    """A certified bound of one sided surface distance (mm): ``lower`` is attained at an
    evaluated surface point, ``upper`` is a rigorous upper bound (float slack included).
    ``converged``: the refinement finished (``upper - lower`` within the tolerance asked,
    or within what the other side of a two-sided bound needed); False when the work cap
    stopped it first. ``evaluated``: triangles whose bound was evaluated."""

    lower: float
    upper: float
    converged: bool
    evaluated: int


@dataclass(frozen=True)
class ErrorBound:
    """The two-sided surface Hausdorff distance between convex pieces and a mesh, certified
    (:func:`hausdorff_bound`), mm.

    ``lower <= true value <= upper``; ``converged``: ``upper - lower <= tolerance`` was
    reached (else the work cap stopped the refinement and ``upper`` is looser, but still
    rigorous). ``pieces_side``: how far the pieces' hull surfaces reach outside the mesh's
    solid; ``mesh_side``: how far the mesh's surface lies outside every piece. Each side is
    refined only as far as the two-sided value needs, so the smaller side's ``upper`` may
    be loose (never below its true value). ``slack``: the float slack added to the upper
    bounds (mm).
    """

    lower: float
    upper: float
    converged: bool
    evaluated: int
    tolerance: float
    slack: float
    pieces_side: SideBound
    mesh_side: SideBound


# --- small geometry ----------------------------------------------------------------------


def _dot(a: Array, b: Array) -> Array:
    """Row-wise dot products over the last axis."""
    out: Array = np.einsum("...i,...i->...", a, b)
    return out


def _closest_on_triangles(p: Array, a: Array, b: Array, c: Array) -> tuple[Array, IntArray]:
    """The closest point of each triangle (a, b, c) to the point p (rows aligned, (n, 3)
    each), and the feature it lies on: 0, 1, 2 the vertex a, b, c; 3, 4, 5 the edge ab,
    bc, ca; 6 the face. (The Voronoi-region tests of Ericson, Real-Time Collision
    Detection, 5.1.5, in his order; degenerate triangles fall back to their edges.)"""
    ab, ac = b - a, c - a
    ap, bp, cp = p - a, p - b, p - c
    d1, d2 = _dot(ab, ap), _dot(ac, ap)
    d3, d4 = _dot(ab, bp), _dot(ac, bp)
    d5, d6 = _dot(ab, cp), _dot(ac, cp)
    va, vb, vc = d3 * d6 - d5 * d4, d5 * d2 - d1 * d6, d1 * d4 - d3 * d2
    conditions = [(d1 <= 0) & (d2 <= 0), (d3 >= 0) & (d4 <= d3), (vc <= 0) & (d1 >= 0) & (d3 <= 0),
                  (d6 >= 0) & (d5 <= d6), (vb <= 0) & (d2 >= 0) & (d6 <= 0),
                  (va <= 0) & (d4 - d3 >= 0) & (d5 - d6 >= 0)]
    region = np.select(conditions, [0, 1, 3, 2, 5, 4], default=6).astype(np.int64)
    # q = a + v * ab + w * ac
    v = np.zeros(len(p))
    w = np.zeros(len(p))
    with np.errstate(divide="ignore", invalid="ignore"):
        m = region == 1
        v[m] = 1.0
        m = region == 2
        w[m] = 1.0
        m = region == 3
        v[m] = d1[m] / (d1[m] - d3[m])
        m = region == 5
        w[m] = d2[m] / (d2[m] - d6[m])
        m = region == 4
        t = (d4[m] - d3[m]) / ((d4[m] - d3[m]) + (d5[m] - d6[m]))
        v[m], w[m] = 1.0 - t, t
        m = region == 6
        denom = va[m] + vb[m] + vc[m]
        v[m], w[m] = vb[m] / denom, vc[m] / denom
    q = a + ab * v[:, None] + ac * w[:, None]
    bad = ~np.isfinite(v + w)
    if bad.any():  # a degenerate triangle: its nearest edge point
        nb = int(bad.sum())
        best = np.full(nb, np.inf)
        qb = np.zeros((nb, 3))
        fb = np.zeros(nb, dtype=np.int64)
        pb = p[bad]
        for code, (s, e) in zip((3, 4, 5), ((a, b), (b, c), (c, a)), strict=True):
            qs = _closest_on_segments(pb, s[bad], e[bad])
            dist = np.linalg.norm(pb - qs, axis=1)
            better = dist < best
            best[better], qb[better], fb[better] = dist[better], qs[better], code
        q[bad], region[bad] = qb, fb
    return q, region


def _closest_on_segments(p: Array, s: Array, e: Array) -> Array:
    """The closest point of each segment (s, e) to p (rows aligned)."""
    d = e - s
    length2 = _dot(d, d)
    with np.errstate(divide="ignore", invalid="ignore"):
        t = np.where(length2 > 0, _dot(p - s, d) / length2, 0.0)
    out: Array = s + d * np.clip(t, 0.0, 1.0)[:, None]
    return out


def _triangle_distance(p: Array, a: Array, b: Array, c: Array) -> Array:
    """Distance from p to the triangle (a, b, c), rows aligned."""
    q, _ = _closest_on_triangles(p, a, b, c)
    return np.asarray(np.linalg.norm(p - q, axis=1), dtype=np.float64)


def _least_in_ball(normal: Array, anchor: Array, tri: Array, centre: Array, radius: Array) -> Array:
    """(n,): the least of normal . (x - anchor) over the part of each triangle (n, 3, 3)
    within the ball (centre, radius); +inf where they do not meet. The least is at a
    corner inside the ball, where an edge leaves the ball, or at the point of the disc in
    which the triangle's plane cuts the ball that is lowest, if the triangle holds it."""
    n = len(tri)
    best = np.full(n, np.inf)
    height = np.einsum("nkd,nd->nk", tri - anchor[:, None, :], normal)
    inside = np.sum((tri - centre[:, None, :]) ** 2, axis=2) <= radius[:, None] ** 2
    best = np.minimum(best, np.min(np.where(inside, height, np.inf), axis=1))
    for k in range(3):
        p, q = tri[:, k], tri[:, (k + 1) % 3]
        d = q - p
        a = _dot(d, d)
        b = 2 * _dot(d, p - centre)
        c = _dot(p - centre, p - centre) - radius**2
        disc = b * b - 4 * a * c
        with np.errstate(divide="ignore", invalid="ignore"):
            root = np.sqrt(np.maximum(disc, 0.0))
            t1 = np.clip((-b - root) / (2 * a), 0.0, 1.0)
            t2 = np.clip((-b + root) / (2 * a), 0.0, 1.0)
        crosses = (disc >= 0) & (a > 0) & ((-b + root) / np.where(a > 0, 2 * a, 1.0) >= 0) & \
            ((-b - root) / np.where(a > 0, 2 * a, 1.0) <= 1)
        h1 = height[:, k] + (height[:, (k + 1) % 3] - height[:, k]) * t1
        h2 = height[:, k] + (height[:, (k + 1) % 3] - height[:, k]) * t2
        best = np.where(crosses, np.minimum(best, np.minimum(h1, h2)), best)
    m = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
    ml = np.linalg.norm(m, axis=1)
    good = ml > 0
    m = m / np.where(good, ml, 1.0)[:, None]
    h = _dot(centre - tri[:, 0], m)
    disc_r = np.sqrt(np.maximum(radius**2 - h * h, 0.0))
    u = normal - m * _dot(normal, m)[:, None]
    ul = np.linalg.norm(u, axis=1)
    low = centre - m * h[:, None] - u / np.where(ul > 0, ul, 1.0)[:, None] * disc_r[:, None]
    # barycentric test of the lowest point of the disc
    e0, e1, e2 = tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0], low - tri[:, 0]
    d00, d01, d11 = _dot(e0, e0), _dot(e0, e1), _dot(e1, e1)
    d20, d21 = _dot(e2, e0), _dot(e2, e1)
    den = d00 * d11 - d01 * d01
    with np.errstate(divide="ignore", invalid="ignore"):
        bv = (d11 * d20 - d01 * d21) / den
        bw = (d00 * d21 - d01 * d20) / den
    holds = good & (np.abs(h) <= radius) & (ul > 0) & (bv >= 0) & (bw >= 0) & (bv + bw <= 1)
    best = np.where(holds, np.minimum(best, _dot(low - anchor, normal)), best)
    # a triangle whose plane is parallel to the level sets: its height is constant
    flat = good & (np.abs(h) <= radius) & ~(ul > 0)
    out: Array = np.where(flat & ~np.isfinite(best), height[:, 0], best)
    return out


def _covering_radius(v: Array) -> Array:
    """(n,) for triangles (n, 3, 3): the largest distance from a point of the triangle to
    its nearest vertex (the circumradius of an acute triangle; for an obtuse one the
    farther of the points of the longest edge equidistant from its ends and the obtuse
    vertex)."""
    a2 = np.sum((v[:, 1] - v[:, 2]) ** 2, axis=1)  # opposite vertex 0
    b2 = np.sum((v[:, 2] - v[:, 0]) ** 2, axis=1)  # opposite vertex 1
    c2 = np.sum((v[:, 0] - v[:, 1]) ** 2, axis=1)  # opposite vertex 2
    a, b, c = np.sqrt(a2), np.sqrt(b2), np.sqrt(c2)
    area2 = np.linalg.norm(np.cross(v[:, 1] - v[:, 0], v[:, 2] - v[:, 0]), axis=1)
    with np.errstate(divide="ignore", invalid="ignore"):
        out = a * b * c / (2.0 * area2)

        def obtuse(x: Array, y2: Array, z2: Array, x2: Array) -> Array:
            # the angle opposite the edge of length x is obtuse; y, z the other edges
            return np.maximum(y2 * x / (y2 + x2 - z2), z2 * x / (z2 + x2 - y2))

        out = np.where(a2 > b2 + c2, obtuse(a, b2, c2, a2), out)
        out = np.where(b2 > a2 + c2, obtuse(b, a2, c2, b2), out)
        out = np.where(c2 > a2 + b2, obtuse(c, a2, b2, c2), out)
    longest = np.maximum(np.maximum(a, b), c)
    out = np.where(np.isfinite(out), out, longest)
    return np.asarray(np.minimum(out, longest), dtype=np.float64)


# --- inputs -----------------------------------------------------------------------------


def _piece_points(piece: Piece, label: str) -> Array:
    points = np.asarray(piece.vertices if isinstance(piece, trimesh.Trimesh) else piece, dtype=np.float64)
    if points.ndim != 2 or points.shape[1] != 3 or len(points) < 4:
        raise InputError(f"{label}: expected at least 4 points (k, 3), got an array of shape {points.shape}")
    if not np.all(np.isfinite(points)):
        raise InputError(f"{label}: its points are not all finite")
    return points


@dataclass(frozen=True)
class _Convex:
    """A convex piece: its hull's vertices, outward facet planes (``normals @ x + offsets``
    <= 0 inside) and triangles."""

    points: Array
    normals: Array
    offsets: Array
    faces: IntArray
    neighbors: IntArray

    @property
    def triangles(self) -> Array:
        return self.points[self.faces]

    def facets(self) -> list[Array]:
        """The hull's planar facets as convex polygons (vertices in order, counter-clockwise
        seen from outside, (k, 3)): Qhull's triangles joined where adjacent and in one
        plane. A group that does not check out as one convex polygon in one plane is given
        as its triangles."""
        n = len(self.faces)
        parent = np.arange(n)

        def find(i: int) -> int:
            while parent[i] != i:
                parent[i] = parent[parent[i]]
                i = int(parent[i])
            return i

        tol = 1e-12 * (1.0 + float(np.max(np.abs(self.points))))
        for i in range(n):
            for j in self.neighbors[i]:
                if j > i and float(self.normals[i] @ self.normals[j]) > 1 - 1e-12 and \
                        abs(float(self.offsets[i] - self.offsets[j])) <= tol:
                    a, b = find(i), find(int(j))
                    if a != b:
                        parent[max(a, b)] = min(a, b)
        roots = np.array([find(i) for i in range(n)])
        out: list[Array] = []
        for root in np.unique(roots):
            group = np.flatnonzero(roots == root)
            loop = _boundary_loop(self.faces[group]) if len(group) >= 2 else None
            if loop is not None and \
                    np.max(np.abs(self.points[loop] @ self.normals[root] + self.offsets[root])) > tol:
                loop = None
            polys = list(self.points[self.faces[group]]) if loop is None else [self.points[loop]]
            for poly in polys:  # counter-clockwise seen from outside
                c = poly.mean(axis=0)
                turn = np.sum(np.cross(poly - c, np.roll(poly, -1, axis=0) - c), axis=0)
                out.append(poly if float(turn @ self.normals[root]) >= 0 else poly[::-1].copy())
        return out


def _boundary_loop(faces: IntArray) -> IntArray | None:
    """The vertices, in order, of the one boundary loop of a disc of triangles, or None
    when the edges used once do not form a single loop through every vertex."""
    edges = np.sort(np.vstack([faces[:, [0, 1]], faces[:, [1, 2]], faces[:, [2, 0]]]), axis=1)
    unique, count = np.unique(edges, axis=0, return_counts=True)
    border = unique[count == 1]
    if len(border) < 3 or len(np.unique(faces)) != len(border):
        return None
    nxt: dict[int, list[int]] = {}
    for a, b in border.tolist():
        nxt.setdefault(a, []).append(b)
        nxt.setdefault(b, []).append(a)
    if any(len(v) != 2 for v in nxt.values()):
        return None
    start = int(border[0, 0])
    loop = [start]
    prev, cur = start, nxt[start][0]
    while cur != start:
        loop.append(cur)
        a, b = nxt[cur]
        prev, cur = cur, (b if a == prev else a)
        if len(loop) > len(border):
            return None
    return np.array(loop, dtype=np.int64) if len(loop) == len(border) else None


def _convex(piece: Piece, label: str) -> _Convex:
    points = _piece_points(piece, label)
    try:
        hull = ConvexHull(points)
    except QhullError as exc:
        raise InputError(f"{label} is flat or degenerate: its points span no volume") from exc
    eq = np.asarray(hull.equations, dtype=np.float64)
    remap = np.full(len(points), -1, dtype=np.int64)
    remap[hull.vertices] = np.arange(len(hull.vertices))
    return _Convex(points[hull.vertices], eq[:, :3].copy(), eq[:, 3].copy(), remap[hull.simplices],
                   np.asarray(hull.neighbors, dtype=np.int64))


def _scale(*point_sets: Array) -> float:
    """The size floating-point errors are relative to: largest |coordinate| plus extent."""
    allp = np.vstack(point_sets)
    return float(np.max(np.abs(allp)) + np.max(np.ptp(allp, axis=0)))


# --- the pieces' union: distances to it ---------------------------------------------------


def _split_polygon(poly: Array, normal: Array, offset: float) -> tuple[Array, Array]:
    """A convex polygon (k, 3) cut by the plane normal . x = offset: the parts behind and
    in front of it."""
    o = poly @ normal - offset
    behind: list[Array] = []
    front: list[Array] = []
    k = len(poly)
    for i in range(k):
        p, q = poly[i], poly[(i + 1) % k]
        op, oq = o[i], o[(i + 1) % k]
        if op <= 0:
            behind.append(p)
        if op >= 0:
            front.append(p)
        if (op < 0 < oq) or (oq < 0 < op):
            x = p + (q - p) * (op / (op - oq))
            behind.append(x)
            front.append(x)
    return np.array(behind), np.array(front)


def _shape(poly: Array) -> tuple[float, float, Array, float]:
    """A convex planar polygon's diameter and width (its least extent across one of its
    edges), and the plane across its length that halves it: unit normal along the edge the
    width is taken from, and offset at the middle of the polygon's extent along it."""
    d = poly[:, None, :] - poly[None, :, :]
    diam = float(np.sqrt(np.max(np.einsum("ijk,ijk->ij", d, d))))
    edges = np.roll(poly, -1, axis=0) - poly
    c = poly.mean(axis=0)
    normal = np.sum(np.cross(poly - c, np.roll(poly, -1, axis=0) - c), axis=0)
    across = np.cross(normal, edges)
    length = np.linalg.norm(across, axis=1)
    good = length > 0
    if not good.any():
        return diam, 0.0, np.zeros(3), 0.0
    heights = np.abs(np.einsum("ikd,id->ik", poly[None, :, :] - poly[:, None, :], across))
    widths = np.where(good, np.max(heights, axis=1) / np.where(good, length, 1.0), np.inf)
    e = int(np.argmin(widths))
    along = edges[e] / np.linalg.norm(edges[e])
    proj = poly @ along
    return diam, float(widths[e]), along, float((proj.max() + proj.min()) / 2)


_ASPECT = 3.0
"""Triangles to refine are cut into convex pieces until each piece's diameter is at most
this many times its width (or small), so that no needle starts the refinement: a needle
stays one under bisection, and its bounds go by its length."""


def _quad_shape(q: Array) -> tuple[Array, Array]:
    """Diameters and widths (least extent across an edge) of convex quadrilaterals (n, 4, 3)."""
    d = q[:, :, None, :] - q[:, None, :, :]
    diam = np.sqrt(np.max(np.einsum("nijk,nijk->nij", d, d), axis=(1, 2)))
    edges = np.roll(q, -1, axis=1) - q
    normal = np.cross(q[:, 2] - q[:, 0], q[:, 3] - q[:, 1])
    across = np.cross(normal[:, None, :], edges)
    length = np.linalg.norm(across, axis=2)
    heights = np.abs(np.einsum("nikd,nid->nik", q[:, None, :, :] - q[:, :, None, :], across))
    with np.errstate(divide="ignore", invalid="ignore"):
        widths = np.where(length > 0, np.max(heights, axis=2) / length, np.inf)
    return diam, np.min(widths, axis=1)


def _well_shaped(polygons: Sequence[Array], smallest: float) -> Array:
    """Triangles (n, 3, 3) exactly covering the convex planar ``polygons``: each polygon of
    four or more corners is halved across its length (perpendicular to the edge it is
    narrowest across) until its diameter is at most ``_ASPECT`` times its width or at most
    ``smallest``, then triangulated (a quadrilateral along its shorter diagonal, others as
    a fan about their vertices' mean). Triangles are kept as they are (needles are cut as
    they are refined, :func:`_split`)."""
    out: list[Array] = []
    tris = [p for p in polygons if len(p) == 3]
    if tris:
        out.append(np.asarray(tris, dtype=np.float64).reshape(-1, 3, 3))
    quads = np.asarray([p for p in polygons if len(p) == 4], dtype=np.float64).reshape(-1, 4, 3)
    stack = [np.asarray(p, dtype=np.float64) for p in polygons if len(p) > 4]
    if len(quads):
        diam, width = _quad_shape(quads)
        good = ~((diam > _ASPECT * width) & (diam > smallest))
        out.append(_quad_triangles(quads[good]))
        if not good.all():
            out.append(_quad_triangles(_quad_cells(quads[~good], smallest)))
    while stack:
        poly = stack.pop()
        if len(poly) < 3:
            continue
        diam_p, width_p, along, middle = _shape(poly)
        if diam_p > _ASPECT * width_p and diam_p > smallest:
            behind, front = _split_polygon(poly, along, middle)
            stack.extend([behind, front])
        elif len(poly) == 3:
            out.append(poly[None])
        elif len(poly) == 4:
            out.append(_quad_triangles(poly[None]))
        else:
            centre = poly.mean(axis=0)
            out.append(np.stack([np.broadcast_to(centre, poly.shape), poly, np.roll(poly, -1, axis=0)], axis=1))
    return np.concatenate(out) if out else np.zeros((0, 3, 3))


def _quad_cells(q: Array, smallest: float) -> Array:
    """Convex quadrilaterals (n, 4, 3) cut into a grid of cells of about their shorter
    side's length (not below ``smallest``; at most 4096 cells each) by the straight lines
    joining evenly spaced points of opposite sides: the cells (m, 4, 3) tile each one."""
    u = np.maximum(np.linalg.norm(q[:, 1] - q[:, 0], axis=1), np.linalg.norm(q[:, 2] - q[:, 3], axis=1))
    v = np.maximum(np.linalg.norm(q[:, 3] - q[:, 0], axis=1), np.linalg.norm(q[:, 2] - q[:, 1], axis=1))
    cell = np.maximum(np.minimum(u, v), smallest)
    nu = np.clip(np.ceil(u / cell), 1, 4096).astype(np.int64)
    nv = np.clip(np.ceil(v / cell), 1, np.maximum(1, 4096 // nu)).astype(np.int64)
    count = nu * nv
    owner = np.repeat(np.arange(len(q)), count)
    k = np.arange(int(count.sum())) - np.repeat(np.cumsum(count) - count, count)
    i, j = k % nu[owner], k // nu[owner]
    qq = q[owner]

    def at(a: Array, b: Array) -> Array:  # the bilinear point (a, b) in [0, 1]^2
        a, b = a[:, None], b[:, None]
        return (1 - a) * (1 - b) * qq[:, 0] + a * (1 - b) * qq[:, 1] + a * b * qq[:, 2] + (1 - a) * b * qq[:, 3]

    fu, fv = nu[owner].astype(np.float64), nv[owner].astype(np.float64)
    u0, u1, v0, v1 = i / fu, (i + 1) / fu, j / fv, (j + 1) / fv
    return np.stack([at(u0, v0), at(u1, v0), at(u1, v1), at(u0, v1)], axis=1)


def _quad_triangles(q: Array) -> Array:
    """Quadrilaterals (n, 4, 3) as two triangles each, along the shorter diagonal when the
    quadrilateral is convex, else along the one inside it."""
    n1 = np.cross(q[:, 1] - q[:, 0], q[:, 2] - q[:, 0])
    n2 = np.cross(q[:, 2] - q[:, 0], q[:, 3] - q[:, 0])
    inside02 = _dot(n1, n2) > 0  # 1 and 3 on opposite sides of the diagonal 0-2
    n3 = np.cross(q[:, 2] - q[:, 1], q[:, 3] - q[:, 1])
    n4 = np.cross(q[:, 3] - q[:, 1], q[:, 0] - q[:, 1])
    inside13 = _dot(n3, n4) > 0
    shorter = np.linalg.norm(q[:, 0] - q[:, 2], axis=1) <= np.linalg.norm(q[:, 1] - q[:, 3], axis=1)
    first = np.where(inside02 & inside13, shorter, inside02)
    a = np.where(first[:, None, None], q[:, [0, 1, 2]], q[:, [0, 1, 3]])
    b = np.where(first[:, None, None], q[:, [0, 2, 3]], q[:, [1, 2, 3]])
    return np.concatenate([a, b])


def _mesh_polygons(vertices: Array, faces: IntArray) -> list[Array]:
    """The mesh's surface as convex planar polygons: its triangles, with pairs of adjacent
    triangles in one plane whose common edge is the longest of both (a rectangle's halves)
    joined into their quadrilateral (convex: its diagonals cross), which has no needle's
    tip as its halves have."""
    tri = vertices[faces]
    edge_len = np.stack([np.linalg.norm(tri[:, 1] - tri[:, 0], axis=1), np.linalg.norm(tri[:, 2] - tri[:, 1], axis=1),
                         np.linalg.norm(tri[:, 0] - tri[:, 2], axis=1)], axis=1)
    longest = np.argmax(edge_len, axis=1)  # local edge (longest, longest + 1)
    a = faces[np.arange(len(faces)), longest]
    b = faces[np.arange(len(faces)), (longest + 1) % 3]
    c = faces[np.arange(len(faces)), (longest + 2) % 3]
    key = np.sort(np.column_stack([a, b]), axis=1)
    order = np.lexsort((key[:, 1], key[:, 0]))
    same = np.all(key[order[1:]] == key[order[:-1]], axis=1)
    used = np.zeros(len(faces), dtype=bool)
    polygons: list[Array] = []
    cross = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
    size = float(np.max(np.abs(vertices))) + 1.0
    for k in np.flatnonzero(same):
        f, g = int(order[k]), int(order[k + 1])
        if used[f] or used[g] or a[f] != b[g] or b[f] != a[g]:  # opposite windings share an edge
            continue
        n1, n2 = cross[f], cross[g]
        l1, l2 = float(np.linalg.norm(n1)), float(np.linalg.norm(n2))
        if l1 == 0 or l2 == 0 or float(n1 @ n2) < (1 - 1e-12) * l1 * l2:
            continue
        # a, the far corner of g, b, the far corner of f: convex, as the common edge is the
        # longest of both (the angles at its ends are acute in each)
        quad = vertices[[a[f], c[g], b[f], c[f]]]
        if abs(float((quad[1] - quad[0]) @ n1)) > 1e-12 * size * l1:
            continue
        used[f] = used[g] = True
        polygons.append(quad)
    polygons.extend(tri[~used])
    return polygons


class _Union:
    """The union of convex pieces: exact distances from points to each piece and to the
    union (0 inside), and the most violated facet plane of a piece at a point."""

    def __init__(self, convexes: Sequence[_Convex]) -> None:
        if not convexes:
            raise InputError("at least one convex piece is needed")
        self.convexes = list(convexes)
        self.normals = np.vstack([c.normals for c in convexes])
        self.offsets = np.concatenate([c.offsets for c in convexes])
        counts = np.array([len(c.offsets) for c in convexes])
        self.starts = np.concatenate([[0], np.cumsum(counts)[:-1]]).astype(np.int64)

    def max_offsets(self, x: Array) -> Array:
        """(n, pieces): the largest facet-plane offset of each point for each piece: <= 0
        inside it, and a lower bound of the distance to it outside."""
        out = np.empty((len(x), len(self.convexes)))
        step = max(1, _CHUNK // max(1, len(self.offsets)))
        for s in range(0, len(x), step):
            o = x[s:s + step] @ self.normals.T + self.offsets
            out[s:s + step] = np.maximum.reduceat(o, self.starts, axis=1)
        return out

    def piece_distance(self, x: Array, ids: IntArray) -> Array:
        """Exact distance from each point to the piece given for it (0 inside)."""
        out = np.zeros(len(x))
        if not len(x):
            return out
        order = np.argsort(ids, kind="stable")
        bounds = np.flatnonzero(np.diff(ids[order])) + 1
        for group in np.split(order, bounds):
            piece = self.convexes[int(ids[group[0]])]
            pts = x[group]
            off = np.max(pts @ piece.normals.T + piece.offsets, axis=1)
            outside = off > 0
            if not outside.any():
                continue
            po = pts[outside]
            best = np.full(len(po), np.inf)
            tri = piece.triangles
            step = max(1, _CHUNK // (8 * len(tri)))
            for s in range(0, len(po), step):
                chunk = po[s:s + step]
                k = len(chunk)
                rep = np.repeat(chunk, len(tri), axis=0)
                t = np.tile(tri, (k, 1, 1))
                dist = _triangle_distance(rep, t[:, 0], t[:, 1], t[:, 2]).reshape(k, len(tri))
                best[s:s + step] = np.min(dist, axis=1)
            out[group[outside]] = np.maximum(best, off[outside])
        return out

    def nearest(self, x: Array) -> tuple[Array, Array, IntArray]:
        """For each point: its distance to the union (0 inside), an upper bound of its
        signed distance to the union's boundary (negative inside: minus the depth in the
        piece it is deepest in), and that piece (inside) or the nearest piece (outside)."""
        m = self.max_offsets(x)
        rows = np.arange(len(x))
        cand = np.argmin(m, axis=1).astype(np.int64)
        least = m[rows, cand]
        inside = least <= 0
        dist = np.zeros(len(x))
        signed = np.where(inside, least, 0.0)
        out = np.flatnonzero(~inside)
        if len(out):
            mo = m[out]
            best = np.full(len(out), np.inf)
            best_id = cand[out].copy()
            done = np.zeros(mo.shape, dtype=bool)
            r = np.arange(len(out))
            while True:
                masked = np.where(done | (mo >= best[:, None]), np.inf, mo)
                nxt = np.argmin(masked, axis=1).astype(np.int64)
                todo = np.isfinite(masked[r, nxt])
                if not todo.any():
                    break
                t = r[todo]
                dd = self.piece_distance(x[out[t]], nxt[t])
                done[t, nxt[t]] = True
                better = dd < best[t]
                best[t[better]] = dd[better]
                best_id[t[better]] = nxt[t[better]]
            dist[out], signed[out], cand[out] = best, best, best_id
        return dist, signed, cand

    def violated_plane(self, x: Array, ids: IntArray) -> Array:
        """(n, 4): the facet plane (unit normal, offset) of the given piece that each point
        lies farthest outside of."""
        out = np.empty((len(x), 4))
        for i in np.unique(ids):
            sel = np.flatnonzero(ids == i)
            piece = self.convexes[int(i)]
            k = np.argmax(x[sel] @ piece.normals.T + piece.offsets, axis=1)
            out[sel, :3], out[sel, 3] = piece.normals[k], piece.offsets[k]
        return out


# --- the mesh's surface: distances to it, and which side a point is on -------------------------


class _Surface:
    """A triangle mesh's surface: exact nearest-triangle queries (bounding spheres in
    kd-trees, grouped by radius), and the side of the surface a point lies on by the sign
    against the angle-weighted pseudonormal of its nearest feature (Baerentzen and Aanaes,
    2005), correct for a closed, consistently oriented mesh."""

    def __init__(self, vertices: Array, faces: IntArray, orientation: float) -> None:
        self.vertices = vertices
        self.faces = faces
        tri = vertices[faces]
        self.tri = tri
        cross = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
        length = np.linalg.norm(cross, axis=1)
        longest2 = np.max(np.stack([np.sum((tri[:, 1] - tri[:, 0]) ** 2, 1), np.sum((tri[:, 2] - tri[:, 1]) ** 2, 1),
                                    np.sum((tri[:, 0] - tri[:, 2]) ** 2, 1)], axis=1), axis=1)
        # a face thinner than 1e-9 of its length has no trustworthy normal: it gets none
        # (it then takes part in no pseudonormal and bounds no half-space)
        reliable = length > 1e-9 * longest2
        with np.errstate(divide="ignore", invalid="ignore"):
            normal = np.where(reliable[:, None], cross / np.where(reliable, length, 1.0)[:, None], 0.0) * orientation
        self.normal = normal
        face_radius = np.max(np.linalg.norm(tri - tri.mean(axis=1)[:, None], axis=2), axis=1)
        # pseudonormals: per (face, local edge ab/bc/ca) and per (face, corner)
        edges = np.stack([faces[:, [0, 1]], faces[:, [1, 2]], faces[:, [2, 0]]], axis=1).reshape(-1, 2)
        _, inverse = np.unique(np.sort(edges, axis=1), axis=0, return_inverse=True)
        inverse = inverse.ravel()
        edge_sum = np.zeros((int(inverse.max()) + 1, 3))
        np.add.at(edge_sum, inverse, np.repeat(normal, 3, axis=0))
        self.edge_normal = edge_sum[inverse].reshape(-1, 3, 3)
        angles = np.empty((len(faces), 3))
        for k in range(3):
            u = tri[:, (k + 1) % 3] - tri[:, k]
            w = tri[:, (k + 2) % 3] - tri[:, k]
            with np.errstate(divide="ignore", invalid="ignore"):
                cosine = _dot(u, w) / (np.linalg.norm(u, axis=1) * np.linalg.norm(w, axis=1))
            angles[:, k] = np.arccos(np.clip(np.nan_to_num(cosine), -1.0, 1.0))
        vertex_sum = np.zeros((len(vertices), 3))
        np.add.at(vertex_sum, faces.ravel(), (angles[:, :, None] * normal[:, None, :]).reshape(-1, 3))
        self.vertex_normal = vertex_sum[faces]
        self.vertex_tree = cKDTree(vertices[np.unique(faces)])
        # the search index: bounding spheres of the faces, large faces by pieces of them
        # (halved across their longest edge, so needles too) so that a query near a long
        # face does not list every face near its middle
        extent = float(np.linalg.norm(np.ptp(vertices, axis=0)))
        cap = max(extent / 200.0, float(np.quantile(face_radius, 0.1)))
        parts, iface = tri, np.arange(len(faces), dtype=np.int64)
        for _ in range(40):
            big = np.flatnonzero(np.max(np.linalg.norm(parts - parts.mean(axis=1)[:, None], axis=2), axis=1) > cap)
            if not len(big) or len(iface) + len(big) > 32 * len(faces):
                break
            p = parts[big]
            lengths = np.stack([np.sum((p[:, 0] - p[:, 1]) ** 2, 1), np.sum((p[:, 1] - p[:, 2]) ** 2, 1),
                                np.sum((p[:, 2] - p[:, 0]) ** 2, 1)], axis=1)
            e = np.argmax(lengths, axis=1)
            rot = (e[:, None] + np.arange(3)) % 3
            p = np.take_along_axis(p, rot[:, :, None], axis=1)
            mid = (p[:, 0] + p[:, 1]) / 2
            kids = np.concatenate([np.stack([p[:, 0], mid, p[:, 2]], 1), np.stack([mid, p[:, 1], p[:, 2]], 1)])
            keep = np.ones(len(parts), dtype=bool)
            keep[big] = False
            iface = np.concatenate([iface[keep], np.tile(iface[big], 2)])
            parts = np.concatenate([parts[keep], kids])
        icentre = parts.mean(axis=1)
        iradius = np.max(np.linalg.norm(parts - icentre[:, None], axis=2), axis=1)
        self.index_centre, self.index_radius, self.index_face = icentre, iradius, iface
        self.centre_tree = cKDTree(icentre)
        self.groups: list[tuple[IntArray, cKDTree, float]] = []
        positive = iradius[iradius > 0]
        smallest = float(positive.min()) if len(positive) else 1.0
        level = np.floor(np.log2(np.maximum(iradius, smallest) / smallest)).astype(np.int64)
        for lv in np.unique(level):
            idx = np.flatnonzero(level == lv).astype(np.int64)
            self.groups.append((idx, cKDTree(icentre[idx]), float(iradius[idx].max())))

    def query(self, x: Array) -> tuple[Array, IntArray, Array, IntArray]:
        """Each point's distance to the surface, its nearest triangle, the nearest point and
        the feature of that triangle it lies on (see :func:`_closest_on_triangles`).

        The distance to the nearest vertex, and to the faces of the four index spheres
        nearest the point, bound it from above (``u``); every face that could be nearer has
        an index sphere within ``u`` of the point plus its radius, and all those are
        measured exactly. (Points are taken in runs of at most ``_CHUNK`` such pairs.)"""
        n = len(x)
        dist = np.empty(n)
        face = np.empty(n, dtype=np.int64)
        near = np.empty((n, 3))
        feat = np.empty(n, dtype=np.int64)
        k0 = min(4, len(self.index_face))
        for s in range(0, n, 4096):
            xs = x[s:s + 4096]
            m = len(xs)
            upper = self.vertex_tree.query(xs)[0]
            _, first = self.centre_tree.query(xs, k=k0)
            first = self.index_face[np.asarray(first, dtype=np.int64).reshape(m, k0)]
            t = self.tri[first.ravel()]
            d0 = _triangle_distance(np.repeat(xs, k0, axis=0), t[:, 0], t[:, 1], t[:, 2]).reshape(m, k0)
            reach = np.minimum(upper, d0.min(axis=1)) * (1 + 1e-12) + 1e-300
            count = np.zeros(m, dtype=np.int64)
            for _idx, tree, rmax in self.groups:
                count += np.asarray(tree.query_ball_point(xs, reach + rmax * (1 + 1e-12), return_length=True),
                                    dtype=np.int64).reshape(m)
            start = 0
            while start < m:  # runs of points whose candidates fit in _CHUNK
                total = np.cumsum(count[start:])
                stop = start + max(1, int(np.searchsorted(total, _CHUNK, side="right")))
                rows = np.arange(start, stop)
                pidx = [np.repeat(rows, k0)]
                fidx = [first[rows].ravel()]
                for idx, tree, rmax in self.groups:
                    hits = tree.query_ball_point(xs[rows], reach[rows] + rmax * (1 + 1e-12))
                    lengths = np.fromiter(map(len, hits), dtype=np.int64, count=len(rows))
                    if not lengths.sum():
                        continue
                    flat = np.fromiter(itertools.chain.from_iterable(hits), dtype=np.int64,
                                       count=int(lengths.sum()))
                    owner = np.repeat(rows, lengths)
                    cand = idx[flat]
                    keep = (np.linalg.norm(xs[owner] - self.index_centre[cand], axis=1)
                            - self.index_radius[cand]) <= reach[owner]
                    pidx.append(owner[keep])
                    fidx.append(self.index_face[cand[keep]])
                pair = np.unique(np.concatenate(pidx) * len(self.faces) + np.concatenate(fidx))
                po, fo = pair // len(self.faces), pair % len(self.faces)
                t = self.tri[fo]
                q, f = _closest_on_triangles(xs[po], t[:, 0], t[:, 1], t[:, 2])
                dd = np.linalg.norm(xs[po] - q, axis=1)
                order = np.lexsort((dd, po))
                first_of = order[np.concatenate([[0], np.flatnonzero(np.diff(po[order])) + 1])]
                at = s + po[first_of]
                dist[at], face[at], near[at], feat[at] = dd[first_of], fo[first_of], q[first_of], f[first_of]
                start = stop
        return dist, face, near, feat

    def side(self, x: Array, face: IntArray, near: Array, feat: IntArray) -> IntArray:
        """+1 where a point is outside the solid, -1 inside, by the sign against the
        pseudonormal of its nearest feature; 0 where that is undecided (the pseudonormal
        vanishes, or the point is on the feature's tangent plane)."""
        pseudo = np.empty((len(x), 3))
        is_face = feat == 6
        pseudo[is_face] = self.normal[face[is_face]]
        is_edge = (feat >= 3) & (feat <= 5)
        pseudo[is_edge] = self.edge_normal[face[is_edge], feat[is_edge] - 3]
        is_vertex = feat <= 2
        pseudo[is_vertex] = self.vertex_normal[face[is_vertex], feat[is_vertex]]
        return np.sign(_dot(x - near, pseudo)).astype(np.int64)

    def _pairs_near(self, x: Array, radius: Array, limit: int) -> tuple[IntArray, IntArray, BoolArray]:
        """(point, face) pairs whose face may come within ``radius`` of the point (every
        face that does is among them), and which points have more than ``limit`` such
        faces (their pairs are left out)."""
        owners: list[IntArray] = []
        cands: list[IntArray] = []
        m = len(x)
        count = np.zeros(m, dtype=np.int64)
        for _idx, tree, rmax in self.groups:  # count first: large balls are not listed
            count += np.asarray(tree.query_ball_point(x, radius + rmax * (1 + 1e-12), return_length=True),
                                dtype=np.int64).reshape(m)
        over = count > limit
        sel = np.flatnonzero(~over)
        x, radius, m = x[sel], radius[sel], len(sel)
        for idx, tree, rmax in self.groups:
            hits = tree.query_ball_point(x, radius + rmax * (1 + 1e-12))
            lengths = np.fromiter(map(len, hits), dtype=np.int64, count=m)
            if not lengths.sum():
                continue
            flat = np.fromiter(itertools.chain.from_iterable(hits), dtype=np.int64, count=int(lengths.sum()))
            owner = np.repeat(np.arange(m), lengths)
            cand = idx[flat]
            keep = (np.linalg.norm(x[owner] - self.index_centre[cand], axis=1)
                    - self.index_radius[cand]) <= radius[owner]
            owners.append(sel[owner[keep]])
            cands.append(self.index_face[cand[keep]])
        if not owners:
            return np.zeros(0, dtype=np.int64), np.zeros(0, dtype=np.int64), over
        pair = np.unique(np.concatenate(owners) * len(self.faces) + np.concatenate(cands))
        return pair // len(self.faces), pair % len(self.faces), over

    def face_distance(self, x: Array, ids: IntArray) -> Array:
        t = self.tri[ids]
        return _triangle_distance(x, t[:, 0], t[:, 1], t[:, 2])


# --- branch and bound ---------------------------------------------------------------------------


@dataclass
class _Points:
    """What a side knows at points: ``up`` an upper bound of the distance function there,
    ``signed`` an upper bound of the signed distance (negative inside), ``low`` a lower
    bound (attained), ``cand`` the convex set (piece, or mesh face) the point is nearest
    to or inside, ``kd`` the distance to that convex set."""

    up: Array
    signed: Array
    low: Array
    cand: IntArray
    kd: Array

    def take(self, idx: IntArray) -> _Points:
        return _Points(self.up[idx], self.signed[idx], self.low[idx], self.cand[idx], self.kd[idx])


class _Side:
    """One side of a surface distance: the function d on a set of surface triangles, and
    the convex sets K with d <= dist(., K)."""

    cuts = True

    def evaluate(self, x: Array) -> _Points:
        raise NotImplementedError

    def pair_distance(self, x: Array, ids: IntArray) -> Array:
        raise NotImplementedError

    def violated_plane(self, x: Array, ids: IntArray) -> Array:
        raise NotImplementedError

    def local_bound(self, v: Array, pts: _Points) -> Array:
        """Another upper bound of sup d over each triangle (inf where there is none)."""
        return np.full(len(v), np.inf)


class _ToUnion(_Side):
    """d(p) = distance from p to the union of convex pieces (0 inside one)."""

    def __init__(self, union: _Union) -> None:
        self.union = union

    def evaluate(self, x: Array) -> _Points:
        dist, signed, cand = self.union.nearest(x)
        return _Points(dist, signed, dist, cand, dist)

    def pair_distance(self, x: Array, ids: IntArray) -> Array:
        return self.union.piece_distance(x, ids)

    def violated_plane(self, x: Array, ids: IntArray) -> Array:
        return self.union.violated_plane(x, ids)


class _ToSolid(_Side):
    """d(p) = distance from p to a mesh's solid (0 inside). The mesh's faces are the
    convex sets (subsets of the closed solid); triangles are not cut (bisection keeps
    them well shaped, and :meth:`local_bound` needs no seams followed)."""

    cuts = False

    def __init__(self, surface: _Surface, inside: InsideTest | None, near: float) -> None:
        self.surface = surface
        self.inside = inside
        self.near = near

    def _outside(self, x: Array) -> tuple[Array, BoolArray, BoolArray]:
        """Distance to the surface, whether far enough from it for the inside test, and
        (where far) whether outside."""
        dist, _, far, outside = self._classify(x)
        return dist, far, outside

    def _classify(self, x: Array) -> tuple[Array, IntArray, BoolArray, BoolArray]:
        """Distance to the surface, nearest face, whether far enough from the surface for
        the inside test, and (where far) whether outside."""
        dist, face, nearest, feat = self.surface.query(x)
        far = dist > self.near
        outside = np.zeros(len(x), dtype=bool)
        if far.any():
            if self.inside is None:
                sign = self.surface.side(x[far], face[far], nearest[far], feat[far])
                outside[far] = sign > 0
                far[np.flatnonzero(far)[sign == 0]] = False  # undecided: treated as on the surface
            else:
                flags = np.asarray(self.inside(x[far]), dtype=bool).reshape(-1)
                if flags.shape != (int(far.sum()),):
                    raise ValueError(f"the inside test returned {flags.shape}, expected ({int(far.sum())},)")
                outside[far] = ~flags
        return dist, face, far, outside

    def evaluate(self, x: Array) -> _Points:
        dist, face, far, outside = self._classify(x)
        known_inside = far & ~outside
        up = np.where(known_inside, 0.0, dist)
        signed = np.where(known_inside, -dist, dist)
        low = np.where(far & outside, dist, 0.0)
        return _Points(up, signed, low, face, dist)

    def pair_distance(self, x: Array, ids: IntArray) -> Array:
        return self.surface.face_distance(x, ids)

    def local_bound(self, v: Array, pts: _Points) -> Array:
        """The bound through the polyhedral solid about the triangle.

        Let ``B`` be the ball about the triangle's centroid of 1.25 times its size (the
        largest distance from the centroid to a vertex), ``K`` the intersection of the
        closed half-spaces behind those mesh faces meeting ``B`` that have the whole
        triangle behind them (to the slack), and ``w`` a point an eighth of the size off
        the triangle, on whichever side is deeper in ``K``. If every mesh face meeting ``B``
        lies, within ``B``, on or in front of one of those planes (to the slack), no
        surface point of ``B`` is inside ``K`` shrunk by the slack; that shrunk ``K`` within
        ``B`` is convex, hence connected, and if it holds ``w`` and ``w`` is inside the
        solid (tested, away from the surface), all of it is solid. The ball about ``w``
        through the triangle's farthest vertex lies in ``B``; projecting onto the shrunk
        ``K``, which holds ``w``, stays in it; so d is at most the distance to the shrunk
        ``K``, which is convex: at most its largest value at a vertex, each bounded by
        the part of the segment from ``w`` to the vertex beyond the shrunk ``K``.

        Flat stretches of surface (one plane), concave edges (the plane of the side the
        triangle is on) and convex edges and corners (all their planes) are covered
        alike: pieces' faces inside the solid that meet its surface along an edge, and
        pieces' faces lying on it, need no refinement down to the tolerance."""
        out = np.full(len(v), np.inf)
        step = 256
        for s0 in range(0, len(v), step):
            sl = slice(s0, s0 + step)
            out[sl] = self._polyhedral(v[sl], pts.take(np.arange(s0, min(s0 + step, len(v)), dtype=np.int64)))
        return out

    def _polyhedral(self, v: Array, pts: _Points) -> Array:
        n = len(v)
        eps = self.near
        out = np.full(n, np.inf)
        centroid = v.mean(axis=1)
        size = np.max(np.linalg.norm(v - centroid[:, None, :], axis=2), axis=1)
        facing = np.cross(v[:, 1] - v[:, 0], v[:, 2] - v[:, 0])
        facing /= np.maximum(np.linalg.norm(facing, axis=1), 1e-300)[:, None]
        # the witness is a point an eighth of the triangle's size off it, behind or in front
        # of it; the ball about either through the triangle lies in the ball about the
        # centroid of radius 1.25 times the triangle's size, whose faces are taken
        witnesses = [centroid - facing * (size / 8)[:, None], centroid + facing * (size / 8)[:, None]]
        radius = 1.25 * size + 2 * eps
        owner, cand, over = self.surface._pairs_near(centroid, radius, 16 * _BALL_FACES)
        t = self.surface.tri[cand]
        meets = _triangle_distance(centroid[owner], t[:, 0], t[:, 1], t[:, 2]) <= radius[owner]
        owner, cand = owner[meets], cand[meets]
        over |= np.bincount(owner, minlength=n) > _BALL_FACES
        keep = ~over[owner]
        owner, cand = owner[keep], cand[keep]
        ok = ~over
        # pad each triangle's faces into (n, m)
        count = np.bincount(owner, minlength=n)
        m = int(count.max(initial=0))
        w = witnesses[0]
        if m == 0:
            known = np.flatnonzero(ok)
        else:
            order = np.argsort(owner, kind="stable")
            owner, cand = owner[order], cand[order]
            slot = np.arange(len(owner)) - np.repeat(np.cumsum(count) - count, count)
            ids = np.zeros((n, m), dtype=np.int64)
            valid = np.zeros((n, m), dtype=bool)
            ids[owner, slot], valid[owner, slot] = cand, True
            normal = self.surface.normal[ids]  # (n, m, 3)
            anchor = self.surface.tri[ids, 0]
            tri_off = np.einsum("nmd,nkd->nmk", normal, v) - _dot(normal, anchor)[:, :, None]  # (n, m, 3)
            usable = valid & (np.max(tri_off, axis=2) <= eps) & np.any(normal != 0, axis=2)
            fv = self.surface.tri[ids]  # (n, m, 3 vertices, 3)
            # for each usable plane (i, p) and face f of i: the face lies on or in front of it
            ui, up = np.nonzero(usable & ok[:, None])
            face_off = (np.einsum("ud,ufkd->ufk", normal[ui, up], fv[ui])
                        - _dot(normal[ui, up], anchor[ui, up])[:, None, None])
            excludes = np.zeros((n, m), dtype=bool)
            hit_u, hit_f = np.nonzero(np.min(face_off, axis=2) >= -eps)
            excludes[ui[hit_u], hit_f] = True
            covered = excludes | ~valid
            # a face not wholly in front of a usable plane may still be where it is in the ball
            i, pl, f = np.nonzero(~covered[:, None, :] & usable[:, :, None] & ok[:, None, None])
            if len(i):
                low = _least_in_ball(normal[i, pl], anchor[i, pl], fv[i, f], centroid[i], radius[i])
                hit = np.zeros((n, m), dtype=bool)
                hit[i[low >= -eps], f[low >= -eps]] = True
                covered |= hit
            ok &= np.all(covered, axis=1)
            offsets = [_dot(normal, w[:, None, :]) - _dot(normal, anchor) for w in witnesses]  # (n, m) each
            depth = [np.max(np.where(usable, o, -np.inf), axis=1) for o in offsets]
            behind = depth[0] <= depth[1]
            w = np.where(behind[:, None], witnesses[0], witnesses[1])
            w_off = np.where(behind[:, None], offsets[0], offsets[1])
            ok &= np.minimum(depth[0], depth[1]) < -eps
            known = np.flatnonzero(ok)
        if not len(known):
            return out
        _, far, outside = self._outside(w[known])
        inside = np.zeros(n, dtype=bool)
        inside[known] = far & ~outside
        ok &= inside
        if m == 0:
            out[ok] = eps
            return out
        # the part of each segment w -> v beyond K shrunk by eps (faces may reach eps into K)
        with np.errstate(divide="ignore", invalid="ignore"):
            frac = np.where(tri_off > -eps, (-eps - w_off[:, :, None]) / (tri_off - w_off[:, :, None]), 1.0)
        frac = np.where(usable[:, :, None], np.clip(frac, 0.0, 1.0), 1.0)
        tstar = np.min(frac, axis=1)  # (n, 3)
        reach = np.linalg.norm(v - w[:, None, :], axis=2)
        bound = np.max((1.0 - tstar) * reach, axis=1) + eps
        out[ok] = bound[ok]
        return out


@dataclass
class _Pool:
    """Triangles still to be settled: vertices (n, 3, 3), what is known at each vertex
    ((n, 3) per field), their upper bounds and the (candidate, vertex) of their best
    convex bound."""

    v: Array
    pts: _Points
    upper: Array
    best: IntArray

    def take(self, idx: IntArray) -> _Pool:
        return _Pool(self.v[idx], self.pts.take(idx), self.upper[idx], self.best[idx])

    @staticmethod
    def concat(pools: Sequence[_Pool]) -> _Pool:
        return _Pool(np.concatenate([p.v for p in pools]),
                     _Points(*(np.concatenate([getattr(p.pts, f) for p in pools])
                               for f in ("up", "signed", "low", "cand", "kd"))),
                     np.concatenate([p.upper for p in pools]), np.concatenate([p.best for p in pools]))


def _triangle_bounds(side: _Side, v: Array, pts: _Points) -> tuple[Array, IntArray]:
    """Upper bounds of sup d over each triangle, and for each the (candidate vertex j,
    worst vertex k) of its convex bound (as j * 3 + k)."""
    n = len(v)
    e01 = np.linalg.norm(v[:, 0] - v[:, 1], axis=1)
    e12 = np.linalg.norm(v[:, 1] - v[:, 2], axis=1)
    e20 = np.linalg.norm(v[:, 2] - v[:, 0], axis=1)
    reach = np.stack([np.maximum(e01, e20), np.maximum(e01, e12), np.maximum(e12, e20)], axis=1)
    lip = np.minimum(np.min(pts.signed + reach, axis=1), np.max(pts.signed, axis=1) + _covering_radius(v))
    lip = np.maximum(lip, 0.0)
    # convex bound: D[:, j, k] = dist(v_k, K of vertex j)
    dmat = np.broadcast_to(pts.kd[:, None, :], (n, 3, 3)).copy()
    differ = pts.cand[:, :, None] != pts.cand[:, None, :]
    rows, js, ks = np.nonzero(differ)
    if len(rows):
        dmat[rows, js, ks] = side.pair_distance(v[rows, ks], pts.cand[rows, js])
    worst = np.max(dmat, axis=2)
    j = np.argmin(worst, axis=1)
    conv = worst[np.arange(n), j]
    k = np.argmax(dmat[np.arange(n), j], axis=1)
    upper = np.minimum(lip, conv)
    again = upper > 0
    if again.any():
        upper[again] = np.minimum(upper[again], side.local_bound(v[again], pts.take(np.flatnonzero(again))))
    upper = np.maximum(upper, np.max(pts.low, axis=1))
    return upper, (j * 3 + k).astype(np.int64)


_MID_CHILDREN = np.array([[0, 3, 2], [3, 1, 2]], dtype=np.int64)
"""Halving (a, b, c) at the midpoint m of ab: (a, m, c), (m, b, c)."""
_LONE_CHILDREN = np.array([[0, 3, 4], [3, 1, 2], [3, 2, 4]], dtype=np.int64)
"""Cutting (a, b, c) through p on ab and q on ac: (a, p, q), and the rest (p, b, c), (p, c, q)."""
_ZERO_CHILDREN = np.array([[0, 1, 3], [0, 3, 2]], dtype=np.int64)
"""Cutting (a, b, c) through a and p on bc: (a, b, p), (a, p, c)."""


def _split(side: _Side, pool: _Pool, eps: float) -> _Pool:
    """The children of the pool's triangles, with their bounds: each triangle is cut along
    the plane that keeps its worst vertex out of the convex set of its best bound when that
    plane separates its vertices, otherwise halved at the midpoint of its longest edge
    (which keeps the children's shapes bounded: a sliver becomes well shaped)."""
    n = len(pool.v)
    r = np.arange(n)
    def classify(off: Array) -> tuple[IntArray, BoolArray, BoolArray]:
        sgn = np.where(off > eps, 1, np.where(off < -eps, -1, 0)).astype(np.int64)
        pos, neg, zero = (sgn > 0).sum(1), (sgn < 0).sum(1), (sgn == 0).sum(1)
        return sgn, (pos >= 1) & (neg >= 1) & (zero == 0), (pos == 1) & (neg == 1) & (zero == 1)

    if side.cuts:
        j, k = pool.best // 3, pool.best % 3
        plane = side.violated_plane(pool.v[r, k], pool.pts.cand[r, j])
        off = _dot(pool.v, plane[:, None, :3]) + plane[:, 3:4]
    else:
        off = np.zeros((n, 3))
    sgn, lone, onezero = classify(off)
    # needles not cut above are cut across their length, at the middle of the longest edge
    v = pool.v
    lengths = np.stack([np.linalg.norm(v[:, 1] - v[:, 0], axis=1), np.linalg.norm(v[:, 2] - v[:, 1], axis=1),
                        np.linalg.norm(v[:, 0] - v[:, 2], axis=1)], axis=1)
    e = np.argmax(lengths, axis=1)
    diam = lengths[r, e]
    area2 = np.linalg.norm(np.cross(v[:, 1] - v[:, 0], v[:, 2] - v[:, 0]), axis=1)
    needle = ~(lone | onezero) & (diam * diam > _ASPECT * area2) & (area2 > 0)
    if needle.any():
        g = np.flatnonzero(needle)
        p0, p1 = v[g, e[g]], v[g, (e[g] + 1) % 3]
        axis = (p1 - p0) / diam[g, None]
        off[g] = np.einsum("nkd,nd->nk", v[g], axis) - _dot(axis, (p0 + p1) / 2)[:, None]
        sgn, lone, onezero = classify(off)
    mid = ~(lone | onezero)

    slots_v: list[Array] = []
    slots_old: list[IntArray] = []  # per group: (m, 3) rows of parent data for slots 0..2
    new_points: list[Array] = []
    layouts: list[tuple[IntArray, IntArray, int]] = []
    groups: list[tuple[IntArray, IntArray, IntArray]] = []  # (rows, rotation (m,3), children)

    g = np.flatnonzero(mid)
    if len(g):
        vg = pool.v[g]
        lengths = np.stack([np.sum((vg[:, 0] - vg[:, 1]) ** 2, axis=1), np.sum((vg[:, 1] - vg[:, 2]) ** 2, axis=1),
                            np.sum((vg[:, 2] - vg[:, 0]) ** 2, axis=1)], axis=1)
        first = np.argmax(lengths, axis=1)  # the longest edge is (first, first + 1)
        groups.append((g, (first[:, None] + np.arange(3)) % 3, _MID_CHILDREN))
    g = np.flatnonzero(lone)
    if len(g):
        s = sgn[g]
        # the lone vertex: the one whose sign occurs once
        first = np.where(s.sum(1) > 0, np.argmin(s, axis=1), np.argmax(s, axis=1))
        groups.append((g, (first[:, None] + np.arange(3)) % 3, _LONE_CHILDREN))
    g = np.flatnonzero(onezero)
    if len(g):
        first = np.argmin(np.abs(sgn[g]), axis=1)
        groups.append((g, (first[:, None] + np.arange(3)) % 3, _ZERO_CHILDREN))

    for rows, rot, children in groups:
        vv = np.take_along_axis(pool.v[rows], rot[:, :, None], axis=1)
        if children is _MID_CHILDREN:
            extra = ((vv[:, 0] + vv[:, 1]) / 2)[:, None, :]
        else:
            oo = np.take_along_axis(off[rows], rot, axis=1)
            if children is _LONE_CHILDREN:
                tp = oo[:, 0] / (oo[:, 0] - oo[:, 1])
                tq = oo[:, 0] / (oo[:, 0] - oo[:, 2])
                extra = np.stack([vv[:, 0] + (vv[:, 1] - vv[:, 0]) * tp[:, None],
                                  vv[:, 0] + (vv[:, 2] - vv[:, 0]) * tq[:, None]], axis=1)
            else:
                t = oo[:, 1] / (oo[:, 1] - oo[:, 2])
                extra = (vv[:, 1] + (vv[:, 2] - vv[:, 1]) * t[:, None])[:, None, :]
        slots_v.append(np.concatenate([vv, extra], axis=1))
        slots_old.append(rot)
        new_points.append(extra.reshape(-1, 3))
        layouts.append((children, rows, extra.shape[1]))

    fresh = side.evaluate(np.concatenate(new_points)) if new_points else None
    children_pools: list[_Pool] = []
    start = 0
    for (children, rows, n_extra), sv, rot in zip(layouts, slots_v, slots_old, strict=True):
        m = len(rows)
        assert fresh is not None
        taken = fresh.take(np.arange(start, start + m * n_extra, dtype=np.int64))
        start += m * n_extra
        fields = {}
        for f in ("up", "signed", "low", "cand", "kd"):
            parent = np.take_along_axis(getattr(pool.pts, f)[rows], rot, axis=1)
            fields[f] = np.concatenate([parent, getattr(taken, f).reshape(m, n_extra)], axis=1)
        cv = sv[:, children].reshape(-1, 3, 3)
        cp = _Points(*(fields[f][:, children].reshape(-1, 3) for f in ("up", "signed", "low", "cand", "kd")))
        upper, best = _triangle_bounds(side, cv, cp)
        children_pools.append(_Pool(cv, cp, upper, best))
    return _Pool.concat(children_pools)


@dataclass
class _Run:
    """One side's refinement state."""

    side: _Side
    pool: _Pool
    lower: float
    settled: float
    evaluated: int


def _start(side: _Side, triangles: Array) -> _Run:
    """A side over ``triangles`` (n, 3, 3), evaluated at their distinct corners."""
    corners, index = np.unique(triangles.reshape(-1, 3), axis=0, return_inverse=True)
    at = side.evaluate(corners)
    pts = at.take(index.ravel().astype(np.int64))
    pts = _Points(*(getattr(pts, f).reshape(-1, 3) for f in ("up", "signed", "low", "cand", "kd")))
    upper, best = _triangle_bounds(side, triangles, pts)
    return _Run(side, _Pool(triangles, pts, upper, best), float(np.max(at.low, initial=0.0)), 0.0, len(triangles))


def _refine(runs: Sequence[_Run], tolerance: float, slack: float, max_triangles: int) -> bool:
    """Branch and bound over all runs at once (sharing the best attained value L):
    triangles whose bound is within ``tolerance`` of L (float slack included) are settled,
    the others split, the largest bounds first, until none is left (True) or
    ``max_triangles`` bounds have been evaluated (False)."""
    eps = slack

    def settle() -> None:
        lower = max(r.lower for r in runs)
        for r in runs:
            done = r.pool.upper + slack <= lower + tolerance
            if done.any():
                r.settled = max(r.settled, float(np.max(r.pool.upper[done])))
                r.pool = r.pool.take(np.flatnonzero(~done).astype(np.int64))

    settle()
    while True:
        total = sum(r.evaluated for r in runs)
        active = [r for r in runs if len(r.pool.upper)]
        if not active:
            return True
        budget = (max_triangles - total) // 3
        if budget <= 0:
            return False
        # the side holding the largest bound goes next
        r = max(active, key=lambda a: float(np.max(a.pool.upper)))
        count = min(len(r.pool.upper), _BATCH, budget)
        if count < len(r.pool.upper):
            pick = np.argpartition(-r.pool.upper, count - 1)[:count]
        else:
            pick = np.arange(len(r.pool.upper))
        rest = np.ones(len(r.pool.upper), dtype=bool)
        rest[pick] = False
        children = _split(r.side, r.pool.take(pick.astype(np.int64)), eps)
        r.evaluated += len(children.upper)
        r.lower = max(r.lower, float(np.max(children.pts.low, initial=0.0)))
        r.pool = _Pool.concat([r.pool.take(np.flatnonzero(rest).astype(np.int64)), children])
        settle()


def _side_bound(run: _Run, slack: float, converged: bool) -> SideBound:
    top = max(run.settled, float(np.max(run.pool.upper, initial=0.0)), run.lower)
    return SideBound(run.lower, top + slack, converged, run.evaluated)


# --- public API --------------------------------------------------------------------------------


def _to_manifold(vertices: Array, faces: IntArray) -> manifold3d.Manifold:
    mesh = manifold3d.Mesh64(vert_properties=np.array(vertices, dtype=np.float64, order="C"),
                             tri_verts=np.array(faces, dtype=np.uint64, order="C"))
    return manifold3d.Manifold(mesh)


def prove_exact(mesh: trimesh.Trimesh, pieces: Sequence[Piece], rtol: float = EXACT_RTOL) -> ExactProof:
    """Prove (or refute) that the union of the convex hulls of ``pieces`` is the solid the
    closed ``mesh`` bounds, with manifold3d booleans in double precision.

    ``excess`` = volume(union - solid) and ``missing`` = volume(solid - union); the pieces
    are exact when both are at most ``rtol`` times the solid's volume. A mesh manifold3d
    does not take as a closed, oriented 2-manifold, a piece with no volume or bad numbers
    give ``exact=False`` with the ``reason``, not an exception.

    This is a statement about volume: a defect of less than ``rtol`` times the volume (a
    fin or sliver of no thickness) is not seen; :func:`hausdorff_bound` bounds distances.
    """
    if not rtol >= 0.0:
        raise InputError(f"rtol must be at least 0, got {rtol}")
    nan = float("nan")
    vertices = np.asarray(mesh.vertices, dtype=np.float64)
    faces = np.asarray(mesh.faces, dtype=np.int64)
    if not len(faces) or not np.all(np.isfinite(vertices)):
        return ExactProof(False, nan, nan, nan, rtol, "the mesh has no faces or non-finite vertices")
    solid = _to_manifold(vertices, faces)
    if solid.status() != manifold3d.Error.NoError or solid.is_empty():  # perhaps corners given twice
        merged = trimesh.Trimesh(vertices=vertices, faces=faces, process=True)
        solid = _to_manifold(np.asarray(merged.vertices, dtype=np.float64), np.asarray(merged.faces, dtype=np.int64))
    status = solid.status()
    if status != manifold3d.Error.NoError or solid.is_empty():
        return ExactProof(False, nan, nan, nan, rtol,
                          f"the mesh is not a closed, oriented 2-manifold (manifold3d: {status.name})")
    volume = float(solid.volume())
    if not volume > 0:
        return ExactProof(False, volume, nan, nan, rtol, "the mesh bounds no volume (is it inside out?)")
    hulls = []
    for i, piece in enumerate(pieces):
        try:
            points = _piece_points(piece, f"piece {i}")
        except InputError as exc:
            return ExactProof(False, volume, nan, nan, rtol, str(exc))
        hull = manifold3d.Manifold.hull_points(np.array(points, dtype=np.float64, order="C"))
        if hull.is_empty() or not hull.volume() > 0:
            return ExactProof(False, volume, nan, nan, rtol, f"piece {i} spans no volume (flat or degenerate)")
        hulls.append(hull)
    if not hulls:
        return ExactProof(False, volume, nan, volume, rtol, "there are no pieces")
    union = manifold3d.Manifold.batch_boolean(hulls, manifold3d.OpType.Add)
    excess = float((union - solid).volume())
    missing = float((solid - union).volume())
    limit = rtol * volume
    reasons = []
    if excess > limit:
        reasons.append(f"the pieces reach outside the mesh by {excess:.6g} mm^3")
    if missing > limit:
        reasons.append(f"the pieces leave {missing:.6g} mm^3 of the mesh out")
    if reasons:
        reasons.append(f"(allowed: {limit:.3g} mm^3, {rtol:g} of its volume {volume:.6g} mm^3)")
    return ExactProof(not reasons, volume, excess, missing, rtol, " ".join(reasons))


def _check(tolerance: float, max_triangles: int) -> None:
    if not tolerance > 0.0:
        raise InputError(f"the tolerance must be more than 0 mm, got {tolerance}")
    if max_triangles < 1:
        raise InputError(f"max_triangles must be at least 1, got {max_triangles}")


def _mesh_arrays(mesh: trimesh.Trimesh) -> tuple[Array, IntArray]:
    vertices = np.asarray(mesh.vertices, dtype=np.float64)
    faces = np.asarray(mesh.faces, dtype=np.int64)
    if faces.ndim != 2 or faces.shape[1] != 3 or not len(faces):
        raise InputError("the mesh has no triangles")
    if not np.all(np.isfinite(vertices)):
        raise InputError("the mesh has non-finite vertices")
    return vertices, faces


def hausdorff_bound(mesh: trimesh.Trimesh, pieces: Sequence[Piece], tolerance: float, *,
                    inside: InsideTest | None = None, max_triangles: int = MAX_TRIANGLES) -> ErrorBound:
    """Certified two-sided surface Hausdorff distance (mm) between the closed ``mesh`` and
    the convex hulls of ``pieces``, as MuJoCo sees them.

    The distance of :func:`treemission.assembly.decompose.hausdorff_mm`, bounded instead
    of sampled. One side: how far a point of the pieces' hull surfaces lies outside the
    mesh's solid (0 inside it); the other: how far a point of the mesh's surface lies
    outside every piece (0 inside one). Surface points inside the other solid count 0, so
    seams where pieces meet inside the part are not error; nor, by the same definition, is
    a piece filling a cavity of the part, or a missing inside of a part whose surface is
    covered (:func:`prove_exact` sees both).

    ``lower`` is attained at an evaluated point; ``upper`` is rigorous. The surfaces'
    triangles are refined until ``upper - lower <= tolerance`` (``converged``) or
    ``max_triangles`` triangle bounds have been evaluated (then ``upper`` is looser, still
    rigorous). Upper bounds include a float slack of 1e-9 of the inputs' size
    (``slack``).

    ``inside``: an inside test of the mesh's solid, points (n, 3) -> (n,) bool, asked only
    of points farther than the slack from the surface (a winding-number test, say, for a
    mesh whose pseudonormals cannot be trusted); the mesh's triangles must still be the
    whole boundary of that solid, as distances are taken to them. Without one the mesh
    must be closed and consistently oriented, and the sign of a point against the
    angle-weighted pseudonormal of its nearest feature decides (Baerentzen and Aanaes).
    The pieces side is as right as this test.
    Raises :class:`InputError` for bad inputs (no pieces, a flat piece, an open mesh
    without an inside test, a tolerance <= 0).
    """
    _check(tolerance, max_triangles)
    vertices, faces = _mesh_arrays(mesh)
    convexes = [_convex(p, f"piece {i}") for i, p in enumerate(pieces)]
    if not convexes:
        raise InputError("at least one convex piece is needed")
    orientation = 1.0
    if inside is None:
        closed = trimesh.Trimesh(vertices=vertices, faces=faces, process=True)
        if not (closed.is_watertight and closed.is_winding_consistent):
            raise InputError("the mesh is not closed and consistently oriented: its solid is not defined "
                             "(repair it, or pass an inside test)")
        vertices, faces = np.asarray(closed.vertices, dtype=np.float64), np.asarray(closed.faces, dtype=np.int64)
        volume = float(closed.volume)
        if volume == 0.0:
            raise InputError("the mesh bounds no volume")
        orientation = 1.0 if volume > 0 else -1.0
    scale = _scale(vertices, *(c.points for c in convexes))
    slack = SLACK_RTOL * scale
    surface = _Surface(vertices, faces, orientation)
    union = _Union(convexes)

    mesh_side = _ToUnion(union)
    smallest = 1e-3 * scale
    runs = [_start(mesh_side, _well_shaped(_mesh_polygons(vertices, faces), smallest))]
    solid_side = _ToSolid(surface, inside, slack)
    runs.append(_start(solid_side, _well_shaped([f for c in convexes for f in c.facets()], smallest)))
    converged = _refine(runs, tolerance, slack, max_triangles)
    mesh_b, pieces_b = (_side_bound(r, slack, converged) for r in runs)
    return ErrorBound(lower=max(mesh_b.lower, pieces_b.lower), upper=max(mesh_b.upper, pieces_b.upper),
                      converged=converged, evaluated=mesh_b.evaluated + pieces_b.evaluated,
                      tolerance=tolerance, slack=slack, pieces_side=pieces_b, mesh_side=mesh_b)


def merged_error_bound(original_pieces: Sequence[Piece], merged_vertices: NDArray[np.floating], tolerance: float,
                       *, max_triangles: int = MAX_TRIANGLES) -> SideBound:
    """How far (mm) the surface of the convex hull of ``merged_vertices`` lies outside the
    union of the convex hulls of ``original_pieces``: ``lower`` attained, ``upper``
    rigorous, refined until they are within ``tolerance`` (or the work cap).

    Distance to each original piece is convex, so on a hull triangle the largest distance
    to a piece is at a vertex; the distance to the union is the least over pieces, bounded
    by the best piece per triangle and refined (a hull bridging two far-apart cubes is
    priced at half their gap, though all its vertices lie on the cubes).

    The error adds to the originals' own: a point of the merged hull outside the original
    pieces lies within ``upper`` of the boundary of their union, which lies on their
    surfaces, each within the originals' pieces-side error of the solid. So after merges
    the pieces side is at most the originals' pieces side plus the largest ``upper`` (the
    mesh side can only shrink, as pieces only grow); for exact originals ``upper`` bounds
    how far the merged hull reaches outside the solid itself.
    """
    _check(tolerance, max_triangles)
    convexes = [_convex(p, f"piece {i}") for i, p in enumerate(original_pieces)]
    merged = _convex(np.asarray(merged_vertices, dtype=np.float64), "the merged hull")
    scale = _scale(merged.points, *(c.points for c in convexes))
    slack = SLACK_RTOL * scale
    side = _ToUnion(_Union(convexes))
    run = _start(side, _well_shaped(merged.facets(), 1e-3 * scale))
    converged = _refine([run], tolerance, slack, max_triangles)
    return _side_bound(run, slack, converged)


def merged_error_lower(original_pieces: Sequence[Piece], merged_vertices: NDArray[np.floating]) -> float:
    """A cheap lower bound (mm) of :func:`merged_error_bound`: the largest distance to the
    union of the original pieces over the merged hull's vertices, edge midpoints and
    triangle centroids (each attained, so never above the true value)."""
    convexes = [_convex(p, f"piece {i}") for i, p in enumerate(original_pieces)]
    merged = _convex(np.asarray(merged_vertices, dtype=np.float64), "the merged hull")
    t = merged.triangles
    probes = np.vstack([merged.points, t.mean(axis=1), (t[:, 0] + t[:, 1]) / 2, (t[:, 1] + t[:, 2]) / 2,
                        (t[:, 2] + t[:, 0]) / 2])
    dist, _, _ = _Union(convexes).nearest(probes)
    return float(np.max(dist))


def merge_cost(original_pieces: Sequence[Piece], a: NDArray[np.floating], b: NDArray[np.floating],
               tolerance: float, *, max_triangles: int = MAX_TRIANGLES) -> SideBound:
    """The price of merging two current pieces (vertices ``a`` and ``b``) into their
    common hull: :func:`merged_error_bound` of that hull against the ORIGINAL pieces
    (not the current ones, whose own overshoot would otherwise be forgotten).

    In a greedy merge loop a price is only good for the pieces it was taken of: stamp
    each heap entry with the versions of its two pieces, bump a piece's version when it
    grows, and drop (or re-price) an entry whose stamps are stale when it is popped. To
    spare the full price of pairs that will not be merged, key new entries by the cheap
    :func:`merged_error_lower` and, when one comes up, price it with this function and
    push it back keyed by its ``upper``; merge a priced entry when it comes up (its
    ``upper`` is then at most every other entry's key) if its ``upper`` is within the
    budget left."""
    merged = np.vstack([np.asarray(a, dtype=np.float64), np.asarray(b, dtype=np.float64)])
    return merged_error_bound(original_pieces, merged, tolerance, max_triangles=max_triangles)


__all__ = [
    "EXACT_RTOL",
    "MAX_TRIANGLES",
    "SLACK_RTOL",
    "ErrorBound",
    "ExactProof",
    "InsideTest",
    "Piece",
    "SideBound",
    "hausdorff_bound",
    "merge_cost",
    "merged_error_bound",
    "merged_error_lower",
    "prove_exact",
]
