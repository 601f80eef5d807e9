"""The case: as one boolean-built mesh, and as boxes.

:func:`case_mesh` builds the five plates and cuts the bearing holes (inscribed
polygons) and the PTO windows with manifold3d, and adds the lid with its opening when
the case has one; FCL collides against it. :func:`case_pieces` covers the same solid
with boxes built from the same parameters (a ring of turned boxes around each inscribed
hole polygon, plus axis-aligned boxes), for physics engines that collide meshes as
convex hulls and boxes as primitives (MuJoCo, MJX). The two describe one solid; the
tests compare them. All lengths mm, world frame.
"""

from __future__ import annotations

from collections.abc import Callable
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


@dataclass(frozen=True)
class RingBox:
    """One box of a bearing hole's ring, in the end wall's (y, z) plane (mm): its inner
    face lies on the line of a hole edge whose outward unit normal is ``normal``; it spans
    ``inner`` .. ``outer`` from the hole's ``centre`` along the normal and ``across``
    (lo, hi) along the edge (direction: the normal turned +90 deg)."""

    centre: tuple[float, float]
    normal: tuple[float, float]
    inner: float
    outer: float
    across: tuple[float, float]

    @property
    def tangent(self) -> Array:
        """(2,) unit vector along the edge."""
        return np.array([-self.normal[1], self.normal[0]])

    def corners(self) -> Array:
        """(4, 2) corners in (y, z)."""
        c, u, t = np.asarray(self.centre), np.asarray(self.normal), self.tangent
        return np.array([c + a * u + b * t for a in (self.inner, self.outer) for b in self.across])


RING_SPLITS = 3
"""How many times :func:`ring_boxes` may halve an edge's wedge to keep a box where it fits."""


def ring_boxes(poly: Array, centre: Array, half: float,
               fits: Callable[[RingBox], bool] = lambda box: True) -> list[RingBox]:
    """Boxes whose union covers the square ``centre`` +- ``half`` (which holds the convex
    polygon ``poly``, (n, 2) counter-clockwise around ``centre``) minus ``poly``, none
    entering ``poly``: one per edge, or a few per edge where one would not ``fit``.

    A box on edge k lies on the outer side of the edge's line, so it never enters the
    polygon. It covers the part of the square minus the polygon in a wedge from
    ``centre`` through two points of edge k: every point there is beyond edge k's line
    (it is outside the polygon, and in that wedge the polygon's boundary is edge k), and
    that part is convex (wedge, square and half-plane), so its extent along the edge's
    normal and along the edge is reached at its corners: the two edge points, where the
    wedge's rays leave the square, and the square's corners inside the wedge. The edges'
    wedges fill the plane. When a box does not ``fit``, its wedge is halved, at most
    ``RING_SPLITS`` times; raises :class:`InputError` past that.
    """
    n = poly.shape[0]
    square = np.array([[-half, -half], [half, -half], [half, half], [-half, half]])
    rel = poly - centre
    boxes: list[RingBox] = []

    def cover(a: Array, b: Array, s0: float, s1: float, depth: int) -> None:
        p0, p1 = a + s0 * (b - a), a + s1 * (b - a)
        mid = (a + b) / 2.0
        u = mid / np.linalg.norm(mid)
        t = np.array([-u[1], u[0]])
        inside = square[[_in_wedge(q, p0, p1) for q in square]]
        pts = np.vstack([p0, p1, _ray_exit(p0, half), _ray_exit(p1, half), inside])
        along, side = pts @ u, pts @ t
        box = RingBox((float(centre[0]), float(centre[1])), (float(u[0]), float(u[1])), float(mid @ u),
                      float(along.max()), (float(side.min()), float(side.max())))
        if fits(box):
            boxes.append(box)
        elif depth < RING_SPLITS:
            cover(a, b, s0, (s0 + s1) / 2.0, depth + 1)
            cover(a, b, (s0 + s1) / 2.0, s1, depth + 1)
        else:
            raise InputError("the wall around a hole is too narrow for its convex pieces")

    for k in range(n):
        cover(rel[k], rel[(k + 1) % n], 0.0, 1.0, 0)
    return boxes


def _in_wedge(q: Array, p0: Array, p1: Array) -> bool:
    """True when ``q`` lies in the wedge from the origin through ``p0`` then ``p1``
    (counter-clockwise, under 180 deg)."""
    return bool(p0[0] * q[1] - p0[1] * q[0] > 0.0 and q[0] * p1[1] - q[1] * p1[0] > 0.0)


def _ray_exit(direction: Array, half: float) -> Array:
    """Where the ray from the origin along ``direction`` leaves the square +- ``half``."""
    scale = half / float(np.abs(direction).max())
    point: Array = direction * scale
    return point


def _box_mesh(lo: tuple[float, float, float], hi: tuple[float, float, float]) -> trimesh.Trimesh:
    lo_a, hi_a = np.asarray(lo), np.asarray(hi)
    centre = trimesh.transformations.translation_matrix((lo_a + hi_a) / 2)
    mesh: trimesh.Trimesh = trimesh.creation.box(extents=hi_a - lo_a, transform=centre)
    return mesh


def _ring_box_mesh(box: RingBox, x0: float, x1: float) -> trimesh.Trimesh:
    """A ring box swept from x0 to x1: a box turned about x (8 vertices, 12 faces)."""
    u = np.array([0.0, *box.normal])
    t = np.array([0.0, *box.tangent])
    lo, hi = box.across
    centre = np.array([(x0 + x1) / 2.0, *box.centre]) + u * (box.inner + box.outer) / 2.0 + t * (lo + hi) / 2.0
    frame = np.eye(4)
    frame[:3, 0], frame[:3, 1], frame[:3, 2] = (1.0, 0.0, 0.0), u, t
    frame[:3, 3] = centre
    mesh: trimesh.Trimesh = trimesh.creation.box(extents=(x1 - x0, box.outer - box.inner, hi - lo), transform=frame)
    return mesh


def _inside_wall(box: RingBox, c: CaseSpec) -> bool:
    """True when the box lies in the end wall's (y, z) rectangle."""
    corners = box.corners()
    return bool(np.all(np.abs(corners[:, 0]) <= c.half_y + 1e-9) and np.all(corners[:, 1] >= c.bottom - 1e-9)
                and np.all(corners[:, 1] <= c.top + 1e-9))


def _clear_of(box: RingBox, centre: Array, radius: float) -> bool:
    """True when the box stays outside the disc (``centre``, ``radius``), hence outside
    the hole polygon inscribed in it."""
    c, u, t = np.asarray(box.centre), np.asarray(box.normal), box.tangent
    d = centre - c
    along = float(np.clip(d @ u, box.inner, box.outer))
    across = float(np.clip(d @ t, *box.across))
    return float(np.linalg.norm(d - along * u - across * t)) >= radius


def case_pieces(c: CaseSpec, tess: Tessellation) -> list[ConvexPiece]:
    """The case as boxes whose union is exactly the :func:`case_mesh` solid (world, mm).

    ``base``; per end wall (``end_px``, ``end_nx``) a ring of ``hole_segments`` turned
    boxes around each bearing hole (``{wall}_counter_{k}``, ``{wall}_main_{k}``, see
    :func:`ring_boxes`, each in the square of side 2 x the bearing radius around its hole)
    and five boxes for the rest (``{wall}_ny``, ``_py`` beside the squares, ``_low``,
    ``_mid``, ``_high`` below, between and above them); ``side_ny_front``, ``_rear``,
    ``_sill``, ``_lintel`` and the same for ``side_py``; with a lid ``lid_nx``, ``lid_px``,
    ``lid_ny``, ``lid_py``. The ring boxes overlap each other and the wall boxes; none
    leaves the solid. A convex piece can hold at most one side of a convex hole, so an
    exact cover has at least ``hole_segments`` pieces per hole.

    Raises :class:`InputError` when the holes' squares do not fit in the wall apart from
    each other, or a ring box would leave the wall or enter the other hole."""
    plates = plate_boxes(c)
    pieces = [ConvexPiece("base", _box_mesh(*plates["base"]), True)]
    zc, zm = c.bearing_centres_z
    r = c.bearing_radius
    if not (r < c.half_y and c.bottom < zc - r and zc + r <= zm - r and zm + r < c.top):
        raise InputError(f"{r:g} mm bearing holes at z = {zc:g} and {zm:g} mm do not fit in the end wall "
                         f"(y -{c.half_y:g}..{c.half_y:g}, z {c.bottom:g}..{c.top:g} mm) apart from each other")
    centres = (np.array([0.0, zc]), np.array([0.0, zm]))
    rings = {}
    for hole, ctr, other in (("counter", centres[0], centres[1]), ("main", centres[1], centres[0])):
        def fits(box: RingBox, other: Array = other) -> bool:
            return _inside_wall(box, c) and _clear_of(box, other, r)
        try:
            rings[hole] = ring_boxes(_hole_polygon(c, tess, float(ctr[1])), ctr, r, fits)
        except InputError as exc:
            raise InputError(f"{r:g} mm bearing holes at z = {zc:g} and {zm:g} mm leave too little end wall "
                             "around each other for the case's convex pieces") from exc
    walls = (("end_px", (c.inner_half_x, c.outer_half_x)), ("end_nx", (-c.outer_half_x, -c.inner_half_x)))
    width = max(2, len(str(tess.hole_segments - 1)))
    for wall, (x0, x1) in walls:
        for hole, boxes in rings.items():
            pieces += [ConvexPiece(f"{wall}_{hole}_{k:0{width}d}", _ring_box_mesh(b, x0, x1), True)
                       for k, b in enumerate(boxes)]
        oy = c.half_y
        frame = {
            "ny": ((x0, -oy, c.bottom), (x1, -r, c.top)),
            "py": ((x0, r, c.bottom), (x1, oy, c.top)),
            "low": ((x0, -r, c.bottom), (x1, r, zc - r)),
            "mid": ((x0, -r, zc + r), (x1, r, zm - r)),
            "high": ((x0, -r, zm + r), (x1, r, c.top)),
        }
        pieces += [ConvexPiece(f"{wall}_{k}", _box_mesh(*b), True) for k, b in frame.items()
                   if b[1][2] > b[0][2]]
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
