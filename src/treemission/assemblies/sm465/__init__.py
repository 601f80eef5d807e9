"""The idealised SM-465 four-speed transmission as an assembly: the mainshaft comes out,
the countershaft and the case stay. Built by the parametric geometry code."""

from __future__ import annotations

from .build import PARAMETERS, Sm465Options, assembly_from_settings, sm465_assembly

__all__ = ["PARAMETERS", "Sm465Options", "assembly_from_settings", "sm465_assembly"]
