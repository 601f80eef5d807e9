"""State spaces of a rigid moving part: R^3 x S^2 for a part with an axis of symmetry,
SE(3) for any other, R^3 for a part that only translates (named by the assembly).
:func:`space_for` picks the one an assembly's moving part needs."""

from __future__ import annotations

import dataclasses

from ..errors import InputError
from ..model.assembly import Assembly
from .base import (
    MAX_MOTION_TURN,
    MotionSpace,
    SpaceSettings,
    arc_lengths,
    densify,
    frame_count,
    path_length,
    segment_lengths,
    sweep_bound,
)
from .r3 import R3Space
from .r3s2 import R3S2Space
from .se3 import SE3Space

SpaceClass = type[R3S2Space] | type[SE3Space] | type[R3Space]
"""A space's class: its pose layout and pose codec are class-level (static)."""

SPACES: dict[str, SpaceClass] = {"R3xS2": R3S2Space, "SE3": SE3Space, "R3": R3Space}
"""The spaces by the name a path file stores: a new space is its module plus a line here."""


def space_for(assembly: Assembly, settings: SpaceSettings | None = None, kind: str | None = None) -> MotionSpace:
    """The state space of ``assembly``'s moving part: R3xS2 when it has an axis of
    symmetry, else SE3 (the assembly's ``space``, or ``kind``, forces one; R3xS2 needs
    the axis; R3 keeps the orientation of the assembly's start)."""
    part = assembly.moving
    if settings is None:
        steps = 0.12 if assembly.step_size is None else assembly.step_size / part.reach
        settings = SpaceSettings.for_part(assembly.volume, part.reach, steps=steps)
    kind = kind or assembly.space or ("R3xS2" if part.axis is not None else "SE3")
    if kind == "R3xS2" and part.axis is None:
        raise InputError(f"the R3xS2 space needs a part with an axis of symmetry; {part.name} has none")
    if kind not in SPACES:
        raise InputError(f"unknown state space {kind!r}; spaces: {', '.join(SPACES)}")
    if kind == "R3":
        settings = dataclasses.replace(settings, fixed=assembly.start.quat)
    space: MotionSpace = SPACES[kind](settings, part.reach)
    return space


__all__ = ["MAX_MOTION_TURN", "SPACES", "MotionSpace", "R3S2Space", "R3Space", "SE3Space", "SpaceClass",
           "SpaceSettings", "arc_lengths", "densify", "frame_count", "path_length", "segment_lengths", "space_for",
           "sweep_bound"]
