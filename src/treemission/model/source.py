"""Where an assembly comes from, as data a path file can store: a built-in assembly with
its settings, or a problem file with the SHA-256 of its bytes."""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from ..errors import InputError


@dataclass(frozen=True)
class AssemblySource:
    """``builtin`` (a name such as ``"sm465"``) with ``settings`` (``--set`` values as
    text), or ``problem`` (a problem file's path) with ``sha256`` of its bytes."""

    builtin: str | None = None
    settings: tuple[tuple[str, str], ...] = ()
    problem: Path | None = None
    sha256: str | None = field(default=None, compare=False)

    def __post_init__(self) -> None:
        if (self.builtin is None) == (self.problem is None):
            raise InputError("an assembly comes from a built-in name or from a problem file, not both or neither")

    def describe(self) -> str:
        """E.g. ``sm465 (bearing_radius=26)`` or ``problems/peg.toml``."""
        if self.problem is not None:
            return str(self.problem)
        extra = ", ".join(f"{k}={v}" for k, v in self.settings)
        return f"{self.builtin}{f' ({extra})' if extra else ''}"

    def to_json(self) -> dict[str, Any]:
        """JSON-ready dict."""
        if self.problem is not None:
            return {"problem": str(self.problem), "sha256": self.sha256}
        return {"builtin": self.builtin, "settings": dict(self.settings)}

    @classmethod
    def from_json(cls, doc: object) -> AssemblySource:
        """The source a path file names; raises :class:`InputError` if malformed."""
        if not isinstance(doc, dict):
            raise InputError("'assembly' must be an object naming a built-in assembly or a problem file")
        if "problem" in doc:
            if not isinstance(doc["problem"], str) or not isinstance(doc.get("sha256"), str | None):
                raise InputError("'assembly.problem' must be a file name and 'assembly.sha256' a hex string")
            return cls(problem=Path(doc["problem"]), sha256=doc.get("sha256"))
        name, settings = doc.get("builtin"), doc.get("settings", {})
        if not isinstance(name, str) or not isinstance(settings, dict) or not all(
                isinstance(k, str) and isinstance(v, str) for k, v in settings.items()):
            raise InputError("'assembly.builtin' must be a name and 'assembly.settings' an object of strings")
        return cls(builtin=name, settings=tuple(sorted(settings.items())))


__all__ = ["AssemblySource"]
