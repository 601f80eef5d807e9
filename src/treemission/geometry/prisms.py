"""Closed convex prisms over polygons (mm)."""

from __future__ import annotations

import numpy as np
import trimesh
from numpy.typing import NDArray

Array = NDArray[np.float64]


def prism_mesh(polygon: Array, z0: float, z1: float) -> trimesh.Trimesh:
    """Closed prism over a convex CCW polygon (n, 2) from z0 to z1 (mm), outward faces.

    Vertices 0..n-1 are the bottom ring, n..2n-1 the top ring; caps are fans.
    """
    n = polygon.shape[0]
    ring = np.arange(n)
    nxt = (ring + 1) % n
    verts = np.vstack([np.column_stack([polygon, np.full(n, z0)]),
                       np.column_stack([polygon, np.full(n, z1)])])
    fan = ring[1:-1]
    bottom = np.column_stack([np.zeros(n - 2, dtype=np.int64), fan + 1, fan])
    top = np.column_stack([np.full(n - 2, n), n + fan, n + fan + 1])
    sides = np.vstack([np.column_stack([ring, nxt, n + nxt]), np.column_stack([ring, n + nxt, n + ring])])
    return trimesh.Trimesh(vertices=verts, faces=np.vstack([bottom, top, sides]), process=False)


__all__ = ["prism_mesh"]
