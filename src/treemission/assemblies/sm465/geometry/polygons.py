"""2-D profiles: conservative regular polygons and tooth outlines.

Every function returns an ``(n, 2)`` float array of counter-clockwise vertices in mm.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

Array = NDArray[np.float64]


def _ring(radii: Array, phase: float = 0.0) -> Array:
    """Vertices at ``radii[k]`` and angle ``phase + 2 pi k / n``; shape (n, 2)."""
    n = radii.shape[0]
    ang = phase + 2.0 * np.pi * np.arange(n) / n
    return np.column_stack([radii * np.cos(ang), radii * np.sin(ang)])


def circumscribed_polygon(radius: float, segments: int) -> Array:
    """Regular ``segments``-gon whose edges touch the circle of ``radius`` from outside.

    Every point of the true disc lies inside it (the vertex radius is r / cos(pi/n)).
    """
    r_vertex = radius / np.cos(np.pi / segments)
    return _ring(np.full(segments, r_vertex), phase=np.pi / segments)


def inscribed_polygon(radius: float, segments: int) -> Array:
    """Regular ``segments``-gon with its vertices on the circle of ``radius``.

    It lies inside the true disc: used for holes, so the hole in the mesh is never
    larger than the real hole.
    """
    return _ring(np.full(segments, float(radius)), phase=np.pi / segments)


def gear_profile(radius: float, teeth: int) -> Array:
    """Tooth outline of a gear: 4 vertices per tooth at radii 0.9r, r, r, 0.9r."""
    cycle = np.array([0.9, 1.0, 1.0, 0.9]) * radius
    return _ring(np.tile(cycle, teeth))


def synchro_profile(radius: float, teeth: int) -> Array:
    """Tooth outline of a synchroniser ring: 4 vertices per tooth at r, 0.95r, 0.95r, r."""
    cycle = np.array([1.0, 0.95, 0.95, 1.0]) * radius
    return _ring(np.tile(cycle, teeth))


def collar_profile(radius: float, start: float, end: float) -> Array:
    """Half cross-section (radial, axial) of a shift collar, for revolving about the axis.

    Cone 0.9r -> r over the first 35 % of the width, a waist of 0.8r over the middle
    30 %, cone r -> 0.9r over the last 35 %. Axial values are in mm from ``start`` to
    ``end``; the profile is closed along the axis (radial 0).
    """
    w = end - start
    a, b = start + 0.35 * w, start + 0.65 * w
    pts = [
        (0.0, start),
        (0.9 * radius, start),
        (radius, a),
        (0.8 * radius, a),
        (0.8 * radius, b),
        (radius, b),
        (0.9 * radius, end),
        (0.0, end),
    ]
    return np.asarray(pts, dtype=np.float64)
