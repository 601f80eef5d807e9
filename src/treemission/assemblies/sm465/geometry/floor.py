"""The floor under the case, as a solid slab the collision checker can test against.

MuJoCo's floor is an infinite plane; the planner's is a slab whose top face is the same
plane and which reaches far beyond anywhere the moving part can go, so both engines see
the same obstacle wherever the part can be. Lengths in mm.
"""

from __future__ import annotations

import trimesh

FLOOR_HALF_EXTENT = 5000.0
"""mm the floor slab reaches from the origin in +-x and +-y."""

FLOOR_DEPTH = 1000.0
"""mm the floor slab reaches below its top face."""


def floor_slab(top_z: float, half_extent: float = FLOOR_HALF_EXTENT, depth: float = FLOOR_DEPTH) -> trimesh.Trimesh:
    """A box with its top face at ``top_z``: x, y in [-half_extent, half_extent], z in
    [top_z - depth, top_z] (mm, world frame)."""
    centre = trimesh.transformations.translation_matrix((0.0, 0.0, top_z - depth / 2.0))
    slab: trimesh.Trimesh = trimesh.creation.box(extents=(2 * half_extent, 2 * half_extent, depth), transform=centre)
    return slab
