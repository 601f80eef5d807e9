"""The manifest that ties one run's outputs together: ``manifest.json`` in an output
folder (format ``treemission.manifest/1``) lists the files that belong to one path file,
each with its SHA-256. ``run``/``plan`` start a new one (deleting the files the previous
manifest listed, when their bytes are unchanged) and finish it last; stage commands
(``verify``, ``render``, ``figures``) add their outputs to it when it belongs to the same
path file and strike the names they overwrite from it otherwise.
"""

from __future__ import annotations

import json
from collections.abc import Collection, Sequence
from pathlib import Path
from typing import Any

from ..errors import InputError
from ..files import same_file, sha256_file, shown, write_json_atomic

MANIFEST_FILE = "manifest.json"
MANIFEST_FORMAT = "treemission.manifest/1"


def _entry(file: Path) -> dict[str, Any]:
    return {"sha256": sha256_file(file), "bytes": file.stat().st_size}


def read_manifest(folder: Path) -> dict[str, Any] | None:
    """The treemission manifest in ``folder``, or None when there is none, it cannot be
    read, or the file of that name is something else (a user's own manifest.json is
    never touched)."""
    try:
        doc = json.loads((Path(folder) / MANIFEST_FILE).read_text(encoding="utf-8"))
    except (OSError, UnicodeDecodeError, ValueError, RecursionError):
        return None
    if not (isinstance(doc, dict) and doc.get("format") == MANIFEST_FORMAT
            and isinstance(doc.get("outputs"), dict) and isinstance(doc.get("path"), str)):
        return None
    return doc


def check_manifest_slot(folder: Path) -> None:
    """Raise :class:`InputError` when ``folder`` holds a file named like the manifest
    that is not a treemission manifest: a run would replace a file it did not write."""
    target = Path(folder) / MANIFEST_FILE
    if (target.exists() or target.is_symlink()) and read_manifest(folder) is None:
        raise InputError(f"{shown(target)} is not a treemission manifest, and a run would replace it")


def check_set_slot(target: Path, own: Collection[str]) -> None:
    """Raise :class:`InputError` when writing ``target`` would take a file of a run set
    that is not a stage command's to replace: the folder's treemission manifest itself,
    or a file it lists under a name not in ``own`` (the names the command makes, e.g.
    ``verification.json`` for ``verify``)."""
    target = Path(target)
    doc = read_manifest(target.parent)
    if doc is None:
        return
    if target.name == MANIFEST_FILE:
        raise InputError(f"{shown(target)} is the manifest of the run in {shown(target.parent)}; no report replaces it")
    if target.name in doc["outputs"] and target.name not in own:
        raise InputError(f"{shown(target)} is a file of the run in {shown(target.parent)} (its manifest lists it); "
                         f"only the command that makes it replaces it")


def _unchanged(folder: Path, name: str, entry: object) -> bool:
    """True when ``folder/name`` is a regular file whose bytes hash as ``entry`` says."""
    file = folder / name
    if Path(name).name != name or not isinstance(entry, dict) or not file.is_file() or file.is_symlink():
        return False
    try:
        return sha256_file(file) == entry.get("sha256")
    except OSError:
        return False


class RunManifest:
    """The manifest of one ``run``/``plan`` in ``folder`` (one instance per command).

    :meth:`begin` replaces the previous manifest by the new set's (empty, incomplete), then
    removes the previous set: every file the old manifest listed whose bytes are
    unchanged. Each :meth:`add` records a file
    just written (and rewrites the manifest, so an interrupted run leaves a manifest
    that says which files it finished and ``"complete": false``); :meth:`finish` marks
    it complete. ``path`` is the name of the run's path file in ``folder``.
    """

    def __init__(self, folder: Path, path: str, seed: int) -> None:
        self.folder = Path(folder)
        self.path = path
        self.seed = int(seed)
        self._outputs: dict[str, dict[str, Any]] = {}

    def begin(self, keep: Sequence[Path] = ()) -> list[Path]:
        """Remove the previous run's outputs (never a file in ``keep``); returns what
        was removed."""
        removed: list[Path] = []
        old = read_manifest(self.folder)
        if old is not None:
            # The new, empty set's manifest first: when it cannot be written (a full
            # disk), the folder is left as it was.
            self._write(complete=False)
            for name, entry in old["outputs"].items():
                file = self.folder / name
                if name != MANIFEST_FILE and _unchanged(self.folder, name, entry) and not any(
                        same_file(file, k) for k in keep):
                    file.unlink(missing_ok=True)
                    removed.append(file)
        return removed

    def add(self, file: Path) -> None:
        """Record ``file`` (in ``folder``) with its hash and rewrite the manifest."""
        file = Path(file)
        self._outputs[file.name] = _entry(file)
        self._write(complete=False)

    def finish(self) -> Path:
        """Mark the set complete; returns the manifest's path."""
        return self._write(complete=True)

    def _write(self, complete: bool) -> Path:
        return write_json_atomic({"format": MANIFEST_FORMAT, "complete": complete, "seed": self.seed,
                                  "path": self.path, "outputs": dict(self._outputs)},
                                 self.folder / MANIFEST_FILE)


def update_manifest(written: Sequence[Path], source_sha256: str) -> None:
    """Keep the manifests next to ``written`` true after a stage command wrote them from
    the path file whose bytes hash to ``source_sha256``.

    In each folder holding a treemission manifest: when that manifest's path file has
    this hash, the written files join it; otherwise the names just overwritten are
    struck from it (they no longer belong to its path file). Folders without one get none.
    """
    by_folder: dict[Path, list[Path]] = {}
    for file in written:
        by_folder.setdefault(Path(file).parent, []).append(Path(file))
    for folder, files in by_folder.items():
        doc = read_manifest(folder)
        if doc is None:
            continue
        outputs: dict[str, Any] = doc["outputs"]
        ours = outputs.get(doc["path"], {})
        same = isinstance(ours, dict) and ours.get("sha256") == source_sha256
        for file in files:
            if same:
                outputs[file.name] = _entry(file)
            else:
                outputs.pop(file.name, None)
        write_json_atomic(doc, folder / MANIFEST_FILE)



__all__ = ["MANIFEST_FILE", "MANIFEST_FORMAT", "RunManifest", "check_manifest_slot", "check_set_slot", "read_manifest",
           "update_manifest"]
