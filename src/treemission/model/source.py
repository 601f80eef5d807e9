"""Where an assembly comes from, as data a path file can store: a built-in assembly with
its settings, or a problem file with the SHA-256 of its bytes and of every file it makes
its readers read (meshes, pieces, visuals)."""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from ..errors import InputError

_SHA256 = re.compile(r"[0-9a-f]{64}")


@dataclass(frozen=True)
class AssemblySource:
    """``builtin`` (a name such as ``"sm465"``) with ``settings`` (``--set`` values as
    text), or ``problem`` (a problem file's path) with ``sha256`` of its bytes and
    ``files``: (name relative to the problem file's folder, SHA-256) of every other file
    reading it reads, sorted; None when not known (a problem not read yet, or a path file
    older than ``treemission.path/3``, which recorded the problem file's hash only)."""

    builtin: str | None = None
    settings: tuple[tuple[str, str], ...] = ()
    problem: Path | None = None
    sha256: str | None = field(default=None, compare=False)
    files: tuple[tuple[str, str], ...] | None = field(default=None, compare=False)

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
            doc: dict[str, Any] = {"problem": str(self.problem), "sha256": self.sha256}
            if self.files is not None:
                doc["files"] = dict(self.files)
            return doc
        return {"builtin": self.builtin, "settings": dict(self.settings)}

    @classmethod
    def from_json(cls, doc: object, files: bool = True) -> AssemblySource:
        """The source a path file names; raises :class:`InputError` if malformed.
        ``files``: whether the document may record the problem's files (``files``, an
        object of name -> SHA-256; ``treemission.path/3``); without them they are not
        known (None)."""
        if not isinstance(doc, dict):
            raise InputError("'assembly' must be an object naming a built-in assembly or a problem file")
        if "problem" in doc:
            if not isinstance(doc["problem"], str) or not isinstance(doc.get("sha256"), str | None):
                raise InputError("'assembly.problem' must be a file name and 'assembly.sha256' a hex string")
            if not doc["problem"] or "\x00" in doc["problem"]:
                raise InputError("'assembly.problem' must be a file name")
            recorded = None
            if files and "files" in doc:
                named = doc["files"]
                if not isinstance(named, dict) or not all(
                        isinstance(k, str) and k and "\x00" not in k and isinstance(v, str) and _SHA256.fullmatch(v)
                        for k, v in named.items()):
                    raise InputError("'assembly.files' must be an object of file names and their SHA-256 (64 hex "
                                     "digits)")
                recorded = tuple(sorted(named.items()))
            return cls(problem=Path(doc["problem"]), sha256=doc.get("sha256"), files=recorded)
        name, settings = doc.get("builtin"), doc.get("settings", {})
        if not isinstance(name, str) or not isinstance(settings, dict) or not all(
                isinstance(k, str) and isinstance(v, str) for k, v in settings.items()):
            raise InputError("'assembly.builtin' must be a name and 'assembly.settings' an object of strings")
        return cls(builtin=name, settings=tuple(sorted(settings.items())))


__all__ = ["AssemblySource"]
