"""The case: as one boolean-built mesh, and as disjoint convex pieces.

:func:`case_mesh` builds the five plates and cuts the bearing holes (inscribed
polygons) and the PTO windows with manifold3d, and adds the lid with its opening when
the case has one; FCL collides against it. :func:`case_pieces` splits the same solid
into convex pieces built from the same parameters (a fan of prisms around each
inscribed hole polygon, plus boxes), for physics engines that collide meshes as convex
hulls. The two describe one solid; the tests compare them. All lengths mm, world frame.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import trimesh

from ....errors import InputError
from .polygons import Array, inscribed_polygon
from .solids import box, prism, to_trimesh, union
from .spec import CaseSpec, Tessellation

Box3 = tuple[tuple[float, float, float], tuple[float, float, float]]


@dataclass(frozen=True)
class ConvexPiece:
    """One convex piece of the case: a name and its closed convex mesh (mm, world)."""

    name: str
    mesh: trimesh.Trimesh
    is_box: bool

    @property
    def box_bounds(self) -> Box3:
        """``(lo, hi)`` corners; meaningful for box pieces."""
        lo, hi = self.mesh.bounds
        return ((float(lo[0]), float(lo[1]), float(lo[2])), (float(hi[0]), float(hi[1]), float(hi[2])))


PLATE_LABELS = {
    "base": "base plate",
    "end_px": "end wall +x",
    "end_nx": "end wall -x",
    "side_ny": "side wall -y",
    "side_py": "side wall +y",
    "lid": "lid",
}
"""Readable names of the plates, keyed as in :func:`plate_boxes`."""


def plate_boxes(c: CaseSpec) -> dict[str, Box3]:
    """The five plates, and the lid when the case has one, as ``(lo, hi)`` boxes (mm),
    before any holes are cut."""
    ix, ox, iy, oy = c.inner_half_x, c.outer_half_x, c.inner_half_y, c.half_y
    boxes = {
        "base": ((-ix, -oy, c.bottom), (ix, oy, c.base_top)),
        "end_px": ((ix, -oy, c.bottom), (ox, oy, c.top)),
        "end_nx": ((-ox, -oy, c.bottom), (-ix, oy, c.top)),
        "side_ny": ((-ix, -oy, c.base_top), (ix, -iy, c.top)),
        "side_py": ((-ix, iy, c.base_top), (ix, oy, c.top)),
    }
    if c.lid:
        boxes["lid"] = ((-ox, -oy, c.top), (ox, oy, c.lid_top))
    return boxes


def lid_opening(c: CaseSpec) -> Box3:
    """The lid's centred rectangular opening as a ``(lo, hi)`` box through the lid (mm).

    Raises :class:`InputError` when the case has no lid, or when the opening does not
    leave a rim of lid on every side."""
    if not c.lid:
        raise InputError("the case has no lid")
    ax, ay = c.lid_opening[0] / 2.0, c.lid_opening[1] / 2.0
    if not (0 < ax < c.outer_half_x and 0 < ay < c.half_y and c.lid_thickness > 0):
        raise InputError(f"the lid opening {c.lid_opening[0]:g} x {c.lid_opening[1]:g} mm must fit inside the "
                         f"{2 * c.outer_half_x:g} x {2 * c.half_y:g} mm lid, and the lid needs a thickness above 0")
    return ((-ax, -ay, c.top), (ax, ay, c.lid_top))


def _lid_frame(c: CaseSpec) -> dict[str, Box3]:
    """The lid minus its opening as four disjoint boxes: the ends in x, as wide as the
    lid, and the two strips between them beside the opening."""
    (x0, y0, z0), (x1, y1, z1) = plate_boxes(c)["lid"]
    (ax0, ay0, _), (ax1, ay1, _) = lid_opening(c)
    return {
        "nx": ((x0, y0, z0), (ax0, y1, z1)),
        "px": ((ax1, y0, z0), (x1, y1, z1)),
        "ny": ((ax0, y0, z0), (ax1, ay0, z1)),
        "py": ((ax0, ay1, z0), (ax1, y1, z1)),
    }


def _hole_polygon(c: CaseSpec, tess: Tessellation, z_centre: float) -> Array:
    """Bearing hole outline in the (y, z) plane, inscribed in the true circle; (n, 2)."""
    outline: Array = inscribed_polygon(c.bearing_radius, tess.hole_segments) + np.array([0.0, z_centre])
    return outline


def case_mesh(c: CaseSpec, tess: Tessellation) -> trimesh.Trimesh:
    """The case as one watertight mesh: plates minus bearing holes minus PTO windows,
    plus the lid minus its opening when the case has one."""
    plates = union([box(lo, hi) for key, (lo, hi) in plate_boxes(c).items() if key != "lid"])
    ox = c.outer_half_x + 1.0
    cutters = []
    for zc in c.bearing_centres_z:
        # prism() extrudes along z; map local (u, v, w) -> world (w, u, v) so the hole
        # polygon lies in (y, z) and the extrusion runs along x.
        hole = prism(_hole_polygon(c, tess, zc), -ox, ox)
        cutters.append(hole.transform(_ZXY))
    wy = c.half_y + 1.0  # one window cutter goes through both side walls
    (x0, x1), (z0, z1) = c.pto_x, c.pto_z
    cutters.append(box((x0, -wy, z0), (x1, wy, z1)))
    solid = plates - union(cutters)
    if c.lid:
        # the lid is cut on its own, so an opening wider than the interior leaves the
        # walls below it whole
        (lx0, ly0, lz0), (lx1, ly1, lz1) = lid_opening(c)
        opening = box((lx0, ly0, lz0 - 1.0), (lx1, ly1, lz1 + 1.0))
        solid = solid + (box(*plate_boxes(c)["lid"]) - opening)
    return to_trimesh(solid)


# Row-major 3x4 affine: world = M @ [u, v, w, 1]; sends local (u, v, w) to (w, u, v).
_ZXY = np.array([[0.0, 0.0, 1.0, 0.0], [1.0, 0.0, 0.0, 0.0], [0.0, 1.0, 0.0, 0.0]])


def _fan_pieces(poly: Array, square: tuple[float, float, float, float]) -> list[Array]:
    """Split ``square`` minus the convex polygon ``poly`` (inside it) into convex parts.

    ``square`` is (u0, v0, u1, v1). Piece k is the square cut by the two rays from the
    polygon's centroid through vertices k and k+1, beyond edge k: convex as the
    intersection of a wedge, the square and a half-plane. Returns (m, 2) outlines.
    """
    u0, v0, u1, v1 = square
    centre = poly.mean(axis=0)
    corners = np.array([[u0, v0], [u1, v0], [u1, v1], [u0, v1]])
    corner_ang = np.arctan2(corners[:, 1] - centre[1], corners[:, 0] - centre[0])
    n = poly.shape[0]
    vert_ang = np.arctan2(poly[:, 1] - centre[1], poly[:, 0] - centre[0])
    pieces = []
    for k in range(n):
        a, b = poly[k], poly[(k + 1) % n]
        pa, pb = _ray_to_box(centre, a, square), _ray_to_box(centre, b, square)
        lo, span = vert_ang[k], (vert_ang[(k + 1) % n] - vert_ang[k]) % (2 * np.pi)
        inside = ((corner_ang - lo) % (2 * np.pi)) < span
        pieces.append(np.vstack([a, b, pb, pa, corners[inside]]))
    return pieces


def _ray_to_box(centre: Array, through: Array, square: tuple[float, float, float, float]) -> Array:
    """Where the ray from ``centre`` through ``through`` leaves the square."""
    u0, v0, u1, v1 = square
    d = through - centre
    ts = []
    for lo, hi, o, dd in ((u0, u1, centre[0], d[0]), (v0, v1, centre[1], d[1])):
        if dd > 0:
            ts.append((hi - o) / dd)
        elif dd < 0:
            ts.append((lo - o) / dd)
    point: Array = centre + min(ts) * d
    return point


def _extrude_x(outline: Array, x0: float, x1: float) -> trimesh.Trimesh:
    """Convex hull of a (y, z) outline swept from x0 to x1."""
    m = outline.shape[0]
    pts = np.vstack([
        np.column_stack([np.full(m, x0), outline]),
        np.column_stack([np.full(m, x1), outline]),
    ])
    hull: trimesh.Trimesh = trimesh.convex.convex_hull(pts)
    return hull


def _box_mesh(lo: tuple[float, float, float], hi: tuple[float, float, float]) -> trimesh.Trimesh:
    lo_a, hi_a = np.asarray(lo), np.asarray(hi)
    centre = trimesh.transformations.translation_matrix((lo_a + hi_a) / 2)
    mesh: trimesh.Trimesh = trimesh.creation.box(extents=hi_a - lo_a, transform=centre)
    return mesh


def case_pieces(c: CaseSpec, tess: Tessellation) -> list[ConvexPiece]:
    """The case as disjoint convex pieces covering exactly the :func:`case_mesh` solid."""
    plates = plate_boxes(c)
    pieces = [ConvexPiece("base", _box_mesh(*plates["base"]), True)]
    # End walls: a square around each bearing hole, split into a fan; boxes around them.
    zc, zm = c.bearing_centres_z
    half = (zm - zc) / 2.0  # the two squares meet halfway between the holes
    squares = [(-half, zc - half, half, zc + half), (-half, zm - half, half, zm + half)]
    if half < c.bearing_radius or zc - half < c.bottom or zm + half > c.top:
        raise InputError("bearing holes too close to each other or to the wall edge")
    polys = [_hole_polygon(c, tess, z) for z in (zc, zm)]
    walls = (("end_px", (c.inner_half_x, c.outer_half_x)), ("end_nx", (-c.outer_half_x, -c.inner_half_x)))
    for wall, (x0, x1) in walls:
        for hole, poly, sq in zip(("counter", "main"), polys, squares, strict=True):
            for k, outline in enumerate(_fan_pieces(poly, sq)):
                pieces.append(ConvexPiece(f"{wall}_{hole}_{k:02d}", _extrude_x(outline, x0, x1), False))
        oy = c.half_y
        frame = {
            "ny": ((x0, -oy, c.bottom), (x1, -half, c.top)),
            "py": ((x0, half, c.bottom), (x1, oy, c.top)),
            "low": ((x0, -half, c.bottom), (x1, half, zc - half)),
            "high": ((x0, -half, zm + half), (x1, half, c.top)),
        }
        pieces += [ConvexPiece(f"{wall}_{k}", _box_mesh(*b), True) for k, b in frame.items()]
    # Side walls: four boxes around the PTO window.
    (wx0, wx1), (wz0, wz1) = c.pto_x, c.pto_z
    for wall in ("side_ny", "side_py"):
        (x0, y0, z0), (x1, y1, z1) = plates[wall]
        frame = {
            "front": ((x0, y0, z0), (wx0, y1, z1)),
            "rear": ((wx1, y0, z0), (x1, y1, z1)),
            "sill": ((wx0, y0, z0), (wx1, y1, wz0)),
            "lintel": ((wx0, y0, wz1), (wx1, y1, z1)),
        }
        pieces += [ConvexPiece(f"{wall}_{k}", _box_mesh(*b), True) for k, b in frame.items()]
    if c.lid:
        pieces += [ConvexPiece(f"lid_{k}", _box_mesh(*b), True) for k, b in _lid_frame(c).items()]
    return pieces
