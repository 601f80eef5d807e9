"""The obstacles of an assembly in the world frame, the floor included, as meshes.

MuJoCo's floor is an infinite plane; the planner's is a slab whose top face is that
plane and which reaches, to every side and below, farther than any point of the moving
part can go inside the working volume. So both engines see the same obstacle wherever
the part can be. Lengths in mm.
"""

from __future__ import annotations

import numpy as np
import trimesh

from ..model.assembly import Assembly, Placement

FLOOR = "floor"
"""The floor's name among the obstacles (and of MuJoCo's floor geom)."""


def placed(mesh: trimesh.Trimesh, placement: Placement) -> trimesh.Trimesh:
    """A copy of a part-frame mesh moved to ``placement`` (world frame)."""
    tf = np.eye(4)
    tf[:3, :3] = placement.rotation()
    tf[:3, 3] = placement.position
    moved: trimesh.Trimesh = mesh.copy().apply_transform(tf)
    return moved


def floor_slab(assembly: Assembly) -> trimesh.Trimesh | None:
    """The floor as a box whose top face is the floor plane, or None without a floor.

    It reaches past the working volume by the part's reach plus 100 mm to every side,
    and as deep below the plane as the volume's height plus twice the reach.
    """
    if assembly.floor is None:
        return None
    lo, hi = np.asarray(assembly.volume.lower), np.asarray(assembly.volume.upper)
    pad = assembly.moving.reach + 100.0
    xy_lo, xy_hi = lo[:2] - pad, hi[:2] + pad
    top = assembly.floor.height
    depth = float(hi[2] - lo[2]) + 2.0 * pad
    extents = (*(xy_hi - xy_lo), depth)
    centre = (*((xy_lo + xy_hi) / 2.0), top - depth / 2.0)
    slab: trimesh.Trimesh = trimesh.creation.box(extents=extents,
                                                 transform=trimesh.transformations.translation_matrix(centre))
    return slab


def obstacle_meshes(assembly: Assembly) -> dict[str, trimesh.Trimesh]:
    """Every obstacle's collision mesh in the world frame, by name; the floor last."""
    meshes = {part.name: placed(part.collision, part.placement) for part in assembly.static}
    slab = floor_slab(assembly)
    if slab is not None:
        meshes[FLOOR] = slab
    return meshes


__all__ = ["FLOOR", "floor_slab", "obstacle_meshes", "placed"]
