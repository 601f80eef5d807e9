"""Dimensions of the idealised SM-465 transmission, as frozen dataclasses.

All lengths are millimetres; the defaults are the values of the geometry reference
(``shared/sm465-geometry.md``), with one placement change: the reference centres the
base plate on the origin, here the case stands on the floor z = 0 (every z of the
reference + 12.5 mm), as a MuJoCo Menagerie model does. World frame: x along the
shafts, y across the case, z up, base plate centred on the origin in x and y.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from enum import StrEnum


class PartKind(StrEnum):
    """What a shaft part looks like in the detailed model."""

    HELICAL = "helical"
    SPUR = "spur"
    SYNCHRO = "synchro"
    COLLAR = "collar"


@dataclass(frozen=True)
class ShaftPart:
    """One coaxial part of a shaft.

    ``start`` and ``end`` are positions along the shaft axis in mm, measured from the
    shaft's start face; ``radius`` is the outermost radius in mm.
    """

    name: str
    kind: PartKind
    radius: float
    start: float
    end: float

    @property
    def width(self) -> float:
        """Axial width in mm."""
        return self.end - self.start


@dataclass(frozen=True)
class ShaftSpec:
    """A shaft: a core cylinder with coaxial parts and centre bores in both end faces."""

    name: str
    parts: tuple[ShaftPart, ...]
    core_radius: float = 18.0
    length: float = 330.0
    bore_radius: float = 9.0
    bore_depth: float = 33.0

    @property
    def half_length(self) -> float:
        """Distance in mm from the start face to the axis midpoint (the pose origin)."""
        return self.length / 2.0

    @property
    def max_radius(self) -> float:
        """Largest outermost radius over the core and all parts, mm."""
        return max([self.core_radius, *(p.radius for p in self.parts)])


def _gear(name: str, r: float, a: float, b: float, kind: PartKind = PartKind.HELICAL) -> ShaftPart:
    return ShaftPart(name, kind, r, a, b)


MAINSHAFT = ShaftSpec(
    name="mainshaft",
    parts=(
        _gear("synchro_34_front", 45, 20, 28, PartKind.SYNCHRO),
        _gear("collar_34", 60, 28, 58, PartKind.COLLAR),
        _gear("synchro_34_rear", 45, 58, 66, PartKind.SYNCHRO),
        _gear("gear_3rd", 45, 66, 91),
        _gear("gear_2nd", 53, 91, 116),
        _gear("synchro_12_front", 48, 116, 124, PartKind.SYNCHRO),
        _gear("gear_reverse", 60, 124, 149, PartKind.SPUR),
        _gear("collar_12", 60, 149, 179, PartKind.COLLAR),
        _gear("synchro_12_rear", 48, 179, 187, PartKind.SYNCHRO),
        _gear("gear_1st", 65, 187, 212),
    ),
)

COUNTERSHAFT = ShaftSpec(
    name="countershaft",
    parts=(
        _gear("counter_1st", 50, 38, 63),
        _gear("counter_reverse", 40, 101, 126, PartKind.SPUR),
        _gear("counter_2nd", 62, 134, 159),
        _gear("counter_3rd", 70, 159, 184),
        _gear("counter_drive", 70, 275, 300),
    ),
)


@dataclass(frozen=True)
class CaseSpec:
    """The case: base plate, two end walls with bearing holes, two side walls with PTO
    windows, open at the top unless ``lid``: then a plate ``lid_thickness`` thick lies on
    the walls, as long and wide as the case, with a centred rectangular opening
    ``lid_opening`` (x, y) wide. ``pto_x`` and ``pto_z`` are the PTO window's world x and
    z ranges. Lengths in mm."""

    wall: float = 25.0
    inner_length: float = 280.0
    width: float = 210.0
    wall_height: float = 300.0
    base_thickness: float = 25.0
    bearing_radius: float = 40.0
    main_bearing_height: float = 215.0
    counter_bearing_height: float = 100.0
    pto_x: tuple[float, float] = (-119.0, -21.0)
    pto_z: tuple[float, float] = (47.5, 182.5)
    lid: bool = False
    lid_thickness: float = 25.0
    lid_opening: tuple[float, float] = (240.0, 150.0)

    @property
    def base_top(self) -> float:
        """z of the top face of the base plate (25)."""
        return self.bottom + self.base_thickness

    @property
    def inner_half_x(self) -> float:
        """x of the end walls' inner faces (140)."""
        return self.inner_length / 2.0

    @property
    def outer_half_x(self) -> float:
        """x of the end walls' outer faces (165)."""
        return self.inner_half_x + self.wall

    @property
    def half_y(self) -> float:
        """y of the side walls' outer faces (105)."""
        return self.width / 2.0

    @property
    def inner_half_y(self) -> float:
        """y of the side walls' inner faces (80)."""
        return self.half_y - self.wall

    @property
    def bottom(self) -> float:
        """z of the bottom face of the base plate: 0, the floor the case stands on."""
        return 0.0

    @property
    def top(self) -> float:
        """z of the top edge of the walls (325)."""
        return self.base_top + self.wall_height

    @property
    def lid_top(self) -> float:
        """z of the case's highest face: the top of the lid, or of the walls without one."""
        return self.top + self.lid_thickness if self.lid else self.top

    @property
    def main_bearing_z(self) -> float:
        """z of the mainshaft bearing hole's centre (240)."""
        return self.base_top + self.main_bearing_height

    @property
    def counter_bearing_z(self) -> float:
        """z of the countershaft bearing hole's centre (125)."""
        return self.base_top + self.counter_bearing_height

    @property
    def bearing_centres_z(self) -> tuple[float, float]:
        """z of both bearing holes' centres, countershaft first; both at y = 0."""
        return (self.counter_bearing_z, self.main_bearing_z)


@dataclass(frozen=True)
class Tessellation:
    """How true circles become polygons.

    Shaft circles get ``shaft_segments``-gons that circumscribe the true circle; bearing
    holes get ``hole_segments``-gons inscribed in the true hole. Both choices make the
    mesh enclose the real part, so a path free for the mesh is free for the part.

    A hole's polygon lies at most r (1 - cos(pi / n)) inside its circle: 0.76 mm of the
    40 mm bearing hole at 16 sides, the 22 mm of play around the mainshaft's tail less
    3.5 %. 16 sides keep the case at 4 x 16 + 19 exact boxes (:func:`~.case.case_pieces`;
    every side of a hole needs a piece of its own); 64 would take 275.
    """

    shaft_segments: int = 64
    hole_segments: int = 16
    detail_segments: int = 100
    helical_divisions: int = 8


@dataclass(frozen=True)
class TransmissionSpec:
    """Everything needed to build the transmission."""

    case: CaseSpec = field(default_factory=CaseSpec)
    mainshaft: ShaftSpec = MAINSHAFT
    countershaft: ShaftSpec = COUNTERSHAFT
    tessellation: Tessellation = field(default_factory=Tessellation)
    gear_teeth: int = 25
    helix_twist_deg: float = 15.0
    synchro_teeth: int = 50

    @property
    def countershaft_pose(self) -> tuple[float, float, float, float, float]:
        """Countershaft pose (x, y, z, theta, phi): start face at x = +165, axis to -x."""
        c = self.case
        x_mid = c.outer_half_x - self.countershaft.half_length
        return (x_mid, 0.0, c.counter_bearing_z, math.pi / 2.0, math.pi)

    @property
    def assembled_pose(self) -> tuple[float, float, float, float, float]:
        """Mainshaft assembled pose: start face at x = -85 on the mainshaft bearing axis."""
        return (-85.0 + self.mainshaft.half_length, 0.0, self.case.main_bearing_z, math.pi / 2.0, 0.0)
