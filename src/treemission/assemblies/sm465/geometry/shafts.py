"""Shaft meshes in the shaft's own frame.

Shaft frame: the axis is local +z, pointing from the start face to the far end; the
origin is the axis midpoint, so the start face is at z = -length/2. Lengths in mm.

- :func:`planning_shaft` builds every part as a cylinder at its outermost radius, with
  polygons that circumscribe the true circle: the mesh encloses the real part.
- :func:`detailed_shaft` builds helical and spur gear teeth, synchroniser teeth, collar
  profiles and the centre bores of both end faces.
"""

from __future__ import annotations

import manifold3d as mf
import trimesh

from ....errors import InputError
from .polygons import (
    circumscribed_polygon,
    collar_profile,
    gear_profile,
    inscribed_polygon,
    synchro_profile,
)
from .solids import prism, revolved, to_trimesh, union
from .spec import PartKind, ShaftPart, ShaftSpec, Tessellation, TransmissionSpec


def _axial(shaft: ShaftSpec, s: float) -> float:
    """Local z (mm) of the axial position ``s`` measured from the start face."""
    return s - shaft.half_length


def planning_shaft(shaft: ShaftSpec, tess: Tessellation, inflate: float = 0.0) -> trimesh.Trimesh:
    """Cylinder model: the core and every part as circumscribing prisms, unioned.

    ``inflate`` (mm) grows every cylinder by that much in radius and at both ends: the
    result contains every point within ``inflate`` of the cylinder model, which lets a
    sampled motion check certify the motion between its samples.
    """
    if inflate < 0:
        raise InputError(f"inflate must be >= 0 mm, got {inflate}")
    d = inflate
    z0, z1 = _axial(shaft, 0.0) - d, _axial(shaft, shaft.length) + d
    n = tess.shaft_segments
    solids = [prism(circumscribed_polygon(shaft.core_radius + d, n), z0, z1)]
    for part in shaft.parts:
        poly = circumscribed_polygon(part.radius + d, n)
        solids.append(prism(poly, _axial(shaft, part.start) - d, _axial(shaft, part.end) + d))
    return to_trimesh(union(solids))


def _detailed_part(part: ShaftPart, shaft: ShaftSpec, spec: TransmissionSpec) -> mf.Manifold:
    a, b = _axial(shaft, part.start), _axial(shaft, part.end)
    tess = spec.tessellation
    if part.kind is PartKind.HELICAL:
        poly = gear_profile(part.radius, spec.gear_teeth)
        return prism(poly, a, b, spec.helix_twist_deg, tess.helical_divisions)
    if part.kind is PartKind.SPUR:
        return prism(gear_profile(part.radius, spec.gear_teeth), a, b)
    if part.kind is PartKind.SYNCHRO:
        return prism(synchro_profile(part.radius, spec.synchro_teeth), a, b)
    return revolved(collar_profile(part.radius, a, b), tess.detail_segments)


def detailed_shaft(shaft: ShaftSpec, spec: TransmissionSpec) -> trimesh.Trimesh:
    """Detailed model: tooth profiles, collars, and a centre bore in each end face."""
    n = spec.tessellation.detail_segments
    z0, z1 = _axial(shaft, 0.0), _axial(shaft, shaft.length)
    core = prism(inscribed_polygon(shaft.core_radius, n), z0, z1)
    body = union([core, *(_detailed_part(p, shaft, spec) for p in shaft.parts)])
    bore = inscribed_polygon(shaft.bore_radius, n)
    eps = 1.0  # the bore cutters poke out of the end faces so the difference is clean
    bores = union([
        prism(bore, z0 - eps, z0 + shaft.bore_depth),
        prism(bore, z1 - shaft.bore_depth, z1 + eps),
    ])
    return to_trimesh(body - bores)
