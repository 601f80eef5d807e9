"""``verification.json``: a MuJoCo replay's report (``treemission.verification/2``) and
what it verified, the path file by name and SHA-256."""

from __future__ import annotations

import json
import os
from pathlib import Path
from typing import Any

from ..files import write_json_atomic
from ..sim.replay import VerificationReport
from .pathfile import PathFile

VERIFICATION_FILE = "verification.json"


def path_identity(path: PathFile, relative_to: Path) -> dict[str, Any]:
    """``{"file", "sha256", "seed", "assembly"}`` of a path file; ``file`` relative to
    ``relative_to`` when on the same drive, else absolute; None for what is unknown."""
    file = None
    if path.file is not None:
        src = Path(path.file).absolute()
        try:
            file = os.path.relpath(src, Path(relative_to).absolute())
        except ValueError:  # another drive (Windows)
            file = str(src)
    plan = path.plan
    return {"file": file, "sha256": path.sha256, "seed": int(plan.seed), "assembly": plan.source.to_json()}


def verification_document(report: VerificationReport, path: PathFile | None, folder: Path) -> dict[str, Any]:
    """``report.to_json()``, with ``"path"`` naming the path file it verified (its file
    relative to ``folder``, where the report is written)."""
    doc = report.to_json()
    if path is not None:
        doc["path"] = path_identity(path, folder)
    return doc


def write_verification(report: VerificationReport, target: Path, path: PathFile | None = None) -> Path:
    """Write the report (:func:`verification_document`) to ``target`` atomically."""
    return write_json_atomic(verification_document(report, path, Path(target).parent), target)


def matching_verification(path: PathFile) -> dict[str, Any] | None:
    """The ``verification.json`` next to ``path``'s file when it verified these very bytes
    (same SHA-256) and holds per-frame data; else None."""
    if path.file is None or path.sha256 is None:
        return None
    try:
        doc = json.loads(Path(path.file).with_name(VERIFICATION_FILE).read_text(encoding="utf-8"))
    except (OSError, ValueError, RecursionError):
        return None
    if (isinstance(doc, dict) and isinstance(doc.get("path"), dict) and doc["path"].get("sha256") == path.sha256
            and isinstance(doc.get("per_frame"), dict)):
        return doc
    return None


__all__ = ["VERIFICATION_FILE", "matching_verification", "path_identity", "verification_document",
           "write_verification"]
