"""A part with an axis of symmetry bounded by a stack of coaxial cylinders.

:func:`enclosing_stack` derives the stack from the part's mesh: every triangle lies
between its lowest and highest vertex along the axis and, being convex, no farther from
the axis than its farthest vertex, so each slab between two consecutive vertex heights
gets the largest such radius of the triangles spanning it (a flat triangle, at one
height, widens the wider slab next to it). The stack therefore encloses every point of
the mesh and, the mesh being closed, the solid it bounds. Lengths in mm.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import trimesh
from numpy.typing import NDArray

from ..geometry.solids import MeshSolid

Array = NDArray[np.float64]

@dataclass(frozen=True)
class CylinderStack:
    """Coaxial cylinders along a part's axis (through the part frame's origin):
    cylinder i spans ``z0[i]``..``z1[i]`` (mm, along ``axis``) with radius
    ``radius[i]`` (mm). Each array is (k,)."""

    axis: Array
    z0: Array
    z1: Array
    radius: Array
    inner: Array
    """(k,): a radius (mm) within which the open slab ``z0[i] < z < z1[i]`` lies wholly
    inside the solid, or -1 where the axis leaves the solid there."""

    def grown(self, margin: float) -> CylinderStack:
        """The stack grown by ``margin`` mm in radius and at both ends: it encloses every
        point within ``margin`` of this one (and the inner radii grow alike: every point
        within them is within ``margin`` of the solid)."""
        inner = np.where(self.inner >= 0.0, self.inner + margin, -1.0)
        return CylinderStack(self.axis, self.z0 - margin, self.z1 + margin, self.radius + margin, inner)


def enclosing_stack(mesh: trimesh.Trimesh, axis: Array, solid: MeshSolid | None = None) -> CylinderStack:
    """The fewest slabs of a stack of coaxial cylinders about ``axis`` (3,) (through the
    origin) that encloses every point of ``mesh`` (see the module docstring). Adjacent
    slabs of the same radius are merged."""
    axis = np.asarray(axis, dtype=np.float64)
    axis = axis / np.linalg.norm(axis)
    v = np.asarray(mesh.vertices, dtype=np.float64)
    z = v @ axis
    r = np.linalg.norm(v - z[:, None] * axis, axis=1)
    faces = np.asarray(mesh.faces, dtype=np.int64)
    fz, fr = z[faces], r[faces].max(axis=1)
    lo, hi = fz.min(axis=1), fz.max(axis=1)
    levels = np.unique(z)
    if len(levels) == 1:
        levels = np.array([levels[0], levels[0]])
    radius = np.zeros(len(levels) - 1)
    # A triangle spanning heights lo..hi covers the slabs between those levels.
    first = np.searchsorted(levels, lo, side="left")
    last = np.searchsorted(levels, hi, side="left")
    for f in np.flatnonzero(last > first):
        radius[first[f]:last[f]] = np.maximum(radius[first[f]:last[f]], fr[f])
    # A flat triangle (at one level) is covered by the wider slab next to its level.
    for f in np.flatnonzero(last == first):
        i = int(first[f])
        below, above = i - 1, i
        j = below if above >= len(radius) or (below >= 0 and radius[below] >= radius[above]) else above
        radius[j] = max(radius[j], fr[f])
    inner = _inner_radii(solid or MeshSolid.from_mesh(mesh), axis, v, z, faces, lo, hi, levels)
    keep = [0]
    for i in range(1, len(radius)):
        if radius[i] != radius[keep[-1]] or inner[i] != inner[keep[-1]]:
            keep.append(i)
    z0 = levels[keep]
    z1 = np.append(levels[keep[1:]], levels[-1])
    return CylinderStack(axis, z0, z1, radius[keep], inner[keep])


def _inner_radii(solid: MeshSolid, axis: Array, v: Array, z: Array, faces: NDArray[np.int64], lo: Array,
                 hi: Array, levels: Array) -> Array:
    """Per slab between consecutive levels: the least distance from the axis of any
    triangle reaching into the open slab, when the axis there lies inside the solid
    (then the disc of that radius does too); else -1."""
    helper = np.array([1.0, 0.0, 0.0]) if abs(axis[0]) < 0.9 else np.array([0.0, 1.0, 0.0])
    e1 = np.cross(axis, helper)
    e1 /= np.linalg.norm(e1)
    e2 = np.cross(axis, e1)
    uv = np.stack([v @ e1, v @ e2], axis=1)[faces]  # (m, 3, 2)
    dist = np.full(len(faces), np.inf)
    for i in range(3):
        a, b = uv[:, i], uv[:, (i + 1) % 3]
        e = b - a
        ll = np.maximum(np.einsum("ij,ij->i", e, e), 1e-300)
        t = np.clip(-np.einsum("ij,ij->i", a, e) / ll, 0.0, 1.0)
        dist = np.minimum(dist, np.linalg.norm(a + t[:, None] * e, axis=1))
    cross = [uv[:, i, 0] * uv[:, (i + 1) % 3, 1] - uv[:, i, 1] * uv[:, (i + 1) % 3, 0] for i in range(3)]
    inside = (np.all(np.stack(cross) >= 0, axis=0) | np.all(np.stack(cross) <= 0, axis=0))
    dist[inside] = 0.0
    inner = np.full(len(levels) - 1, -1.0)
    for k in range(len(levels) - 1):
        a, b = levels[k], levels[k + 1]
        if not b > a or not solid.contains((axis * (0.5 * (a + b)))[None, :])[0]:
            continue
        reach = (lo < b) & (hi > a)
        inner[k] = float(dist[reach].min()) if reach.any() else -1.0
    return inner


__all__ = ["CylinderStack", "enclosing_stack"]
