"""Settings given as text (``--set key=value``, ``--planner name:key=value,...``) read
into a frozen dataclass by the types of its fields.

A field of type ``bool`` takes ``true``/``false``; ``int`` and ``float`` a finite number;
``str`` any text; ``float | None`` also ``none``. Unknown keys and values of the wrong
type are :class:`~treemission.errors.InputError` with one line naming the valid keys.
"""

from __future__ import annotations

import dataclasses
import math
import typing
from collections.abc import Mapping
from typing import Any, TypeVar

from .errors import InputError

T = TypeVar("T")


def parse_pairs(text: str, what: str) -> dict[str, str]:
    """``"a=1,b=2"`` -> ``{"a": "1", "b": "2"}``; an empty text gives ``{}``."""
    out: dict[str, str] = {}
    for item in (part.strip() for part in text.split(",")) if text.strip() else ():
        key, sep, value = item.partition("=")
        if not sep or not key.strip() or not value.strip():
            raise InputError(f"{what}: an option must be written key=value, got {item!r}")
        if key.strip() in out:
            raise InputError(f"{what}: option {key.strip()!r} is given twice")
        out[key.strip()] = value.strip()
    return out


def _value(text: str, kind: Any, key: str, what: str) -> Any:
    args = typing.get_args(kind)
    if type(None) in args:
        if text.lower() == "none":
            return None
        kind = next(a for a in args if a is not type(None))
    if kind is bool:
        if text.lower() not in ("true", "false"):
            raise InputError(f"{what}: {key} must be true or false, got {text!r}")
        return text.lower() == "true"
    if kind in (int, float):
        try:
            number = int(text) if kind is int else float(text)
        except ValueError:
            raise InputError(f"{what}: {key} must be {'a whole number' if kind is int else 'a number'}, "
                             f"got {text!r}") from None
        if not math.isfinite(number):
            raise InputError(f"{what}: {key} must be finite, got {text!r}")
        return number
    return text


def from_options(cls: type[T], options: Mapping[str, str], what: str) -> T:
    """An instance of the frozen dataclass ``cls`` with the fields ``options`` name set
    from their text (the others at their defaults); ``what`` names the thing in messages
    (e.g. ``"planner rrt-connect"``)."""
    hints = typing.get_type_hints(cls)
    names = [f.name for f in dataclasses.fields(cls)  # type: ignore[arg-type]
             if f.init and not f.name.startswith("_")]
    unknown = sorted(set(options) - set(names))
    if unknown:
        raise InputError(f"{what}: unknown option {unknown[0]!r}; options: {', '.join(names) or 'none'}")
    values = {key: _value(text, hints[key], key, what) for key, text in options.items()}
    return cls(**values)


__all__ = ["from_options", "parse_pairs"]
