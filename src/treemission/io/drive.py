"""``drive.json``: a driven replay's report (``treemission.drive/1``) and what it drove:
the path file by name and SHA-256, or, for a plan made for the drive, its seed and
problem."""

from __future__ import annotations

from pathlib import Path
from typing import Any

from ..files import write_json_atomic
from ..planning.plan import Plan
from ..sim.replay.dynamic import DriveReport
from .pathfile import PathFile
from .verification import path_identity

DRIVE_FILE = "drive.json"


def drive_document(report: DriveReport, plan: Plan, path: PathFile | None, folder: Path) -> dict[str, Any]:
    """``report.to_json()``, with ``"path"`` naming what was driven: the path file
    (relative to ``folder``, where the report is written), or with ``"file"`` null the
    seed and problem of ``plan``, planned for the drive and not written."""
    doc = report.to_json()
    if path is not None:
        doc["path"] = path_identity(path, folder)
    else:
        doc["path"] = {"file": None, "sha256": None, "seed": int(plan.seed), "assembly": plan.source.to_json()}
    return doc


def write_drive(report: DriveReport, target: Path, plan: Plan, path: PathFile | None = None) -> Path:
    """Write the report (:func:`drive_document`) to ``target`` atomically."""
    return write_json_atomic(drive_document(report, plan, path, Path(target).parent), target)


__all__ = ["DRIVE_FILE", "drive_document", "write_drive"]
