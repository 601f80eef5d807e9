"""Built-in assemblies by name. Each is made by code of its own package, which is the
only place that knows its part names."""

from __future__ import annotations

from collections.abc import Callable, Mapping

from ..errors import InputError
from ..model.assembly import Assembly
from ..model.disassembly import Disassembly

Builder = Callable[[Mapping[str, str]], Assembly]
DisassemblyBuilder = Callable[[Mapping[str, str]], Disassembly]


def _sm465(values: Mapping[str, str]) -> Assembly:
    from .sm465 import assembly_from_settings

    return assembly_from_settings(values)


BUILTIN: dict[str, Builder] = {"sm465": _sm465}
"""Builders of the built-in assemblies, each taking its ``--set`` values as text."""


def _sm465_teardown(values: Mapping[str, str]) -> Disassembly:
    from .sm465.teardown import disassembly_from_settings

    return disassembly_from_settings(values)


DISASSEMBLIES: dict[str, DisassemblyBuilder] = {"sm465": _sm465_teardown}
"""Builders of the built-in assemblies that have several removable parts, by name; any
other built-in is a disassembly of its one moving part."""


def builtin_disassembly(name: str, values: Mapping[str, str] | None = None) -> Disassembly:
    """The built-in assembly ``name`` as a disassembly, its parameters set from ``values``."""
    if name in DISASSEMBLIES:
        return DISASSEMBLIES[name](values or {})
    return Disassembly.of(builtin(name, values))


def builtin(name: str, values: Mapping[str, str] | None = None) -> Assembly:
    """The built-in assembly ``name`` with its parameters set from ``values``."""
    if name not in BUILTIN:
        raise InputError(f"unknown assembly {name!r}; built-in assemblies: {', '.join(sorted(BUILTIN))}")
    return BUILTIN[name](values or {})


def parse_settings(items: list[str]) -> dict[str, str]:
    """``["key=value", ...]`` -> ``{"key": "value"}``; raises :class:`InputError` on a bad item."""
    out: dict[str, str] = {}
    for item in items:
        key, sep, value = item.partition("=")
        if not sep or not key.strip() or not value.strip():
            raise InputError(f"a setting must be written key=value, got {item!r}")
        if key.strip() in out:
            raise InputError(f"setting {key.strip()!r} is given twice")
        out[key.strip()] = value.strip()
    return out


__all__ = ["BUILTIN", "DISASSEMBLIES", "builtin", "builtin_disassembly", "parse_settings"]
