"""Where an assembly comes from, as data a path file can store: a built-in assembly with
its settings, or a problem file with the SHA-256 of its bytes and of every file reading
it reads. :func:`read_problem` makes the assembly again, so that ``verify``, ``render``
and ``figures`` see the very problem that was planned, and refuses it when any of those
files changed."""

from __future__ import annotations

import dataclasses
import hashlib
from collections.abc import Callable, Mapping
from pathlib import Path
from typing import TypeVar

from ..errors import InputError
from ..files import shown
from ..limits import MAX_PROBLEM_FILE_BYTES
from ..model.assembly import Assembly
from ..model.disassembly import Disassembly
from ..model.source import AssemblySource
from .meshes import InputFiles, read_input, recording, resolved

PROBLEM_SUFFIXES = {".toml": "toml", ".cfg": "ompl"}
"""Problem-file formats by file ending: treemission's TOML, OMPL.app's rigid-body .cfg."""


def problem_source(path: Path) -> AssemblySource:
    """The source of a problem file, hashing its bytes now (its other files are known
    once it is read: :func:`read_problem`)."""
    path = Path(path)
    data = read_input(path, "problem file", MAX_PROBLEM_FILE_BYTES, record=False)
    return AssemblySource(problem=path.absolute(), sha256=hashlib.sha256(data).hexdigest())


def read_problem(source: AssemblySource) -> tuple[Assembly, AssemblySource]:
    """The assembly ``source`` names and the source with the identity of every file its
    reading read (``files``). A problem file whose bytes no longer match the recorded
    SHA-256, or one of whose files changed since ``source.files`` was recorded, is
    refused (:class:`InputError` naming the file), as soon as that file is read: the path
    was planned for another problem. A source without recorded files (a path file of
    ``treemission.path/2`` or older) has only its problem file checked. A file with
    several removable parts is refused here: it is read by :func:`read_disassembly`."""
    if source.builtin is not None:
        from . import builtin

        return builtin(source.builtin, dict(source.settings)), source

    def toml(path: Path) -> Assembly:
        from .toml_problem import read_toml_problem

        return read_toml_problem(path)

    def ompl(path: Path) -> Assembly:
        from .ompl_cfg import read_ompl_cfg

        return read_ompl_cfg(path)

    return _read_file(source, {"toml": toml, "ompl": ompl})


def read_disassembly(source: AssemblySource) -> tuple[Disassembly, AssemblySource]:
    """The disassembly ``source`` names (a problem with several removable parts; a
    single-part problem is one of one part), checked as :func:`read_problem` checks."""
    if source.builtin is not None:
        from . import builtin_disassembly

        return builtin_disassembly(source.builtin, dict(source.settings)), source

    def toml(path: Path) -> Disassembly:
        from .toml_problem import read_toml_disassembly

        return read_toml_disassembly(path)

    def ompl(path: Path) -> Disassembly:
        from .ompl_cfg import read_ompl_cfg

        return Disassembly.of(read_ompl_cfg(path))

    return _read_file(source, {"toml": toml, "ompl": ompl})


T = TypeVar("T")


def _read_file(source: AssemblySource, readers: Mapping[str, Callable[[Path], T]]) -> tuple[T, AssemblySource]:
    """Read ``source``'s problem file with the reader of its kind, recording (and
    checking) the files it reads."""
    assert source.problem is not None
    path = source.problem
    kind = PROBLEM_SUFFIXES.get(path.suffix.lower())
    if kind is None:
        raise InputError(f"{shown(path)}: unknown problem file type {path.suffix[:20]!r}; known: "
                         f"{', '.join(sorted(PROBLEM_SUFFIXES))}")
    now = problem_source(path)
    if source.sha256 is not None and now.sha256 != source.sha256:
        raise InputError(f"{shown(path)} has changed since the path was planned (SHA-256 differs)")
    expected = dict(source.files) if source.files is not None else None
    files = InputFiles(_folder(path), expected)
    with recording(files):
        record = readers[kind](path)
    files.check()
    return record, dataclasses.replace(source, sha256=source.sha256 or now.sha256, files=files.items())


def _folder(problem: Path) -> Path:
    """The folder the names of a problem's files are relative to: its file's, links followed."""
    return resolved(Path(problem).absolute()).parent


def input_files(source: AssemblySource) -> tuple[Path, ...]:
    """Every file ``source`` is known to read: the problem file and its recorded files
    (absolute); nothing for a built-in assembly."""
    if source.problem is None:
        return ()
    folder = _folder(source.problem)
    return (Path(source.problem).absolute(), *(folder / name for name, _ in source.files or ()))


def load_assembly(source: AssemblySource) -> Assembly:
    """The assembly ``source`` names (:func:`read_problem`, checked the same way)."""
    return read_problem(source)[0]


__all__ = ["PROBLEM_SUFFIXES", "AssemblySource", "input_files", "load_assembly", "problem_source", "read_disassembly",
           "read_problem"]
