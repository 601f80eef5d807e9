"""The sequence file, ``treemission.sequence/1``: a planned disassembly.

A sequence file is JSON::

    {"format": "treemission.sequence/1", "units": {"length": "mm", "angle": "rad"},
     "assembly": {"problem": "box.toml", "sha256": "...", "files": {...}},
     "name": "box", "seed": N, "strategy": "first", "settings": {...},
     "parts": ["cover", "peg"], "order": ["cover", "peg"], "complete": true, "stuck": [],
     "steps": [{"part": "cover", "present": ["peg"], "path": {...}}, ...],
     "attempts": [...], "blockers": {...}, "precedence": [[before, after, why], ...],
     "blocking": {...}, "seconds": 12.5}

``assembly`` names the problem as a path file does (a built-in with its settings, or a
problem file with the SHA-256 of it and of every file it reads). ``order`` lists the
parts in the order they came out, ``stuck`` those that did not. Each step's ``path`` is a
complete ``treemission.path/3`` document of the part's removal in its own state space,
planned with every part of ``present`` (and the fixed parts) in place and every part
taken out before it gone. ``attempts`` record every try, ``blockers`` what each stuck
part's failed searches ran into, ``blocking`` the straight-line blocking relation.
"""

from __future__ import annotations

import hashlib
import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from ..errors import InputError, PathFileError
from ..files import json_bytes, shown, write_bytes_atomic
from ..model.source import AssemblySource
from ..workflow.sequence import SequenceResult, Step
from .pathfile import UNITS, plan_document, plan_from_document, read_json_document

FORMAT = "treemission.sequence/1"


@dataclass(frozen=True)
class SequenceFile:
    """A sequence as its file holds it: the source, the name, the seed, the steps (part,
    parts in place, plan), what did not come out, the document itself, and for a file
    read or written its name and the SHA-256 of its bytes."""

    source: AssemblySource
    name: str
    seed: int
    steps: tuple[Step, ...]
    stuck: tuple[str, ...]
    document: dict[str, Any] = field(repr=False)
    file: Path | None = None
    sha256: str | None = field(default=None, repr=False)

    @property
    def order(self) -> tuple[str, ...]:
        """The parts in the order they came out."""
        return tuple(s.part for s in self.steps)


def _finite(value: float) -> float | None:
    return value if math.isfinite(value) else None


def sequence_document(result: SequenceResult) -> dict[str, Any]:
    """The JSON document of ``result`` (see the module docstring)."""
    return {
        "format": FORMAT,
        "units": dict(UNITS),
        "assembly": result.source.to_json(),
        "name": result.name,
        "seed": int(result.seed),
        "strategy": result.strategy,
        "settings": dict(result.settings),
        "parts": list(result.parts),
        "order": list(result.order),
        "complete": result.complete,
        "stuck": list(result.stuck),
        "steps": [{"part": s.part, "present": list(s.present), "path": plan_document(s.plan)} for s in result.steps],
        "attempts": [{"stage": a.stage, "part": a.part, "present": list(a.present), "seed": a.seed,
                      "success": a.success, "seconds": _finite(a.seconds), "iterations": a.iterations,
                      "reason": a.reason, "touched": dict(a.touched), "length_mm": _finite(a.length_mm)}
                     for a in result.attempts],
        "blockers": {part: dict(result.blockers(part)) for part in result.stuck},
        "precedence": [list(edge) for edge in result.precedence()],
        "blocking": None if result.blocking is None else result.blocking.to_json(),
        "seconds": _finite(result.seconds),
    }


def save_sequence(result: SequenceResult, target: Path) -> SequenceFile:
    """Write ``result`` to ``target`` (atomically); the file as written."""
    doc = sequence_document(result)
    data = json_bytes(doc)
    target = write_bytes_atomic(data, target)
    return SequenceFile(result.source, result.name, result.seed, result.steps, result.stuck, doc, target,
                        hashlib.sha256(data).hexdigest())


def _names(doc: dict[str, Any], key: str, source: Path) -> list[str]:
    value = doc.get(key)
    if not isinstance(value, list) or not all(isinstance(v, str) and v for v in value):
        raise PathFileError(f"{shown(source)}: '{key}' must be a list of part names")
    return value


def load_sequence(source: Path) -> SequenceFile:
    """Read and check a ``treemission.sequence/1`` file: its fields, each step's path
    (as :func:`~treemission.io.pathfile.load_path` checks a path file), that every step's
    path was planned for the sequence's problem, and that the steps' parts in place
    follow from the order. :class:`PathFileError` with a one-line reason otherwise."""
    source = Path(source)
    doc, data = read_json_document(source, "sequence file", "run 'treemission sequence' to make one")
    if not isinstance(doc, dict) or doc.get("format") != FORMAT:
        raise PathFileError(f"{shown(source)}: not a {FORMAT} file (the 'format' field is missing or different)")
    if doc.get("units") != UNITS:
        raise PathFileError(f"{shown(source)}: units must be {UNITS}")
    try:
        assembly = AssemblySource.from_json(doc.get("assembly"))
    except InputError as exc:
        raise PathFileError(f"{shown(source)}: {exc}") from None
    seed = doc.get("seed")
    if not isinstance(seed, int) or isinstance(seed, bool) or not 0 <= seed < 2**63:
        raise PathFileError(f"{shown(source)}: 'seed' must be an integer from 0 to 2**63 - 1")
    name = doc.get("name")
    if not isinstance(name, str):
        raise PathFileError(f"{shown(source)}: 'name' must be the problem's name")
    parts, stuck = _names(doc, "parts", source), _names(doc, "stuck", source)
    rows = doc.get("steps")
    if not isinstance(rows, list):
        raise PathFileError(f"{shown(source)}: 'steps' must be a list")
    steps: list[Step] = []
    left = list(parts)
    for i, row in enumerate(rows):
        where = f"{shown(source)}: 'steps'[{i}]"
        if not isinstance(row, dict) or not isinstance(row.get("part"), str):
            raise PathFileError(f"{where} must be an object with 'part', 'present' and 'path'")
        part = row["part"]
        present = _names({"present": row.get("present", None)}, "present", source)
        if part not in left:
            raise PathFileError(f"{where}: part {part!r} is not one of the parts still in place")
        if sorted(present) != sorted(p for p in left if p != part):
            raise PathFileError(f"{where}: 'present' must list the parts still in place besides {part!r}")
        try:
            plan = plan_from_document(row.get("path"), source)
        except PathFileError as exc:
            raise PathFileError(f"{where}: {str(exc).removeprefix(f'{shown(source)}: ')}") from None
        if plan.source != assembly:
            raise PathFileError(f"{where}: its path was planned for another problem than the sequence's")
        steps.append(Step(part, tuple(present), plan))
        left.remove(part)
    if sorted(stuck) != sorted(left):
        raise PathFileError(f"{shown(source)}: 'stuck' must list the parts no step takes out")
    return SequenceFile(assembly, name, seed, tuple(steps), tuple(stuck), doc, source,
                        hashlib.sha256(data).hexdigest())


def is_sequence_file(path: Path) -> bool:
    """True when ``path`` reads as JSON whose ``format`` is a sequence file's (a cheap
    look, for commands that take either a path or a sequence file)."""
    try:
        with Path(path).open("rb") as fh:
            head = fh.read(4096)
    except OSError:
        return False
    return f'"format": "{FORMAT}"'.encode() in head or f'"format":"{FORMAT}"'.encode() in head


__all__ = ["FORMAT", "SequenceFile", "is_sequence_file", "load_sequence", "save_sequence", "sequence_document"]
