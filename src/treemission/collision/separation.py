"""Certain "apart" answers for a stack of cylinders against obstacles built of convex pieces.

An obstacle whose convex pieces are exact (their union is its solid, as the SM-465's
are by construction) is apart from a solid when every piece is. A cylinder and a convex
piece are apart when a plane separates them; this module tries the planes that are cheap
to find and nearly always enough here: a bounding sphere of the piece, the cylinder's
two end planes, and every face plane of the piece. When one of them separates every
piece from every cylinder, the answer "apart" is certain; otherwise it is "may touch"
and FCL judges the obstacle's mesh as before. So the pre-check never changes a verdict,
it only spares FCL the queries it can settle.

The cylinders are a :class:`~treemission.collision.cylinders.CylinderStack` enclosing the
moving part (grown by the probe's margin); every radius, both ends and every plane offset
are widened by :data:`SLACK`, so rounding can only ever turn "apart" into "may touch".
The kernel is compiled with numba on first use and cached on disk. Lengths in mm.
"""

from __future__ import annotations

import math

import numba
import numpy as np
import trimesh
from numpy.typing import NDArray

from .cylinders import CylinderStack

Array = NDArray[np.float64]
IntArray = NDArray[np.int64]

SLACK = 1e-6
"""mm by which every test errs towards "may touch"."""


def _qhull(points: Array) -> tuple[Array, object]:
    """The distinct points (k, 3) and qhull's hull of them: a flat first simplex is
    searched past ("Qs"), then the input joggled ("QJ"). Raises ValueError for points
    that span no solid."""
    from scipy.spatial import ConvexHull, QhullError

    pts = np.unique(np.asarray(points, dtype=np.float64), axis=0)
    for options in ("Qt", "Qt Qs", "QJ"):
        try:
            return pts, ConvexHull(pts, qhull_options=options)
        except QhullError:
            continue
    raise ValueError(f"no convex hull of these {len(pts)} points: they span less than a solid")


def hull_vertices(points: Array) -> Array:
    """The vertices (k, 3) of the convex hull of points (n, 3)."""
    pts, hull = _qhull(points)
    vertices: Array = pts[hull.vertices]  # type: ignore[attr-defined]
    return vertices


def hull_of(points: Array) -> tuple[Array, Array]:
    """The convex hull of points (n, 3): the distinct points (k, 3) and the hull's
    distinct face planes (m, 4), unit outward normal (nx, ny, nz) and offset d, the hull
    lying where n . x <= d (every offset the largest over the points, so no point lies
    outside any plane, even where qhull had to joggle the input). Raises ValueError
    for points that span no solid."""
    # Every input point stands for the hull: the kernels' supports and spheres need
    # every extreme point, and offsets taken over all of them keep each point inside.
    vertices, hull = _qhull(points)
    equations = np.asarray(hull.equations, dtype=np.float64)  # type: ignore[attr-defined]
    normals = equations[:, :3] / np.linalg.norm(equations[:, :3], axis=1, keepdims=True)
    # Coplanar facets give one plane.
    key = np.round(np.column_stack([normals, -equations[:, 3]]) / np.array([1e-9, 1e-9, 1e-9, 1e-6]))
    _, first = np.unique(key, axis=0, return_index=True)
    normals = normals[np.sort(first)]
    planes: Array = np.column_stack([normals, (vertices @ normals.T).max(axis=0)])
    return vertices, planes


class PieceSet:
    """The convex pieces (world frame) of the obstacles whose decomposition is exact.

    ``names`` are those obstacles, in order; every array is packed piece after piece:
    planes (P, 4) with ``plane_start`` (n + 1,), vertices (V, 3) with ``vertex_start``,
    bounding spheres ``centres`` (n, 3) and ``radii`` (n,), and ``owner`` (n,): the index
    in ``names`` of the obstacle each piece belongs to.
    """

    def __init__(self, pieces: dict[str, list[trimesh.Trimesh]]) -> None:
        self.names = tuple(pieces)
        planes, verts, centres, radii, owner = [], [], [], [], []
        plane_start, vertex_start = [0], [0]
        for index, name in enumerate(self.names):
            for mesh in pieces[name]:
                v, pl = hull_of(np.asarray(mesh.vertices))
                planes.append(pl)
                verts.append(v)
                plane_start.append(plane_start[-1] + len(pl))
                vertex_start.append(vertex_start[-1] + len(v))
                c = v.mean(axis=0)
                centres.append(c)
                radii.append(float(np.linalg.norm(v - c, axis=1).max()))
                owner.append(index)
        self.planes = np.ascontiguousarray(np.concatenate(planes) if planes else np.zeros((0, 4)))
        self.vertices = np.ascontiguousarray(np.concatenate(verts) if verts else np.zeros((0, 3)))
        self.plane_start = np.asarray(plane_start, dtype=np.int64)
        self.vertex_start = np.asarray(vertex_start, dtype=np.int64)
        self.centres = np.ascontiguousarray(np.asarray(centres, dtype=np.float64).reshape(-1, 3))
        self.radii = np.asarray(radii, dtype=np.float64)
        self.owner = np.asarray(owner, dtype=np.int64)

    @property
    def piece_count(self) -> int:
        """How many convex pieces the set holds."""
        return len(self.radii)

    def classify_many(self, stack: CylinderStack, positions: Array, axes: Array, floor: float | None,
                      until_unsettled: bool = False) -> tuple[NDArray[np.int8], int]:
        """Answers (n, n_obstacles + 1) for the stack at n placements: its frame's origin at
        ``positions`` (n, 3) mm with its axis along ``axes`` (n, 3) (unit, world). The last
        column is the floor (the plane z = ``floor`` mm with solid below; APART when there
        is no floor). A row with a SURE answer may leave the rest of it unclassified.

        Also returns how many rows were filled: all of them, or with ``until_unsettled``
        the rows up to and including the first that is not APART throughout."""
        out = np.zeros((len(positions), len(self.names) + 1), dtype=np.int8)
        filled = _classify_many(np.ascontiguousarray(positions, dtype=np.float64),
                                np.ascontiguousarray(axes, dtype=np.float64), stack.z0, stack.z1, stack.radius,
                                stack.inner, self.centres, self.radii, self.owner, self.plane_start, self.planes,
                                self.vertex_start, self.vertices, -math.inf if floor is None else float(floor),
                                floor is not None, until_unsettled, out)
        return out, int(filled)

    def classify(self, stack: CylinderStack, rotation: Array, position: Array) -> NDArray[np.int8]:
        """Per obstacle of :attr:`names` (n_obstacles,), for the stack placed by
        (rotation (3, 3), position (3,) mm): :data:`APART` when certainly apart, :data:`SURE`
        when certainly touching (then the others may be left unclassified), else :data:`MAY`."""
        out = np.zeros(len(self.names), dtype=np.int8)
        _may_touch(np.ascontiguousarray(position, dtype=np.float64), rotation @ stack.axis, stack.z0, stack.z1,
                   stack.radius, stack.inner, self.centres, self.radii, self.owner, self.plane_start, self.planes,
                   self.vertex_start, self.vertices, out)
        return out


APART, MAY, SURE = 0, 1, 2
"""Answers per obstacle: certainly apart, may touch (FCL judges), certainly touching."""

SEARCH_STEPS = 32
"""Steps of the separating-direction search after the plain planes fail."""


@numba.njit(cache=True, nogil=True)
def _cylinder_support(p: Array, u: Array, lo: float, hi: float, r: float, dx: float, dy: float, dz: float,
                      out: Array) -> float:
    """The point (into ``out``) of the cylinder farthest along (dx, dy, dz), and the
    support value h(d) = max d . x over the cylinder."""
    du = dx * u[0] + dy * u[1] + dz * u[2]
    t = hi if du > 0.0 else lo
    px, py, pz = dx - du * u[0], dy - du * u[1], dz - du * u[2]
    n = math.sqrt(px * px + py * py + pz * pz)
    f = r / n if n > 0.0 else 0.0
    out[0] = p[0] + t * u[0] + f * px
    out[1] = p[1] + t * u[1] + f * py
    out[2] = p[2] + t * u[2] + f * pz
    h: float = dx * out[0] + dy * out[1] + dz * out[2]
    return h


@numba.njit(cache=True, nogil=True)
def _search_apart(p: Array, u: Array, lo: float, hi: float, r: float, vertices: Array, v0: int, v1: int,
                  centre: Array) -> bool:
    """Look for a direction d with max d . x over the cylinder below min d . y over the
    piece's vertices (a separating plane: a certificate, checked as found). Steps of
    the Frank-Wolfe form of Gilbert's distance algorithm on the Minkowski difference
    steer d towards the direction of least distance. True only with a certificate."""
    mid = 0.5 * (lo + hi)
    # x: a point of the difference (cylinder minus piece), first the centres'.
    x0 = p[0] + mid * u[0] - centre[0]
    x1 = p[1] + mid * u[1] - centre[1]
    x2 = p[2] + mid * u[2] - centre[2]
    a = np.empty(3)
    for _ in range(SEARCH_STEPS):
        dx, dy, dz = -x0, -x1, -x2
        norm = math.sqrt(dx * dx + dy * dy + dz * dz)
        if norm <= 1e-9:
            return False
        ha = _cylinder_support(p, u, lo, hi, r, dx, dy, dz, a)
        # The piece's vertex least along d.
        best, bi = math.inf, v0
        for v in range(v0, v1):
            t = dx * vertices[v, 0] + dy * vertices[v, 1] + dz * vertices[v, 2]
            if t < best:
                best, bi = t, v
        if ha < best - SLACK * norm:
            return True
        # s = support point of the difference along d; x moves to the point of the
        # segment x..s nearest the origin.
        s0, s1, s2 = a[0] - vertices[bi, 0], a[1] - vertices[bi, 1], a[2] - vertices[bi, 2]
        e0, e1, e2 = s0 - x0, s1 - x1, s2 - x2
        ee = e0 * e0 + e1 * e1 + e2 * e2
        if ee <= 0.0:
            return False
        t = -(x0 * e0 + x1 * e1 + x2 * e2) / ee
        if t <= 0.0:
            return False
        t = min(t, 1.0)
        x0, x1, x2 = x0 + t * e0, x1 + t * e1, x2 + t * e2
    return False


@numba.njit(cache=True, nogil=True)
def _surely_inside(p: Array, u: Array, lo: float, hi: float, ri: float, planes: Array, i0: int, i1: int,
                   vertices: Array, v0: int, v1: int) -> bool:
    """Is a point of the solid cylinder (base ``p + lo u`` .. ``p + hi u``, radius ``ri``)
    certainly inside the piece with planes ``i0..i1`` (vertices ``v0..v1``)? Tries the
    axis segment, the piece's vertices, then the cylinder's deepest point through the
    face it least penetrates. True only for a point found inside both."""
    if hi <= lo:
        return False
    # The axis segment clipped by every plane.
    t0, t1 = lo, hi
    for i in range(i0, i1):
        nx, ny, nz, d = planes[i, 0], planes[i, 1], planes[i, 2], planes[i, 3] - SLACK
        nu = nx * u[0] + ny * u[1] + nz * u[2]
        np_ = nx * p[0] + ny * p[1] + nz * p[2]
        if abs(nu) < 1e-12:
            if np_ > d:
                t1 = -math.inf
                break
            continue
        t = (d - np_) / nu
        if nu > 0.0:
            t1 = min(t1, t)
        else:
            t0 = max(t0, t)
    if t0 < t1:
        return True
    # A vertex of the piece inside the cylinder.
    for w in range(v0, v1):
        dx, dy, dz = vertices[w, 0] - p[0], vertices[w, 1] - p[1], vertices[w, 2] - p[2]
        t = dx * u[0] + dy * u[1] + dz * u[2]
        if lo < t < hi:
            ex, ey, ez = dx - t * u[0], dy - t * u[1], dz - t * u[2]
            if ex * ex + ey * ey + ez * ez < ri * ri:
                return True
    # The face least penetrated: its deepest cylinder point, tested against every plane.
    best, bi = math.inf, -1
    for i in range(i0, i1):
        nx, ny, nz, d = planes[i, 0], planes[i, 1], planes[i, 2], planes[i, 3]
        nu = nx * u[0] + ny * u[1] + nz * u[2]
        a0 = nx * (p[0] + lo * u[0]) + ny * (p[1] + lo * u[1]) + nz * (p[2] + lo * u[2])
        m = min(a0, a0 + nu * (hi - lo)) - ri * math.sqrt(max(0.0, 1.0 - nu * nu))
        depth = d - m
        if depth < best:
            best, bi = depth, i
    if bi < 0 or best <= 0.0:
        return False
    x = np.empty(3)
    _cylinder_support(p, u, lo, hi, ri, -planes[bi, 0], -planes[bi, 1], -planes[bi, 2], x)
    for i in range(i0, i1):
        if planes[i, 0] * x[0] + planes[i, 1] * x[1] + planes[i, 2] * x[2] > planes[i, 3] - SLACK:
            return False
    return True


@numba.njit(cache=True, nogil=True)
def _may_touch(p: Array, u: Array, z0: Array, z1: Array, rad: Array, inner: Array, centres: Array, radii: Array,
               owner: IntArray, plane_start: IntArray, planes: Array, vertex_start: IntArray, vertices: Array,
               out: NDArray[np.int8]) -> bool:
    """Fill ``out`` per obstacle (APART, MAY, SURE); True as soon as one is SURE."""
    k_count = len(z0)
    # The stack's own bounds: the axis segment and the largest radius.
    s_lo, s_hi = z0[0] - SLACK, z1[k_count - 1] + SLACK
    r_max = 0.0
    for k in range(k_count):
        r_max = max(r_max, rad[k])
    for j in range(len(radii)):
        o = owner[j]
        qx, qy, qz = centres[j, 0] - p[0], centres[j, 1] - p[1], centres[j, 2] - p[2]
        sc = qx * u[0] + qy * u[1] + qz * u[2]
        rho = radii[j]
        s = min(max(sc, s_lo), s_hi)
        dx, dy, dz = qx - s * u[0], qy - s * u[1], qz - s * u[2]
        reach = r_max + rho + 2.0 * SLACK
        if dx * dx + dy * dy + dz * dz > reach * reach:
            continue
        # The piece's extent along the axis: only cylinders whose span meets it can
        # touch it (their end planes separate the others).
        smin, smax = math.inf, -math.inf
        for v in range(vertex_start[j], vertex_start[j + 1]):
            t = (vertices[v, 0] - p[0]) * u[0] + (vertices[v, 1] - p[1]) * u[1] + (vertices[v, 2] - p[2]) * u[2]
            smin = min(smin, t)
            smax = max(smax, t)
        for k in range(k_count):
            lo = z0[k] - SLACK
            hi = z1[k] + SLACK
            if smax < lo or smin > hi:
                continue
            r = rad[k] + SLACK
            # Bounding sphere against the cylinder's axis segment.
            s = min(max(sc, lo), hi)
            dx, dy, dz = qx - s * u[0], qy - s * u[1], qz - s * u[2]
            reach = r + rho + SLACK
            if dx * dx + dy * dy + dz * dz > reach * reach:
                continue
            # The piece's face planes: the cylinder wholly outside one of them.
            separated = False
            for i in range(plane_start[j], plane_start[j + 1]):
                nx, ny, nz, d = planes[i, 0], planes[i, 1], planes[i, 2], planes[i, 3]
                nu = nx * u[0] + ny * u[1] + nz * u[2]
                ext = r * math.sqrt(max(0.0, 1.0 - nu * nu))
                a0 = nx * (p[0] + lo * u[0]) + ny * (p[1] + lo * u[1]) + nz * (p[2] + lo * u[2])
                a1 = a0 + nu * (hi - lo)
                if min(a0, a1) - ext > d + SLACK:
                    separated = True
                    break
            if separated or _search_apart(p, u, lo, hi, r, vertices, vertex_start[j], vertex_start[j + 1],
                                          centres[j]):
                continue
            if inner[k] > SLACK and _surely_inside(p, u, z0[k] + SLACK, z1[k] - SLACK, inner[k] - SLACK,
                                                   planes, plane_start[j], plane_start[j + 1], vertices,
                                                   vertex_start[j], vertex_start[j + 1]):
                out[o] = SURE
                return True
            # Not settled: FCL judges this obstacle, unless another pair is certain.
            out[o] = MAY
    return False


@numba.njit(cache=True, nogil=True)
def _floor_answer(p: Array, u: Array, z0: Array, z1: Array, rad: Array, inner: Array, top: float) -> int:
    """The stack against the half-space below z = ``top``: APART when its lowest point
    is above, SURE when a point of an inner cylinder is below, else MAY."""
    side = math.sqrt(max(0.0, 1.0 - u[2] * u[2]))
    lowest = math.inf
    sure = False
    for k in range(len(z0)):
        e0 = p[2] + (z0[k] - SLACK) * u[2]
        e1 = p[2] + (z1[k] + SLACK) * u[2]
        lowest = min(lowest, min(e0, e1) - (rad[k] + SLACK) * side)
        if inner[k] > SLACK and z1[k] - z0[k] > 2.0 * SLACK:
            i0 = p[2] + (z0[k] + SLACK) * u[2]
            i1 = p[2] + (z1[k] - SLACK) * u[2]
            if min(i0, i1) - (inner[k] - SLACK) * side < top - SLACK:
                sure = True
    if sure:
        return SURE
    if lowest > top + SLACK:
        return APART
    return MAY


@numba.njit(cache=True, nogil=True)
def _classify_many(positions: Array, axes: Array, z0: Array, z1: Array, rad: Array, inner: Array, centres: Array,
                   radii: Array, owner: IntArray, plane_start: IntArray, planes: Array, vertex_start: IntArray,
                   vertices: Array, top: float, has_floor: bool, until_unsettled: bool,
                   out: NDArray[np.int8]) -> int:
    n_obs = out.shape[1] - 1
    for i in range(positions.shape[0]):
        if has_floor:
            out[i, n_obs] = _floor_answer(positions[i], axes[i], z0, z1, rad, inner, top)
            if out[i, n_obs] == SURE:
                if until_unsettled:
                    return i + 1
                continue
        _may_touch(positions[i], axes[i], z0, z1, rad, inner, centres, radii, owner, plane_start, planes,
                   vertex_start, vertices, out[i, :n_obs])
        if until_unsettled:
            for k in range(n_obs + 1):
                if out[i, k] != APART:
                    return i + 1
    count: int = positions.shape[0]
    return count


__all__ = ["APART", "MAY", "SLACK", "SURE", "PieceSet", "hull_of", "hull_vertices"]
