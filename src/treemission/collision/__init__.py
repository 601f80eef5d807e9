"""Collision checking of an assembly's moving part: FCL models built once, pose checks,
certified motion checks (margin and containment)."""

from __future__ import annotations

from .checker import (
    MIN_RESOLUTION_FRACTION,
    AssemblyChecker,
    CheckCounters,
    CollisionSettings,
    bisection_order,
    check_resolution,
    max_resolution,
    min_resolution,
)
from .world import FLOOR, floor_slab, obstacle_meshes

__all__ = ["FLOOR", "MIN_RESOLUTION_FRACTION", "AssemblyChecker", "CheckCounters", "CollisionSettings",
           "bisection_order", "check_resolution", "floor_slab", "max_resolution", "min_resolution", "obstacle_meshes"]
