"""The idealised SM-465 four-speed transmission as an assembly: the mainshaft comes out,
the countershaft and the case stay. Built by the parametric geometry code.

The builder (:mod:`.build`) is imported on first use, so that the parametric geometry
(:mod:`.geometry`) can be imported on its own, without the MJCF and collision code the
builder uses.
"""

from __future__ import annotations

import importlib
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    from .build import PARAMETERS, Sm465Options, assembly_from_settings, derived_start, goal_pose, sm465_assembly

__all__ = ["PARAMETERS", "Sm465Options", "assembly_from_settings", "derived_start", "goal_pose", "sm465_assembly"]


def __getattr__(name: str) -> Any:
    if name in __all__:
        return getattr(importlib.import_module(".build", __name__), name)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
