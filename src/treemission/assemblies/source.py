"""Where an assembly comes from, as data a path file can store: a built-in assembly with
its settings, or a problem file with the SHA-256 of its bytes. :func:`load_assembly`
makes the assembly again, so that ``verify``, ``render`` and ``figures`` see the very
problem that was planned."""

from __future__ import annotations

import hashlib
from pathlib import Path

from ..errors import InputError
from ..model.assembly import Assembly
from ..model.source import AssemblySource

PROBLEM_SUFFIXES = {".toml": "toml", ".cfg": "ompl"}
"""Problem-file formats by file ending: treemission's TOML, OMPL.app's rigid-body .cfg."""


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
