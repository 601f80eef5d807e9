"""Is a point inside a closed triangle mesh? And can one solid lie inside another?

FCL's mesh-against-mesh collide reports crossing surfaces only, so a solid lying wholly
inside another counts as free. Two closed surfaces that do not cross are either nested
or apart, and then one point of the inner solid decides which: it lies inside the outer
solid exactly when the two are nested. This module answers that point question.

:class:`SolidInterior` tests by ray parity: a ray from the point in a fixed direction
crosses a closed surface an odd number of times exactly when the point is inside.
Triangles are binned by their projection on the plane normal to the ray, so a query
looks only at the few triangles whose shadow covers the point. A ray that grazes an
edge or a vertex, or a point on the surface itself, is ambiguous; then the next of
three directions is tried, and if all three are ambiguous the point counts as inside
(the safe answer for a collision check). Lengths are in the mesh's units (mm here).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import cached_property

import numpy as np
import trimesh
from numpy.typing import NDArray

from .sphere import Array

IntArray = NDArray[np.int64]

_DIRECTIONS = np.array([
    [1.0, 0.0123456789, 0.00987654321],
    [0.0135792468, 1.0, 0.0246813579],
    [0.0111213141, 0.0191817161, 1.0],
])
"""Ray directions, tried in order: nearly but not exactly along the axes, so that rays
from axis-aligned geometry rarely graze an edge (each is normalised before use)."""

_BARY_EPS = 1e-9
"""Barycentric coordinates this close to 0 count as hitting an edge: ambiguous."""


class _RayBins:
    """Triangles binned by their shadow on the plane normal to one ray direction."""

    def __init__(self, vertices: Array, faces: IntArray, direction: Array) -> None:
        d = direction / np.linalg.norm(direction)
        helper = np.array([0.0, 0.0, 1.0]) if abs(d[2]) < 0.9 else np.array([1.0, 0.0, 0.0])
        e1 = np.cross(d, helper)
        e1 /= np.linalg.norm(e1)
        e2 = np.cross(d, e1)
        self.d, self.e1, self.e2 = d, e1, e2
        tri = vertices[faces]  # (m, 3, 3)
        uv = np.stack([tri @ e1, tri @ e2], axis=-1)  # (m, 3, 2)
        self.a = tri[:, 0]
        normal = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
        self.normal = normal
        self.n_dot_d = normal @ d
        self.uv0 = uv[:, 0]
        self.uv1 = uv[:, 1] - uv[:, 0]
        self.uv2 = uv[:, 2] - uv[:, 0]
        self.det = self.uv1[:, 0] * self.uv2[:, 1] - self.uv2[:, 0] * self.uv1[:, 1]
        scale = float(np.max(np.ptp(vertices, axis=0))) or 1.0
        self.length_eps = 1e-9 * scale
        # Shadows smaller than this in area (edge-on triangles) are handled as ambiguous.
        self.det_eps = 1e-12 * scale * scale
        lo, hi = uv.min(axis=1), uv.max(axis=1)  # (m, 2)
        self.origin = lo.min(axis=0)
        span = np.maximum(hi.max(axis=0) - self.origin, 1e-12)
        cells = max(1, math.ceil(math.sqrt(len(faces))))
        self.shape = (cells, cells)
        self.cell = span / cells
        i0 = self._cell_index(lo)
        i1 = self._cell_index(hi)
        members: list[list[int]] = [[] for _ in range(cells * cells)]
        for t in range(len(faces)):
            for i in range(i0[t, 0], i1[t, 0] + 1):
                row = i * cells
                for j in range(i0[t, 1], i1[t, 1] + 1):
                    members[row + j].append(t)
        self.start = np.zeros(cells * cells + 1, dtype=np.int64)
        self.start[1:] = np.cumsum([len(m) for m in members])
        self.members = np.fromiter((t for m in members for t in m), dtype=np.int64, count=int(self.start[-1]))

    def _cell_index(self, uv: Array) -> IntArray:
        idx = np.floor((uv - self.origin) / self.cell).astype(np.int64)
        clipped: IntArray = np.clip(idx, 0, np.asarray(self.shape) - 1)
        return clipped

    def crossings(self, p: Array) -> int | None:
        """How many times the ray from ``p`` (3,) crosses the surface; None if ambiguous."""
        u, v = float(p @ self.e1), float(p @ self.e2)
        gu, gv = (u - self.origin[0]) / self.cell[0], (v - self.origin[1]) / self.cell[1]
        if not (0.0 <= gu <= self.shape[0] and 0.0 <= gv <= self.shape[1]):
            return 0  # outside every shadow: the ray meets nothing
        i, j = min(int(gu), self.shape[0] - 1), min(int(gv), self.shape[1] - 1)
        k = i * self.shape[1] + j
        cand = self.members[self.start[k]:self.start[k + 1]]
        if cand.size == 0:
            return 0
        det = self.det[cand]
        wu, wv = u - self.uv0[cand, 0], v - self.uv0[cand, 1]
        e1, e2 = self.uv1[cand], self.uv2[cand]
        flat = np.abs(det) <= self.det_eps
        safe = np.where(flat, 1.0, det)
        s = (wu * e2[:, 1] - e2[:, 0] * wv) / safe
        t = (e1[:, 0] * wv - wu * e1[:, 1]) / safe
        w = 1.0 - s - t
        inside = (s > _BARY_EPS) & (t > _BARY_EPS) & (w > _BARY_EPS) & ~flat
        on_edge = ~flat & ~inside & (s > -_BARY_EPS) & (t > -_BARY_EPS) & (w > -_BARY_EPS)
        if on_edge.any():
            return None
        if flat.any():
            # An edge-on triangle only matters if the point's shadow lies on it.
            fl = cand[flat]
            tri_uv = np.stack([self.uv0[fl], self.uv0[fl] + self.uv1[fl], self.uv0[fl] + self.uv2[fl]], axis=1)
            lo, hi = tri_uv.min(axis=1), tri_uv.max(axis=1)
            eps = self.length_eps
            if np.any((lo[:, 0] - eps <= u) & (u <= hi[:, 0] + eps) & (lo[:, 1] - eps <= v) & (v <= hi[:, 1] + eps)):
                return None
        hit = cand[inside]
        if hit.size == 0:
            return 0
        depth = np.einsum("ij,ij->i", self.normal[hit], self.a[hit] - p) / self.n_dot_d[hit]
        if np.any(np.abs(depth) <= self.length_eps):
            return None  # the point lies on the surface
        return int(np.count_nonzero(depth > 0.0))


_GRID_CELLS = 64
"""Cells of the occupancy grid along the longest side of a mesh's bounding box."""

_UNKNOWN, _OUTSIDE, _INSIDE, _MIXED = 0, 1, 2, 3


class SolidInterior:
    """Point-in-solid test for a closed (watertight) mesh, in the mesh's own frame.

    A grid over the bounding box (about 64 cells along its longest side) marks every
    cell that a triangle's bounding box touches as mixed. Any other cell lies wholly on
    one side of the surface, so the first exact ray test of a point in it settles the
    whole cell; later points there are answered from the grid. Points in mixed cells
    always get the exact test. The grid only ever caches exact answers, so the result
    never depends on the order of the queries.
    """

    def __init__(self, mesh: trimesh.Trimesh) -> None:
        self._vertices = np.asarray(mesh.vertices, dtype=np.float64)
        self._faces = np.asarray(mesh.faces, dtype=np.int64)
        self.lower = self._vertices.min(axis=0)
        self.upper = self._vertices.max(axis=0)
        self._bins: list[_RayBins] = []
        extent = np.maximum(self.upper - self.lower, 1e-9)
        self._cell = float(extent.max()) / _GRID_CELLS
        self._shape = tuple(int(n) for n in np.ceil(extent / self._cell).astype(np.int64) + 1)
        self._status = np.full(self._shape, _UNKNOWN, dtype=np.int8)
        tri = self._vertices[self._faces]
        eps = 1e-9
        lo = np.floor((tri.min(axis=1) - self.lower) / self._cell - eps).astype(np.int64)
        hi = np.floor((tri.max(axis=1) - self.lower) / self._cell + eps).astype(np.int64)
        lo = np.clip(lo, 0, np.asarray(self._shape) - 1)
        hi = np.clip(hi, 0, np.asarray(self._shape) - 1)
        for (a, b, c), (x, y, z) in zip(lo.tolist(), hi.tolist(), strict=True):
            self._status[a:x + 1, b:y + 1, c:z + 1] = _MIXED

    def _direction(self, k: int) -> _RayBins:
        while len(self._bins) <= k:
            self._bins.append(_RayBins(self._vertices, self._faces, _DIRECTIONS[len(self._bins)]))
        return self._bins[k]

    def _exact(self, p: Array) -> bool | None:
        for k in range(len(_DIRECTIONS)):
            n = self._direction(k).crossings(p)
            if n is not None:
                return n % 2 == 1
        return None

    def contains(self, p: Array) -> bool:
        """True when the point ``p`` (3,) lies inside the solid or on its surface."""
        lo, hi, cell = self.lower, self.upper, self._cell
        x, y, z = float(p[0]), float(p[1]), float(p[2])
        if not (lo[0] <= x <= hi[0] and lo[1] <= y <= hi[1] and lo[2] <= z <= hi[2]):
            return False
        idx = (min(int((x - lo[0]) / cell), self._shape[0] - 1),
               min(int((y - lo[1]) / cell), self._shape[1] - 1),
               min(int((z - lo[2]) / cell), self._shape[2] - 1))
        status = self._status[idx]
        if status == _OUTSIDE:
            return False
        if status == _INSIDE:
            return True
        inside = self._exact(np.asarray(p, dtype=np.float64))
        if inside is None:
            return True  # ambiguous along every ray: on or next to the surface
        if status == _UNKNOWN:
            self._status[idx] = _INSIDE if inside else _OUTSIDE
        return inside


@dataclass(frozen=True)
class SolidSummary:
    """What decides whether one solid can lie inside another, without placing them:
    ``volume`` (mm^3) and ``diameter`` bounds (mm) of the largest connected piece,
    and one vertex of each connected piece (k, 3) in the mesh frame."""

    volume_max: float
    volume_min: float
    diameter_min: float
    diameter_max: float
    points: Array


def summarise(mesh: trimesh.Trimesh) -> SolidSummary:
    """Volumes, diameter bounds and one representative vertex per connected piece."""
    pieces = mesh.split(only_watertight=False) if len(mesh.faces) else []
    pieces = pieces or [mesh]
    volumes = [abs(float(p.volume)) for p in pieces]
    hull_vertices = [np.asarray(p.convex_hull.vertices) for p in pieces]
    # Exact diameter of the smallest piece's vertex set (a lower bound on any piece's
    # reach) and the bounding-box diagonal of the whole (an upper bound).
    diam_min = min(_vertex_diameter(v) for v in hull_vertices)
    diam_max = float(np.linalg.norm(np.ptp(np.asarray(mesh.vertices), axis=0)))
    points = np.array([np.asarray(p.vertices)[0] for p in pieces], dtype=np.float64)
    return SolidSummary(max(volumes), min(volumes), diam_min, diam_max, points)


def _vertex_diameter(v: Array) -> float:
    if len(v) < 2:
        return 0.0
    d2 = np.sum((v[:, None, :] - v[None, :, :]) ** 2, axis=-1)
    return float(math.sqrt(d2.max()))


def may_contain(outer: SolidSummary, inner: SolidSummary) -> bool:
    """False when no connected piece of ``inner`` can fit inside ``outer``: every piece
    of ``inner`` has more volume, or a longer reach, than all of ``outer`` can hold."""
    return inner.volume_min <= outer.volume_max * (1 + 1e-9) and inner.diameter_min <= outer.diameter_max * (1 + 1e-9)


class Solid:
    """A closed mesh with its :class:`SolidSummary` and, built on first use, its
    :class:`SolidInterior`: shared by every nesting test the mesh takes part in."""

    def __init__(self, mesh: trimesh.Trimesh) -> None:
        self.mesh = mesh
        self.summary = summarise(mesh)

    @cached_property
    def interior(self) -> SolidInterior:
        """The point-in-solid test of this mesh."""
        return SolidInterior(self.mesh)


class NestingTest:
    """Does one solid lie inside another, given that their surfaces do not cross?

    ``moving`` is in its own frame and is placed by a rotation and translation (mm);
    ``static`` is in the world frame. Answers True when any connected piece of either
    lies inside the other.
    """

    def __init__(self, moving: Solid, static: Solid) -> None:
        self._moving_points = moving.summary.points
        self._static_points = static.summary.points
        self._static_interior = static.interior if may_contain(static.summary, moving.summary) else None
        self._moving_interior = moving.interior if may_contain(moving.summary, static.summary) else None

    @property
    def possible(self) -> bool:
        """False when neither solid can ever lie inside the other."""
        return self._static_interior is not None or self._moving_interior is not None

    def moving_inside(self, rotation: Array, translation: Array) -> bool:
        """True when, placed at (rotation (3, 3), translation (3,) mm), a piece of
        ``moving`` lies inside ``static``: the one way round that remains when no surface
        of ``static`` meets the moving solid."""
        if self._static_interior is not None:
            for p in self._moving_points @ rotation.T + translation:
                if self._static_interior.contains(p):
                    return True
        return False

    def nested(self, rotation: Array, translation: Array) -> bool:
        """True when, with ``moving`` placed at (rotation (3, 3), translation (3,) mm),
        a piece of one solid lies inside the other."""
        if self._static_interior is not None:
            for p in self._moving_points @ rotation.T + translation:
                if self._static_interior.contains(p):
                    return True
        if self._moving_interior is not None:
            for p in (self._static_points - translation) @ rotation:
                if self._moving_interior.contains(p):
                    return True
        return False


__all__ = ["NestingTest", "Solid", "SolidInterior", "SolidSummary", "may_contain", "summarise"]
