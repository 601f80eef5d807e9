"""The solid a part sweeps when it spins about its axis, as a mesh that encloses it.

A part planned in R^3 x S^2 has no roll in its state: between two states it may turn
about its own axis by any amount. So the planner must move what the part sweeps when it
spins: its solid of revolution. :func:`revolution_hull` builds a closed mesh that holds
it: for each slab between two consecutive heights of the part's vertices along the axis,
a prism over a regular polygon circumscribing the largest distance from the axis of any
triangle reaching into the slab (the bound of :func:`treemission.collision.cylinders`:
a triangle lies no farther from the axis than its farthest vertex). Every prism is
convex, and their union is the hull, so they are its exact convex pieces. Lengths mm;
the axis is the part frame's +z through its origin.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import trimesh
from numpy.typing import NDArray

from .prisms import prism_mesh

Array = NDArray[np.float64]

SIDES = 64
"""Sides of the polygons: the hull lies at most r (1 / cos(pi / 64) - 1), 0.12 % of the
radius, beyond the solid of revolution."""


@dataclass(frozen=True)
class RevolutionHull:
    """The hull (a closed mesh of stacked prisms), its prisms one by one, and ``growth``
    (mm): a bound on how far out from the part's surface, radially, the hull reaches
    (per slab the hull's radius less the least distance from the axis of any triangle
    reaching into the slab): what spinning costs the part in room."""

    mesh: trimesh.Trimesh
    prisms: tuple[trimesh.Trimesh, ...]
    growth: float


def _slabs(vertices: Array, faces: NDArray[np.int64]) -> tuple[Array, Array]:
    """Heights (k + 1,) and outer radii (k,) of the slabs between consecutive vertex
    heights; adjacent slabs of one radius merged."""
    z = vertices[:, 2]
    r = np.hypot(vertices[:, 0], vertices[:, 1])
    levels = np.unique(z)
    if len(levels) < 2:
        raise ValueError("a part with an axis needs height along it")
    fz, fr = z[faces], r[faces].max(axis=1)
    lo, hi = fz.min(axis=1), fz.max(axis=1)
    radius = np.zeros(len(levels) - 1)
    first = np.searchsorted(levels, lo, side="left")
    last = np.searchsorted(levels, hi, side="left")
    for f in np.flatnonzero(last > first):
        radius[first[f]:last[f]] = np.maximum(radius[first[f]:last[f]], fr[f])
    for f in np.flatnonzero(last == first):  # a flat triangle widens the wider slab next to it
        i = int(first[f])
        j = i - 1 if i >= len(radius) or (i > 0 and radius[i - 1] >= radius[i]) else i
        radius[j] = max(radius[j], fr[f])
    keep = [0] + [i for i in range(1, len(radius)) if radius[i] != radius[i - 1]]
    return np.append(levels[keep], levels[-1]), radius[keep]


def _axis_distances(vertices: Array, faces: NDArray[np.int64]) -> Array:
    """Per triangle (m,): its least distance from the z axis (its projection on the
    x-y plane against the origin: 0 when it covers it)."""
    uv = vertices[:, :2][faces]  # (m, 3, 2)
    dist = np.full(len(faces), np.inf)
    for i in range(3):
        a, b = uv[:, i], uv[:, (i + 1) % 3]
        e = b - a
        t = np.clip(-np.einsum("ij,ij->i", a, e) / np.maximum(np.einsum("ij,ij->i", e, e), 1e-300), 0.0, 1.0)
        dist = np.minimum(dist, np.linalg.norm(a + t[:, None] * e, axis=1))
    cross = np.stack([uv[:, i, 0] * uv[:, (i + 1) % 3, 1] - uv[:, i, 1] * uv[:, (i + 1) % 3, 0] for i in range(3)])
    dist[np.all(cross >= 0, axis=0) | np.all(cross <= 0, axis=0)] = 0.0
    return dist


def revolution_hull(mesh: trimesh.Trimesh, sides: int = SIDES) -> RevolutionHull:
    """The :class:`RevolutionHull` of ``mesh`` about its +z axis (see the module
    docstring)."""
    vertices = np.asarray(mesh.vertices, dtype=np.float64)
    faces = np.asarray(mesh.faces, dtype=np.int64)
    heights, radii = _slabs(vertices, faces)
    circumscribe = 1.0 / math.cos(math.pi / sides)
    angles = (np.arange(sides) + 0.5) * 2.0 * math.pi / sides
    unit = np.column_stack([np.cos(angles), np.sin(angles)]) * circumscribe
    prisms = tuple(prism_mesh(unit * max(r, 1e-9), float(z0), float(z1))
                   for z0, z1, r in zip(heights[:-1], heights[1:], radii, strict=True))
    hull = trimesh.Trimesh(np.vstack([q.vertices for q in prisms]),
                           np.vstack([q.faces + 2 * sides * k for k, q in enumerate(prisms)]), process=False)
    near = _axis_distances(vertices, faces)
    fz = vertices[faces][:, :, 2]
    growth = 0.0
    for z0, z1, r in zip(heights[:-1], heights[1:], radii, strict=True):
        inside = (fz.min(axis=1) < z1) & (fz.max(axis=1) > z0)
        if inside.any():
            growth = max(growth, r * circumscribe - float(near[inside].min()))
    return RevolutionHull(mesh=hull, prisms=prisms, growth=growth)


__all__ = ["SIDES", "RevolutionHull", "revolution_hull"]
