"""An assembly with several parts that may leave: the record a disassembly sequence is
planned over.

A :class:`Disassembly` holds the parts that never move (``fixed``), the parts that may
be taken out (``removable``, each a :class:`RemovablePart`: its meshes in its own
frame, where it sits in the assembly, where it must go), and what every removal shares
(working volume, floor, cameras, default collision settings). :meth:`Disassembly.stage`
turns it into the single-part :class:`~treemission.model.assembly.Assembly` of one step:
that part moving, every part still in place an obstacle. Lengths mm, quaternions
(w, x, y, z).
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass

import numpy as np

from ..errors import InputError
from .assembly import Assembly, Box, Camera, Floor, Goal, MovingPart, Placement, StaticPart


@dataclass(frozen=True)
class RemovablePart:
    """A part that may be taken out: ``part`` (meshes in its own frame, mass, optional
    axis), its ``placement`` in the assembly (the start of its removal), its ``goal``
    (None: the disassembly's ``goal``), and, where it differs from the disassembly's,
    its collision ``resolution`` / ``clearance`` / planner ``step_size`` (mm) and its state
    space by name (``space``; None: by its axis) and its working ``volume`` (None: the
    disassembly's). ``note`` says why it sits where it does."""

    part: MovingPart
    placement: Placement
    goal: Goal | None = None
    resolution: float | None = None
    clearance: float | None = None
    step_size: float | None = None
    space: str | None = None
    volume: Box | None = None
    note: str = ""

    @property
    def name(self) -> str:
        """The part's name."""
        return self.part.name

    def as_static(self) -> StaticPart:
        """The part as an obstacle where it sits (its collision mesh, which for a part
        with an axis read from a file is the hull it sweeps when it spins: an obstacle at
        least as large as the part)."""
        p = self.part
        volume_m3 = abs(float(p.collision.volume)) * 1e-9 if p.collision.is_volume else 0.0
        density = p.mass.mass / volume_m3 if volume_m3 > 0 else None
        return StaticPart(p.name, p.collision, placement=self.placement, visual=p.visual, pieces=p.pieces,
                          rgba=p.rgba, density=density)


@dataclass(frozen=True)
class Disassembly:
    """Parts that stay (``fixed``) and parts that may leave (``removable``, in the order
    a sequence tries them), in one working ``volume`` (mm, world: where a moving part's
    frame origin stays), with an optional ``floor``, ``cameras``, a default ``goal`` for
    removable parts that bring none, and default collision settings for every step."""

    name: str
    fixed: tuple[StaticPart, ...]
    removable: tuple[RemovablePart, ...]
    volume: Box
    goal: Goal | None = None
    floor: Floor | None = None
    cameras: tuple[Camera, ...] = ()
    notes: tuple[tuple[str, str], ...] = ()
    description: str = ""
    resolution: float | None = None
    clearance: float | None = None
    step_size: float | None = None

    def __post_init__(self) -> None:
        if not self.removable:
            raise InputError(f"{self.name}: a disassembly needs at least one removable part")
        names = [p.name for p in self.fixed] + [p.name for p in self.removable]
        dupes = sorted({n for n in names if names.count(n) > 1})
        if dupes:
            raise InputError(f"{self.name}: part names must be unique, {dupes[0]!r} is given twice")
        if {"floor", "world"} & set(names):
            raise InputError(f"{self.name}: a part may not be named 'floor' or 'world'")
        for r in self.removable:
            if r.goal is None and self.goal is None:
                raise InputError(f"{self.name}: removable part {r.name!r} has no goal and the problem gives no "
                                 f"default goal")
            volume = r.volume or self.volume
            if not volume.contains(np.asarray(r.placement.position, dtype=np.float64)):
                raise InputError(f"{self.name}: removable part {r.name!r} sits at {r.placement.position} mm, "
                                 f"outside its working volume {volume.lower} .. {volume.upper}")

    @property
    def part_names(self) -> tuple[str, ...]:
        """The removable parts' names, in the order a sequence tries them."""
        return tuple(r.name for r in self.removable)

    def removable_part(self, name: str) -> RemovablePart:
        """The removable part ``name``; :class:`InputError` naming the known ones."""
        for r in self.removable:
            if r.name == name:
                return r
        raise InputError(f"{self.name} has no removable part {name!r}; removable parts: "
                         f"{', '.join(self.part_names)}")

    def stage(self, name: str, present: Iterable[str] | None = None) -> Assembly:
        """The single-part problem of taking ``name`` out while the removable parts
        ``present`` (None: all others) are still in place: those and the fixed parts are
        its obstacles."""
        moving = self.removable_part(name)
        here = set(self.part_names if present is None else present) - {name}
        unknown = sorted(here - set(self.part_names))
        if unknown:
            raise InputError(f"{self.name} has no removable part {unknown[0]!r}")
        others = tuple(r.as_static() for r in self.removable if r.name in here)
        goal = moving.goal if moving.goal is not None else self.goal
        assert goal is not None  # __post_init__
        return Assembly(
            name=self.name, static=self.fixed + others, moving=moving.part, start=moving.placement, goal=goal,
            volume=moving.volume or self.volume, floor=self.floor, cameras=self.cameras,
            notes=self.notes + ((("start", moving.note),) if moving.note else ()),
            description=self.description,
            resolution=moving.resolution if moving.resolution is not None else self.resolution,
            clearance=moving.clearance if moving.clearance is not None else self.clearance,
            step_size=moving.step_size if moving.step_size is not None else self.step_size,
            space=moving.space)

    @classmethod
    def of(cls, assembly: Assembly) -> Disassembly:
        """A single-part problem as a disassembly of one removable part."""
        notes = tuple((k, v) for k, v in assembly.notes if k != "start")
        removable = RemovablePart(assembly.moving, assembly.start, assembly.goal, note=assembly.note("start") or "",
                                  space=assembly.space)
        return cls(name=assembly.name, fixed=assembly.static, removable=(removable,), volume=assembly.volume,
                   floor=assembly.floor, cameras=assembly.cameras, notes=notes, description=assembly.description,
                   resolution=assembly.resolution, clearance=assembly.clearance, step_size=assembly.step_size)


__all__ = ["Disassembly", "RemovablePart"]
