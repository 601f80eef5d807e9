"""Build the SM-465 :class:`~treemission.model.assembly.Assembly` from its parameters.

The static parts are the countershaft (at its pose) and the case; the moving part is
the mainshaft, axially symmetric about its +z, which the parametric code can grow by
any margin exactly. Collision meshes are the planning (cylinder) model, visual meshes
the detailed model, and the convex pieces for MuJoCo are exact by construction: the
shafts' prisms and the case's boxes and fan prisms. Lengths mm.

Variants (``--set key=value``, :class:`Sm465Options`): the bearing-hole radius, and a
lid on the open top with a centred rectangular opening. The start follows from the
bearing play (:func:`derived_start`); the goal stands upright above the case's top.
"""

from __future__ import annotations

import dataclasses
import functools
import math
from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np

from ...errors import InputError
from ...geometry.rotations import from_matrix
from ...geometry.sphere import rotation_from_axis, to_axis_form
from ...model.assembly import (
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
from ...units import STEEL_DENSITY, m_to_mm
from .geometry import PLATE_LABELS, Transmission, TransmissionSpec, planning_shaft, plate_boxes
from .geometry.spec import CaseSpec
from .inertia import shaft_inertia
from .prisms import shaft_collision_prisms

RESOLUTION = 5.0
"""mm of point travel between the first collision samples of a motion."""

CLEARANCE = 1.0
"""mm every accepted state keeps from the case, the countershaft and the floor."""

START_LIFT = 10.0
"""mm the default start lifts the mainshaft above its assembled pose in +z."""

FULL_LIFT_PLAY = 12.0
"""mm of radial bearing play from which the start is the assembled pose lifted
``START_LIFT``: it leaves 2 mm between the tail and the top of the bearing hole."""

START_SHIFT = 2.0
"""mm the derived start (less play than ``FULL_LIFT_PLAY``) moves the mainshaft in +x, off
the end-face plane x = 6 that its 2nd gear shares with the countershaft's 3rd counter gear."""

START_REASON = (
    "start = assembled pose lifted {lift:g} mm in +z: in the cylinder model the meshing "
    "gears touch the countershaft at exactly the sum of their tip radii (the contact "
    "vanishes between 8 and 8.5 mm of lift), so the real shaft first lifts straight up, "
    "which its {play:g} mm of play in the bearing hole allows"
)

DERIVED_START_REASON = (
    "start = assembled pose moved {shift:g} mm in +x and lifted {lift:g} mm in +z, derived from the "
    "{play:g} mm of play in the bearing hole (a {full:g} mm lift needs {full_play:g} mm): in the cylinder "
    "model the meshing gears touch the countershaft at exactly the sum of their tip radii, and at x = 6 the "
    "mainshaft's 2nd gear and the countershaft's 3rd counter gear share an end-face plane with overlapping "
    "radii; the shift parts that plane by {shift:g} mm, and a lift of half the play leaves {lift:g} mm both "
    "to the meshing gears and to the top of the bearing hole"
)

MODEL_NOTE = (
    "The case's collision pieces are boxes whose union is exactly its planning mesh: axis-aligned boxes for "
    "the base plate, the side walls around their PTO windows and the end walls around their bearing holes, "
    "and around each hole (a {n}-gon inscribed in the {r:g} mm circle, at most {sag:.2f} mm inside it) a ring "
    "of {n} turned boxes, each lying on one side of the hole; boxes overlap, none leaves the case. The shafts' "
    "pieces are the planning mesh's prisms, one per part. In the "
    "assembled pose (the `start` keyframe before its lift) the cylinder model's meshing gears touch the "
    "countershaft at distance 0: their tip radii add up to the 115 mm between the axes, and at x = 6 mm the "
    "mainshaft's 2nd gear and the countershaft's 3rd counter gear have flush end faces (one plane, "
    "overlapping radii), so MuJoCo reports contacts there; the `start` keyframe is clear of both."
)
"""What the model's README says about its bodies and pieces (the assembly's ``model`` note)."""

GOAL_CLEARANCE = 22.5
"""mm between the top of the case (walls, or lid) and the lower end face of the upright
goal pose."""

CAST_IRON_DENSITY = 7200.0
"""kg/m^3 of the case (grey cast iron), for the mass a model gives it; the shafts are steel."""

VOLUME = Box((-250.0, -200.0, 62.5), (250.0, 200.0, 572.5))
"""Working volume of the mainshaft's axis midpoint (mm) for the open case; a lid raises
its top by the lid's thickness, so the goal keeps the same room above it."""

BEARING_RADIUS_MAX = 55.0
"""mm: the largest bearing radius accepted. The two holes of an end wall are 115 mm
apart, so at 57.5 mm they would meet; 55 leaves 5 mm of wall between them."""

LID_THICKNESS_RANGE = (1.0, 100.0)
"""mm: the lid thicknesses accepted."""

LID_CLEARANCE = 5.0
"""mm the lid opening must leave on each side of the mainshaft's largest gear, in x and
in y, for the shaft to pass upright (so at least 130 + 2 x 5 = 140 mm)."""

LID_RIM = 5.0
"""mm of lid the opening must leave on every side."""

_RGBA = {
    "case": (0.35, 0.55, 0.85, 0.3),
    "countershaft": (0.95, 0.55, 0.15, 1.0),
    "mainshaft": (0.78, 0.22, 0.2, 1.0),
}

CAMERAS = (
    Camera("overview", position=(620.0, -800.0, 562.5), target=(-20.0, 0.0, 302.5)),
    Camera("side", position=(0.0, -1100.0, 332.5), target=(0.0, 0.0, 312.5)),
)


@dataclass(frozen=True)
class Sm465Options:
    """Parameters a user may set (``--set key=value``), mm.

    ``bearing_radius``: radius of the bearing holes in both end walls (the shafts' core
    is 18 mm). ``lid``: a plate on the open top, ``lid_thickness`` thick, with a centred
    rectangular opening ``lid_opening_x`` by ``lid_opening_y``. The default opening lets
    the mainshaft (130 mm across its largest gear) out upright: 150 mm across the shafts,
    and 240 mm along them, room for the gear end to rise out while the tail is still in
    its bearing hole (at 220 mm the planner finds no way out in 20 000 iterations).
    """

    bearing_radius: float = 40.0
    lid: bool = False
    lid_thickness: float = 25.0
    lid_opening_x: float = 240.0
    lid_opening_y: float = 150.0

    def case(self, base: CaseSpec | None = None) -> CaseSpec:
        """The case spec of these options (on ``base``, default the reference case)."""
        return dataclasses.replace(base or CaseSpec(), bearing_radius=self.bearing_radius, lid=self.lid,
                                   lid_thickness=self.lid_thickness,
                                   lid_opening=(self.lid_opening_x, self.lid_opening_y))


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
    pieces = tuple(ConvexPiece(f"case_{p.name}", p.mesh, p.is_box)
                   for p in tr.case_pieces)
    regions = tuple(Region(PLATE_LABELS[key], lo, hi) for key, (lo, hi) in plate_boxes(tr.spec.case).items())
    return StaticPart("case", tr.case, visual=tr.case, pieces=Decomposition(pieces, exact=True), regions=regions,
                      rgba=_RGBA["case"], density=CAST_IRON_DENSITY)


def _mainshaft(tr: Transmission) -> MovingPart:
    inertia = shaft_inertia(tr.mainshaft_detailed)
    mass = MassProperties(inertia.mass, (0.0, 0.0, float(m_to_mm(inertia.com_z))), inertia.diaginertia)
    grow = functools.partial(planning_shaft, tr.spec.mainshaft, tr.spec.tessellation)
    return MovingPart("mainshaft", tr.mainshaft, mass, visual=tr.mainshaft_detailed,
                      pieces=_prisms("mainshaft", tr), axis=(0.0, 0.0, 1.0), grow=grow, rgba=_RGBA["mainshaft"])


Pose = tuple[float, float, float, float, float]


def derived_start(spec: TransmissionSpec) -> tuple[Pose, str]:
    """The start pose (x, y, z, theta, phi) for ``spec``'s bearing play, and why.

    With at least ``FULL_LIFT_PLAY`` of play: the assembled pose lifted ``START_LIFT``,
    (80, 0, 250, pi/2, 0) for the reference case. With less, a 10 mm lift would hit
    the top of the bearing hole: the shaft moves ``START_SHIFT`` in +x, off the end-face
    plane its 2nd gear shares with the 3rd counter gear, and lifts by half the play, so
    that it keeps the same clearance to the meshing gears below and to the top of the
    bearing hole above.
    """
    x, y, z, th, ph = spec.assembled_pose
    play = spec.case.bearing_radius - spec.mainshaft.core_radius
    if play >= FULL_LIFT_PLAY:
        return (x, y, z + START_LIFT, th, ph), START_REASON.format(lift=START_LIFT, play=play)
    lift = play / 2.0
    reason = DERIVED_START_REASON.format(shift=START_SHIFT, lift=lift, play=play, full=START_LIFT,
                                         full_play=FULL_LIFT_PLAY)
    return (x + START_SHIFT, y, z + lift, th, ph), reason


def goal_pose(spec: TransmissionSpec) -> Pose:
    """Removed: upright above the middle of the case, its lower end face
    ``GOAL_CLEARANCE`` above the case's top (walls or lid): (0, 0, 512.5, 0, 0) open."""
    return (0.0, 0.0, spec.case.lid_top + spec.mainshaft.half_length + GOAL_CLEARANCE, 0.0, 0.0)


def _model_note(spec: TransmissionSpec) -> str:
    n, r = spec.tessellation.hole_segments, spec.case.bearing_radius
    return MODEL_NOTE.format(n=n, r=r, sag=r * (1.0 - math.cos(math.pi / n)))


def sm465_assembly(spec: TransmissionSpec | None = None) -> Assembly:
    """The SM-465 removal problem for ``spec`` (default: the reference geometry)."""
    tr = Transmission(spec or TransmissionSpec())
    s = tr.spec
    counter = StaticPart("countershaft", tr.countershaft, placement=_placement(s.countershaft_pose),
                         visual=tr.countershaft_detailed, pieces=_prisms("countershaft", tr),
                         rgba=_RGBA["countershaft"], density=STEEL_DENSITY)
    start, reason = derived_start(s)
    play = s.case.bearing_radius - s.mainshaft.core_radius
    # Less play than the derived start's full lift: the first steps out of the bearing
    # pocket must fit in it, so a planner step moves the shaft at most the play.
    step = play if play < FULL_LIFT_PLAY else None
    rise = s.case.lid_top - s.case.top
    volume = Box(VOLUME.lower, (VOLUME.upper[0], VOLUME.upper[1], VOLUME.upper[2] + rise))
    return Assembly(
        name="sm465",
        static=(counter, _case_part(tr)),
        moving=_mainshaft(tr),
        start=_placement(start),
        goal=_placement(goal_pose(s)),
        volume=volume,
        floor=Floor(s.case.bottom),
        cameras=CAMERAS,
        notes=(("start", reason), ("model", _model_note(s))),
        description="SM-465 four-speed manual transmission: take the mainshaft out past the countershaft",
        resolution=RESOLUTION,
        clearance=CLEARANCE,
        step_size=step,
    )


def _number(key: str, text: str) -> float:
    try:
        value = float(text)
    except ValueError:
        raise InputError(f"sm465 setting {key} must be a number, got {text!r}") from None
    if not math.isfinite(value):
        raise InputError(f"sm465 setting {key} must be finite, got {text!r}")
    return value


def _flag(key: str, text: str) -> bool:
    word = text.strip().lower()
    if word not in ("true", "false"):
        raise InputError(f"sm465 setting {key} must be true or false, got {text!r}")
    return word == "true"


def _parse(key: str, text: str) -> float | bool:
    return _flag(key, text) if PARAMETERS[key].type in (bool, "bool") else _number(key, text)


def check_options(options: Sm465Options, spec: TransmissionSpec | None = None) -> None:
    """Raise :class:`InputError` (one line, naming the setting and its range) when an
    option is out of range: the bearing radius, the lid's thickness, and an opening that
    must fit inside the lid and let the mainshaft's largest gear through."""
    s = spec or TransmissionSpec()
    core, case = s.mainshaft.core_radius, s.case
    r = options.bearing_radius
    if not core < r <= BEARING_RADIUS_MAX:
        raise InputError(f"sm465 setting bearing_radius must be above the {core:g} mm shaft core and at most "
                         f"{BEARING_RADIUS_MAX:g} mm, got {r:g}")
    lid_keys = ("lid_thickness", "lid_opening_x", "lid_opening_y")
    if not options.lid:
        return
    lo, hi = LID_THICKNESS_RANGE
    if not lo <= options.lid_thickness <= hi:
        raise InputError(f"sm465 setting lid_thickness must be from {lo:g} to {hi:g} mm, got "
                         f"{options.lid_thickness:g}")
    gear = 2.0 * s.mainshaft.max_radius
    need = gear + 2.0 * LID_CLEARANCE
    for key, outer in zip(lid_keys[1:], (2.0 * case.outer_half_x, 2.0 * case.half_y), strict=True):
        value = getattr(options, key)
        most = outer - 2.0 * LID_RIM
        if not need <= value <= most:
            raise InputError(f"sm465 setting {key} must be from {need:g} mm (the mainshaft's {gear:g} mm gear with "
                             f"{LID_CLEARANCE:g} mm each side) to {most:g} mm (a {LID_RIM:g} mm rim of the "
                             f"{outer:g} mm lid), got {value:g}")


def spec_from_settings(values: Mapping[str, str]) -> TransmissionSpec:
    """The transmission spec of parameters given as text, e.g. ``{"bearing_radius": "26"}``
    or ``{"lid": "true", "lid_opening_x": "180"}``. Raises :class:`InputError` for an
    unknown key (listing the known ones), a value that is not a number (or true/false for
    ``lid``), a value out of range, lid settings without ``lid=true``."""
    unknown = sorted(set(values) - set(PARAMETERS))
    if unknown:
        raise InputError(f"unknown sm465 setting {unknown[0]!r}; settings: {', '.join(sorted(PARAMETERS))}")
    options = Sm465Options(**{k: _parse(k, v) for k, v in values.items()})  # type: ignore[arg-type]
    stray = sorted(k for k in values if k.startswith("lid_"))
    if stray and not options.lid:
        raise InputError(f"sm465 setting {stray[0]} needs lid=true")
    base = TransmissionSpec()
    check_options(options, base)
    return dataclasses.replace(base, case=options.case(base.case))


def assembly_from_settings(values: Mapping[str, str]) -> Assembly:
    """The SM-465 with parameters given as text (:func:`spec_from_settings`). (A bearing
    radius whose derived start keeps too little clearance is refused when a plan checks
    its start, like any start.)"""
    return sm465_assembly(spec_from_settings(values))
