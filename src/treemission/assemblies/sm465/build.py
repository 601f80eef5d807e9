"""Build the SM-465 :class:`~treemission.assembly.record.Assembly` from its parameters.

The static parts are the countershaft (at its pose) and the case; the moving part is
the mainshaft, axially symmetric about its +z, which the parametric code can grow by
any margin exactly. Collision meshes are the planning (cylinder) model, visual meshes
the detailed model, and the convex pieces for MuJoCo are exact by construction: the
shafts' prisms and the case's boxes and fan prisms. Lengths mm.
"""

from __future__ import annotations

import dataclasses
import functools
import math
from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np

from ...assembly.record import (
    Assembly,
    Box,
    Camera,
    ConvexPiece,
    Decomposition,
    Floor,
    MassProperties,
    MovingPart,
    Placement,
    Region,
    StaticPart,
)
from ...errors import InputError
from .geometry import PLATE_LABELS, Transmission, TransmissionSpec, planning_shaft, plate_boxes
from .inertia import shaft_inertia
from .prisms import shaft_collision_prisms
from ...pose import rotation_from_axis, to_axis_form
from ...space.rotations import from_matrix
from ...units import m_to_mm

START_LIFT = 10.0
"""mm the default start lifts the mainshaft above its assembled pose in +z."""

START_REASON = (
    "start = assembled pose lifted {lift:g} mm in +z: in the cylinder model the meshing "
    "gears touch the countershaft at exactly the sum of their tip radii (the contact "
    "vanishes between 8 and 8.5 mm of lift), so the real shaft first lifts straight up, "
    "which its {play:g} mm of play in the bearing hole allows"
)

GOAL_CLEARANCE = 22.5
"""mm between the top of the walls and the lower end face of the upright goal pose."""

VOLUME = Box((-250.0, -200.0, 50.0), (250.0, 200.0, 560.0))
"""Working volume of the mainshaft's axis midpoint (mm)."""

_RGBA = {
    "case": (0.35, 0.55, 0.85, 0.3),
    "countershaft": (0.95, 0.55, 0.15, 1.0),
    "mainshaft": (0.78, 0.22, 0.2, 1.0),
}

CAMERAS = (
    Camera("overview", position=(620.0, -800.0, 550.0), target=(-20.0, 0.0, 290.0)),
    Camera("side", position=(0.0, -1100.0, 320.0), target=(0.0, 0.0, 300.0)),
)


@dataclass(frozen=True)
class Sm465Options:
    """Parameters a user may set (``--set key=value``)."""

    bearing_radius: float = 40.0


PARAMETERS = {f.name: f for f in dataclasses.fields(Sm465Options)}
"""The settable parameters by name."""


def _placement(pose: tuple[float, float, float, float, float]) -> Placement:
    """A (x, y, z, theta, phi) shaft pose as a placement."""
    q = to_axis_form(np.asarray(pose, dtype=np.float64))
    quat = from_matrix(rotation_from_axis(q[3:6]))
    return Placement((float(q[0]), float(q[1]), float(q[2])), (float(quat[0]), float(quat[1]), float(quat[2]),
                                                              float(quat[3])))


def _prisms(shaft_name: str, tr: Transmission) -> Decomposition:
    shaft = getattr(tr.spec, shaft_name)
    pieces = tuple(ConvexPiece(f"{shaft_name}_{part}", mesh) for part, mesh in
                   shaft_collision_prisms(shaft, tr.spec.tessellation))
    return Decomposition(pieces, exact=True)


def _case_part(tr: Transmission) -> StaticPart:
    pieces = tuple(ConvexPiece(f"case_{p.name}", p.mesh, p.is_box) for p in tr.case_pieces)
    regions = tuple(Region(PLATE_LABELS[key], lo, hi) for key, (lo, hi) in plate_boxes(tr.spec.case).items())
    return StaticPart("case", tr.case, visual=tr.case, pieces=Decomposition(pieces, exact=True), regions=regions,
                      rgba=_RGBA["case"])


def _mainshaft(tr: Transmission) -> MovingPart:
    inertia = shaft_inertia(tr.mainshaft_detailed)
    mass = MassProperties(inertia.mass, (0.0, 0.0, float(m_to_mm(inertia.com_z))), inertia.diaginertia)
    grow = functools.partial(planning_shaft, tr.spec.mainshaft, tr.spec.tessellation)
    return MovingPart("mainshaft", tr.mainshaft, mass, visual=tr.mainshaft_detailed,
                      pieces=_prisms("mainshaft", tr), axis=(0.0, 0.0, 1.0), grow=grow, rgba=_RGBA["mainshaft"])


def sm465_assembly(spec: TransmissionSpec | None = None) -> Assembly:
    """The SM-465 removal problem for ``spec`` (default: the reference geometry)."""
    tr = Transmission(spec or TransmissionSpec())
    s = tr.spec
    counter = StaticPart("countershaft", tr.countershaft, placement=_placement(s.countershaft_pose),
                         visual=tr.countershaft_detailed, pieces=_prisms("countershaft", tr),
                         rgba=_RGBA["countershaft"])
    x, y, z, th, ph = s.assembled_pose
    start = (x, y, z + START_LIFT, th, ph)
    goal = (0.0, 0.0, s.case.top + s.mainshaft.half_length + GOAL_CLEARANCE, 0.0, 0.0)
    play = s.case.bearing_radius - s.mainshaft.core_radius
    return Assembly(
        name="sm465",
        static=(counter, _case_part(tr)),
        moving=_mainshaft(tr),
        start=_placement(start),
        goal=_placement(goal),
        volume=VOLUME,
        floor=Floor(s.case.bottom),
        cameras=CAMERAS,
        notes=(("start", START_REASON.format(lift=START_LIFT, play=play)),),
        description="SM-465 four-speed manual transmission: take the mainshaft out past the countershaft",
    )


def _number(key: str, text: str) -> float:
    try:
        value = float(text)
    except ValueError:
        raise InputError(f"sm465 setting {key} must be a number, got {text!r}") from None
    if not math.isfinite(value):
        raise InputError(f"sm465 setting {key} must be finite, got {text!r}")
    return value


def assembly_from_settings(values: Mapping[str, str]) -> Assembly:
    """The SM-465 with parameters given as text, e.g. ``{"bearing_radius": "26"}``."""
    unknown = sorted(set(values) - set(PARAMETERS))
    if unknown:
        raise InputError(f"unknown sm465 setting {unknown[0]!r}; settings: {', '.join(sorted(PARAMETERS))}")
    options = Sm465Options(**{k: _number(k, v) for k, v in values.items()})
    spec = TransmissionSpec(case=dataclasses.replace(TransmissionSpec().case, bearing_radius=options.bearing_radius))
    return sm465_assembly(spec)
