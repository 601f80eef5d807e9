"""Small solid-modelling helpers on top of manifold3d, and conversion to trimesh."""

from __future__ import annotations

import manifold3d as mf
import numpy as np
import trimesh

from .polygons import Array


def prism(polygon: Array, z0: float, z1: float, twist_deg: float = 0.0, divisions: int = 0) -> mf.Manifold:
    """Extrude a CCW ``(n, 2)`` polygon along +z from ``z0`` to ``z1`` (mm).

    ``twist_deg`` turns the top section relative to the bottom (helical gears), with
    ``divisions`` intermediate sections.
    """
    section = mf.CrossSection([np.ascontiguousarray(polygon, dtype=np.float64)])
    solid = mf.Manifold.extrude(section, z1 - z0, divisions, twist_deg)
    return solid.translate((0.0, 0.0, z0))


def revolved(profile: Array, segments: int) -> mf.Manifold:
    """Revolve a (radial, axial) profile about the z axis with ``segments`` sides."""
    section = mf.CrossSection([np.ascontiguousarray(profile, dtype=np.float64)])
    return mf.Manifold.revolve(section, segments)


def box(lo: tuple[float, float, float], hi: tuple[float, float, float]) -> mf.Manifold:
    """Axis-aligned box from corner ``lo`` to corner ``hi`` (mm)."""
    size = tuple(h - lo_ for lo_, h in zip(lo, hi, strict=True))
    return mf.Manifold.cube(size).translate(lo)


def union(solids: list[mf.Manifold]) -> mf.Manifold:
    """Boolean union of several solids."""
    return mf.Manifold.batch_boolean(solids, mf.OpType.Add)


def to_trimesh(solid: mf.Manifold) -> trimesh.Trimesh:
    """Convert a manifold solid to a watertight :class:`trimesh.Trimesh` (mm)."""
    mesh = solid.to_mesh64()
    verts = np.asarray(mesh.vert_properties, dtype=np.float64)[:, :3]
    faces = np.asarray(mesh.tri_verts, dtype=np.int64)
    return trimesh.Trimesh(vertices=verts, faces=faces, process=False)
