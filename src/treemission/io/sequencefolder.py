"""A sequence's output folder as the workflow's sink: the sequence file first, each
step's verification, the figures, the videos and the page, each written atomically and
entered in the folder's manifest as soon as it is in place (:mod:`.manifest`)."""

from __future__ import annotations

import hashlib
from collections.abc import Sequence
from pathlib import Path
from typing import Any

from ..files import json_bytes, write_data
from ..sim.replay import VerificationReport
from ..workflow.sequence import SequenceResult, Step
from ..workflow.teardown import step_name
from .runfolder import ManifestFolder
from .sequencefile import SequenceFile, sequence_document

SEQUENCE_FILE = "sequence.json"


class SequenceFolder(ManifestFolder):
    """The folder of one ``sequence`` command: ``sequence.json`` first
    (:class:`~treemission.io.runfolder.ManifestFolder`); ``file`` is the written
    sequence file, once there is one."""

    def __init__(self, folder: Path, seed: int, keep: Sequence[Path] = ()) -> None:
        super().__init__(folder, SEQUENCE_FILE, seed, keep)
        self.file: SequenceFile | None = None

    def sequence(self, result: SequenceResult) -> str:
        """Write ``sequence.json``."""
        doc = sequence_document(result)
        data = json_bytes(doc)
        with self.open(SEQUENCE_FILE) as tmp:
            write_data(tmp, data)
        self.file = SequenceFile(result.source, result.name, result.seed, result.steps, result.stuck, doc,
                                 self.folder / SEQUENCE_FILE, hashlib.sha256(data).hexdigest())
        return SEQUENCE_FILE

    def step_verification(self, index: int, step: Step, report: VerificationReport) -> str:
        """Write ``stepN_PART_verification.json``, naming the sequence file and the step."""
        doc: dict[str, Any] = report.to_json()
        if self.file is not None:
            doc["sequence"] = {"file": SEQUENCE_FILE, "sha256": self.file.sha256, "step": index + 1,
                               "part": step.part}
        name = f"{step_name(index, step.part)}_verification.json"
        with self.open(name) as tmp:
            write_data(tmp, json_bytes(doc))
        return name


__all__ = ["SEQUENCE_FILE", "SequenceFolder"]
