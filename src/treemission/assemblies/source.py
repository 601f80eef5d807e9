"""Where an assembly comes from, as data a path file can store: a built-in assembly with
its settings, or a problem file with the SHA-256 of its bytes. :func:`load_assembly`
makes the assembly again, so that ``verify``, ``render`` and ``figures`` see the very
problem that was planned."""

from __future__ import annotations

import hashlib
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from ..errors import InputError
from ..model.assembly import Assembly

PROBLEM_SUFFIXES = {".toml": "toml", ".cfg": "ompl"}
"""Problem-file formats by file ending: treemission's TOML, OMPL.app's rigid-body .cfg."""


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


def problem_source(path: Path) -> AssemblySource:
    """The source of a problem file, hashing its bytes now."""
    path = Path(path)
    try:
        data = path.read_bytes()
    except OSError as exc:
        raise InputError(f"cannot read the problem file {path} ({exc.strerror or exc})") from exc
    return AssemblySource(problem=path.absolute(), sha256=hashlib.sha256(data).hexdigest())


def load_assembly(source: AssemblySource) -> Assembly:
    """Make the assembly ``source`` names. A problem file whose bytes no longer match the
    recorded SHA-256 is refused: the path was planned for another problem."""
    if source.builtin is not None:
        from . import builtin

        return builtin(source.builtin, dict(source.settings))
    assert source.problem is not None
    path = source.problem
    kind = PROBLEM_SUFFIXES.get(path.suffix.lower())
    if kind is None:
        raise InputError(f"{path}: unknown problem file type {path.suffix!r}; known: "
                         f"{', '.join(sorted(PROBLEM_SUFFIXES))}")
    now = problem_source(path)
    if source.sha256 is not None and now.sha256 != source.sha256:
        raise InputError(f"{path} has changed since the path was planned (SHA-256 differs)")
    if kind == "toml":
        from .toml_problem import read_toml_problem

        return read_toml_problem(path)
    from .ompl_cfg import read_ompl_cfg

    return read_ompl_cfg(path)


__all__ = ["PROBLEM_SUFFIXES", "AssemblySource", "load_assembly", "problem_source"]
