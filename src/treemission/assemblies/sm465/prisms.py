"""Convex collision pieces of the SM-465's shafts, for engines that collide meshes as
convex hulls (MuJoCo): the very polygons of the FCL planning model
(:func:`~.geometry.planning_shaft`), one circumscribed ``shaft_segments``-gon prism for the
core and one per part. Each prism is convex and their union is the planning mesh, so the
decomposition is exact. The case's pieces are :func:`~.geometry.case_pieces`. Shaft
frame, mm.
"""

from __future__ import annotations

import trimesh

from ...geometry.prisms import prism_mesh
from .geometry import ShaftSpec, Tessellation
from .geometry.polygons import circumscribed_polygon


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


__all__ = ["shaft_collision_prisms"]
