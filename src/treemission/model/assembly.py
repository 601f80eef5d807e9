"""The assembly record: everything a removal problem is, as data.

Every stage (collision checking, the state space, planning, the MJCF writer, replay,
rendering, figures, bench, CLI) takes an :class:`Assembly` and nothing else about the
problem. Lengths are mm, masses kg, inertia kg m^2, angles rad; static geometry is in
the world frame, the moving part's in its own part frame. Quaternions are (w, x, y, z).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Protocol

import numpy as np
import trimesh
from numpy.typing import NDArray

from ..errors import InputError

Array = NDArray[np.float64]
Vec3 = tuple[float, float, float]
Quat = tuple[float, float, float, float]
RGBA = tuple[float, float, float, float]


@dataclass(frozen=True)
class Placement:
    """A rigid placement of the moving part: its frame's origin at ``position`` (mm,
    world) and its orientation ``quat`` (w, x, y, z), part frame to world."""

    position: Vec3
    quat: Quat = (1.0, 0.0, 0.0, 0.0)

    def __post_init__(self) -> None:
        values = (*self.position, *self.quat)
        if len(self.position) != 3 or len(self.quat) != 4 or not np.all(np.isfinite(values)):
            raise InputError(f"a placement needs 3 finite position and 4 finite quaternion numbers, got {values}")
        if abs(float(np.linalg.norm(self.quat)) - 1.0) > 1e-6:
            raise InputError(f"a placement's quaternion must have unit length, got {self.quat}")

    def rotation(self) -> Array:
        """The rotation matrix (3, 3), part frame to world."""
        w, x, y, z = self.quat
        return np.array([
            [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
            [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
            [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
        ])


@dataclass(frozen=True)
class ConvexPiece:
    """One convex piece of a part for engines that collide meshes as convex hulls: a name,
    its closed convex mesh (mm, the part's frame) and whether it is a box (in any
    orientation; models give it a box geom)."""

    name: str
    mesh: trimesh.Trimesh
    is_box: bool = False


@dataclass(frozen=True)
class Region:
    """A named box (mm, the part's frame) used to say where on a part a contact is, e.g.
    ``Region("end wall +x", lo, hi)``."""

    label: str
    lower: Vec3
    upper: Vec3


@dataclass(frozen=True)
class Decomposition:
    """Convex pieces standing for a mesh, and how faithful they are: ``exact`` when their
    union is the mesh's solid by construction; otherwise ``error_mm`` is the measured
    two-sided Hausdorff distance between the pieces' surface and the mesh's."""

    pieces: tuple[ConvexPiece, ...]
    exact: bool
    error_mm: float = 0.0


RESOLUTION_FRACTION = 0.03
"""A problem's default collision resolution as a fraction of its moving part's reach
(5 mm for a part that reaches 166 mm)."""

CLEARANCE_FRACTION = 0.006
"""A problem's default clearance as a fraction of its moving part's reach (1 mm for a part
that reaches 166 mm)."""

IDENTITY = Placement((0.0, 0.0, 0.0))
"""The placement that leaves a part where its meshes are."""


@dataclass(frozen=True)
class StaticPart:
    """A part that does not move, placed at ``placement``: ``collision`` (closed mesh, mm,
    part frame) is what the planner checks against; ``visual`` is for pictures (the
    collision mesh if None); ``pieces`` the convex decomposition for MuJoCo (made by the
    MJCF writer if None); ``regions`` name where on it a contact is; ``density``
    (kg/m^3) of its material, for the mass a model gives it (None: the exporter's
    default)."""

    name: str
    collision: trimesh.Trimesh
    placement: Placement = IDENTITY
    visual: trimesh.Trimesh | None = None
    pieces: Decomposition | None = None
    regions: tuple[Region, ...] = ()
    rgba: RGBA = (0.6, 0.6, 0.65, 1.0)
    density: float | None = None


@dataclass(frozen=True)
class MassProperties:
    """Mass (kg), centre of mass (mm, part frame) and principal moments (kg m^2) about it,
    with ``frame`` the principal axes' orientation (w, x, y, z) in the part frame."""

    mass: float
    com: Vec3
    inertia: Vec3
    frame: Quat = (1.0, 0.0, 0.0, 0.0)


class Grower(Protocol):
    """Makes a copy of a part grown by a margin: a closed mesh (mm, part frame) holding
    every point within ``margin`` mm of the part."""

    def __call__(self, margin: float) -> trimesh.Trimesh:
        """The grown copy."""
        ...


@dataclass(frozen=True)
class MovingPart:
    """The part to take out. ``collision`` (mesh, mm, part frame) is what the planner
    moves; ``axis`` is the part-frame unit axis of symmetry (then R3 x S2 is its state
    space, which has no roll: the collision mesh must then enclose the part at every turn
    about the axis, as the hull of its solid of revolution does), else None (SE(3)).
    ``grow`` makes exact grown copies where the geometry is parametric; without it the
    checker measures distances to the mesh itself."""

    name: str
    collision: trimesh.Trimesh
    mass: MassProperties
    visual: trimesh.Trimesh | None = None
    pieces: Decomposition | None = None
    axis: Vec3 | None = None
    grow: Grower | None = field(default=None, compare=False)
    rgba: RGBA = (0.78, 0.22, 0.2, 1.0)
    spin_growth: float | None = None
    """For a part with an axis whose collision mesh is the hull of its solid of
    revolution (a part read from a file): how far (mm) the hull reaches beyond the part;
    None when the collision mesh itself encloses the real, round part at every roll (the
    SM-465's planning model, by construction)."""

    @property
    def reach(self) -> float:
        """Largest distance (mm) of any collision-mesh point from the part frame's origin:
        a turn by an angle a moves no point of the part more than reach * a."""
        return float(np.max(np.linalg.norm(np.asarray(self.collision.vertices), axis=1)))


@dataclass(frozen=True)
class Box:
    """An axis-aligned box, ``lower`` to ``upper`` (mm, world)."""

    lower: Vec3
    upper: Vec3

    def __post_init__(self) -> None:
        if not all(np.isfinite((*self.lower, *self.upper))):
            raise InputError(f"a box needs finite corners, got {self.lower} .. {self.upper}")
        if any(hi <= lo for lo, hi in zip(self.lower, self.upper, strict=True)):
            raise InputError(f"a box must have lower < upper on every axis, got {self.lower} .. {self.upper}")

    def contains(self, point: Array) -> bool:
        """True when ``point`` (3,) lies in the closed box."""
        return bool(np.all(np.asarray(self.lower) <= point) and np.all(point <= np.asarray(self.upper)))


@dataclass(frozen=True)
class OutsideBox:
    """A goal region: the moving part wholly outside ``box`` (every collision-mesh vertex
    outside it, which for a box means the part's solid is outside too)."""

    box: Box


Goal = Placement | OutsideBox


@dataclass(frozen=True)
class Floor:
    """The plane z = ``height`` (mm): everything below it is solid, as MuJoCo's floor."""

    height: float


@dataclass(frozen=True)
class Camera:
    """A fixed camera looking from ``position`` at ``target`` (mm, world), z up, with
    vertical field of view ``fovy`` (degrees)."""

    name: str
    position: Vec3
    target: Vec3
    fovy: float = 45.0


@dataclass(frozen=True)
class Assembly:
    """A removal problem: the static parts, the floor, the moving part, where it starts,
    where it must go, the working volume its frame origin stays in, and cameras.

    ``notes`` holds prose keyed by topic, e.g. ``notes["start"]``: why the start is where
    it is (``-v`` prints it).
    """

    name: str
    static: tuple[StaticPart, ...]
    moving: MovingPart
    start: Placement
    goal: Goal
    volume: Box
    floor: Floor | None = None
    cameras: tuple[Camera, ...] = ()
    notes: tuple[tuple[str, str], ...] = ()
    description: str = ""
    resolution: float | None = None
    """Default collision resolution (mm) for this problem: how far any point of the part
    may move between the first samples of a motion; None: :data:`RESOLUTION_FRACTION` of
    the part's reach (:attr:`default_resolution`)."""
    clearance: float | None = None
    """Default clearance (mm) every accepted state keeps; None: :data:`CLEARANCE_FRACTION`
    of the part's reach, at most half the resolution (:attr:`default_clearance`)."""
    step_size: float | None = None
    """mm one planner step may move the part, where the problem's tight spots call for
    less than the default (0.12 of the part's reach); None for the default."""
    space: str | None = None
    """The moving part's state space by name (``treemission.spaces.SPACES``), e.g. a
    translation-only one; None: R3xS2 for a part with an axis, else SE3."""

    def __post_init__(self) -> None:
        names = [p.name for p in self.static]
        if len(set(names)) != len(names):
            raise InputError(f"static part names must be unique, got {names}")
        reserved = {"floor", "world", self.moving.name}  # MuJoCo names its world body "world"
        clash = reserved & set(names)
        if clash:
            raise InputError(f"a static part may not be named {sorted(clash)[0]!r}")

    @property
    def default_resolution(self) -> float:
        """mm: the problem's own collision resolution, or a fraction of the part's reach."""
        return self.resolution if self.resolution is not None else RESOLUTION_FRACTION * self.moving.reach

    @property
    def default_clearance(self) -> float:
        """mm: the problem's own clearance, or a fraction of the part's reach (at most half
        the resolution)."""
        if self.clearance is not None:
            return self.clearance
        return min(CLEARANCE_FRACTION * self.moving.reach, self.default_resolution / 2.0)

    def note(self, topic: str) -> str | None:
        """The note on ``topic``, or None."""
        return dict(self.notes).get(topic)

    @property
    def obstacle_names(self) -> tuple[str, ...]:
        """Every obstacle the moving part must stay clear of: the static parts by name,
        and ``"floor"`` when there is a floor."""
        return tuple(p.name for p in self.static) + (("floor",) if self.floor is not None else ())
