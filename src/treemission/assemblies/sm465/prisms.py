"""Convex collision pieces of the SM-465, for engines that collide meshes as convex hulls
(MuJoCo): prisms of the shafts, and the case in as few convex pieces as an exact cover
allows.

Shafts: the very polygons of the FCL planning model (:func:`~.geometry.planning_shaft`),
one circumscribed ``shaft_segments``-gon prism for the core and one per part. Each prism
is convex and their union is the planning mesh, so the decomposition is exact.

Case (:func:`case_collision_pieces`): the base plate and the side walls around their PTO
windows are boxes. Each end wall is cut into vertical strips (along y) at the y of every
vertex of its bearing-hole polygons (the planning mesh's inscribed ``hole_segments``-gons;
both holes are centred on y = 0 with one radius, so their vertices share those y), plus
one box on each side beyond the holes. Inside a strip each hole's edge is one straight
side below and one above, so the strip minus the holes is three convex prisms: below the
countershaft hole, between the holes, above the mainshaft hole. Their union is the
planning solid exactly. It is the fewest an exact cover can have: a convex piece holds at
most one side of a convex hole (two sides would bring the triangle between them, which is
hole), a piece touching a downward-facing side of the lower hole or an upward-facing side
of the upper one can touch no side of the other hole, and the vertical sides pair up in
the side boxes: 3 (n/2 - 1) + 2 pieces per end wall for an even n (95 for n = 64, against
2 x 64 + 8 for fans around each hole in a square frame). World frame, mm.
"""

from __future__ import annotations

import itertools

import numpy as np
import trimesh
from numpy.typing import NDArray

from ...errors import InputError
from ...mjcf.meshes import prism_mesh
from .geometry import CaseSpec, ShaftSpec, Tessellation
from .geometry.case import ConvexPiece, lid_opening, plate_boxes
from .geometry.polygons import circumscribed_polygon, inscribed_polygon

Array = NDArray[np.float64]
Rect = tuple[float, float, float, float]
"""(u0, v0, u1, v1): a rectangle in the (y, z) plane, mm."""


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


def _z_range(poly: Array, y: float) -> tuple[float, float]:
    """Lowest and highest z of the convex polygon ``poly`` ((n, 2) as (y, z)) on the
    vertical line at ``y`` (within its y range)."""
    a, b = poly, np.roll(poly, -1, axis=0)
    zs = [float(p[1]) for p in poly if abs(p[0] - y) <= 1e-9]
    for (ya, za), (yb, zb) in zip(a, b, strict=True):
        if (ya - y) * (yb - y) < 0.0:
            zs.append(float(za + (y - ya) / (yb - ya) * (zb - za)))
    return min(zs), max(zs)


def _prism_x(outline: list[tuple[float, float]], x0: float, x1: float) -> trimesh.Trimesh:
    """Convex hull of a (y, z) outline swept from x0 to x1."""
    pts = np.array([(x, y, z) for x in (x0, x1) for y, z in outline], dtype=np.float64)
    hull: trimesh.Trimesh = trimesh.convex.convex_hull(pts)
    return hull


def _box(name: str, lo: tuple[float, float, float], hi: tuple[float, float, float]) -> ConvexPiece:
    lo_a, hi_a = np.asarray(lo, dtype=np.float64), np.asarray(hi, dtype=np.float64)
    mesh = trimesh.creation.box(extents=hi_a - lo_a, transform=trimesh.transformations.translation_matrix(
        (lo_a + hi_a) / 2.0))
    return ConvexPiece(name, mesh, True)


def _end_wall(c: CaseSpec, tess: Tessellation, wall: str, x0: float, x1: float) -> list[ConvexPiece]:
    """One end wall minus its two bearing holes: the strips' prisms and the side boxes."""
    zc, zm = c.bearing_centres_z
    r, oy = c.bearing_radius, c.half_y
    base = inscribed_polygon(r, tess.hole_segments)
    counter, main = base + np.array([0.0, zc]), base + np.array([0.0, zm])
    ys = np.unique(np.round(base[:, 0], 12))
    pieces = [_box(f"{wall}_ny", (x0, -oy, c.bottom), (x1, float(ys[0]), c.top)),
              _box(f"{wall}_py", (x0, float(ys[-1]), c.bottom), (x1, oy, c.top))]
    width = max(2, len(str(len(ys) - 2)))
    for i, (ya, yb) in enumerate(itertools.pairwise(ys)):
        (ca_lo, ca_hi), (cb_lo, cb_hi) = _z_range(counter, ya), _z_range(counter, yb)
        (ma_lo, ma_hi), (mb_lo, mb_hi) = _z_range(main, ya), _z_range(main, yb)
        outlines = {
            "below": [(ya, c.bottom), (yb, c.bottom), (yb, cb_lo), (ya, ca_lo)],
            "between": [(ya, ca_hi), (yb, cb_hi), (yb, mb_lo), (ya, ma_lo)],
            "above": [(ya, ma_hi), (yb, mb_hi), (yb, c.top), (ya, c.top)],
        }
        pieces += [ConvexPiece(f"{wall}_{i:0{width}d}_{key}", _prism_x(outline, x0, x1), False)
                   for key, outline in outlines.items()]
    return pieces


def case_collision_pieces(c: CaseSpec, tess: Tessellation) -> list[ConvexPiece]:
    """The case as disjoint convex pieces whose union is the :func:`~.geometry.case_mesh`
    solid (world frame, mm): ``base``; per end wall (``end_px``, ``end_nx``) the boxes
    ``{wall}_ny`` and ``{wall}_py`` and the strips' prisms ``{wall}_{i}_below``,
    ``_between`` and ``_above``; ``side_ny_front``, ``_rear``, ``_sill``, ``_lintel`` and
    the same for ``side_py``; with a lid ``lid_nx``, ``lid_px``, ``lid_ny``, ``lid_py``.
    Raises :class:`InputError` when the holes do not fit between each other and the
    wall's edges."""
    zc, zm = c.bearing_centres_z
    r = c.bearing_radius
    if not (r < c.half_y and c.bottom < zc - r and zc + r < zm - r and zm + r < c.top):
        raise InputError(f"{r:g} mm bearing holes at z = {zc:g} and {zm:g} mm do not fit in the end wall "
                         f"(y -{c.half_y:g}..{c.half_y:g}, z {c.bottom:g}..{c.top:g} mm) apart from each other")
    plates = plate_boxes(c)
    pieces = [_box("base", *plates["base"])]
    pieces += _end_wall(c, tess, "end_px", c.inner_half_x, c.outer_half_x)
    pieces += _end_wall(c, tess, "end_nx", -c.outer_half_x, -c.inner_half_x)
    (wx0, wx1), (wz0, wz1) = c.pto_x, c.pto_z
    for wall in ("side_ny", "side_py"):
        (x0, y0, z0), (x1, y1, z1) = plates[wall]
        pieces += [_box(f"{wall}_front", (x0, y0, z0), (wx0, y1, z1)),
                   _box(f"{wall}_rear", (wx1, y0, z0), (x1, y1, z1)),
                   _box(f"{wall}_sill", (wx0, y0, z0), (wx1, y1, wz0)),
                   _box(f"{wall}_lintel", (wx0, y0, wz1), (wx1, y1, z1))]
    if c.lid:
        (lx0, ly0, lz0), (lx1, ly1, lz1) = plates["lid"]
        (ax0, ay0, _), (ax1, ay1, _) = lid_opening(c)
        pieces += [_box("lid_nx", (lx0, ly0, lz0), (ax0, ly1, lz1)),
                   _box("lid_px", (ax1, ly0, lz0), (lx1, ly1, lz1)),
                   _box("lid_ny", (ax0, ly0, lz0), (ax1, ay0, lz1)),
                   _box("lid_py", (ax0, ay1, lz0), (ax1, ly1, lz1))]
    return pieces


__all__ = ["case_collision_pieces", "shaft_collision_prisms"]
