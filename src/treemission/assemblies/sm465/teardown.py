"""The SM-465 as a disassembly: the case stays; the lid (with ``lid=true``), the
mainshaft, the countershaft and the cluster gear may leave, tried in that order.

The single-part problem's countershaft is one rigid body whose gears (up to r 70) cannot
pass its r 40 bearing holes and whose core spans both end walls, with less axial play
between its end gears and the walls than the walls are thick: it can never come out.
Here it is what it is in a real SM-465: a pin (the countershaft proper, its core) through
the bearing holes and the bore of a cluster gear (its gears on one tube). The pin slides
out through an end wall; the cluster gear, once the pin and the mainshaft are gone,
lifts out of the top.

The lid is a part of its own here (in the single-part problem it is part of the case):
the plate with its opening, resting ``LID_LIFT`` above the walls so that its start keeps
the clearance the planner keeps. The mainshaft starts where the single-part problem
starts it (:func:`~.build.derived_start`), with its goal. Lengths mm.
"""

from __future__ import annotations

import dataclasses
import functools
import itertools
from collections.abc import Mapping

import numpy as np
import trimesh

from ...model.assembly import Box, ConvexPiece, Decomposition, MassProperties, MovingPart, Placement
from ...model.disassembly import Disassembly, RemovablePart
from ...units import STEEL_DENSITY, m_to_mm
from ..meshes import mass_properties
from .build import (
    _RGBA,
    CAST_IRON_DENSITY,
    _case_part,
    _mainshaft,
    _placement,
    sm465_assembly,
    spec_from_settings,
)
from .geometry import (
    ShaftSpec,
    Transmission,
    TransmissionSpec,
    detailed_shaft,
    lid_opening,
    planning_shaft,
    plate_boxes,
)
from .geometry.polygons import circumscribed_polygon
from .geometry.solids import box, prism, to_trimesh, union
from .inertia import shaft_inertia
from .prisms import shaft_collision_prisms

LID_LIFT = 2.0
"""mm between the walls' top and the lid's underside in the assembled state: the lid
rests on the walls, and twice the SM-465's 1 mm clearance lets its removal start free."""

LID_RISE = 150.0
"""mm the lid's goal lies above its place."""

LID_RGBA = (0.55, 0.6, 0.7, 0.45)

CLUSTER_BORE = 20.0
"""mm: half width of the cluster gear's square bore; the pin (r 18, as a circumscribed
polygon) keeps 2 mm from it, twice the clearance."""

CLUSTER_TUBE_RADIUS = 30.0
"""mm: radius of the tube that joins the cluster gear's gears."""

CLUSTER_GOAL_CLEARANCE = 30.0
"""mm between the case's top and the lifted cluster gear's lowest point at its goal."""

PIN_OVERHANG = 10.0
"""mm the pulled pin's end face lies beyond the -x end wall at its goal."""

CLUSTER_RGBA = (0.95, 0.7, 0.2, 1.0)

PIN_NOTE = ("the countershaft (the pin the cluster gear turns on) sits in both bearing holes and through the cluster "
            "gear's bore; it slides out along its axis through the -x end wall")
CLUSTER_NOTE = ("the cluster gear (the countershaft's gears on one tube, with a bore for the pin) is held by the pin "
                "and, from above, by the mainshaft's gears that mesh with it; its gears cannot pass the bearing "
                "holes, so it lifts out of the open top")
LID_NOTE = "the lid rests on the walls; its start is {lift:g} mm above them, so that it keeps the planner's clearance"


def _lid(spec: TransmissionSpec) -> tuple[MovingPart, Placement]:
    """The lid (its frame at the plate's centre, mm) and its place above the walls."""
    c = spec.case
    lo, hi = plate_boxes(c)["lid"]
    (olo, ohi) = lid_opening(c)
    centre = np.array([(a + b) / 2.0 for a, b in zip(lo, hi, strict=True)])
    plate = box(tuple(np.subtract(lo, centre)), tuple(np.subtract(hi, centre)))
    cut = box((olo[0] - centre[0], olo[1] - centre[1], lo[2] - centre[2] - 1.0),
              (ohi[0] - centre[0], ohi[1] - centre[1], hi[2] - centre[2] + 1.0))
    mesh = to_trimesh(plate - cut)
    (x0, y0, z0), (x1, y1, z1) = np.subtract(lo, centre), np.subtract(hi, centre)
    (ax0, ay0, _), (ax1, ay1, _) = np.subtract(olo, centre), np.subtract(ohi, centre)
    frames = {"nx": ((x0, y0, z0), (ax0, y1, z1)), "px": ((ax1, y0, z0), (x1, y1, z1)),
              "ny": ((ax0, y0, z0), (ax1, ay0, z1)), "py": ((ax0, ay1, z0), (ax1, y1, z1))}
    pieces = Decomposition(tuple(ConvexPiece(f"lid_{k}", trimesh.creation.box(bounds=np.array([a, b])), True)
                                 for k, (a, b) in frames.items()), exact=True)
    part = MovingPart("lid", mesh, mass_properties(mesh, density=CAST_IRON_DENSITY), visual=mesh, pieces=pieces,
                      rgba=LID_RGBA)
    return part, Placement((float(centre[0]), float(centre[1]), float(centre[2] + LID_LIFT)))


def _pin(spec: TransmissionSpec) -> tuple[MovingPart, ShaftSpec]:
    """The countershaft proper: its core alone, the pin the cluster gear turns on."""
    shaft = dataclasses.replace(spec.countershaft, parts=())
    tess = spec.tessellation
    inertia = shaft_inertia(detailed_shaft(shaft, spec))
    mass = MassProperties(inertia.mass, (0.0, 0.0, float(m_to_mm(inertia.com_z))), inertia.diaginertia)
    pieces = Decomposition(tuple(ConvexPiece(f"countershaft_{name}", mesh)
                                 for name, mesh in shaft_collision_prisms(shaft, tess)), exact=True)
    part = MovingPart("countershaft", planning_shaft(shaft, tess), mass, visual=detailed_shaft(shaft, spec),
                      pieces=pieces, axis=(0.0, 0.0, 1.0), grow=functools.partial(planning_shaft, shaft, tess),
                      rgba=_RGBA["countershaft"])
    return part, shaft


def cluster_sections(spec: TransmissionSpec) -> list[tuple[float, float, float]]:
    """The cluster gear as axial sections (z0, z1, radius) in the shaft frame (mm): each
    gear at its radius, the tube of ``CLUSTER_TUBE_RADIUS`` between them."""
    shaft = spec.countershaft
    half = shaft.half_length
    first, last = min(p.start for p in shaft.parts), max(p.end for p in shaft.parts)
    cuts = sorted({first, last, *(p.start for p in shaft.parts), *(p.end for p in shaft.parts)})
    sections = []
    for a, b in itertools.pairwise(cuts):
        radius = max([CLUSTER_TUBE_RADIUS, *(p.radius for p in shaft.parts if p.start <= a and b <= p.end)])
        sections.append((a - half, b - half, radius))
    return sections


def _cluster(spec: TransmissionSpec) -> MovingPart:
    """The cluster gear: the countershaft's gears on a tube, with a square bore of half
    width ``CLUSTER_BORE`` that the pin passes through. Each axial section is four convex
    pieces (the section's polygon beyond each side of the bore), exact by construction."""
    n = spec.tessellation.shaft_segments
    b = CLUSTER_BORE
    pieces: list[ConvexPiece] = []
    solids = []
    big = 10.0 * spec.countershaft.max_radius
    for i, (z0, z1, radius) in enumerate(cluster_sections(spec)):
        section = prism(circumscribed_polygon(radius, n), z0, z1)
        sides = {"px": box((b, -big, z0 - 1), (big, big, z1 + 1)), "nx": box((-big, -big, z0 - 1), (-b, big, z1 + 1)),
                 "py": box((-b, b, z0 - 1), (b, big, z1 + 1)), "ny": box((-b, -big, z0 - 1), (b, -b, z1 + 1))}
        for key, side in sides.items():
            piece = section ^ side
            solids.append(piece)
            pieces.append(ConvexPiece(f"cluster_gear_{i}_{key}", to_trimesh(piece)))
    mesh = to_trimesh(union(solids))
    return MovingPart("cluster_gear", mesh, mass_properties(mesh, density=STEEL_DENSITY), visual=mesh,
                      pieces=Decomposition(tuple(pieces), exact=True), rgba=CLUSTER_RGBA)


def sm465_disassembly(spec: TransmissionSpec | None = None) -> Disassembly:
    """The SM-465 teardown for ``spec``: the case fixed; the lid (when ``spec`` has one),
    the mainshaft and the countershaft removable, in that order."""
    spec = spec or TransmissionSpec()
    single = sm465_assembly(spec)
    open_case = dataclasses.replace(spec, case=dataclasses.replace(spec.case, lid=False))
    tr = Transmission(open_case)
    removable: list[RemovablePart] = []
    if spec.case.lid:
        lid, where = _lid(spec)
        up = Placement((where.position[0], where.position[1], where.position[2] + LID_RISE))
        removable.append(RemovablePart(lid, where, up, note=LID_NOTE.format(lift=LID_LIFT)))
    main = _mainshaft(tr)
    removable.append(RemovablePart(main, single.start, single.goal, note=single.note("start") or ""))
    seat = _placement(spec.countershaft_pose)
    pin, pin_shaft = _pin(spec)
    c = spec.case
    out_x = -(c.outer_half_x + pin_shaft.half_length + PIN_OVERHANG)
    pin_volume = Box((out_x - PIN_OVERHANG, single.volume.lower[1], single.volume.lower[2]), single.volume.upper)
    removable.append(RemovablePart(pin, seat, Placement((out_x, seat.position[1], seat.position[2]), seat.quat),
                                   volume=pin_volume, note=PIN_NOTE))
    lift = c.lid_top + spec.countershaft.max_radius + CLUSTER_GOAL_CLEARANCE
    removable.append(RemovablePart(_cluster(spec), seat, Placement((seat.position[0], seat.position[1], lift),
                                                                   seat.quat), note=CLUSTER_NOTE))
    notes = tuple((k, v) for k, v in single.notes if k != "start")
    return Disassembly(
        name="sm465", fixed=(_case_part(tr),), removable=tuple(removable), volume=single.volume,
        floor=single.floor, cameras=single.cameras, notes=notes,
        description="SM-465 four-speed manual transmission taken apart: lid, mainshaft, countershaft",
        resolution=single.resolution, clearance=single.clearance, step_size=single.step_size)


def disassembly_from_settings(values: Mapping[str, str]) -> Disassembly:
    """The SM-465 teardown with parameters given as text (``--set``, as the single-part
    problem takes them)."""
    return sm465_disassembly(spec_from_settings(values))


__all__ = ["LID_LIFT", "disassembly_from_settings", "sm465_disassembly"]
