"""Meshes for the MJCF model: convex collision prisms of the shafts, and STL bytes.

The collision prisms are the very polygons of the FCL planning model
(:func:`treemission.geometry.planning_shaft`): one circumscribed ``shaft_segments``-gon
prism for the core and one per part. MuJoCo collides each mesh as its convex hull, and
each prism is convex, so their union is the planning mesh. Shaft frame, mm.
"""

from __future__ import annotations

import numpy as np
import trimesh

from ..geometry import ShaftSpec, Tessellation
from ..geometry.polygons import Array, circumscribed_polygon
from ..units import mm_to_m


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


def shaft_collision_prisms(shaft: ShaftSpec, tess: Tessellation) -> list[tuple[str, trimesh.Trimesh]]:
    """``[("core", mesh), (part.name, mesh), ...]``: convex prisms in the shaft frame, mm.

    Same polygons and axial extents as the planning mesh, whose solid is their union.
    """
    n = tess.shaft_segments
    half = shaft.half_length
    pieces = [("core", prism_mesh(circumscribed_polygon(shaft.core_radius, n), -half, shaft.length - half))]
    for part in shaft.parts:
        poly = circumscribed_polygon(part.radius, n)
        pieces.append((part.name, prism_mesh(poly, part.start - half, part.end - half)))
    return pieces


def stl_bytes(mesh_mm: trimesh.Trimesh) -> bytes:
    """Binary STL of a mesh given in mm, written in metres (deterministic bytes)."""
    metres = trimesh.Trimesh(vertices=mm_to_m(mesh_mm.vertices), faces=mesh_mm.faces, process=False)
    data = metres.export(file_type="stl")  # typed as dict | bytes | str: binary STL is bytes
    if not isinstance(data, bytes):
        raise TypeError(f"trimesh exported STL as {type(data).__name__}, not bytes")
    return data
